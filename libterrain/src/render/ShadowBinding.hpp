#pragma once

#include "gl/Program.hpp"

namespace terrain {
class ShadowPass;
}

namespace terrain::detail {

// Sets what shaders/shadow.glsl reads: the shadow map on texture `unit`, the light's matrix and
// the biases, or uShadowEnabled = 0 when `shadow` is null. `program` must be current.
void bindShadow(const gl::Program& program, const ShadowPass* shadow, GLuint unit);

} // namespace terrain::detail
