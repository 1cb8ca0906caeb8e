#pragma once

#include "gl/Gl.hpp"

namespace terrain::gl {

// A texture image unit, by the name the render layer gives it (render/TextureUnits.hpp), so a
// sampler and the texture bound for it cannot disagree on a bare number.
struct TextureUnit {
    GLuint index;
};

} // namespace terrain::gl
