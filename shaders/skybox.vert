#version 330 core
layout(location = 0) in vec3 aPosition;

uniform mat4 uViewRotation; // the view without translation: the sky never comes closer
uniform mat4 uProjection;
uniform vec3 uScaleRatio;

out vec3 vDirection;

void main() {
    vDirection = aPosition;
    vec4 clip = uProjection * uViewRotation * vec4(aPosition * uScaleRatio, 1.0);
    gl_Position = clip.xyww; // z = w: depth 1.0 after the divide, the far plane
}
