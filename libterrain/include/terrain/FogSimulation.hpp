#pragma once

#include <terrain/FogDesc.hpp>
#include <terrain/ParticleInstance.hpp>

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace terrain {

// Fog as a particle simulation without GL: particles spawn at spawnRate per second on a disc
// around the camera, heightAboveWater over the water, drift horizontally in a random direction,
// fade in and out, and die when their lifespan ends. Particles a moving camera leaves beyond the
// radius re-enter ahead of it, mirrored through it (after a jump of more than twice the radius,
// at a fresh spawn offset), as RainSimulation's drops do: fog lives 20 s, long enough for a
// flying camera to leave all of it behind otherwise.
//
// Frame-rate independence: spawns accumulate fractionally over time, and a particle that was due
// partway through a step is placed and aged as if it had spawned then; the j-th spawn's random
// draws depend only on (seed, j). So two half steps equal one full step (up to float rounding)
// while the camera stays put and maxAlive is not reached.
//
// Layout: the alive particles are the first aliveCount() entries of every array, oldest first
// (deaths are compacted in order each update). Positions and alpha are the render-ready
// ParticleInstance array; drift velocity and remaining life are separate arrays.
class FogSimulation {
public:
    // No particles yet (unless desc.prewarm); throws Error when the desc is invalid.
    explicit FogSimulation(const FogDesc& desc = {},
                           const glm::vec3& cameraPosition = {-3.0f, 3.0f, -3.0f});

    // Ages, moves and kills particles, then spawns the ones due in this step around
    // cameraPosition (dt <= 0 or not finite: no change).
    void update(float dt, const glm::vec3& cameraPosition);

    // Per-instance data for an instanced draw: {x, y, z, alpha}, aliveCount() entries.
    std::span<const ParticleInstance> instances() const { return m_instances; }
    // Seconds until each particle dies, parallel to instances().
    std::span<const float> remainingLife() const { return m_life; }
    std::size_t aliveCount() const { return m_instances.size(); } // <= desc().maxAlive
    // Spawns due since construction, including those dropped because maxAlive was reached.
    std::uint64_t spawnCount() const { return m_spawns; }
    // Particles moved ahead of the camera after it left them behind, since construction.
    std::uint64_t recycleCount() const { return m_recycled; }
    const FogDesc& desc() const { return m_desc; }

private:
    float alphaAt(float life) const;
    // Moves the particles farther than the radius from the camera back onto its disc.
    void recycleAround(const glm::vec3& cameraPosition);

    FogDesc m_desc;
    std::vector<ParticleInstance> m_instances;
    std::vector<float> m_velocityX;
    std::vector<float> m_velocityZ;
    std::vector<float> m_life;
    double m_spawnDebt = 0.0; // fractional spawns owed, in [0, 1) between updates
    std::uint64_t m_spawns = 0;
    std::uint64_t m_recycled = 0;
    // Camera x, z at the last recycling pass: the pass runs only once the camera has moved.
    float m_recycleX = 0.0f;
    float m_recycleZ = 0.0f;
};

} // namespace terrain
