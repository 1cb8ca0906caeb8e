#pragma once

#include <terrain/SpawnDistribution.hpp>

#include "core/Random.hpp"

#include <glm/vec2.hpp>

#include <cmath>
#include <numbers>

namespace terrain::detail {

// Horizontal (x, z) offset of a weather particle from the camera: angle uniform in [0, 2*pi),
// radius by `distribution` (see SpawnDistribution). Draws exactly two numbers, angle first.
inline glm::vec2 spawnOffset(Pcg32& rng, float radius, SpawnDistribution distribution) {
    const float angle = rng.uniform() * (2.0f * std::numbers::pi_v<float>);
    const float u = rng.uniform();
    const float r = radius * (distribution == SpawnDistribution::UniformDisc ? std::sqrt(u) : u);
    return {r * std::cos(angle), r * std::sin(angle)};
}

} // namespace terrain::detail
