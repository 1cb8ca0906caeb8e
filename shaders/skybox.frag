#version 330 core
in vec3 vDirection;

uniform samplerCube uSky;
uniform bool uSkyFogEnabled;
uniform vec3 uSkyFogColour;
uniform float uFogSkyBlend;

out vec4 fragColour;

void main() {
    vec3 sky = texture(uSky, vDirection).rgb;
    if (uSkyFogEnabled) {
        // Thicker toward the horizon, as distance fog would be on a real horizon.
        float horizon = 1.0 - clamp(normalize(vDirection).y * 2.0, 0.0, 1.0);
        sky = mix(sky, uSkyFogColour, uFogSkyBlend * horizon);
    }
    fragColour = vec4(sky, 1.0);
}
