// Direction through texel coordinates uv (0..1) of cube face `face` (0..5 = +X, -X, +Y, -Y, +Z,
// -Z), following the GL cube map convention, so a face rendered with this matches sampling.
vec3 cubeFaceDirection(int face, vec2 uv) {
    vec2 c = uv * 2.0 - 1.0;
    if (face == 0) return normalize(vec3(1.0, -c.y, -c.x));
    if (face == 1) return normalize(vec3(-1.0, -c.y, c.x));
    if (face == 2) return normalize(vec3(c.x, 1.0, c.y));
    if (face == 3) return normalize(vec3(c.x, -1.0, -c.y));
    if (face == 4) return normalize(vec3(c.x, -c.y, 1.0));
    return normalize(vec3(-c.x, -c.y, -1.0));
}
