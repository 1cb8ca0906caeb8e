#include <terrain/Error.hpp>
#include <terrain/Log.hpp>
#include <terrain/Scene.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Skybox.hpp>
#include <terrain/Terrain.hpp>
#include <terrain/WeatherSystem.hpp>

#include "gl/Gl.hpp"
#include "gl/Query.hpp"
#include "render/GpuPassTimer.hpp"
#include "render/LightMarker.hpp"
#include "render/MainPass.hpp"
#include "render/PassWarmUp.hpp"
#include "render/PostProcess.hpp"

#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <string>

namespace terrain {

namespace {

// Rain and fog live on this scene's water.
WeatherDesc weatherFor(const SceneDesc& d) {
    WeatherDesc w = d.weather;
    w.rain.waterLevel = d.water.level;
    w.fog.waterLevel = d.water.level;
    return w;
}

} // namespace

struct Scene::Impl {
    GlContext& context;
    // The heightfield loads (or is generated) on a worker thread while this thread builds the
    // GL passes whose settings do not follow the terrain and draws them once
    // (detail::warmUpPassesWithoutTheTerrain), so that a driver that compiles at the first draw
    // does it meanwhile: for a large field the two take about as long, so the first frame comes
    // up to twice as soon.
    std::future<Heightfield> field;
    Skybox skybox;
    ReflectionPass reflection;
    ShadowPass shadow;
    // Built from the unfitted desc, its settings that follow the terrain (level, extent, depth
    // colours) set again once it is known: they are uniforms, so its shader compiles meanwhile.
    Water water;
    detail::PostProcess post;
    // The loaded field, until the terrain takes it; the desc fitted to it (SceneDesc::fittedTo)
    // is what every pass below is built from and what desc() returns.
    Heightfield loaded;
    SceneDesc desc;
    Terrain terrain;
    WeatherSystem weather;
    detail::LightMarker marker;
    double time = 0.0;
    bool lighting = true;
    bool timing = false;
    FrameTimings timings;
    std::optional<detail::GpuPassTimer> gpuTimer; // with GPU timing on
    bool lightMarker = false;

    Impl(GlContext& c, const SceneDesc& d)
        : context(c)
        , field(std::async(
              std::launch::async,
              [terrainDesc = d.terrain] { return Terrain::loadHeightfield(terrainDesc); }))
        // The sun's direction does not change with the fit (only its distance does).
        , skybox(c, d.skybox, d.light.toLight())
        , reflection(c, d.reflection)
        , shadow(c, d.shadow)
        , water(c, d.water)
        , post(c, d.post) // the fit leaves the post pass as it is
        , loaded(warmUpThenWaitForTheField(d))
        , desc(d.fittedTo(loaded))
        // A streamed terrain reads its tiles itself; `loaded` is its coarse copy, for the fit.
        , terrain(desc.terrain.streaming.enabled ? Terrain(c, desc.terrain)
                                                 : Terrain(c, std::move(loaded), desc.terrain))
        , weather(c, weatherFor(desc), desc.camera.position,
                  [this](float x, float z) { return terrain.heightAt(x, z); })
        , marker(desc.light) {
        water.setDesc(desc.water);
    }

    Heightfield warmUpThenWaitForTheField(const SceneDesc& d) {
        try {
            detail::warmUpPassesWithoutTheTerrain(context, d, skybox, reflection, shadow, water,
                                                  post);
        } catch (const Error& e) {
            // Only time is at stake: the first frame makes the same targets and says what fails.
            log(LogLevel::Debug, std::string("scene: warming up the passes: ") + e.what());
        }
        return field.get();
    }

    FrameInputs frameFor(const RenderView& view) const {
        FrameInputs frame;
        frame.view = view;
        frame.light = desc.light;
        frame.lighting = lighting;
        frame.time = time;
        frame.sky = &skybox;
        frame.shadow = desc.shadow.enabled ? &shadow : nullptr;
        frame.fog = weather.fogState();
        frame.terrain = &terrain;
        const SkyboxDesc& sky = desc.skybox;
        if (sky.aerialPerspective && skybox.isProcedural() && sky.model == SkyModel::Preetham) {
            frame.hazeDensity = 1.0f / sky.hazeDistance;
        }
        return frame;
    }

    // Everything that shows in the water's planar reflection (the terrain, once it exists).
    void drawReflected(const RenderView& view) {
        // With the shadows, as the main view: the reflection then draws with the main pass's
        // terrain program, not one of its own, which a software rasteriser compiles in the first
        // frame (0.06-0.12 s of 1.7 s cold); the shadow taps of a half-resolution reflection
        // cost a frame about 0.3 ms there.
        terrain.draw(frameFor(view));
    }
};

Scene::Scene(GlContext& context, const SceneDesc& desc) {
    desc.validate();
    context.makeCurrent();
    m_impl = std::make_unique<Impl>(context, desc);
}

Scene::~Scene() {
    m_impl->context.makeCurrent(); // GL objects are deleted in their context
}

void Scene::update(const Camera& camera, float dt) {
    if (dt > 0.0f && std::isfinite(dt)) {
        m_impl->time += double(dt);
        m_impl->weather.update(dt, camera.position());
    }
}

void Scene::render(const Camera& camera) {
    Impl& s = *m_impl;
    s.context.makeCurrent();
    // A reset context draws nothing and holds none of the scene's objects: say so, every frame.
    s.context.checkNotLost();
    using Clock = std::chrono::steady_clock;
    // After each pass: GL errors are looked for (only where the driver has no KHR_debug to report
    // them as they happen), and with timing on the pass is fenced by glFinish so its time is its
    // own.
    // `next`: the pass that follows, whose GPU time query begins here, after the fence, so that
    // with both timings on each query holds its own pass's work and no wait for the one before.
    auto mark = [&s](double* into, Clock::time_point& since, const char* pass,
                     std::optional<detail::Pass> next) {
        s.context.checkGlErrors(pass);
        if (s.gpuTimer) {
            s.gpuTimer->endPass();
        }
        if (s.timing) {
            glFinish();
            const Clock::time_point now = Clock::now();
            if (into != nullptr) {
                *into = std::chrono::duration<double, std::milli>(now - since).count();
            }
            since = now;
        }
        if (s.gpuTimer) {
            if (next) {
                s.gpuTimer->beginPass(*next);
            } else {
                s.gpuTimer->endFrame();
            }
        }
    };
    FrameTimings t;
    Clock::time_point start = Clock::now();
    s.terrain.beginFrame();
    if (s.gpuTimer) {
        s.gpuTimer->beginFrame();
    }
    using detail::Pass;
    mark(nullptr, start, "the work before the frame", Pass::Shadow);
    const Clock::time_point frameStart = start;

    const Extent size = s.context.framebufferSize();
    const RenderView mainView = detail::mainViewOf(camera, size);

    if (s.desc.shadow.enabled) {
        t.shadowRendered = s.shadow.update(s.terrain, s.desc.light);
    }
    mark(&t.shadow, start, "the shadow pass", Pass::Reflection);
    // The planar reflection is the water's: no water, no reflection pass.
    const bool reflecting = s.desc.reflection.enabled && s.desc.water.enabled;
    if (reflecting) {
        s.reflection.render(camera, s.desc.water.level, size,
                            [&](const RenderView& mirrored) { s.drawReflected(mirrored); });
    }
    mark(&t.reflection, start, "the reflection pass", Pass::Terrain);

    detail::beginMainPass(s.context, s.post, size);
    glClearColor(s.desc.clearColour.r, s.desc.clearColour.g, s.desc.clearColour.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    FrameInputs frame = s.frameFor(mainView);
    frame.reflection = reflecting ? &s.reflection : nullptr;
    s.terrain.draw(frame);
    mark(&t.terrain, start, "the terrain", Pass::Water);
    if (s.desc.water.enabled) {
        detail::drawWater(s.water, s.post, frame);
    }
    mark(&t.water, start, "the water", Pass::Sky);
    if (s.lightMarker) {
        s.marker.draw(mainView.viewProjection());
    }
    s.skybox.draw(mainView.view, mainView.projection, frame.fog, s.time);
    mark(&t.sky, start, "the sky", Pass::Particles);
    const GLuint fogLayer = detail::drawWeather(s.weather, s.post, frame);
    mark(&t.particles, start, "the particles", Pass::Post);
    if (s.post.enabled()) {
        s.post.finish(s.context.defaultFramebuffer(), fogLayer, s.weather.fogLayerTint());
    }
    mark(&t.post, start, "the post pass", std::nullopt);
    // Leave the sRGB conversion off, as GL's default, for whatever the caller draws next.
    glDisable(GL_FRAMEBUFFER_SRGB);
    if (s.timing) {
        t.total = std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count();
        t.gpu = s.timings.gpu;
        s.timings = t;
    }
    if (s.gpuTimer) {
        s.gpuTimer->poll(false);
        s.timings.gpu = s.gpuTimer->latest();
    }
}

void Scene::setTimingEnabled(bool on) {
    m_impl->timing = on;
}

bool Scene::setGpuTimingEnabled(bool on) {
    Impl& s = *m_impl;
    s.context.makeCurrent();
    if (!on || !gl::TimerQuery::available()) {
        s.gpuTimer.reset();
        return !on;
    }
    if (!s.gpuTimer) {
        s.gpuTimer.emplace();
    }
    return true;
}

void Scene::collectGpuTimings() {
    Impl& s = *m_impl;
    if (s.gpuTimer) {
        s.context.makeCurrent();
        s.gpuTimer->poll(true);
        s.timings.gpu = s.gpuTimer->latest();
    }
}

const FrameTimings& Scene::lastTimings() const {
    return m_impl->timings;
}

double Scene::time() const {
    return m_impl->time;
}
void Scene::setTime(double seconds) {
    m_impl->time = seconds;
}
void Scene::setLighting(bool on) {
    m_impl->lighting = on;
}
bool Scene::lighting() const {
    return m_impl->lighting;
}
void Scene::setLightMarker(bool on) {
    m_impl->lightMarker = on;
}
bool Scene::lightMarker() const {
    return m_impl->lightMarker;
}
void Scene::setWireframe(bool on) {
    Terrain& terrain = m_impl->terrain;
    if (on) {
        terrain.setDebugView(TerrainDebugView::Wireframe);
    } else if (terrain.debugView() == TerrainDebugView::Wireframe) {
        terrain.setDebugView(TerrainDebugView::None);
    }
}
bool Scene::wireframe() const {
    return m_impl->terrain.debugView() == TerrainDebugView::Wireframe;
}
const SceneDesc& Scene::desc() const {
    return m_impl->desc;
}
WeatherSystem& Scene::weather() {
    return m_impl->weather;
}
Terrain& Scene::terrain() {
    return m_impl->terrain;
}
Water& Scene::water() {
    return m_impl->water;
}
const Skybox& Scene::skybox() const {
    return m_impl->skybox;
}
const ShadowPass& Scene::shadow() const {
    return m_impl->shadow;
}
const ReflectionPass& Scene::reflection() const {
    return m_impl->reflection;
}

} // namespace terrain
