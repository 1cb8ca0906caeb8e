#include <terrain/FogSimulation.hpp>

#include "core/Random.hpp"
#include "core/SpawnDisc.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace terrain {

namespace {

// Key that separates recycling draws from the spawn draws (keyed by spawn index alone).
constexpr std::uint64_t kRecycleKey = ~std::uint64_t(0);

} // namespace

FogSimulation::FogSimulation(const FogDesc& desc, const glm::vec3& cameraPosition)
    : m_desc(desc)
    , m_recycleX(cameraPosition.x)
    , m_recycleZ(cameraPosition.z) {
    m_desc.validate();
    const auto capacity = static_cast<std::size_t>(m_desc.maxAlive);
    m_instances.reserve(capacity);
    m_velocityX.reserve(capacity);
    m_velocityZ.reserve(capacity);
    m_life.reserve(capacity);
    if (m_desc.prewarm) {
        // One step of a whole lifespan is exact (spawns are aged by when they were due), so
        // this is the fog of a camera that has been standing here forever.
        update(m_desc.lifespan, cameraPosition);
    }
}

float FogSimulation::alphaAt(float life) const {
    const float age = m_desc.lifespan - life;
    float alpha = 1.0f;
    if (m_desc.fadeIn > 0.0f) {
        alpha = std::min(alpha, age / m_desc.fadeIn);
    }
    if (m_desc.fadeOut > 0.0f) {
        alpha = std::min(alpha, life / m_desc.fadeOut);
    }
    return std::clamp(alpha, 0.0f, 1.0f);
}

void FogSimulation::update(float dt, const glm::vec3& cameraPosition) {
    if (!(dt > 0.0f) || !std::isfinite(dt)) {
        return;
    }

    // Age, move and compact in order, so the survivors stay oldest first.
    const std::size_t n = m_instances.size();
    std::size_t alive = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const float life = m_life[i] - dt;
        if (!(life > 0.0f)) {
            continue;
        }
        ParticleInstance p = m_instances[i];
        p.x += m_velocityX[i] * dt;
        p.z += m_velocityZ[i] * dt;
        p.alpha = alphaAt(life);
        m_instances[alive] = p;
        m_velocityX[alive] = m_velocityX[i];
        m_velocityZ[alive] = m_velocityZ[i];
        m_life[alive] = life;
        ++alive;
    }
    m_instances.resize(alive);
    m_velocityX.resize(alive);
    m_velocityZ.resize(alive);
    m_life.resize(alive);
    if (detail::timeToRecycle(m_recycleX, m_recycleZ, cameraPosition.x, cameraPosition.z,
                              m_desc.radius)) {
        recycleAround(cameraPosition);
    }

    // Spawn j (1-based within this step) was due when the owed count crossed j, so at the end of
    // the step it is (owed - j) / rate seconds old. Those already past their lifespan are skipped
    // without being drawn, which keeps a huge dt cheap.
    const double rate = m_desc.spawnRate;
    if (!(rate > 0.0)) {
        return;
    }
    const double owed = m_spawnDebt + rate * static_cast<double>(dt);
    const double due = std::floor(owed);
    const double lifespan = m_desc.lifespan;
    const double firstLive = std::max(1.0, std::floor(owed - rate * lifespan) + 1.0);
    const float y = m_desc.waterLevel + m_desc.heightAboveWater;
    const auto capacity = static_cast<std::size_t>(m_desc.maxAlive);
    for (double j = firstLive; j <= due && m_instances.size() < capacity; j += 1.0) {
        const double age = (owed - j) / rate;
        if (!(age < lifespan)) {
            continue;
        }
        const auto index = m_spawns + static_cast<std::uint64_t>(j);
        detail::Pcg32 rng(detail::keyedSeed(m_desc.seed, index));
        const glm::vec2 offset = detail::spawnOffset(rng, m_desc.radius, m_desc.distribution);
        const float angle = rng.uniform() * (2.0f * std::numbers::pi_v<float>);
        const float speed = rng.uniform() * m_desc.maxDriftSpeed;
        const float vx = speed * std::cos(angle);
        const float vz = speed * std::sin(angle);
        const auto ageF = static_cast<float>(age);
        const float life = m_desc.lifespan - ageF;
        if (!(life > 0.0f)) {
            continue;
        }
        m_instances.push_back({cameraPosition.x + offset.x + vx * ageF, y,
                               cameraPosition.z + offset.y + vz * ageF, alphaAt(life)});
        m_velocityX.push_back(vx);
        m_velocityZ.push_back(vz);
        m_life.push_back(life);
    }
    m_spawns += static_cast<std::uint64_t>(due);
    m_spawnDebt = owed - due;
}

void FogSimulation::recycleAround(const glm::vec3& cameraPosition) {
    const auto fresh = [&] {
        detail::Pcg32 rng(detail::keyedSeed(m_desc.seed, kRecycleKey, m_recycled));
        return detail::spawnOffset(rng, m_desc.radius, m_desc.distribution);
    };
    for (ParticleInstance& p : m_instances) {
        if (detail::bringOntoDisc(p.x, p.z, cameraPosition.x, cameraPosition.z, m_desc.radius,
                                  fresh)) {
            ++m_recycled;
        }
    }
}

} // namespace terrain
