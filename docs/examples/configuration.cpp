// Scene configuration without GL: SceneDesc from JSON, --set style overrides, component descs.

#include "ExampleCheck.hpp"

#include <terrain/Error.hpp>
#include <terrain/LightDesc.hpp>
#include <terrain/ReflectionDesc.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/ShadowDesc.hpp>
#include <terrain/SkyboxDesc.hpp>
#include <terrain/TerrainDesc.hpp>
#include <terrain/WaterDesc.hpp>

#include <cstdio>
#include <string>

int main() {
    // [scene-desc]
    // Any subset of the keys in docs/configuration.md; the rest keep the reference's defaults.
    terrain::SceneDesc desc = terrain::SceneDesc::fromJson(
        R"({"water": {"grid": 40}, "shadow": {"resolution": 1024}})", "inline.json");
    desc.set("terrain.island.width", "129"); // what --set terrain.island.width=129 does
    desc.weather.enabled = true;             // or set the members directly
    desc.validate();                         // throws terrain::Error naming the field
    desc.save("scene.json");                 // every key, written atomically
    const terrain::SceneDesc again = terrain::SceneDesc::load("scene.json");
    // again == desc; relative paths in a file resolve against the file's folder.
    // [scene-desc]
    example::check(again == desc && again.water.grid == 40 && again.shadow.resolution == 1024 &&
                       again.terrain.island.width == 129 && again.weather.enabled,
                   "save and load round-trip every key");
    bool unknownKeyRefused = false;
    try {
        terrain::SceneDesc::fromJson(R"({"water": {"gird": 40}})", "typo.json");
    } catch (const terrain::Error& error) {
        unknownKeyRefused = std::string(error.what()).find("gird") != std::string::npos;
    }
    example::check(unknownKeyRefused, "an unknown key is an error naming it");

    // [component-descs]
    terrain::SceneDesc scene;
    scene.light = {.position = {10.0f, 8.0f, 4.0f}, .colour = {1.0f, 0.9f, 0.8f}};
    scene.skybox.panorama = "sky.hdr"; // or six faces; none: the procedural sky
    scene.terrain.heightmap = "dem.tif";
    scene.terrain.heightfield = {.horizontalScale = 1.0f, .verticalScale = 1.0f, .offset = 0.0f};
    scene.terrain.colourTexture = "dem-colour.png";
    scene.terrain.lod = {.finestRange = 64.0f};
    scene.water = {.level = 0.0f, .grid = 200};
    scene.water.waves = terrain::GerstnerWaves::referencePreset(0.3f);
    scene.reflection = {.resolutionScale = 0.25f};
    scene.shadow = {.resolution = 4096, .pcfRadius = 1};
    scene.camera.farPlane = 5000.0f;
    // Paths are only opened when a Scene (or Terrain, Skybox ...) is built.
    // [component-descs]
    scene.validate();
    const terrain::SceneDesc reread = terrain::SceneDesc::fromJson(scene.toJson());
    example::check(reread == scene && reread.water.waves.waves.size() == 2,
                   "component descs survive the JSON round trip");
    example::check(scene.water.speed == terrain::WaterDesc{}.speed,
                   "unnamed members keep their defaults");
    // [look-descs]
    terrain::SceneDesc look; // the modern look is the default
    look.post = {.exposure = 1.4f, .toneMapping = terrain::ToneMapping::Aces, .fxaa = true};
    look.skybox.model = terrain::SkyModel::Preetham; // or SkyModel::Gradient
    look.skybox.turbidity = 3.0f;                    // hazier air, paler sky
    look.skybox.cloudCover = 0.6f;
    const terrain::SceneDesc before = look.withReferenceLook(); // the reference's shading
    // [look-descs]
    example::check(!before.post.hdr && before.skybox.model == terrain::SkyModel::Gradient &&
                       before.water.grid == look.water.grid,
                   "the reference look turns the modern look off and keeps the rest");
    example::check(terrain::SceneDesc::configurationReference().find("water.grid") !=
                       std::string::npos,
                   "the configuration reference lists water.grid");
    std::printf("configuration: ok\n");
    return 0;
}
