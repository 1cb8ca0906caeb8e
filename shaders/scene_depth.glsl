// The frame's depth drawn before this pass, as a texture (FrameInputs::sceneDepth), and the
// distance along the view axis it stands for.
uniform sampler2D uSceneDepth;
uniform vec2 uDepthParams; // the view's projection [2][2] and [3][2] (perspective)

// A depth-buffer value back to distance along the view axis: the inverse of the projection's
// z row, z_ndc = (A z + B) / -z.
float viewDepthOf(float depth) {
    return uDepthParams.y / (2.0 * depth - 1.0 + uDepthParams.x);
}
