// A Scene: one small headless frame, its timings, the run-time toggles, GL object accounting.

#include "ExampleCheck.hpp"

#include <terrain/Camera.hpp>
#include <terrain/FrameTimings.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/GlObjectCount.hpp>
#include <terrain/HeadlessContext.hpp>
#include <terrain/Image.hpp>
#include <terrain/ReflectionPass.hpp>
#include <terrain/Scene.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Terrain.hpp>
#include <terrain/Water.hpp>
#include <terrain/WeatherSystem.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>

namespace {

// Share of pixels that differ between two frames of the same size.
double changedShare(const terrain::Image& a, const terrain::Image& b) {
    std::size_t changed = 0;
    for (std::size_t i = 0; i < a.u8().size(); i += 4) {
        changed += a.u8()[i] != b.u8()[i] || a.u8()[i + 1] != b.u8()[i + 1] ||
                   a.u8()[i + 2] != b.u8()[i + 2];
    }
    return double(changed) / double(a.u8().size() / 4);
}

} // namespace

int main() {
    if (!example::headlessBackendAvailable()) {
        return example::kSkipped;
    }
    {
        // [scene-frame]
        std::unique_ptr<terrain::GlContext> context =
            terrain::createHeadlessContext({.width = 160, .height = 120});
        terrain::SceneDesc desc; // the default island; smaller passes for a quick frame
        desc.terrain.island.width = 129;
        desc.shadow.resolution = 512;
        terrain::Scene scene(*context, desc);
        terrain::Camera camera(desc.cameraDesc());

        scene.setTimingEnabled(true); // glFinish between passes: for measuring only
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
        const terrain::Image frame = context->readPixels();
        frame.save("scene-frame.png");
        const terrain::FrameTimings& timings = scene.lastTimings(); // milliseconds per pass
        std::printf("frame %.1f ms: terrain %.1f, water %.1f, shadow %.1f\n", timings.total,
                    timings.terrain, timings.water, timings.shadow);
        // [scene-frame]
        example::check(timings.shadowRendered && timings.total > 0.0,
                       "the first frame renders the shadow map and is timed");
        example::check(scene.terrain().lastSelection().triangleCount() > 0,
                       "the terrain drew triangles");

        // [scene-toggles]
        scene.setLighting(false);         // the demo's L: unlit base colour
        scene.setLightMarker(true);       // M: the light cube
        scene.weather().setEnabled(true); // N: rain, fog particles, distance fog
        terrain::GerstnerWaves waves = scene.water().waves();
        waves.stepAmplitude(+2); // + twice: wave amplitude + 0.2
        scene.water().setWaves(waves);
        scene.setWireframe(true); // the terrain as lines
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
        const std::uint64_t shadowMaps = scene.shadow().renderCount(); // re-rendered on change
        const terrain::Image mirrored = scene.reflection().readColour();
        // [scene-toggles]
        const terrain::Image toggled = context->readPixels();
        example::check(changedShare(frame, toggled) > 0.2, "the toggles change the frame");
        example::check(scene.water().waves().waves[0].amplitude > 0.19f, "waves are 0.2 high");
        example::check(shadowMaps >= 1 && mirrored.width() == 80,
                       "the reflection is half the window's width");
    }

    std::unique_ptr<terrain::GlContext> context =
        terrain::createHeadlessContext({.width = 32, .height = 32});
    terrain::SceneDesc desc;
    desc.terrain.island.width = 65;
    // [gl-object-count]
    const std::int64_t before = terrain::liveGlObjectCount();
    {
        terrain::Scene scene(*context, desc); // buffers, textures, programs, framebuffers ...
    }
    const bool allFreed = terrain::liveGlObjectCount() == before; // true
    // [gl-object-count]
    example::check(allFreed, "destroying the Scene frees every GL object it made");
    return 0;
}
