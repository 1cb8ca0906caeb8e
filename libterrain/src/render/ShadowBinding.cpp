#include "render/ShadowBinding.hpp"

namespace terrain::detail {

void bindShadow(const gl::Program& program, const ShadowPass* shadow, GLuint unit) {
    program.set("uShadowMap", int(unit));
    program.set("uShadowEnabled", shadow != nullptr ? 1 : 0);
}

} // namespace terrain::detail
