#pragma once

#include <terrain/GlContext.hpp>
#include <terrain/Image.hpp>

namespace terrain::test {

// The foundation's golden scene, drawn with the gl layer alone: a checker texture is rendered
// through an FBO pass into a render target, which then textures two lit, intersecting quads drawn
// with depth testing into the context's default framebuffer. Returns the frame.
Image renderFoundationScene(GlContext& context);

} // namespace terrain::test
