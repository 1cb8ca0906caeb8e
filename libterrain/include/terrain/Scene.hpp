#pragma once

#include <terrain/Camera.hpp>
#include <terrain/FrameTimings.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/ReflectionPass.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Skybox.hpp>
#include <terrain/Terrain.hpp>
#include <terrain/Water.hpp>
#include <terrain/WeatherSystem.hpp>

#include <memory>

namespace terrain {

// Owns everything drawn and orders a frame. A Scene renders into its context's default
// framebuffer at whatever size that has now, so resizes and fullscreen switches need no call.
class Scene {
public:
    // Builds every component from `desc` (validated first). Throws Error naming the file or field.
    // The context must outlive the Scene.
    Scene(GlContext& context, const SceneDesc& desc);
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // Advances time-dependent state (waves, particles) by dt seconds.
    void update(const Camera& camera, float dt);
    // Draws one frame as seen by `camera` into the context's default framebuffer. Throws Error
    // only when the context is lost: the driver reset it (ErrorCode::ContextLost, see
    // GlContext::contextLost; make a new context and Scene) or it cannot be made current. GL
    // errors are counted on the context (GlContext::glErrorCount), not thrown.
    void render(const Camera& camera);

    // Per-pass timing of render() (glFinish between passes; off by default).
    void setTimingEnabled(bool on);
    // Per-pass GPU time from timer queries (FrameTimings::gpu), never stalling the frame: each
    // render() reads the results that are in. Returns whether the driver has timer queries.
    bool setGpuTimingEnabled(bool on);
    // Waits for the GPU times still outstanding (at the end of a run) into lastTimings().gpu.
    void collectGpuTimings();
    const FrameTimings& lastTimings() const;

    double time() const; // seconds of simulated time (sum of update dts)
    void setTime(double seconds);

    // The viewer's toggles (keys L, M).
    void setLighting(bool on);
    bool lighting() const;
    void setLightMarker(bool on);
    bool lightMarker() const;
    // Terrain drawn as lines (a debug view; see also terrain().setDebugView for LOD colours).
    // Turning it off leaves any other debug view (LOD colours) as it is.
    void setWireframe(bool on);
    bool wireframe() const;

    const SceneDesc& desc() const;

    // The components, for settings that change at run time (wave height, ...).
    Terrain& terrain();
    Water& water();
    WeatherSystem& weather();
    const Skybox& skybox() const;
    const ReflectionPass& reflection() const;
    const ShadowPass& shadow() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
