#version 330 core
#include "lighting.glsl"

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;

uniform sampler2D uTexture;
uniform vec4 uTint;
uniform vec3 uToLight;   // direction toward a directional light
uniform vec3 uLightColour;
uniform vec3 uEye;
uniform float uAmbient;
uniform float uDiffuse;
uniform float uSpecular;
uniform float uShininess;
uniform bool uLit;       // false: base colour only

out vec4 fragColour;

void main() {
    vec4 base = texture(uTexture, vUv) * uTint;
    vec3 light = uLit ? phong(vNormal, uToLight, uEye - vWorldPosition, uLightColour, uLightColour * uAmbient,
                                   uDiffuse, uSpecular, uShininess, 0.0)
                           : vec3(1.0);
    fragColour = vec4(base.rgb * light, base.a);
}
