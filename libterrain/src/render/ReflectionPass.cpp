#include <terrain/Error.hpp>
#include <terrain/ReflectionPass.hpp>

#include "gl/Framebuffer.hpp"
#include "gl/Renderbuffer.hpp"
#include "gl/Texture.hpp"
#include "render/GlStateGuard.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace terrain {

struct ReflectionPass::Impl {
    GlContext& context;
    ReflectionDesc desc;
    Extent size;
    gl::Texture colour;
    gl::Renderbuffer depth;
    gl::Framebuffer framebuffer;

    void resize(Extent wanted) {
        if (wanted == size && framebuffer) {
            return;
        }
        // Both store linear light for the water to sample: half floats as they are, sRGB8
        // encoded (and clipped at 1).
        colour = desc.hdr
                     ? gl::Texture::createStorage2D(wanted.width, wanted.height, GL_RGBA16F,
                                                    GL_RGBA, GL_HALF_FLOAT)
                     : gl::Texture::createStorage2D(wanted.width, wanted.height, GL_SRGB8_ALPHA8,
                                                    GL_RGBA, GL_UNSIGNED_BYTE);
        depth = gl::Renderbuffer::create(GL_DEPTH_COMPONENT24, wanted.width, wanted.height);
        colour.setLabel("reflection colour");
        framebuffer = gl::Framebuffer::create();
        framebuffer.setLabel("reflection target");
        framebuffer.attach(GL_COLOR_ATTACHMENT0, colour);
        framebuffer.attach(GL_DEPTH_ATTACHMENT, depth);
        framebuffer.checkComplete("reflection target");
        size = wanted;
    }
};

ReflectionPass::ReflectionPass(GlContext& context, const ReflectionDesc& desc)
    : m_impl(std::make_unique<Impl>(Impl{context, desc, {}, {}, {}, {}})) {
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
    try {
        s.resize(view.viewport);
    } catch (const Error&) {
        return; // per-frame calls never throw; an impossible size leaves the old target
    }
    s.framebuffer.bind();
    glViewport(0, 0, s.size.width, s.size.height);
    glEnable(GL_FRAMEBUFFER_SRGB);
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
