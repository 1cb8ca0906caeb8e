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

// Weather follows a moving camera: once the camera has moved this share of the spawn radius
// since the last look, particles it left beyond the radius are brought back onto the disc.
// Particles a step behind stay visible for a moment, and a hovering camera costs nothing.
inline constexpr float kRecycleStep = 0.05f;

// True (and (x, z) becomes the camera's) when the camera has moved far enough from (x, z), the
// place of the last look, for another one. A radius of 0 spawns every particle at the camera:
// there is no disc to come back to, so never.
inline bool timeToRecycle(float& x, float& z, float cameraX, float cameraZ, float radius) {
    if (!(radius > 0.0f) || !(std::hypot(cameraX - x, cameraZ - z) > kRecycleStep * radius)) {
        return false;
    }
    x = cameraX;
    z = cameraZ;
    return true;
}

// Brings a particle at (x, z) that the camera left farther than `radius` away back onto the
// disc, and returns whether it moved. Within twice the radius it is mirrored through the camera
// (r + e behind becomes r - e ahead), so particles enter the disc at the rate they leave it and
// its density stays even; farther (the camera jumped) it takes the offset `freshOffset()` draws.
template <typename FreshOffset>
bool bringOntoDisc(float& x, float& z, float cameraX, float cameraZ, float radius,
                   FreshOffset&& freshOffset) {
    const float dx = x - cameraX;
    const float dz = z - cameraZ;
    const float d = std::hypot(dx, dz);
    if (!(d > radius)) {
        return false;
    }
    if (d < 2.0f * radius) {
        const float k = -(2.0f * radius - d) / d;
        x = cameraX + dx * k;
        z = cameraZ + dz * k;
    } else {
        const glm::vec2 offset = freshOffset();
        x = cameraX + offset.x;
        z = cameraZ + offset.y;
    }
    return true;
}

} // namespace terrain::detail
