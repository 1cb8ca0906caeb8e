// The scene's light as surfaces see it: a sun (uLightPosition.w = 0, direction uToLight) or a
// point light at uLightPosition.xyz (w = 1).
uniform vec3 uToLight;        // unit vector toward the sun
uniform vec4 uLightPosition;  // xyz: the light's position; w: 1 for a point light, 0 for a sun

vec3 toLightAt(vec3 world) {
    return uLightPosition.w > 0.5 ? normalize(uLightPosition.xyz - world) : uToLight;
}
