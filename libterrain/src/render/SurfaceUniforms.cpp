#include "render/SurfaceUniforms.hpp"

#include "render/ShadowBinding.hpp"

namespace terrain::detail {

void setSurfaceUniforms(const gl::Program& program, const FrameInputs& frame) {
    program.set("uViewProjection", frame.view.viewProjection());
    program.set("uEye", frame.view.eye);
    program.set("uClipPlane",
                frame.view.clipEnabled ? frame.view.clipPlane : glm::vec4(0, 0, 0, 1));
    program.set("uToLight", frame.light.toLight());
    program.set("uLightPosition",
                glm::vec4(frame.light.position.value(), frame.light.directional ? 0.0f : 1.0f));
    program.set("uLightColour", frame.light.colour * frame.light.intensity);
    program.set("uLit", frame.lighting ? 1 : 0);
    program.set("uFogEnabled", frame.fog.enabled ? 1 : 0);
    program.set("uFogColour", frame.fog.colour);
    program.set("uFogStart", frame.fog.start);
    program.set("uFogEnd", frame.fog.end);
    program.set("uFogHeightDensity", frame.fog.heightDensity);
    program.set("uFogHeightFalloff", frame.fog.heightFalloff);
    bindShadow(program, frame.shadow, kShadowMapUnit);
}

} // namespace terrain::detail
