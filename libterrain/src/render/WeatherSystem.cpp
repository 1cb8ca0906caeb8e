#include <terrain/Error.hpp>
#include <terrain/Log.hpp>
#include <terrain/WeatherSystem.hpp>

#include "core/ParticleCulling.hpp"
#include "core/ProceduralTextures.hpp"
#include "gl/Buffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/FrameBlock.hpp"
#include "render/GlStateGuard.hpp"
#include "render/LowResolutionLayer.hpp"
#include "render/Programs.hpp"
#include "render/TextureUnits.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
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
    // The sprites the GL objects are made from: the desc's files, read by the constructor (a bad
    // one is its error), or empty for the procedural ones.
    Image rainImage;
    Image fogImage;
    // The GL objects are made the first time the weather draws (or at once when it starts on):
    // most scenes start with it off, and a shader compile is most of a cold start's time.
    bool glFailed = false;
    std::optional<detail::ParticleProgram> program;
    detail::FrameBlock frameBlock;
    gl::Buffer corners;
    Layer rainLayer;
    Layer fogLayer;
    detail::LowResolutionLayer lowResolution;
    // The particles of the frame being drawn that can reach the view (cullParticles), reused.
    std::vector<ParticleInstance> visible;
    std::size_t drawnRain = 0;
    std::size_t drawnFog = 0;

    Impl(GlContext& context, const WeatherDesc& d, const glm::vec3& eye, GroundHeightQuery ground)
        : desc(d)
        , rain(d.rain, eye, std::move(ground))
        , fog(d.fog, eye)
        , enabled(d.enabled)
        , lowResolution(context) {}

    void makeGlObjects() {
        program.emplace();
        const float quad[8] = {-0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f, 0.5f, 0.5f};
        corners = gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const float>(quad));
        rainLayer = makeLayer(corners, rainImage.empty() ? detail::rainSprite(64) : rainImage);
        fogLayer = makeLayer(corners, fogImage.empty() ? detail::fogSprite(128, 11) : fogImage);
        rainImage = Image();
        fogImage = Image();
    }

    // Makes the GL objects the first time they are needed; false when that failed (said once:
    // per-frame calls never throw).
    bool haveGlObjects() {
        if (program || glFailed) {
            return !glFailed;
        }
        try {
            makeGlObjects();
        } catch (const Error& e) {
            glFailed = true;
            program.reset();
            log(LogLevel::Error, std::string("weather: cannot draw the particles: ") + e.what());
        }
        return !glFailed;
    }

    // Keeps the particles of `all` whose billboards, at most `reachPixels` from their centres,
    // can reach the view (in `visible`); returns how many.
    std::size_t cull(std::span<const ParticleInstance> all, const RenderView& view,
                     float reachPixels) {
        detail::cullParticles(all, view.viewProjection(), view.viewport, reachPixels, visible);
        return visible.size();
    }

    // Draws the particles cull() kept with `layer`'s sprite into the bound framebuffer.
    void drawVisible(const Layer& layer) const {
        if (visible.empty()) {
            return;
        }
        // Streamed each frame: the simulation moved every particle.
        layer.instances.upload(GL_ARRAY_BUFFER, std::as_bytes(std::span(visible)), GL_STREAM_DRAW);
        layer.sprite.bind(detail::units::kColour);
        layer.vao.bind();
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(visible.size()));
        glBindVertexArray(0);
    }

    // Draws the fog puffs cull() kept into the low-resolution layer (resized already); the
    // frame's framebuffer and viewport are bound again after.
    void drawFogIntoLayer() {
        const detail::GlStateGuard frameTarget;
        lowResolution.bind();
        // The same blend as into the frame: the layer accumulates colour and coverage.
        program->sceneDepthTexel.set(lowResolution.framePixelsPerTexel());
        drawVisible(fogLayer);
    }

    // The particles into the bound framebuffer; soft fog puffs into the low-resolution layer,
    // which is blended over the frame last when `blendLayer`, else left for the caller and
    // returned (0: no layer this frame).
    std::uint32_t render(const FrameInputs& frame, bool blendLayer);
};

WeatherSystem::WeatherSystem(GlContext& context, const WeatherDesc& desc,
                             const glm::vec3& cameraPosition, GroundHeightQuery ground) {
    desc.validate();
    context.makeCurrent();
    m_impl = std::make_unique<Impl>(context, desc, cameraPosition, std::move(ground));
    Impl& s = *m_impl;
    if (!desc.rainTexture.empty()) {
        s.rainImage = Image::load(desc.rainTexture);
    }
    if (!desc.fogTexture.empty()) {
        s.fogImage = Image::load(desc.fogTexture);
    }
    if (desc.enabled) {
        s.makeGlObjects(); // on from the start: any failure is the constructor's error
    }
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
    m_impl->render(frame, /*blendLayer=*/true);
}

std::uint32_t WeatherSystem::drawLeavingFogLayer(const FrameInputs& frame) const {
    return m_impl->render(frame, /*blendLayer=*/false);
}

std::uint32_t WeatherSystem::Impl::render(const FrameInputs& frame, bool blendLayer) {
    drawnRain = 0;
    drawnFog = 0;
    if (!enabled || !haveGlObjects()) {
        return 0;
    }
    const detail::ParticleProgram& p = *program;
    p.program.use();
    frameBlock.use(frame);
    p.sprite.set(detail::units::kColour);
    GLboolean depthMask = GL_TRUE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    // Soft particles test against the frame's depth texture themselves; the framebuffer they
    // draw into then has no depth.
    const bool soft = desc.softParticles && frame.sceneDepth != 0;
    // Soft puffs go into a low-resolution layer (made here, before the textures are bound).
    const bool fogLayered = soft && desc.fogDownsample > 1 && !fog.instances().empty() &&
                            lowResolution.resize(frame.view.viewport, desc.fogDownsample);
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
    // Premultiplied colour over the frame (particle.frag), and coverage: an opaque frame stays
    // opaque.
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    p.sceneDepthTexel.set(glm::vec2(1.0f));

    const FogDesc& fogDesc = desc.fog;
    p.worldSized.set(true);
    p.worldSize.set(fogDesc.worldSize);
    // projection[1][1] = 1 / tan(fov / 2): pixels per unit at distance 1 = that times half the
    // height.
    p.pixelsPerUnit.set(frame.view.projection[1][1] * 0.5f *
                        float(std::max(1, frame.view.viewport.height)));
    p.maxSize.set(fogDesc.size);
    p.aspect.set(1.0f);
    p.colour.set(fogDesc.colour);
    p.streaks.set(false);
    p.softDistance.set(desc.fogSoftDistance);
    // A puff is at most fogDesc.size pixels across (particle.vert).
    drawnFog = cull(fog.instances(), frame.view, 0.5f * fogDesc.size);
    const bool layerDrawn = fogLayered && drawnFog > 0;
    if (layerDrawn) {
        drawFogIntoLayer();
        p.sceneDepthTexel.set(glm::vec2(1.0f));
    } else if (drawnFog > 0) {
        drawVisible(fogLayer);
    }

    const RainDesc& rainDesc = desc.rain;
    p.worldSized.set(false);
    p.sizeScale.set(rainDesc.pointSizeScale);
    p.minSize.set(rainDesc.minPointSize);
    p.maxSize.set(rainDesc.maxPointSize);
    p.aspect.set(desc.rainAspect);
    p.colour.set(glm::vec4(rainDesc.colour, 0.8f));
    p.streaks.set(desc.rainStreaks);
    p.streakDirection.set(glm::normalize(rainDesc.direction));
    p.streakWidth.set(desc.rainStreakWidth);
    p.streakLength.set(desc.rainStreakLength);
    p.nearFade.set(desc.rainNearFade);
    p.softDistance.set(desc.rainSoftDistance);
    drawnRain = cull(rain.instances(), frame.view, rainReachPixels(desc));
    drawVisible(rainLayer);
    // The layer's puffs go over the rain: both are faint where they overlap, and over is what a
    // caller blending the layer in a later pass gets too.
    std::uint32_t leftLayer = 0;
    if (layerDrawn && blendLayer) {
        lowResolution.composite();
    } else if (layerDrawn) {
        leftLayer = lowResolution.texture();
    }

    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(depthMask);
    return leftLayer;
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
