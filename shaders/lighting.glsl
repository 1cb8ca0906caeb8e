// Phong lighting shared by every lit surface. Directions point from the surface toward the light
// and toward the eye; all vectors are in world space. `ambientLight` is the ambient term's light
// (the reference: the light's colour times the material's ambient; sky_light.glsl: the sky's).
vec3 phong(vec3 normal, vec3 toLight, vec3 toEye, vec3 lightColour, vec3 ambientLight,
           float diffuse, float specular, float shininess, float shadow) {
    vec3 n = normalize(normal);
    vec3 l = normalize(toLight);
    float lambert = max(dot(n, l), 0.0);
    vec3 r = reflect(-l, n);
    float highlight = specular > 0.0 && lambert > 0.0 ? pow(max(dot(normalize(toEye), r), 0.0), shininess) : 0.0;
    // The reference applies shadow to the diffuse term only; ambient stays.
    return ambientLight + lightColour * ((1.0 - shadow) * (diffuse * lambert + specular * highlight));
}
