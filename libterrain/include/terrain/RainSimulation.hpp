#pragma once

#include <terrain/GroundHeightQuery.hpp>
#include <terrain/ParticleInstance.hpp>
#include <terrain/RainDesc.hpp>

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace terrain {

// Rain as a particle simulation without GL: a fixed number of drops that spawn on a disc around
// the camera, fall in a straight line along the wind at the rain speed, die on the water (or the
// ground query, or surfaceOffset above either) and respawn around the camera's position of that
// moment. Drops a moving camera leaves behind (farther than desc.radius) re-enter ahead of it,
// mirrored through the camera, at the height they had (or, after a jump of more than twice the
// radius, at a fresh spawn point): without that, a camera flying faster than the rain falls
// would leave the rain behind for a whole drop lifetime.
//
// Frame-rate independence is exact: each drop's impact time is computed when it spawns, a drop
// that dies inside a step respawns and is advanced by the rest of the step, and its new spawn
// point depends only on (seed, drop index, respawn count), not on the order of processing. So two
// half steps give the same drops as one full step (up to float rounding) as long as the camera
// does not move between them.
//
// Layout: positions live in the render-ready ParticleInstance array; remaining lives and respawn
// counters are separate arrays (structure of arrays), so the per-frame pass is two straight,
// vectorisable loops and respawning (about count * dt / 5.4 s drops per frame) is the only
// scattered work.
class RainSimulation {
public:
    // Spawns desc.count drops around cameraPosition; throws Error when the desc is invalid.
    explicit RainSimulation(const RainDesc& desc = {},
                            const glm::vec3& cameraPosition = {-3.0f, 3.0f, -3.0f},
                            GroundHeightQuery ground = {});

    // Advances all drops by dt seconds (dt <= 0 or not finite: no change); drops that die
    // respawn around cameraPosition.
    void update(float dt, const glm::vec3& cameraPosition);

    // Ground height where drops die; affects drops spawned from now on. Empty: water only.
    void setGroundHeightQuery(GroundHeightQuery ground);

    // Per-instance data for an instanced draw: {x, y, z, alpha = 1}, aliveCount() entries.
    std::span<const ParticleInstance> instances() const { return m_instances; }
    // Seconds until each drop dies, parallel to instances().
    std::span<const float> remainingLife() const { return m_life; }
    // Drops alive: always desc().count (rain keeps its count constant).
    std::size_t aliveCount() const { return m_instances.size(); }
    // Respawns since construction (not counting the initial spawn).
    std::uint64_t respawnCount() const { return m_respawns; }
    // Drops moved ahead of the camera after it left them behind, since construction.
    std::uint64_t recycleCount() const { return m_recycled; }
    // Unit fall velocity direction times speed, units/s.
    glm::vec3 velocity() const { return m_velocity; }
    const RainDesc& desc() const { return m_desc; }

private:
    // Places drop i at a new spawn point around the camera and advances it by age seconds.
    void spawn(std::size_t i, const glm::vec3& cameraPosition, float age);
    // Seconds from (x, y, z) until the drop reaches the kill surface.
    float timeToImpact(float x, float y, float z) const;
    // Moves the drops farther than the radius from the camera back onto its disc.
    void recycleAround(const glm::vec3& cameraPosition);

    RainDesc m_desc;
    GroundHeightQuery m_ground;
    glm::vec3 m_velocity{0.0f};
    std::vector<ParticleInstance> m_instances;
    std::vector<float> m_life;
    std::vector<std::uint32_t> m_generation;
    std::uint64_t m_respawns = 0;
    std::uint64_t m_recycled = 0;
    // Camera x, z at the last recycling pass: the pass runs only once the camera has moved.
    float m_recycleX = 0.0f;
    float m_recycleZ = 0.0f;
};

} // namespace terrain
