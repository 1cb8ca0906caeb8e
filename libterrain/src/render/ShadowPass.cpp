#include <terrain/Error.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Terrain.hpp>

#include "gl/Framebuffer.hpp"
#include "gl/Texture.hpp"
#include "render/GlStateGuard.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <limits>

namespace terrain {

namespace {

// The light's view and an orthographic projection that just encloses the terrain's box.
RenderView fitLightToTerrain(const Heightfield& field, const glm::vec3& toLight) {
    const glm::vec3 lo = field.worldMin();
    const glm::vec3 hi = field.worldMax();
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float radius = glm::length(hi - lo) * 0.5f + 1.0f;
    const glm::vec3 dir = glm::normalize(toLight);
    const glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    RenderView view;
    view.eye = centre + dir * (2.0f * radius);
    view.view = glm::lookAt(view.eye, centre, up);
    glm::vec3 mn(std::numeric_limits<float>::max());
    glm::vec3 mx(-std::numeric_limits<float>::max());
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
        const glm::vec3 p = glm::vec3(view.view * glm::vec4(corner, 1.0f));
        mn = glm::min(mn, p);
        mx = glm::max(mx, p);
    }
    // View space looks down -z: near/far are the negated z extremes, with a little margin.
    view.projection = glm::ortho(mn.x, mx.x, mn.y, mx.y, -mx.z - 0.5f, -mn.z + 0.5f);
    return view;
}

std::uint64_t bitsOf(const glm::vec3& v) {
    std::uint32_t b[3];
    std::memcpy(b, &v, sizeof b);
    return (std::uint64_t(b[0]) * 0x9E3779B97F4A7C15ULL) ^ (std::uint64_t(b[1]) << 21) ^
           (std::uint64_t(b[2]) << 42) ^ b[2];
}

} // namespace

struct ShadowPass::Impl {
    ShadowDesc desc;
    gl::Texture depth;
    gl::Framebuffer framebuffer;
    RenderView light;
    std::uint64_t renders = 0;
    bool valid = false;
    std::uint64_t lastLight = 0;
    std::uint64_t lastSelection = 0;
    std::uint64_t lastContent = 0;
    const Terrain* lastTerrain = nullptr;
};

ShadowPass::ShadowPass(GlContext& context, const ShadowDesc& desc)
    : m_impl(std::make_unique<Impl>()) {
    desc.validate();
    context.makeCurrent();
    Impl& s = *m_impl;
    s.desc = desc;
    s.depth = gl::Texture::createDepth(desc.resolution, desc.resolution, true);
    context.checkAllocation("the " + std::to_string(desc.resolution) + "^2 shadow map",
                            std::uint64_t(desc.resolution) * std::uint64_t(desc.resolution) * 4,
                            "lower shadow.resolution");
    s.depth.setLabel("shadow map");
    s.framebuffer = gl::Framebuffer::create();
    s.framebuffer.setLabel("shadow pass");
    s.framebuffer.attach(GL_DEPTH_ATTACHMENT, s.depth);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    s.framebuffer.checkComplete("shadow map");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

ShadowPass::~ShadowPass() = default;

bool ShadowPass::update(Terrain& terrain, const LightDesc& light) {
    Impl& s = *m_impl;
    const glm::vec3 toLight = light.toLight();
    const std::uint64_t lightKey = bitsOf(toLight);
    if (!s.valid || lightKey != s.lastLight || &terrain != s.lastTerrain) {
        s.light = fitLightToTerrain(terrain.heightfield(), toLight);
        s.light.viewport = {s.desc.resolution, s.desc.resolution}; // the casters' screen
    }
    const std::uint64_t selection = terrain.selectForDepth(s.light);
    if (s.valid && lightKey == s.lastLight && selection == s.lastSelection &&
        &terrain == s.lastTerrain && terrain.contentVersion() == s.lastContent) {
        return false;
    }
    detail::GlStateGuard guard;
    s.framebuffer.bind();
    glViewport(0, 0, s.desc.resolution, s.desc.resolution);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    terrain.drawDepth(s.light);
    s.valid = true;
    s.lastLight = lightKey;
    s.lastSelection = selection;
    s.lastTerrain = &terrain;
    s.lastContent = terrain.contentVersion();
    ++s.renders;
    return true;
}

void ShadowPass::invalidate() {
    m_impl->valid = false;
}

const RenderView& ShadowPass::lightView() const {
    return m_impl->light;
}

glm::mat4 ShadowPass::lightViewProjection() const {
    return m_impl->light.viewProjection();
}

std::uint64_t ShadowPass::renderCount() const {
    return m_impl->renders;
}

const ShadowDesc& ShadowPass::desc() const {
    return m_impl->desc;
}

std::uint32_t ShadowPass::depthTextureName() const {
    return m_impl->depth.id();
}

} // namespace terrain
