// The vertex side of shadow.glsl: the light-space clip position, interpolated per fragment.
uniform mat4 uLightViewProjection;
out vec4 vLightClip;

void passLightClip(vec3 world) {
    vLightClip = uLightViewProjection * vec4(world, 1.0);
}
