// Weather without GL: rain and fog particle simulations and the weather settings.

#include "ExampleCheck.hpp"

#include <terrain/FogDesc.hpp>
#include <terrain/FogSimulation.hpp>
#include <terrain/FogState.hpp>
#include <terrain/GroundHeightQuery.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/ParticleInstance.hpp>
#include <terrain/RainDesc.hpp>
#include <terrain/RainSimulation.hpp>
#include <terrain/SpawnDistribution.hpp>
#include <terrain/WeatherDesc.hpp>

#include <cstdio>
#include <span>

int main() {
    const terrain::Heightfield field = terrain::generateIsland({.width = 129});
    const glm::vec3 camera{6.4f, 3.0f, 6.4f};

    // [rain]
    // 2000 drops on a 10-unit disc around the camera that die on the water or on the terrain.
    const terrain::GroundHeightQuery ground = [&](float x, float z) {
        return field.heightAt(x, z);
    };
    terrain::RainSimulation rain({.count = 2000, .radius = 10.0f}, camera, ground);
    rain.update(1.0f / 60.0f, camera);
    const std::span<const terrain::ParticleInstance> drops = rain.instances();
    // One {x, y, z, alpha} vec4 per drop: a ready instanced vertex buffer (16-byte stride).
    // [rain]
    example::check(drops.size() == 2000 && rain.aliveCount() == 2000, "rain keeps its count");
    bool aboveGround = true;
    for (const terrain::ParticleInstance& d : drops) {
        aboveGround = aboveGround && d.y >= field.heightAt(d.x, d.z) - 0.1f;
    }
    example::check(aboveGround, "no drop is more than 0.1 below the terrain");

    // [fog]
    // Fog puffs: 10 a second, most of them near the camera, there from the first frame.
    terrain::FogSimulation fog({.spawnRate = 10.0f,
                                .distribution = terrain::SpawnDistribution::CentreBiased,
                                .prewarm = true},
                               camera);
    fog.update(0.5f, camera);
    // About spawnRate * lifespan (200) are alive; each instance's alpha fades in and out.
    // [fog]
    example::check(fog.aliveCount() >= 195 && fog.aliveCount() <= 205,
                   "prewarmed fog holds spawnRate * lifespan puffs");
    example::check(fog.instances().front().alpha < 1.0f, "the oldest puff is fading out");

    // [weather-desc]
    terrain::WeatherDesc weather; // what SceneDesc::weather holds
    weather.enabled = true;       // the demo's N key toggles it at run time
    weather.rain.count = 5000;
    weather.fog.maxAlive = 500;
    weather.distanceFog = {.enabled = true, .start = 10.0f, .end = 40.0f, .heightDensity = 0.1f};
    weather.validate(); // throws terrain::Error naming e.g. "weather.rain.count"
    // [weather-desc]
    example::check(weather.distanceFog.colour == terrain::FogState{}.colour,
                   "unnamed FogState fields keep their defaults");
    std::printf("%zu drops, %zu fog puffs\n", rain.aliveCount(), fog.aliveCount());
    return 0;
}
