#version 330 core
#include "fog.glsl"

in vec2 vUv;
in float vAlpha;
in float vDistance;

uniform sampler2D uSprite;
uniform vec4 uColour;

out vec4 fragColour;

void main() {
    vec4 sprite = texture(uSprite, vUv);
    float alpha = sprite.a * uColour.a * vAlpha;
    if (alpha < 0.004) {
        discard;
    }
    // Far particles fade out into the distance fog like everything else.
    fragColour = vec4(sprite.rgb * uColour.rgb, alpha * (1.0 - fogAmount(vDistance, 0.0)));
}
