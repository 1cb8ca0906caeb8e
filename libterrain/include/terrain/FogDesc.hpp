#pragma once

#include <terrain/Fitted.hpp>
#include <terrain/SpawnDistribution.hpp>

#include <glm/vec4.hpp>

#include <cstdint>

namespace terrain {

// Fog particles; the defaults are the reference engine's fog (weather fog.h) where it has one.
struct FogDesc {
    int maxAlive = 2000; // most particles alive at once; spawns beyond it are dropped (2000)
    // New particles per second (default 2). The reference's "spawnRate = 0.5" is the interval in
    // seconds between spawns (one particle every 0.5 s), i.e. 2 per second; it also restarts
    // its timer each spawn, which loses the remainder, so at 60 Hz it spawns every 0.5167 s.
    // Here fractional spawns accumulate over time, so the rate does not depend on frame rate.
    float spawnRate = 2.0f;
    float lifespan = 20.0f; // seconds from spawn to death (default 20, the reference's Life)
    // Spawn disc radius around the camera, units (island 20; fitted, Fitted.hpp).
    Fitted<float> radius = Fitted<float>::follow(20.0f);
    SpawnDistribution distribution = SpawnDistribution::UniformDisc; // radius law (reference's)
    float waterLevel = -1.0f; // world y of the water, units (default -1)
    // Spawn y = waterLevel + this, units (island 1, the reference's; fitted).
    Fitted<float> heightAboveWater = Fitted<float>::follow(1.0f);
    // Horizontal drift: direction uniform in [0, 2*pi), speed uniform in [0, maxDriftSpeed),
    // units/s (default 1; the reference draws x and z each in [-1, 1]).
    Fitted<float> maxDriftSpeed = Fitted<float>::follow(1.0f);
    // Alpha ramps 0 -> 1 over the first fadeIn seconds and 1 -> 0 over the last fadeOut seconds
    // of life (defaults 2 and 4; the reference pops in and out at full alpha).
    float fadeIn = 2.0f;
    float fadeOut = 4.0f;
    // Renderer hint: point-sprite diameter in pixels, the same at every distance, as the
    // reference's glPointSize(1000) (the driver clamps it to GL_POINT_SIZE_RANGE).
    float size = 1000.0f;
    // Puff diameter in world units: nearer puffs are larger, and none is bigger than `size`
    // pixels (default 8). Far puffs cover less of the screen, which is most of their cost.
    Fitted<float> worldSize = Fitted<float>::follow(8.0f);
    // Linear RGBA; alpha times each particle's alpha. Alpha is low because every puff is a
    // screen-sized billboard and dozens overlap (the reference's glPointSize(1000)).
    glm::vec4 colour{0.8f, 0.8f, 0.85f, 0.08f};
    // When true the constructor runs the simulation for one lifespan, so fog is there at once
    // (default false, as the reference: the first particle appears after 1 / spawnRate s).
    bool prewarm = false;
    std::uint64_t seed = 2; // random seed; the same seed gives the same particles (default 2)

    // Throws Error naming the field, e.g. "fog.spawnRate must be >= 0, got -1".
    void validate() const;
};

} // namespace terrain
