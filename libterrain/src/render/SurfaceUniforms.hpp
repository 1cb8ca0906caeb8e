#pragma once

#include "gl/Program.hpp"

#include <terrain/FrameInputs.hpp>

namespace terrain::detail {

// Texture units shared by every lit surface, so passes never fight over them.
inline constexpr GLuint kShadowMapUnit = 7;

// Sets what shaders/lighting.glsl, fog.glsl and shadow.glsl read, plus uViewProjection, uEye
// and uClipPlane, from one frame's inputs. `program` must be current.
void setSurfaceUniforms(const gl::Program& program, const FrameInputs& frame);

} // namespace terrain::detail
