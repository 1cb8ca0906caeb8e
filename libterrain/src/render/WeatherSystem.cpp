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
#include "render/ProgramVariants.hpp"
#include "render/Programs.hpp"
#include "render/TextureUnits.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace terrain {

namespace {

// One sprite layer: an instance buffer over the shared corner quad.
struct Layer {
    gl::Buffer instances;
    gl::VertexArray vao;
    gl::Texture sprite;
};

// `srgb`: the sprite's colour is sRGB-encoded (an image file). The procedural sprites are white,
// the same either way, and a linear texture samples faster on software rasterisers. An empty
// `sprite` makes no texture: the procedural drop is a formula (particle.frag's uRainProfile).
Layer makeLayer(const gl::Buffer& corners, const Image& sprite, bool srgb) {
    Layer layer;
    layer.vao = gl::VertexArray::create();
    layer.vao.bind();
    glBindBuffer(GL_ARRAY_BUFFER, corners.id());
    layer.vao.floatAttribute(0, 2, 2 * sizeof(float), 0);
    layer.instances = gl::Buffer::create();
    glBindBuffer(GL_ARRAY_BUFFER, layer.instances.id());
    layer.vao.floatAttribute(1, 4, sizeof(ParticleInstance), 0, 1);
    glBindVertexArray(0);
    if (!sprite.empty()) {
        layer.sprite = gl::Texture::create2D(sprite, {.srgb = srgb, .wrap = GL_CLAMP_TO_EDGE});
    }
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

// Whether every texel of `sprite` has full red, green and blue (alpha aside): then its particles
// are all of their colour's hue, and a layer of them needs their coverage alone.
bool isWhite(const Image& sprite) {
    if (sprite.channels() < 3) {
        return false; // a grey image samples as red alone
    }
    for (int y = 0; y < sprite.height(); ++y) {
        for (int x = 0; x < sprite.width(); ++x) {
            for (int c = 0; c < 3; ++c) {
                if (sprite.normalized(x, y, c) < 1.0f) {
                    return false;
                }
            }
        }
    }
    return true;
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
    bool glMade = false;
    bool glFailed = false;
    // Per kind of particle and soft or not (a handful: a scene's weather rarely changes).
    detail::ProgramVariants<detail::ParticleProgram> programs;
    detail::FrameBlock frameBlock;
    gl::Buffer corners;
    Layer rainLayer;
    Layer fogLayer;
    detail::LowResolutionLayer lowResolution;
    // The particles of the frame being drawn that can reach the view (cullParticles), reused.
    std::vector<ParticleInstance> visible;
    std::size_t drawnRain = 0;
    std::size_t drawnFog = 0;
    // The fog sprite is white: its puffs' layer holds their coverage alone (LowResolutionLayer).
    bool fogWhite = false;

    // What the layer's texels are multiplied by to give premultiplied colour.
    glm::vec4 layerTint() const {
        return fogWhite ? glm::vec4(glm::vec3(desc.fog.colour), 1.0f) : glm::vec4(1.0f);
    }

    Impl(GlContext& context, const WeatherDesc& d, const glm::vec3& eye, GroundHeightQuery ground)
        : desc(d)
        , rain(d.rain, eye, std::move(ground))
        , fog(d.fog, eye)
        , enabled(d.enabled)
        , lowResolution(context) {}

    // The program that draws fog puffs or rain drops (`drops`), soft or not.
    const detail::ParticleProgram& programFor(bool drops, bool soft) {
        return programs.get({{"uSoft", soft},
                             {"uStreaks", drops && desc.rainStreaks},
                             {"uWorldSized", !drops},
                             {"uRainProfile", drops && desc.rainTexture.empty()}});
    }

    void makeGlObjects() {
        // The programs a frame will most likely use, so a shader error is found here: the puffs'
        // as the desc has them, and depth-tested rain, which soft particles draw too wherever
        // the frame's framebuffer comes with its depth (a Scene's; render()). Soft rain (a depth
        // texture and no such framebuffer) compiles at its first draw rather than in every
        // scene that never draws it.
        programFor(false, desc.softParticles);
        programFor(true, false);
        const float quad[8] = {-0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f, 0.5f, 0.5f};
        corners = gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const float>(quad));
        rainLayer = makeLayer(corners, rainImage, true);
        const bool fogFromFile = !fogImage.empty();
        const Image fogSprite = fogFromFile ? std::move(fogImage) : detail::fogSprite(128, 11);
        fogWhite = isWhite(fogSprite);
        fogLayer = makeLayer(corners, fogSprite, fogFromFile);
        rainImage = Image();
        fogImage = Image();
        glMade = true;
    }

    // Makes the GL objects the first time they are needed; false when that failed (said once:
    // per-frame calls never throw).
    bool haveGlObjects() {
        if (glMade || glFailed) {
            return !glFailed;
        }
        try {
            makeGlObjects();
        } catch (const Error& e) {
            failed(e);
        }
        return !glFailed;
    }

    void failed(const Error& e) {
        glFailed = true;
        log(LogLevel::Error, std::string("weather: cannot draw the particles: ") + e.what());
    }

    // Keeps the particles of `all` whose billboards, at most `reachPixels` from their centres,
    // can reach the view (in `visible`, their alpha faded by `fade`); returns how many.
    std::size_t cull(std::span<const ParticleInstance> all, const RenderView& view,
                     float reachPixels, const detail::LandingFade& fade = {}) {
        detail::cullParticles(all, view.viewProjection(), view.viewport, reachPixels, visible,
                              fade);
        return visible.size();
    }

    // Draws the particles cull() kept with `layer`'s sprite into the bound framebuffer.
    void drawVisible(const Layer& layer) const {
        if (visible.empty()) {
            return;
        }
        // Streamed each frame: the simulation moved every particle.
        layer.instances.upload(GL_ARRAY_BUFFER, std::as_bytes(std::span(visible)), GL_STREAM_DRAW);
        if (layer.sprite) {
            layer.sprite.bind(detail::units::kColour);
        }
        layer.vao.bind();
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(visible.size()));
        glBindVertexArray(0);
    }

    // Draws the fog puffs cull() kept into the low-resolution layer (resized already); the
    // frame's framebuffer and viewport are bound again after.
    void drawFogIntoLayer(const detail::ParticleProgram& p) {
        const detail::GlStateGuard frameTarget;
        lowResolution.bind();
        // The same blend as into the frame: the layer accumulates colour and coverage.
        p.sceneDepthTexel.set(lowResolution.framePixelsPerTexel());
        drawVisible(fogLayer);
    }

    // Uses `p` with what both kinds of particle share set.
    void use(const detail::ParticleProgram& p, const FrameInputs& frame, bool soft) {
        p.program.use();
        p.sprite.set(detail::units::kColour);
        p.soft.set(soft);
        p.sceneDepth.set(frame.view.projection);
        p.sceneDepthTexel.set(glm::vec2(1.0f));
    }

    // The puffs cull() keeps, into the bound framebuffer or, when `layered`, into the
    // low-resolution layer; true when the layer holds some.
    bool drawFog(const detail::ParticleProgram& p, const FrameInputs& frame, bool soft,
                 bool layered);
    // The drops cull() keeps, into the bound framebuffer or, when `depthTested`, into
    // frame.sceneFramebuffer, tested by its depth buffer.
    void drawRain(const detail::ParticleProgram& r, const FrameInputs& frame, bool soft,
                  bool depthTested);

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
    // Soft particles test against the frame's depth texture themselves; the framebuffer they
    // draw into then has no depth. Rain drops do not need to: given the framebuffer with that
    // depth, they are depth-tested there and fade out as they land.
    const bool soft = desc.softParticles && frame.sceneDepth != 0;
    const bool rainDepthTested = soft && frame.sceneFramebuffer != 0;
    const detail::ParticleProgram* fogProgram = nullptr;
    const detail::ParticleProgram* rainProgram = nullptr;
    try { // before any state changes: per-frame calls never throw
        fogProgram = &programFor(false, soft);
        rainProgram = &programFor(true, soft && !rainDepthTested);
    } catch (const Error& e) {
        failed(e);
        return 0;
    }
    frameBlock.use(frame);
    GLboolean depthMask = GL_TRUE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    // Soft puffs go into a low-resolution layer (made here, before the textures are bound).
    const bool fogLayered = soft && desc.fogDownsample > 1 && !fog.instances().empty() &&
                            lowResolution.resize(frame.view.viewport, desc.fogDownsample, fogWhite);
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

    // Puffs at full resolution go under the rain. Layered ones are blended over everything
    // later, so the rain may go first: drawn into the frame's framebuffer, which is bound
    // already in a Scene, it saves a switch of targets (a flush on a software rasteriser).
    bool layerDrawn = false;
    if (fogLayered && rainDepthTested) {
        drawRain(*rainProgram, frame, soft, rainDepthTested);
        layerDrawn = drawFog(*fogProgram, frame, soft, fogLayered);
    } else {
        layerDrawn = drawFog(*fogProgram, frame, soft, fogLayered);
        drawRain(*rainProgram, frame, soft, rainDepthTested);
    }
    // The layer's puffs go over the rain: both are faint where they overlap, and over is what a
    // caller blending the layer in a later pass gets too.
    std::uint32_t leftLayer = 0;
    if (layerDrawn && blendLayer) {
        lowResolution.composite(layerTint());
    } else if (layerDrawn) {
        leftLayer = lowResolution.texture();
    }

    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(depthMask);
    return leftLayer;
}

bool WeatherSystem::Impl::drawFog(const detail::ParticleProgram& p, const FrameInputs& frame,
                                  bool soft, bool layered) {
    const FogDesc& fogDesc = desc.fog;
    // A puff is at most fogDesc.size pixels across (particle.vert).
    drawnFog = cull(fog.instances(), frame.view, 0.5f * fogDesc.size);
    if (drawnFog == 0) {
        return false;
    }
    use(p, frame, soft);
    p.worldSized.set(true);
    p.worldSize.set(fogDesc.worldSize);
    // projection[1][1] = 1 / tan(fov / 2): pixels per unit at distance 1 = that times half the
    // height.
    p.pixelsPerUnit.set(frame.view.projection[1][1] * 0.5f *
                        float(std::max(1, frame.view.viewport.height)));
    p.maxSize.set(fogDesc.size);
    p.aspect.set(1.0f);
    // Into a layer of coverage alone the puffs draw white: their colour is its tint.
    p.colour.set(layered && fogWhite ? glm::vec4(1.0f, 1.0f, 1.0f, fogDesc.colour.a)
                                     : fogDesc.colour);
    p.streaks.set(false);
    p.softDistance.set(desc.fogSoftDistance);
    p.rainProfile.set(false);
    if (layered) {
        drawFogIntoLayer(p);
        return true;
    }
    drawVisible(fogLayer);
    return false;
}

void WeatherSystem::Impl::drawRain(const detail::ParticleProgram& r, const FrameInputs& frame,
                                   bool soft, bool depthTested) {
    const RainDesc& rainDesc = desc.rain;
    use(r, frame, soft && !depthTested);
    r.worldSized.set(false);
    r.sizeScale.set(rainDesc.pointSizeScale);
    r.minSize.set(rainDesc.minPointSize);
    r.maxSize.set(rainDesc.maxPointSize);
    r.aspect.set(desc.rainAspect);
    r.colour.set(glm::vec4(rainDesc.colour, 0.8f));
    r.streaks.set(desc.rainStreaks);
    r.streakDirection.set(glm::normalize(rainDesc.direction));
    r.streakWidth.set(desc.rainStreakWidth);
    r.streakLength.set(desc.rainStreakLength);
    r.nearFade.set(desc.rainNearFade);
    r.softDistance.set(desc.rainSoftDistance);
    r.rainProfile.set(desc.rainTexture.empty());
    // A drop one or two pixels wide shows no fade where it meets a surface; what shows is where
    // it lands, so depth-tested it fades out over its last rainSoftDistance units of fall instead.
    detail::LandingFade landing;
    if (depthTested) {
        landing = {rain.remainingLife(),
                   desc.rainSoftDistance.value() / std::max(rainDesc.speed.value(), 1e-6f)};
    }
    drawnRain = cull(rain.instances(), frame.view, rainReachPixels(desc), landing);
    if (!depthTested) {
        drawVisible(rainLayer);
        return;
    }
    const detail::GlStateGuard callersTarget;
    glBindFramebuffer(GL_FRAMEBUFFER, frame.sceneFramebuffer);
    // The depth attached there must not be bound for sampling while they draw: that is a
    // feedback loop in GL's terms even where the program's branch does not sample it (a program
    // without variants).
    gl::bindTexture(GL_TEXTURE_2D, 0, detail::units::kSceneDepth);
    glEnable(GL_DEPTH_TEST);
    drawVisible(rainLayer);
    glDisable(GL_DEPTH_TEST);
    gl::bindTexture(GL_TEXTURE_2D, frame.sceneDepth, detail::units::kSceneDepth);
}

glm::vec4 WeatherSystem::fogLayerTint() const {
    return m_impl->layerTint();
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
