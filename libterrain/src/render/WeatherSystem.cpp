#include <terrain/Error.hpp>
#include <terrain/WeatherSystem.hpp>

#include "core/ParticleCulling.hpp"
#include "core/ProceduralTextures.hpp"
#include "gl/Buffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/FrameBlock.hpp"
#include "render/Programs.hpp"
#include "render/TextureUnits.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace terrain {

namespace {

// One sprite layer: an instance buffer over the shared corner quad.
struct Layer {
    gl::Buffer instances;
    gl::VertexArray vao;
    gl::Texture sprite;
};

Layer makeLayer(const gl::Buffer& corners, Image sprite) {
    Layer layer;
    layer.vao = gl::VertexArray::create();
    layer.vao.bind();
    glBindBuffer(GL_ARRAY_BUFFER, corners.id());
    layer.vao.floatAttribute(0, 2, 2 * sizeof(float), 0);
    layer.instances = gl::Buffer::create();
    glBindBuffer(GL_ARRAY_BUFFER, layer.instances.id());
    layer.vao.floatAttribute(1, 4, sizeof(ParticleInstance), 0, 1);
    glBindVertexArray(0);
    layer.sprite = gl::Texture::create2D(sprite, {.srgb = true, .wrap = GL_CLAMP_TO_EDGE});
    return layer;
}

// How far from its centre a rain billboard may reach, in pixels (particle.vert's sizes): a
// streak is at most rainStreakWidth across and max(rainStreakLength, width) along; an upright
// billboard at most maxPointSize tall and that times rainAspect wide.
float rainReachPixels(const WeatherDesc& d) {
    if (d.rainStreaks) {
        const float width = std::max(d.rainStreakWidth, 1.0f);
        return 0.5f * (width + std::max(d.rainStreakLength, width));
    }
    return 0.5f * d.rain.maxPointSize * (1.0f + d.rainAspect);
}

} // namespace

struct WeatherSystem::Impl {
    WeatherDesc desc;
    RainSimulation rain;
    FogSimulation fog;
    bool enabled;
    std::optional<detail::ParticleProgram> program;
    detail::FrameBlock frameBlock;
    gl::Buffer corners;
    Layer rainLayer;
    Layer fogLayer;
    // The particles of the frame being drawn that can reach the view (cullParticles), reused.
    mutable std::vector<ParticleInstance> visible;
    mutable std::size_t drawnRain = 0;
    mutable std::size_t drawnFog = 0;

    Impl(const WeatherDesc& d, const glm::vec3& eye, GroundHeightQuery ground)
        : desc(d)
        , rain(d.rain, eye, std::move(ground))
        , fog(d.fog, eye)
        , enabled(d.enabled) {}

    // Draws the particles of `all` whose billboards, at most `reachPixels` from their centres,
    // can reach the view; returns how many.
    std::size_t drawLayer(const Layer& layer, std::span<const ParticleInstance> all,
                          const RenderView& view, float reachPixels) const {
        detail::cullParticles(all, view.viewProjection(), view.viewport, reachPixels, visible);
        if (visible.empty()) {
            return 0;
        }
        // Streamed each frame: the simulation moved every particle.
        layer.instances.upload(GL_ARRAY_BUFFER, std::as_bytes(std::span(visible)), GL_STREAM_DRAW);
        layer.sprite.bind(detail::units::kColour);
        layer.vao.bind();
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(visible.size()));
        glBindVertexArray(0);
        return visible.size();
    }
};

WeatherSystem::WeatherSystem(GlContext& context, const WeatherDesc& desc,
                             const glm::vec3& cameraPosition, GroundHeightQuery ground) {
    desc.validate();
    context.makeCurrent();
    m_impl = std::make_unique<Impl>(desc, cameraPosition, std::move(ground));
    Impl& s = *m_impl;
    s.program.emplace();
    const float corners[8] = {-0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f, 0.5f, 0.5f};
    s.corners = gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const float>(corners));
    s.rainLayer = makeLayer(s.corners, desc.rainTexture.empty() ? detail::rainSprite(64)
                                                                : Image::load(desc.rainTexture));
    s.fogLayer = makeLayer(s.corners, desc.fogTexture.empty() ? detail::fogSprite(128, 11)
                                                              : Image::load(desc.fogTexture));
}

WeatherSystem::~WeatherSystem() = default;

void WeatherSystem::setEnabled(bool on) {
    m_impl->enabled = on;
}

bool WeatherSystem::enabled() const {
    return m_impl->enabled;
}

void WeatherSystem::update(float dt, const glm::vec3& cameraPosition) {
    if (!m_impl->enabled) {
        return;
    }
    m_impl->rain.update(dt, cameraPosition);
    m_impl->fog.update(dt, cameraPosition);
}

void WeatherSystem::draw(const FrameInputs& frame) const {
    Impl& s = *m_impl;
    s.drawnRain = 0;
    s.drawnFog = 0;
    if (!s.enabled) {
        return;
    }
    const detail::ParticleProgram& p = *s.program;
    p.program.use();
    s.frameBlock.use(frame);
    p.sprite.set(detail::units::kColour);
    GLboolean depthMask = GL_TRUE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    // Soft particles test against the frame's depth texture themselves; the framebuffer they
    // draw into then has no depth.
    const bool soft = s.desc.softParticles && frame.sceneDepth != 0;
    p.soft.set(soft);
    p.sceneDepth.set(frame.view.projection);
    if (soft) {
        gl::bindTexture(GL_TEXTURE_2D, frame.sceneDepth, detail::units::kSceneDepth);
        glDisable(GL_DEPTH_TEST);
    } else {
        glEnable(GL_DEPTH_TEST);
    }
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);

    const FogDesc& fog = s.desc.fog;
    p.worldSized.set(true);
    p.worldSize.set(fog.worldSize);
    // projection[1][1] = 1 / tan(fov / 2): pixels per unit at distance 1 = that times half the
    // height.
    p.pixelsPerUnit.set(frame.view.projection[1][1] * 0.5f *
                        float(std::max(1, frame.view.viewport.height)));
    p.maxSize.set(fog.size);
    p.aspect.set(1.0f);
    p.colour.set(fog.colour);
    p.streaks.set(false);
    p.softDistance.set(s.desc.fogSoftDistance);
    // A puff is at most fog.size pixels across (particle.vert).
    s.drawnFog = s.drawLayer(s.fogLayer, s.fog.instances(), frame.view, 0.5f * fog.size);

    const RainDesc& rain = s.desc.rain;
    p.worldSized.set(false);
    p.sizeScale.set(rain.pointSizeScale);
    p.minSize.set(rain.minPointSize);
    p.maxSize.set(rain.maxPointSize);
    p.aspect.set(s.desc.rainAspect);
    p.colour.set(glm::vec4(rain.colour, 0.8f));
    p.streaks.set(s.desc.rainStreaks);
    p.streakDirection.set(glm::normalize(rain.direction));
    p.streakWidth.set(s.desc.rainStreakWidth);
    p.streakLength.set(s.desc.rainStreakLength);
    p.nearFade.set(s.desc.rainNearFade);
    p.softDistance.set(s.desc.rainSoftDistance);
    s.drawnRain = s.drawLayer(s.rainLayer, s.rain.instances(), frame.view, rainReachPixels(s.desc));

    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(depthMask);
}

std::size_t WeatherSystem::drawnRainDrops() const {
    return m_impl->drawnRain;
}

std::size_t WeatherSystem::drawnFogPuffs() const {
    return m_impl->drawnFog;
}

FogState WeatherSystem::fogState() const {
    FogState state = m_impl->desc.distanceFog;
    state.enabled = m_impl->enabled && state.enabled;
    return state;
}

const RainSimulation& WeatherSystem::rain() const {
    return m_impl->rain;
}
const FogSimulation& WeatherSystem::fog() const {
    return m_impl->fog;
}
const WeatherDesc& WeatherSystem::desc() const {
    return m_impl->desc;
}

} // namespace terrain
