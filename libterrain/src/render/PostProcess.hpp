#pragma once

#include "gl/Framebuffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/ProgramVariants.hpp"
#include "render/Programs.hpp"

#include <terrain/Extent.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/PostDesc.hpp>

#include <glm/vec4.hpp>

namespace terrain::detail {

// The frame's HDR target and the pass that brings it to the output (PostDesc): the scene is
// shaded into an RGBA16F colour and a depth texture, then exposed, tone mapped and FXAA'd in one
// full-screen pass into the output framebuffer. Without hdr it does nothing and the scene draws
// into the output directly.
class PostProcess {
public:
    PostProcess(GlContext& context, const PostDesc& desc);

    bool enabled() const { return m_desc.hdr; }
    // Binds the HDR target, sized `size` (made or remade to fit), for the frame's passes. Throws
    // Error when the driver cannot make a target of that size (the old one stays).
    void begin(Extent size);
    // Copies the whole frame drawn so far, colour and depth, into textures a pass may sample
    // while it draws into the target (the water's refraction); sceneColour/sceneDepth name them.
    // A scissor the caller has on does not clip the copy (and stays on).
    void copyScene();
    GLuint sceneColour() const { return m_copyColour.id(); }
    GLuint sceneDepth() const { return m_copyDepth.id(); }
    // Binds the HDR colour alone, without its depth, so a pass can read the frame's depth
    // (frameDepth) as a texture with no feedback loop; it tests depth itself (the particles).
    void bindColourOnly();
    GLuint frameDepth() const { return m_depth.id(); }
    // The HDR target itself, colour and depth (what begin() binds).
    GLuint frameFramebuffer() const { return m_hdrTarget.id(); }
    // Tone maps the HDR target into `output`, a framebuffer of the same size. A `particleLayer`
    // texture (WeatherSystem::drawLeavingFogLayer, any size), times `layerTint` premultiplied
    // colour, is blended over the frame first, in the same pass.
    void finish(GLuint output, GLuint particleLayer = 0,
                const glm::vec4& layerTint = glm::vec4(1.0f));

    // The pass's programs made so far: one per combination of features drawn (with or without a
    // particle layer, FXAA, ACES), each compiled at its first draw.
    std::size_t variantCount() const { return m_programs.size(); }

private:
    GlContext& m_context;
    PostDesc m_desc;
    Extent m_size{0, 0};
    gl::Texture m_hdr;
    gl::Texture m_depth;
    gl::Framebuffer m_hdrTarget;
    gl::Framebuffer m_colourOnly;
    // The copy of the frame under the water, made when first asked for at this size.
    gl::Texture m_copyColour;
    gl::Texture m_copyDepth;
    gl::Framebuffer m_copyTarget;
    ProgramVariants<PostProgram> m_programs;
    gl::VertexArray m_emptyVao; // the fullscreen triangle needs no buffers
};

} // namespace terrain::detail
