#pragma once

#include "gl/Framebuffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/Programs.hpp"

#include <terrain/Extent.hpp>
#include <terrain/GlContext.hpp>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <optional>

namespace terrain::detail {

// A colour layer a whole number of times smaller than the frame on each side, which big, soft,
// low-contrast particles (fog puffs) draw into and which is then blended over the frame: a
// quarter of the resolution on each side is a sixteenth of their fill, most of what they cost.
//
// The layer holds premultiplied colour and coverage (blend GL_ONE, GL_ONE_MINUS_SRC_ALPHA into
// it), so compositing it is the same "over" as drawing each particle into the frame, at the
// layer's resolution. Particles of one colour need their coverage alone: "over" keeps the colour
// a multiple of the coverage, colour * coverage, so such a layer is one channel (read as that
// channel in all four, times a tint of the colour and 1): a quarter of the bytes to blend into
// and to filter, which a software rasteriser's full-screen tap feels.
class LowResolutionLayer {
public:
    explicit LowResolutionLayer(GlContext& context);

    // Makes or remakes the layer for a frame of `frame` pixels divided by `divisor`, of coverage
    // alone or of colour and coverage. Call it before binding the textures a draw needs: making
    // a texture binds it on the active unit. Returns false when the driver cannot hold a target
    // of that size: it says why once (a warning) and is not tried again until the size changes.
    // Never throws.
    bool resize(Extent frame, int divisor, bool coverageOnly);
    // Binds the layer (as resized) for drawing, all of it cleared to transparent whatever scissor
    // is on (which stays on), its viewport set.
    void bind() const;
    // Frame pixels per layer pixel on each axis (about the divisor; exact, for depth lookups).
    glm::vec2 framePixelsPerTexel() const;
    // The layer's colour texture (GL name), as last drawn.
    std::uint32_t texture() const { return m_colour.id(); }
    // Blends the layer, its texels times `tint` (premultiplied colour), over the framebuffer and
    // viewport bound now (the frame's); leaves the blend state set to the layer's and depth
    // testing off. Never throws (a program that cannot be made is logged once, and nothing
    // blended).
    void composite(const glm::vec4& tint);

private:
    GlContext& m_context;
    Extent m_frame{0, 0};
    Extent m_size{0, 0};
    Extent m_failedFrame{0, 0};
    int m_divisor = 0;
    bool m_coverageOnly = false;
    gl::Texture m_colour;
    gl::Framebuffer m_framebuffer;
    std::optional<ParticleCompositeProgram> m_program;
    bool m_compositeFailed = false;
    gl::VertexArray m_emptyVao; // the fullscreen triangle needs no buffers
};

} // namespace terrain::detail
