#pragma once

#include "gl/Framebuffer.hpp"
#include "gl/Renderbuffer.hpp"

#include <terrain/Extent.hpp>

namespace terrain::gl {

// The default framebuffer of a headless context: sRGB RGBA8 colour and 24/8 depth-stencil storage.
class OffscreenTarget {
public:
    OffscreenTarget() = default;
    explicit OffscreenTarget(Extent size);
    GLuint framebuffer() const { return m_framebuffer.id(); }
    Extent size() const { return m_size; }
    void reset(); // deletes the GL objects (while the context is still current)

private:
    Extent m_size;
    Renderbuffer m_colour;
    Renderbuffer m_depth;
    Framebuffer m_framebuffer;
};

// Throws Error unless both sides of `size` are at least 1 and fit the driver's limit.
void checkTargetSize(Extent size, const char* what);

} // namespace terrain::gl
