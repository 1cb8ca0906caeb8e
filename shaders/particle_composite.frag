#version 330 core
// A low-resolution particle layer (premultiplied colour, coverage in alpha, once multiplied by
// uLayerTint) over the frame, drawn with blend GL_ONE, GL_ONE_MINUS_SRC_ALPHA and filtered
// bilinearly up to the frame's pixels.
in vec2 vUv;

uniform sampler2D uLayer;
uniform vec4 uLayerTint;

out vec4 fragColour;

void main() {
    fragColour = texture(uLayer, vUv) * uLayerTint;
}
