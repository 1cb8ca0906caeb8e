// Headless frame time of whole scenes at 800x600 with every feature on, along a fixed camera path.
// Each iteration renders one frame and waits for it (glFinish), so the time is the frame's.
// TERRAIN_BENCHMARK_SIZE=WxH renders at another size (scripts/gpu-benchmarks.sh: 1920x1080);
// TERRAIN_GL_BACKEND, TERRAIN_EGL_PLATFORM and TERRAIN_EGL_DEVICE choose where. Each frame
// benchmark's label names the renderer, the EGL device and the size.
#include <terrain/EglContext.hpp>
#include <terrain/Error.hpp>
#include <terrain/HeadlessContext.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/Scene.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Terrain.hpp>

#include <benchmark/benchmark.h>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace terrain;

// TERRAIN_BENCHMARK_SIZE, or 800x600.
Extent benchmarkSize() {
    Extent size{800, 600};
    if (const char* text = std::getenv("TERRAIN_BENCHMARK_SIZE"); text != nullptr && *text) {
        if (std::sscanf(text, "%dx%d", &size.width, &size.height) != 2 || size.width <= 0 ||
            size.height <= 0) {
            throw Error(ErrorCode::InvalidValue,
                        std::string("TERRAIN_BENCHMARK_SIZE='") + text + "' is not WxH");
        }
    }
    return size;
}

GlContext& context() {
    static std::unique_ptr<GlContext> ctx = [] {
        const Extent size = benchmarkSize();
        return createHeadlessContext({.width = size.width, .height = size.height});
    }();
    return *ctx;
}

// "llvmpipe (LLVM 15.0.6, 256 bits), egl surfaceless, 800x600".
std::string contextLabel() {
    GlContext& c = context();
    std::string label = c.rendererName() + ", " + toString(c.backend());
    if (const auto* egl = dynamic_cast<const EglContext*>(&c)) {
        label += " " + egl->deviceDescription();
    }
    const Extent size = c.framebufferSize();
    return label + ", " + std::to_string(size.width) + "x" + std::to_string(size.height);
}

// The median of `values` (0 for none).
double median(std::vector<double> values) {
    if (values.empty()) {
        return 0.0;
    }
    const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

// Every feature on: shadows, reflection, waves, weather (rain, fog particles, distance fog).
SceneDesc allFeatures(SceneDesc desc) {
    desc.shadow.enabled = true;
    desc.reflection.enabled = true;
    desc.weather.enabled = true;
    desc.weather.fog.prewarm = true;
    desc.water.waves = GerstnerWaves::referencePreset(0.2f);
    return desc;
}

// The reference engine's scene from its own files (in its look, or in the modern one), or nothing
// when they are not here.
bool referenceDesc(SceneDesc& desc, bool modernLook = false) {
    const fs::path seed = TERRAIN_SEED_ASSETS_DIR;
    if (!fs::exists(seed / "heightmap.bmp")) {
        return false;
    }
    desc = modernLook ? SceneDesc::referenceData(seed) : SceneDesc::referenceAssets(seed);
    return true;
}

// A slow orbit around the island centre starting at the reference's camera start.
void poseOnPath(Camera& camera, int frame) {
    const float angle = glm::radians(225.0f) + float(frame % 600) * 0.002f;
    const glm::vec3 centre{6.4f, 0.0f, 6.4f};
    const float radius = 13.6f;
    const glm::vec3 eye =
        centre + glm::vec3(std::cos(angle) * radius, 3.0f, std::sin(angle) * radius);
    const glm::vec3 to = centre - eye;
    camera.setPose(eye, glm::degrees(std::atan2(to.z, to.x)), -10.0f);
}

// Two ways of rendering a frame, timed on the same path: each pose renders both, A first on even
// frames and B first on odd ones, since the first render after the camera moves pays for more
// than the second (a few ms here, measured with A and B the same scene) and a burst of load on a
// shared machine slows a frame or two by far more than the difference being measured.
struct PairedFrameTimes {
    double a = 0.0; // median frame ms of each
    double b = 0.0;
    // The mean over the two orders of the median difference A - B: the order's bias cancels.
    double difference = 0.0;
};

template <class RenderA, class RenderB>
PairedFrameTimes timePaired(benchmark::State& state, Camera& camera, RenderA&& renderA,
                            RenderB&& renderB) {
    using Clock = std::chrono::steady_clock;
    const auto timed = [](auto&& render) {
        const Clock::time_point start = Clock::now();
        render();
        context().finish();
        return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    };
    std::vector<double> a;
    std::vector<double> b;
    std::vector<double> aFirst;
    std::vector<double> bFirst;
    int frame = 0;
    for (auto _ : state) {
        poseOnPath(camera, ++frame);
        const bool aGoesFirst = frame % 2 == 0;
        double ta = 0.0;
        double tb = 0.0;
        if (aGoesFirst) {
            ta = timed(renderA);
            tb = timed(renderB);
        } else {
            tb = timed(renderB);
            ta = timed(renderA);
        }
        a.push_back(ta);
        b.push_back(tb);
        (aGoesFirst ? aFirst : bFirst).push_back(ta - tb);
    }
    return {median(a), median(b), 0.5 * (median(aFirst) + median(bFirst))};
}

// Two scenes on the same path through timePaired, each warmed up first (shaders, first shadow
// map) and stepped by 1/60 s before each of its frames.
PairedFrameTimes timeTwoScenes(benchmark::State& state, Scene& a, Scene& b) {
    Camera camera;
    poseOnPath(camera, 0);
    for (Scene* scene : {&a, &b}) {
        scene->render(camera);
    }
    context().finish();
    const auto render = [&](Scene& scene) {
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
    };
    return timePaired(
        state, camera, [&] { render(a); }, [&] { render(b); });
}

void runFrames(benchmark::State& state, Scene& scene, bool perPass) {
    Camera camera;
    scene.setTimingEnabled(perPass);
    // Per pass, the GPU's own times too (timer queries, read without waiting).
    const bool gpuTiming = perPass && scene.setGpuTimingEnabled(true);
    FrameTimings::Gpu gpuSum;
    int gpuFrames = 0;
    std::uint64_t lastGpuFrame = 0;
    int frame = 0;
    FrameTimings sum;
    int shadowRenders = 0;
    poseOnPath(camera, 0);
    scene.render(camera); // warm-up: shaders, first shadow map
    context().finish();
    for (auto _ : state) {
        poseOnPath(camera, ++frame);
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
        context().finish();
        if (perPass) {
            const FrameTimings& t = scene.lastTimings();
            sum.shadow += t.shadow;
            sum.reflection += t.reflection;
            sum.terrain += t.terrain;
            sum.water += t.water;
            sum.sky += t.sky;
            sum.particles += t.particles;
            sum.post += t.post;
            shadowRenders += t.shadowRendered ? 1 : 0;
            if (t.gpu.valid && t.gpu.frame != lastGpuFrame) {
                lastGpuFrame = t.gpu.frame;
                gpuSum.shadow += t.gpu.shadow;
                gpuSum.reflection += t.gpu.reflection;
                gpuSum.terrain += t.gpu.terrain;
                gpuSum.water += t.gpu.water;
                gpuSum.sky += t.gpu.sky;
                gpuSum.particles += t.gpu.particles;
                gpuSum.post += t.gpu.post;
                gpuSum.total += t.gpu.total;
                ++gpuFrames;
            }
        }
    }
    state.SetLabel(contextLabel());
    if (gpuTiming && gpuFrames > 0) {
        const double n = double(gpuFrames);
        state.counters["gpu_shadow_ms"] = gpuSum.shadow / n;
        state.counters["gpu_reflection_ms"] = gpuSum.reflection / n;
        state.counters["gpu_terrain_ms"] = gpuSum.terrain / n;
        state.counters["gpu_water_ms"] = gpuSum.water / n;
        state.counters["gpu_sky_ms"] = gpuSum.sky / n;
        state.counters["gpu_particles_ms"] = gpuSum.particles / n;
        state.counters["gpu_post_ms"] = gpuSum.post / n;
        state.counters["gpu_total_ms"] = gpuSum.total / n;
    }
    if (perPass) {
        const double n = double(state.iterations());
        state.counters["shadow_ms"] = sum.shadow / n;
        state.counters["reflection_ms"] = sum.reflection / n;
        state.counters["terrain_ms"] = sum.terrain / n;
        state.counters["water_ms"] = sum.water / n;
        state.counters["sky_ms"] = sum.sky / n;
        state.counters["particles_ms"] = sum.particles / n;
        state.counters["post_ms"] = sum.post / n;
        state.counters["shadow_renders"] = shadowRenders;
    }
    state.counters["triangles"] =
        double(scene.terrain().lastSelection().triangleCount() + scene.water().triangleCount());
}

void BM_FrameDefaultScene(benchmark::State& state) {
    Scene scene(context(), allFeatures(SceneDesc()));
    runFrames(state, scene, state.range(0) != 0);
}
BENCHMARK(BM_FrameDefaultScene)
    ->ArgName("perPass")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The reference engine's scene, every feature on: in its own look, or its data in the modern look.
void referenceFrames(benchmark::State& state, bool modernLook) {
    SceneDesc desc;
    if (!referenceDesc(desc, modernLook)) {
        state.SkipWithError("the reference assets (../shared/seed/assets) are not here");
        return;
    }
    Scene scene(context(), allFeatures(desc));
    runFrames(state, scene, state.range(0) != 0);
}

void BM_FrameReferenceScene(benchmark::State& state) {
    referenceFrames(state, /*modernLook=*/false);
}
// The speed issue's frame: the reference engine's data in the modern look.
void BM_FrameReferenceData(benchmark::State& state) {
    referenceFrames(state, /*modernLook=*/true);
}
BENCHMARK(BM_FrameReferenceScene)
    ->ArgName("perPass")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FrameReferenceData)
    ->ArgName("perPass")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The modern look's cost against the reference look's, every other feature on: the two scenes
// render alternately, frame by frame, on the same path, so a loaded machine slows both alike and
// the ratio holds. range(0): 0 the island, 1 the reference engine's own scene (its photo sky
// stays, so there the new look is the HDR target, tone mapping, FXAA and the sun). Each pose
// renders both looks in alternating order (timePaired). Counters: each look's median frame ms,
// their ratio and the modern look's extra ms.
void BM_FrameLookBudget(benchmark::State& state) {
    SceneDesc modern;
    if (state.range(0) == 1 && !referenceDesc(modern, /*modernLook=*/true)) {
        state.SkipWithError("the reference assets (../shared/seed/assets) are not here");
        return;
    }
    modern = allFeatures(modern);
    Scene reference(context(), modern.withReferenceLook());
    Scene current(context(), modern);
    const PairedFrameTimes t = timeTwoScenes(state, current, reference);
    state.counters["reference_ms"] = t.b;
    state.counters["modern_ms"] = t.a;
    // The ratio of the medians, and the modern look's extra time, order-corrected.
    state.counters["modern_over_reference"] = t.a / std::max(t.b, 1e-9);
    state.counters["modern_extra_ms"] = t.difference;
}
BENCHMARK(BM_FrameLookBudget)
    ->ArgName("referenceScene")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);

// What the weather costs: one scene, every feature on, rendered on the same path with the weather
// on and off in alternate frames, so a loaded machine slows both alike and the difference holds.
// range(0): 0 the island, 1 the reference engine's data in the modern look, 2 the same in the
// reference look (no HDR frame, so no soft particles and no low-resolution fog layer), 3 the
// island with its fog puffs at full resolution (weather.fogDownsample = 1: the layer's baseline,
// in the same binary); the island's weather in parts: 4 on with one drop and no puffs (what being
// on costs: the distance fog, the sky's fog), 5 the rain alone, 6 the fog puffs alone. Counters:
// the median frame ms of each half, weather_ms, the median of the pairs' differences (issue
// target: at most 3 ms on llvmpipe at 800x600), and the rain drops drawn a frame.
void BM_FrameWeatherBudget(benchmark::State& state) {
    SceneDesc desc = allFeatures(SceneDesc());
    const int64_t which = state.range(0);
    const bool referenceData = which == 1 || which == 2 || which == 7 || which == 8;
    if (referenceData) {
        if (!referenceDesc(desc, /*modernLook=*/which != 2)) {
            state.SkipWithError("the reference assets (../shared/seed/assets) are not here");
            return;
        }
        desc = allFeatures(desc);
    }
    if (which == 3) {
        desc.weather.fogDownsample = 1;
    }
    const bool noRain = which == 4 || which == 6 || which == 8;
    const bool noPuffs = which == 4 || which == 5 || which == 7;
    if (noRain) {
        desc.weather.rain.count = 1;
    }
    if (noPuffs) {
        desc.weather.fog.spawnRate = 0.0f;
        desc.weather.fog.prewarm = false;
    }
    Scene scene(context(), desc);
    Camera camera;
    poseOnPath(camera, 0);
    scene.render(camera); // warm-up: shaders, first shadow map
    scene.weather().setEnabled(false);
    scene.render(camera);
    context().finish();
    double drops = 0.0;
    int draws = 0;
    const auto render = [&](bool weather) {
        scene.weather().setEnabled(weather);
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
        if (weather) {
            drops += double(scene.weather().drawnRainDrops());
            ++draws;
        }
    };
    const PairedFrameTimes t = timePaired(
        state, camera, [&] { render(true); }, [&] { render(false); });
    state.counters["weather_on_ms"] = t.a;
    state.counters["weather_off_ms"] = t.b;
    state.counters["weather_ms"] = t.difference;
    state.counters["drops_drawn"] = drops / double(std::max(draws, 1));
    state.SetLabel(contextLabel());
}
BENCHMARK(BM_FrameWeatherBudget)
    ->ArgName("scene")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(4)
    ->Arg(5)
    ->Arg(6)
    ->Arg(7)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);

// What each default feature of the modern look costs: the default island with every feature on,
// and the same scene with one feature off, rendered alternately frame by frame on the same path
// (so load slows both alike). range(0) picks the feature (kFeatures). Counters: the median frame
// ms of each, and cost_ms, the median of the pairs' differences.
struct FeatureSwitch {
    const char* name;
    void (*off)(SceneDesc&);
};
const FeatureSwitch kFeatures[] = {
    {"nothing (the same scene twice: the order's own bias)", [](SceneDesc&) {}},
    {"terrain.fragmentNormals", [](SceneDesc& d) { d.terrain.fragmentNormals = false; }},
    {"terrain.layerMaps", [](SceneDesc& d) { d.terrain.layerMaps = false; }},
    {"terrain.layeredMaterial", [](SceneDesc& d) { d.terrain.layeredMaterial = false; }},
    {"light.skyLight", [](SceneDesc& d) { d.light.skyLight = false; }},
    {"skybox.aerialPerspective", [](SceneDesc& d) { d.skybox.aerialPerspective = false; }},
    {"water.refraction", [](SceneDesc& d) { d.water.refraction = false; }},
    {"water.detailNormals", [](SceneDesc& d) { d.water.detailNormals = false; }},
    {"water.foam", [](SceneDesc& d) { d.water.foam = false; }},
    {"water.microfacet", [](SceneDesc& d) { d.water.microfacet = false; }},
    {"post.fxaa", [](SceneDesc& d) { d.post.fxaa = false; }},
    {"reflection.enabled", [](SceneDesc& d) { d.reflection.enabled = false; }},
    {"weather.enabled", [](SceneDesc& d) { d.weather.enabled = false; }},
    {"shadow.enabled", [](SceneDesc& d) { d.shadow.enabled = false; }},
    // Not features but the geometry's density: half the vertices on screen each way.
    {"terrain.lod.vertexSpacingPixels 6 -> 12",
     [](SceneDesc& d) { d.terrain.lod.vertexSpacingPixels = 12.0f; }},
    {"water.grid 100 -> 50", [](SceneDesc& d) { d.water.grid = 50; }},
    // The weather's two particle kinds, each alone (the other and the distance fog stay on).
    {"weather.rain (count 1)", [](SceneDesc& d) { d.weather.rain.count = 1; }},
    {"weather.fog puffs (none spawn)",
     [](SceneDesc& d) {
         d.weather.fog.spawnRate = 0.0f;
         d.weather.fog.prewarm = false;
     }},
};

void BM_FrameFeatureCost(benchmark::State& state) {
    const FeatureSwitch& feature = kFeatures[state.range(0)];
    const SceneDesc all = allFeatures(SceneDesc());
    SceneDesc without = all;
    feature.off(without);
    Scene with(context(), all);
    Scene less(context(), without);
    const PairedFrameTimes t = timeTwoScenes(state, with, less);
    state.counters["with_ms"] = t.a;
    state.counters["without_ms"] = t.b;
    state.counters["cost_ms"] = t.difference;
    state.SetLabel(std::string(feature.name) + " off; " + contextLabel());
}
BENCHMARK(BM_FrameFeatureCost)
    ->DenseRange(0, int(std::size(kFeatures)) - 1)
    ->ArgName("feature")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

// Programs compiled per combination of features (GlContext::setShaderVariants, the default)
// against the programs that branch on uniforms, on one scene and path, alternately frame by
// frame. range(0): 0 the default island with every feature on, 1 the reference scene in the
// modern look. Counters: the median frame ms of each, saved_ms (the median of the pairs'
// differences) and ratio (variants over branching).
void BM_FrameShaderVariants(benchmark::State& state) {
    SceneDesc desc = allFeatures(SceneDesc());
    if (state.range(0) == 1) {
        if (!referenceDesc(desc, /*modernLook=*/true)) {
            state.SkipWithError("the reference assets (../shared/seed/assets) are not here");
            return;
        }
        desc = allFeatures(desc);
    }
    Scene scene(context(), desc);
    Camera camera;
    poseOnPath(camera, 0);
    for (const bool variants : {false, true}) { // warm-up: both sets of programs compiled
        context().setShaderVariants(variants);
        scene.render(camera);
    }
    context().finish();
    const auto render = [&](bool variants) {
        context().setShaderVariants(variants);
        scene.update(camera, 1.0f / 60.0f);
        scene.render(camera);
    };
    const PairedFrameTimes t = timePaired(
        state, camera, [&] { render(true); }, [&] { render(false); });
    context().setShaderVariants(true);
    state.counters["variants_ms"] = t.a;
    state.counters["branching_ms"] = t.b;
    state.counters["saved_ms"] = -t.difference;
    state.counters["ratio"] = t.a / t.b;
    state.SetLabel(contextLabel());
}
BENCHMARK(BM_FrameShaderVariants)
    ->ArgName("scene")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);

// The same island at growing sample counts, seen from the same camera: LOD keeps the frame cost
// bounded by the screen. Field generation happens before timing starts.
void BM_FrameHeightfieldSize(benchmark::State& state) {
    SceneDesc desc = allFeatures(SceneDesc());
    desc.terrain.island.width = int(state.range(0));
    Scene scene(context(), desc);
    runFrames(state, scene, state.range(1) != 0);
    state.counters["samples"] = double(state.range(0)) * double(state.range(0));
}
BENCHMARK(BM_FrameHeightfieldSize)
    ->ArgNames({"side", "perPass"})
    ->ArgsProduct({{257, 1025, 4097, 8193}, {0}})
    ->ArgsProduct({{257, 8193}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(20);

} // namespace

namespace {

// One re-render of the shadow map (2048^2 by default) for the default island, forced each
// iteration; steady frames skip it entirely (see shadow_renders in BM_FrameDefaultScene).
// range(1): 1 the depth program compiled for the terrain (no holes, in memory), 0 the one that
// branches on uniforms (GlContext::setShaderVariants), the baseline.
void BM_ShadowPassRerender(benchmark::State& state) {
    context().setShaderVariants(state.range(1) != 0);
    Terrain terrain(context(), TerrainDesc{});
    ShadowPass pass(context(), ShadowDesc{.resolution = int(state.range(0))});
    const LightDesc light;
    for (auto _ : state) {
        pass.invalidate();
        pass.update(terrain, light);
        context().finish();
    }
    context().setShaderVariants(true);
}
BENCHMARK(BM_ShadowPassRerender)
    ->ArgNames({"resolution", "variants"})
    ->ArgsProduct({{1024, 2048, 4096}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The first frame of a 4097^2 16-bit PNG heightfield: load, upload, LOD tree, shaders, one
// rendered frame with every feature on. The file is written once before timing.
void BM_FirstFrame4097PngU16(benchmark::State& state) {
    const fs::path path = fs::temp_directory_path() / "terrain-bench-4097-u16.png";
    if (!fs::exists(path)) {
        const Heightfield island = generateIsland({.width = 4097});
        Image image(4097, 4097, 1, PixelType::U16);
        auto out = image.u16();
        const float lo = island.minHeight();
        const float span = island.maxHeight() - lo;
        for (std::size_t i = 0; i < out.size(); ++i) {
            out[i] = std::uint16_t((island.heights()[i] - lo) / span * 65535.0f + 0.5f);
        }
        image.save(path);
    }
    SceneDesc desc = allFeatures(SceneDesc());
    desc.terrain.heightmap = path;
    using Clock = std::chrono::steady_clock;
    double teardown = 0.0;
    for (auto _ : state) {
        const Clock::time_point start = Clock::now();
        std::optional<Scene> scene(std::in_place, context(), desc);
        Camera camera(desc.cameraDesc());
        scene->render(camera);
        context().finish();
        const Clock::time_point shown = Clock::now();
        state.SetIterationTime(std::chrono::duration<double>(shown - start).count());
        scene.reset();
        context().finish();
        teardown += std::chrono::duration<double, std::milli>(Clock::now() - shown).count();
    }
    state.counters["teardown_ms"] = teardown / double(state.iterations());
}
BENCHMARK(BM_FirstFrame4097PngU16)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);

} // namespace
