#include <terrain/Error.hpp>
#include <terrain/Log.hpp>
#include <terrain/ReflectionPass.hpp>

#include "gl/Framebuffer.hpp"
#include "gl/Renderbuffer.hpp"
#include "gl/Texture.hpp"
#include "render/GlStateGuard.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace terrain {

struct ReflectionPass::Impl {
    GlContext& context;
    ReflectionDesc desc;
    Extent size;
    gl::Texture colour;
    gl::Renderbuffer depth;
    gl::Framebuffer framebuffer;
    Extent failedSize; // the last size resize() could not make

    void resize(Extent wanted) {
        if (wanted == size && framebuffer) {
            return;
        }
        // Made aside and swapped in whole, so that a size the driver cannot hold throws and
        // leaves the old target as it was. Both store linear light for the water to sample:
        // half floats as they are, sRGB8 encoded (and clipped at 1).
        const std::uint64_t pixels = std::uint64_t(wanted.width) * std::uint64_t(wanted.height);
        const std::string remedy = "lower reflection.resolutionScale, or reflection.width and "
                                   "reflection.height";
        gl::Texture newColour =
            desc.hdr ? gl::Texture::createStorage2D(wanted.width, wanted.height, GL_RGBA16F,
                                                    GL_RGBA, GL_HALF_FLOAT)
                     : gl::Texture::createStorage2D(wanted.width, wanted.height, GL_SRGB8_ALPHA8,
                                                    GL_RGBA, GL_UNSIGNED_BYTE);
        context.checkAllocation("the " + std::to_string(wanted.width) + "x" +
                                    std::to_string(wanted.height) + " reflection colour target",
                                pixels * (desc.hdr ? 8 : 4), remedy);
        gl::Renderbuffer newDepth =
            gl::Renderbuffer::create(GL_DEPTH_COMPONENT24, wanted.width, wanted.height);
        context.checkAllocation("the reflection depth target", pixels * 4, remedy);
        newColour.setLabel("reflection colour");
        gl::Framebuffer newTarget = gl::Framebuffer::create();
        newTarget.setLabel("reflection target");
        newTarget.attach(GL_COLOR_ATTACHMENT0, newColour);
        newTarget.attach(GL_DEPTH_ATTACHMENT, newDepth);
        newTarget.checkComplete("reflection target");
        colour = std::move(newColour);
        depth = std::move(newDepth);
        framebuffer = std::move(newTarget);
        size = wanted;
    }
};

ReflectionPass::ReflectionPass(GlContext& context, const ReflectionDesc& desc)
    : m_impl(std::make_unique<Impl>(Impl{context, desc, {}, {}, {}, {}, {}})) {
    desc.validate();
}

ReflectionPass::~ReflectionPass() = default;

Extent ReflectionPass::targetSize(Extent windowSize) const {
    const ReflectionDesc& d = m_impl->desc;
    if (d.width > 0) {
        return {d.width, d.height};
    }
    return {std::max(1, int(std::lround(float(windowSize.width) * d.resolutionScale))),
            std::max(1, int(std::lround(float(windowSize.height) * d.resolutionScale)))};
}

RenderView ReflectionPass::mirroredView(const Camera& camera, float waterLevel,
                                        Extent windowSize) const {
    const glm::vec3 eye = camera.position();
    const glm::vec3 front = camera.front();
    RenderView view;
    view.eye = {eye.x, 2.0f * waterLevel - eye.y, eye.z};
    const glm::vec3 mirroredFront{front.x, -front.y, front.z};
    view.view = glm::lookAt(view.eye, view.eye + mirroredFront, glm::vec3(0.0f, 1.0f, 0.0f));
    // The window's aspect, not the target's: water looks the reflection up by screen position.
    const float aspect =
        windowSize.height > 0 ? float(windowSize.width) / float(windowSize.height) : 1.0f;
    view.projection = camera.projectionMatrix(aspect);
    view.clipPlane = {0.0f, 1.0f, 0.0f, -(waterLevel - m_impl->desc.clipOffset)};
    view.clipEnabled = true;
    view.viewport = targetSize(windowSize);
    return view;
}

void ReflectionPass::render(const Camera& camera, float waterLevel, Extent windowSize,
                            const std::function<void(const RenderView&)>& drawScene) {
    Impl& s = *m_impl;
    detail::GlStateGuard guard;
    const RenderView view = mirroredView(camera, waterLevel, windowSize);
    if (view.viewport == s.failedSize) {
        return; // tried and logged already
    }
    try {
        s.resize(view.viewport);
    } catch (const Error& e) {
        // Per-frame calls never throw: an impossible size leaves the old target, says why once,
        // and is not tried again until the size changes.
        s.failedSize = view.viewport;
        log(LogLevel::Warning, std::string("reflection pass: ") + e.what());
        return;
    }
    s.framebuffer.bind();
    glViewport(0, 0, s.size.width, s.size.height);
    glEnable(GL_FRAMEBUFFER_SRGB);
    // Its own depth state: the pass may be the frame's first (no shadow map to draw), where GL's
    // initial state has the depth test off.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_CLIP_DISTANCE0);
    drawScene(view);
    glDisable(GL_CLIP_DISTANCE0);
}

Extent ReflectionPass::size() const {
    return m_impl->size;
}

const ReflectionDesc& ReflectionPass::desc() const {
    return m_impl->desc;
}

Image ReflectionPass::readColour() const {
    const Impl& s = *m_impl;
    Image image(std::max(1, s.size.width), std::max(1, s.size.height), 4, PixelType::U8);
    if (!s.framebuffer) {
        return image;
    }
    detail::GlStateGuard guard;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.framebuffer.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, s.size.width, s.size.height, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.bytes().data());
    return image.flippedVertically();
}

std::uint32_t ReflectionPass::colourTextureName() const {
    return m_impl->colour.id();
}

} // namespace terrain
