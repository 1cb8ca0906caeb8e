#version 330 core
// Writes nothing but depth.
void main() {}
