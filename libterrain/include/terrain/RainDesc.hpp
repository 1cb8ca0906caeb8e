#pragma once

#include <terrain/Fitted.hpp>
#include <terrain/SpawnDistribution.hpp>

#include <glm/vec3.hpp>

#include <cstdint>

namespace terrain {

// Rain particles; the defaults are the reference engine's rain (weather rain.h). Fitted fields
// follow the terrain's extent (Fitted.hpp; the island's values given).
struct RainDesc {
    int count = 10000; // drops alive at all times (default 10000)
    // Lowest spawn height, world y in units (island 10; 11 island units above the water, scaled).
    Fitted<float> spawnHeight = Fitted<float>::follow(10.0f);
    // Spawn y is spawnHeight + uniform [0, this), units (island 10).
    Fitted<float> spawnHeightJitter = Fitted<float>::follow(10.0f);
    // Spawn disc radius around the camera, units (island 20).
    Fitted<float> radius = Fitted<float>::follow(20.0f);
    SpawnDistribution distribution = SpawnDistribution::UniformDisc; // radius law (reference's)
    // Fall speed along direction, units/s (island 4).
    Fitted<float> speed = Fitted<float>::follow(4.0f);
    glm::vec3 direction{1.0f, -4.0f, 0.3f}; // fall direction, normalised on use; y must be < 0
    glm::vec3 colour{0.5f, 0.6f, 0.9f};     // linear RGB for the renderer (0.5, 0.6, 0.9)
    float waterLevel = -1.0f;               // drops die on this plane, world y (default -1)
    // Drops die this far above the water (and the ground query), units. The reference kills at
    // waterLevel + 1; the default 0 kills on the surface itself.
    float surfaceOffset = 0.0f;
    // With a ground query, the spacing of its samples along a drop's horizontal path when the
    // impact point is found at spawn, units (default 0.25, about 5 terrain cells).
    Fitted<float> groundQueryStep = Fitted<float>::follow(0.25f);
    // When true the first drops start spread along their fall paths (as in steady rain) instead
    // of all at spawn height, which the reference does (one sheet of rain falls first).
    bool prewarm = true;
    // Renderer hints (the reference's rain.vs): point size = clamp(pointSizeScale / distance,
    // minPointSize, maxPointSize) pixels, so near drops are larger.
    Fitted<float> pointSizeScale = Fitted<float>::follow(100.0f); // pixels times units (island 100)
    float minPointSize = 2.0f;                                    // pixels (default 2)
    float maxPointSize = 500.0f;                                  // pixels (default 500)
    std::uint64_t seed = 1; // random seed; the same seed gives the same drops (default 1)

    // Throws Error naming the field, e.g. "rain.count must be > 0, got 0".
    void validate() const;
};

} // namespace terrain
