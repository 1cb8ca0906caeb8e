#version 330 core
// Depth-only terrain for shadow maps: writes nothing but depth, and nothing where the field has
// a hole, so holes let light through.
#include "terrain_holes.glsl"

in vec3 vWorld;
in float vHole;

void main() {
    if (inHole(vWorld, vHole)) {
        discard;
    }
}
