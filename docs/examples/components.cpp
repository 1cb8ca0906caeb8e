// Scene components on their own: each built from its desc, the off-screen passes driven by hand
// with FrameInputs and RenderView.

#include "ExampleCheck.hpp"

#include <terrain/Camera.hpp>
#include <terrain/FrameInputs.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/HeadlessContext.hpp>
#include <terrain/Image.hpp>
#include <terrain/LightDesc.hpp>
#include <terrain/ReflectionPass.hpp>
#include <terrain/RenderView.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Skybox.hpp>
#include <terrain/Terrain.hpp>
#include <terrain/Water.hpp>
#include <terrain/WeatherSystem.hpp>

#include <cstdio>
#include <memory>

int main() {
    if (!example::headlessBackendAvailable()) {
        return example::kSkipped;
    }
    std::unique_ptr<terrain::GlContext> context =
        terrain::createHeadlessContext({.width = 128, .height = 96});
    const terrain::Camera camera; // the default pose, looking at the island

    // [components]
    // Each component needs a current context that outlives it; Scene builds the same ones.
    terrain::TerrainDesc terrainDesc;
    terrainDesc.island.width = 129;
    terrain::Terrain terrain(*context, terrainDesc);
    terrain::Water water(*context, {.grid = 32});
    const terrain::LightDesc light;
    terrain::Skybox sky(*context, {.bakedFaceSize = 64}, light.toLight());
    terrain::WeatherSystem weather(*context, {.enabled = true}, camera.position(),
                                   [&](float x, float z) { return terrain.heightAt(x, z); });
    terrain::ShadowPass shadow(*context, {.resolution = 512});
    terrain::ReflectionPass reflection(*context, {.resolutionScale = 0.5f});
    // [components]
    example::check(sky.isProcedural() && water.triangleCount() == 2 * 32 * 32,
                   "procedural sky; the water grid is grid^2 quads");

    // [passes]
    const bool rendered = shadow.update(terrain, light); // true: the first time
    const bool again = shadow.update(terrain, light);    // false: nothing changed

    // The reflection calls back once with the mirrored view and the water-level clip plane.
    reflection.render(camera, water.desc().level, context->framebufferSize(),
                      [&](const terrain::RenderView& view) {
                          terrain::FrameInputs frame{.view = view, .light = light, .sky = &sky};
                          terrain.draw(frame);
                      });
    const terrain::Image mirrored = reflection.readColour(); // alpha > 0 where terrain is

    weather.update(1.0f / 60.0f, camera.position());
    const terrain::FogState fog = weather.fogState(); // what surfaces apply while it is on
    // [passes]
    example::check(rendered && !again && shadow.renderCount() == 1,
                   "the shadow map renders once for an unchanged light and terrain");
    std::size_t reflected = 0;
    for (std::size_t i = 3; i < mirrored.u8().size(); i += 4) {
        reflected += mirrored.u8()[i] > 0;
    }
    example::check(mirrored.width() == 64 && reflected > 0,
                   "the half-size reflection target shows terrain");
    example::check(fog.enabled && weather.rain().aliveCount() == 10000,
                   "weather on: distance fog and the default 10000 drops");

    // [frame-inputs]
    // What Scene fills in for every draw of the main pass.
    terrain::FrameInputs frame;
    frame.view = {.view = camera.viewMatrix(),
                  .projection = camera.projectionMatrix(128.0f / 96.0f),
                  .eye = camera.position(),
                  .viewport = context->framebufferSize()};
    frame.light = light;
    frame.fog = fog;
    frame.time = 2.0; // seconds: waves and the water texture's scroll
    frame.sky = &sky;
    frame.reflection = &reflection;
    frame.shadow = &shadow;
    frame.terrain = &terrain; // water depth effects
    // terrain.draw(frame); water.draw(frame); weather.draw(frame); draw into the bound target
    // [frame-inputs]
    example::check(frame.view.viewProjection() ==
                       camera.projectionMatrix(128.0f / 96.0f) * camera.viewMatrix(),
                   "viewProjection is projection * view");
    std::printf("%zu reflected pixels, %zu drops\n", reflected, weather.rain().aliveCount());
    return 0;
}
