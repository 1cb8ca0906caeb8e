#include <terrain/RainSimulation.hpp>

#include "core/Random.hpp"
#include "core/SpawnDisc.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace terrain {

namespace {

// Lives are decremented in blocks of this many drops; a block is scanned for deaths only when
// its vectorised pass counted one, so the scattered respawn work is skipped for most blocks.
constexpr std::size_t kBlock = 256;
// A drop may die and respawn this many times within one update (only a dt of several lifetimes
// needs more); past it the rest of the step is dropped for that drop.
constexpr int kMaxRespawnsPerUpdate = 8;
// Bisection steps that refine a ground impact between two samples (2^-16 of a sample spacing).
constexpr int kImpactBisections = 16;
// Key that separates the prewarm draw from the spawn draws of the same drop.
constexpr std::uint64_t kPrewarmKey = ~std::uint64_t(0);

// Subtracts dt from `count` lives and returns how many reached zero. Called with the constant
// kBlock for full blocks: a constant trip count is what GCC's -O2 cost model needs to vectorise.
inline int ageLives(float* __restrict life, std::size_t count, float dt) {
    int dead = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const float l = life[i] - dt;
        life[i] = l;
        dead += l <= 0.0f ? 1 : 0;
    }
    return dead;
}

} // namespace

RainSimulation::RainSimulation(const RainDesc& desc, const glm::vec3& cameraPosition,
                               GroundHeightQuery ground)
    : m_desc(desc)
    , m_ground(std::move(ground))
    , m_recycleX(cameraPosition.x)
    , m_recycleZ(cameraPosition.z) {
    m_desc.validate();
    m_velocity = glm::normalize(m_desc.direction) * m_desc.speed.value();
    const auto n = static_cast<std::size_t>(m_desc.count);
    m_instances.resize(n);
    m_life.resize(n);
    m_generation.assign(n, 0u);
    for (std::size_t i = 0; i < n; ++i) {
        spawn(i, cameraPosition, 0.0f);
        if (m_desc.prewarm) {
            detail::Pcg32 rng(detail::keyedSeed(m_desc.seed, i, kPrewarmKey));
            const float age = rng.uniform() * m_life[i];
            ParticleInstance& p = m_instances[i];
            p.x += m_velocity.x * age;
            p.y += m_velocity.y * age;
            p.z += m_velocity.z * age;
            m_life[i] -= age;
        }
    }
}

void RainSimulation::setGroundHeightQuery(GroundHeightQuery ground) {
    m_ground = std::move(ground);
}

void RainSimulation::update(float dt, const glm::vec3& cameraPosition) {
    if (!(dt > 0.0f) || !std::isfinite(dt)) {
        return;
    }
    const float dx = m_velocity.x * dt;
    const float dy = m_velocity.y * dt;
    const float dz = m_velocity.z * dt;
    const std::size_t n = m_instances.size();
    ParticleInstance* __restrict instances = m_instances.data();
    float* __restrict life = m_life.data();

    // All drops move by the same vector; alpha += 0 keeps the body a full 4-lane vector add.
    for (std::size_t i = 0; i < n; ++i) {
        instances[i].x += dx;
        instances[i].y += dy;
        instances[i].z += dz;
        instances[i].alpha += 0.0f;
    }

    for (std::size_t base = 0; base < n; base += kBlock) {
        const std::size_t end = std::min(base + kBlock, n);
        const int dead = end - base == kBlock ? ageLives(life + base, kBlock, dt)
                                              : ageLives(life + base, end - base, dt);
        if (dead == 0) {
            continue;
        }
        for (std::size_t i = base; i < end; ++i) {
            for (int k = 0; k < kMaxRespawnsPerUpdate && life[i] <= 0.0f; ++k) {
                // The drop hit the surface -life[i] seconds ago; its successor has been falling
                // for that long already.
                ++m_generation[i];
                ++m_respawns;
                spawn(i, cameraPosition, -life[i]);
            }
            life[i] = std::max(life[i], 0.0f);
        }
    }
    if (detail::timeToRecycle(m_recycleX, m_recycleZ, cameraPosition.x, cameraPosition.z,
                              m_desc.radius)) {
        recycleAround(cameraPosition);
    }
}

void RainSimulation::recycleAround(const glm::vec3& cameraPosition) {
    for (std::size_t i = 0; i < m_instances.size(); ++i) {
        ParticleInstance& p = m_instances[i];
        // After a jump: a fresh point on the disc, drawn like a spawn's.
        const auto fresh = [&] {
            ++m_generation[i];
            detail::Pcg32 rng(detail::keyedSeed(m_desc.seed, i, m_generation[i]));
            return detail::spawnOffset(rng, m_desc.radius, m_desc.distribution);
        };
        if (detail::bringOntoDisc(p.x, p.z, cameraPosition.x, cameraPosition.z, m_desc.radius,
                                  fresh)) {
            // The ground under its new path decides when it lands (0: it is already below the
            // surface there, and respawns on the next update).
            m_life[i] = timeToImpact(p.x, p.y, p.z);
            ++m_recycled;
        }
    }
}

void RainSimulation::spawn(std::size_t i, const glm::vec3& cameraPosition, float age) {
    detail::Pcg32 rng(detail::keyedSeed(m_desc.seed, i, m_generation[i]));
    const glm::vec2 offset = detail::spawnOffset(rng, m_desc.radius, m_desc.distribution);
    const float x = cameraPosition.x + offset.x;
    const float z = cameraPosition.z + offset.y;
    const float y = m_desc.spawnHeight + rng.uniform() * m_desc.spawnHeightJitter;
    ParticleInstance& p = m_instances[i];
    p.x = x + m_velocity.x * age;
    p.y = y + m_velocity.y * age;
    p.z = z + m_velocity.z * age;
    p.alpha = 1.0f;
    m_life[i] = timeToImpact(x, y, z) - age;
}

float RainSimulation::timeToImpact(float x, float y, float z) const {
    const float waterKill = m_desc.waterLevel + m_desc.surfaceOffset;
    const float fallRate = -m_velocity.y;
    const float waterTime = (y - waterKill) / fallRate;
    if (!(waterTime > 0.0f)) {
        return 0.0f;
    }
    if (!m_ground) {
        return waterTime;
    }
    // Height above the kill surface after t seconds; the first t where it is <= 0 is the impact.
    // Sampled along the horizontal path, then bisected, because terrain under a slanted drop
    // changes as it falls. Only spawns pay for this, never the per-frame pass.
    const auto clearance = [&](float t) {
        const float ground = m_ground(x + m_velocity.x * t, z + m_velocity.z * t);
        const float surface =
            std::isfinite(ground) ? std::max(waterKill, ground + m_desc.surfaceOffset) : waterKill;
        return y + m_velocity.y * t - surface;
    };
    if (clearance(0.0f) <= 0.0f) {
        return 0.0f;
    }
    const float horizontal = std::hypot(m_velocity.x, m_velocity.z) * waterTime;
    const int samples =
        static_cast<int>(std::clamp(std::ceil(horizontal / m_desc.groundQueryStep), 1.0f, 4096.0f));
    float lo = 0.0f;
    for (int k = 1; k <= samples; ++k) {
        const float t = waterTime * static_cast<float>(k) / static_cast<float>(samples);
        if (clearance(t) <= 0.0f) {
            float hi = t;
            for (int b = 0; b < kImpactBisections; ++b) {
                const float mid = 0.5f * (lo + hi);
                (clearance(mid) <= 0.0f ? hi : lo) = mid;
            }
            return hi;
        }
        lo = t;
    }
    return waterTime;
}

} // namespace terrain
