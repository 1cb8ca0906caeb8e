#include <terrain/Error.hpp>
#include <terrain/FogSimulation.hpp>
#include <terrain/RainSimulation.hpp>

#include "core/Random.hpp"
#include "core/SpawnDisc.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace terrain {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kFrame = 1.0f / 60.0f;

// Checks that horizontal offsets follow `distribution` on a disc of `radius`: every offset within
// the disc, mean radius and mean squared radius at their analytic values, and uniform angles
// (mean cos and sin near 0, chi-square over 16 sectors below the 0.1% critical value).
void expectSpawnStatistics(const std::vector<glm::vec2>& offsets, float radius,
                           SpawnDistribution distribution) {
    const auto n = static_cast<double>(offsets.size());
    // UniformDisc: density 2r/R^2 -> E[r] = 2R/3, E[r^2] = R^2/2, sd(r) = R/sqrt(18).
    // CentreBiased: r uniform -> E[r] = R/2, E[r^2] = R^2/3, sd(r) = R/sqrt(12).
    const bool uniformDisc = distribution == SpawnDistribution::UniformDisc;
    const double meanR = uniformDisc ? 2.0 * radius / 3.0 : radius / 2.0;
    const double meanR2 = uniformDisc ? radius * radius / 2.0 : radius * radius / 3.0;
    const double sdR = radius / std::sqrt(uniformDisc ? 18.0 : 12.0);
    double sumR = 0.0, sumR2 = 0.0, sumCos = 0.0, sumSin = 0.0;
    std::array<int, 16> sectors{};
    for (const glm::vec2 o : offsets) {
        const double r = std::hypot(double(o.x), double(o.y));
        ASSERT_LE(r, radius * (1.0 + 1e-6));
        sumR += r;
        sumR2 += r * r;
        if (r > 0.0) {
            sumCos += o.x / r;
            sumSin += o.y / r;
        }
        double angle = std::atan2(double(o.y), double(o.x));
        if (angle < 0.0) {
            angle += 2.0 * std::numbers::pi;
        }
        const auto sector = std::min(15, int(angle / (2.0 * std::numbers::pi) * 16.0));
        ++sectors[std::size_t(sector)];
    }
    // Tolerances of 5 standard errors: a correct sampler fails with probability < 1e-6.
    EXPECT_NEAR(sumR / n, meanR, 5.0 * sdR / std::sqrt(n));
    // Var(r^2) = E[r^4] - E[r^2]^2 = R^4/3 - R^4/4 (disc), R^4/5 - R^4/9 (uniform r).
    const double r4 = double(radius) * radius * radius * radius;
    const double sdR2 = std::sqrt(uniformDisc ? r4 / 12.0 : r4 * 4.0 / 45.0);
    EXPECT_NEAR(sumR2 / n, meanR2, 5.0 * sdR2 / std::sqrt(n));
    // cos and sin of a uniform angle have variance 1/2.
    EXPECT_NEAR(sumCos / n, 0.0, 5.0 * std::sqrt(0.5 / n));
    EXPECT_NEAR(sumSin / n, 0.0, 5.0 * std::sqrt(0.5 / n));
    const double expected = n / 16.0;
    double chi2 = 0.0;
    for (const int count : sectors) {
        chi2 += (count - expected) * (count - expected) / expected;
    }
    EXPECT_LT(chi2, 37.70); // chi-square, 15 degrees of freedom, p = 0.001
}

TEST(WeatherSpawnTest, BothRadiusLawsMatchTheirAnalyticStatistics) {
    for (const auto distribution :
         {SpawnDistribution::UniformDisc, SpawnDistribution::CentreBiased}) {
        detail::Pcg32 rng(42);
        std::vector<glm::vec2> offsets(100000);
        for (auto& o : offsets) {
            o = detail::spawnOffset(rng, 20.0f, distribution);
        }
        expectSpawnStatistics(offsets, 20.0f, distribution);
    }
}

TEST(WeatherSpawnTest, TheTwoRadiusLawsAreDistinguishable) {
    // Guards the statistics test itself: the disc law's mean radius is 2R/3 and must not pass as
    // the centre-biased R/2 (or the other way round).
    detail::Pcg32 rng(7);
    double disc = 0.0, biased = 0.0;
    for (int i = 0; i < 100000; ++i) {
        disc += glm::length(detail::spawnOffset(rng, 1.0f, SpawnDistribution::UniformDisc));
        biased += glm::length(detail::spawnOffset(rng, 1.0f, SpawnDistribution::CentreBiased));
    }
    EXPECT_NEAR(disc / 1e5, 2.0 / 3.0, 0.005);
    EXPECT_NEAR(biased / 1e5, 0.5, 0.005);
}

TEST(RainSimulationTest, DefaultsAreTheReferenceRain) {
    const RainSimulation rain;
    EXPECT_EQ(rain.aliveCount(), 10000u);
    const glm::vec3 v = rain.velocity();
    EXPECT_NEAR(glm::length(v), 4.0f, 1e-5f);
    const glm::vec3 expected = glm::normalize(glm::vec3(1.0f, -4.0f, 0.3f)) * 4.0f;
    EXPECT_NEAR(glm::length(v - expected), 0.0f, 1e-6f);
}

TEST(RainSimulationTest, InitialSpawnFollowsTheDistributionAroundTheCamera) {
    const glm::vec3 camera{5.0f, 3.0f, -7.0f};
    for (const auto distribution :
         {SpawnDistribution::UniformDisc, SpawnDistribution::CentreBiased}) {
        const RainDesc desc{.count = 100000, .distribution = distribution, .prewarm = false};
        const RainSimulation rain(desc, camera);
        std::vector<glm::vec2> offsets;
        for (const ParticleInstance& p : rain.instances()) {
            offsets.push_back({p.x - camera.x, p.z - camera.z});
            ASSERT_GE(p.y, desc.spawnHeight);
            ASSERT_LT(p.y, desc.spawnHeight + desc.spawnHeightJitter);
            ASSERT_EQ(p.alpha, 1.0f);
        }
        expectSpawnStatistics(offsets, desc.radius, distribution);
    }
}

TEST(RainSimulationTest, DropsDieOnTheWaterAndRespawnAroundTheMovingCamera) {
    const RainDesc desc{.count = 2000};
    glm::vec3 camera{-3.0f, 3.0f, -3.0f};
    RainSimulation rain(desc, camera);
    const glm::vec3 v = rain.velocity();
    const float dropTime = (desc.spawnHeight + desc.spawnHeightJitter - desc.waterLevel) / -v.y;
    std::vector<bool> respawned(rain.aliveCount(), false);
    std::vector<float> lastLife(rain.remainingLife().begin(), rain.remainingLife().end());
    const int frames = int(std::ceil(dropTime / kFrame)) + 10;
    for (int f = 0; f < frames; ++f) {
        camera += glm::vec3(0.2f, 0.0f, 0.1f); // 12 units/s
        rain.update(kFrame, camera);
        const auto instances = rain.instances();
        const auto life = rain.remainingLife();
        for (std::size_t i = 0; i < instances.size(); ++i) {
            const ParticleInstance& p = instances[i];
            ASSERT_GE(p.y, desc.waterLevel - 1e-3f) << "drop " << i << " frame " << f;
            ASSERT_GT(life[i], 0.0f);
            // Where the drop will die: on the water plane, not above or below it.
            ASSERT_NEAR(p.y + v.y * life[i], desc.waterLevel, 2e-3f);
            if (life[i] > lastLife[i]) {
                // Respawned this frame: around the camera's new position, advanced by at most
                // one frame of fall.
                respawned[i] = true;
                const float d = std::hypot(p.x - camera.x, p.z - camera.z);
                ASSERT_LE(d, desc.radius + glm::length(glm::vec2(v.x, v.z)) * kFrame + 1e-3f);
                ASSERT_LE(p.y, desc.spawnHeight + desc.spawnHeightJitter);
                ASSERT_GE(p.y, desc.spawnHeight + v.y * kFrame - 1e-4f);
            }
            lastLife[i] = life[i];
        }
    }
    for (std::size_t i = 0; i < respawned.size(); ++i) {
        ASSERT_TRUE(respawned[i]) << "drop " << i << " never respawned";
    }
    EXPECT_GE(rain.respawnCount(), std::uint64_t(desc.count));
}

TEST(RainSimulationTest, DropsTheCameraLeavesBehindReenterAheadOfIt) {
    const RainDesc desc{.count = 4000};
    glm::vec3 camera{0.0f, 3.0f, 0.0f};
    RainSimulation rain(desc, camera);
    const glm::vec3 v = rain.velocity();
    // The recycling pass runs every 5% of the radius the camera moves; between passes a drop
    // can be that, one frame's flight and its own drift beyond the radius.
    const float slack = 0.05f * desc.radius + 0.2f + glm::length(glm::vec2(v.x, v.z)) * 0.2f;
    auto expectAllOnTheDisc = [&](const char* when) {
        const auto instances = rain.instances();
        const auto life = rain.remainingLife();
        for (std::size_t i = 0; i < instances.size(); ++i) {
            const ParticleInstance& p = instances[i];
            ASSERT_LE(std::hypot(p.x - camera.x, p.z - camera.z), desc.radius + slack)
                << "drop " << i << " " << when;
            // Still dying on the water, from wherever it was moved to.
            ASSERT_NEAR(p.y + v.y * life[i], desc.waterLevel, 2e-3f) << "drop " << i;
        }
    };
    // 12 units/s along +x for 10 s: six radii, faster than any drop's lifetime lets it follow.
    // From the first pass on: before it, prewarmed drops may sit up to their drift outside.
    for (int f = 0; f < 600; ++f) {
        camera.x += 0.2f;
        rain.update(kFrame, camera);
        if (f >= 5) {
            expectAllOnTheDisc("while flying");
        }
    }
    EXPECT_GT(rain.recycleCount(), std::uint64_t(desc.count));
    // The disc stays evenly filled: half the drops ahead, a quarter within half the radius.
    int ahead = 0;
    int inner = 0;
    for (const ParticleInstance& p : rain.instances()) {
        ahead += p.x > camera.x ? 1 : 0;
        inner += std::hypot(p.x - camera.x, p.z - camera.z) < 0.5f * desc.radius ? 1 : 0;
    }
    EXPECT_NEAR(double(ahead) / desc.count, 0.5, 0.05);
    EXPECT_NEAR(double(inner) / desc.count, 0.25, 0.05);
    // A jump of far more than the disc: every drop is back on it at once.
    camera += glm::vec3(1000.0f, 0.0f, -400.0f);
    rain.update(kFrame, camera);
    expectAllOnTheDisc("after a jump");
}

TEST(RainSimulationTest, DropsDieOnTheGroundWhereItIsAboveTheWater) {
    const auto ground = [](float x, float z) {
        return 1.0f + 2.0f * std::sin(0.3f * x) * std::cos(0.3f * z);
    };
    const RainDesc desc{.count = 3000, .surfaceOffset = 0.1f};
    const glm::vec3 camera{0.0f, 3.0f, 0.0f};
    RainSimulation rain(desc, camera, ground);
    const glm::vec3 v = rain.velocity();
    int onGround = 0;
    for (int f = 0; f < 400; ++f) {
        rain.update(kFrame, camera);
        const auto instances = rain.instances();
        const auto life = rain.remainingLife();
        for (std::size_t i = 0; i < instances.size(); ++i) {
            const ParticleInstance& p = instances[i];
            const float surface = std::max(desc.waterLevel, ground(p.x, p.z)) + desc.surfaceOffset;
            ASSERT_GE(p.y, surface - 2e-2f) << "drop " << i << " is under the surface";
            const glm::vec3 impact = glm::vec3(p.x, p.y, p.z) + v * life[i];
            const float g = ground(impact.x, impact.z);
            ASSERT_NEAR(impact.y, std::max(desc.waterLevel, g) + desc.surfaceOffset, 2e-2f);
            onGround += g > desc.waterLevel + 0.5f ? 1 : 0;
        }
    }
    EXPECT_GT(onGround, 0); // some drops did land on the hills, not on the water
}

TEST(RainSimulationTest, TwoHalfStepsEqualOneFullStep) {
    const RainDesc desc{.count = 5000, .seed = 99};
    const glm::vec3 camera{1.0f, 2.0f, 3.0f};
    RainSimulation full(desc, camera);
    RainSimulation half(desc, camera);
    // 8 s: longer than any drop's life, so every drop dies and respawns inside some step.
    for (int step = 0; step < 80; ++step) {
        full.update(0.1f, camera);
        half.update(0.05f, camera);
        half.update(0.05f, camera);
    }
    EXPECT_GT(full.respawnCount(), std::uint64_t(desc.count));
    EXPECT_EQ(full.respawnCount(), half.respawnCount());
    float worst = 0.0f;
    for (std::size_t i = 0; i < full.aliveCount(); ++i) {
        const ParticleInstance& a = full.instances()[i];
        const ParticleInstance& b = half.instances()[i];
        worst = std::max(worst, glm::length(glm::vec3(a.x - b.x, a.y - b.y, a.z - b.z)));
    }
    EXPECT_LT(worst, 1e-3f);
}

TEST(RainSimulationTest, SameSeedSameDropsDifferentSeedDifferentDrops) {
    const glm::vec3 camera{0.0f, 3.0f, 0.0f};
    RainSimulation a(RainDesc{.count = 1000, .seed = 5}, camera);
    RainSimulation b(RainDesc{.count = 1000, .seed = 5}, camera);
    RainSimulation c(RainDesc{.count = 1000, .seed = 6}, camera);
    for (int f = 0; f < 300; ++f) {
        a.update(kFrame, camera);
        b.update(kFrame, camera);
        c.update(kFrame, camera);
    }
    int different = 0;
    for (std::size_t i = 0; i < a.aliveCount(); ++i) {
        ASSERT_EQ(a.instances()[i].x, b.instances()[i].x);
        ASSERT_EQ(a.instances()[i].y, b.instances()[i].y);
        ASSERT_EQ(a.instances()[i].z, b.instances()[i].z);
        different += a.instances()[i].x != c.instances()[i].x ? 1 : 0;
    }
    EXPECT_GT(different, 990);
}

TEST(RainSimulationTest, ValidateNamesTheField) {
    const auto message = [](const RainDesc& desc) {
        try {
            desc.validate();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(message(RainDesc{.count = 0}), "weather.rain.count must be > 0, got 0");
    EXPECT_EQ(message(RainDesc{.speed = -4.0f}), "weather.rain.speed must be > 0, got -4");
    EXPECT_NE(message(RainDesc{.direction = {1.0f, 0.0f, 0.0f}}).find("rain.direction"),
              std::string::npos);
    EXPECT_EQ(message(RainDesc{}), "");
    EXPECT_THROW(RainSimulation(RainDesc{.radius = -1.0f}), Error);
}

TEST(FogSimulationTest, AliveCountNeverExceedsTheMaximum) {
    const FogDesc desc{.maxAlive = 50, .spawnRate = 100.0f};
    const glm::vec3 camera{0.0f, 3.0f, 0.0f};
    FogSimulation fog(desc, camera);
    std::size_t most = 0;
    for (int f = 0; f < 300; ++f) {
        fog.update(f % 7 == 0 ? 0.5f : kFrame, camera); // uneven frames, some long
        ASSERT_LE(fog.aliveCount(), std::size_t(desc.maxAlive));
        most = std::max(most, fog.aliveCount());
    }
    EXPECT_EQ(most, std::size_t(desc.maxAlive));
    // One huge step is capped too.
    FogSimulation burst(desc, camera);
    burst.update(1000.0f, camera);
    EXPECT_EQ(burst.aliveCount(), std::size_t(desc.maxAlive));
}

TEST(FogSimulationTest, ParticlesTheCameraLeavesBehindReenterAheadOfIt) {
    const FogDesc desc{.spawnRate = 20.0f, .prewarm = true};
    glm::vec3 camera{0.0f, 3.0f, 0.0f};
    FogSimulation fog(desc, camera);
    // The pass runs every 5% of the radius the camera moves; between passes a particle can be
    // that, one frame's flight and its own drift beyond the radius.
    const float slack = 0.05f * desc.radius + 0.2f + desc.maxDriftSpeed * 0.2f;
    auto expectAllOnTheDisc = [&](const char* when) {
        ASSERT_GT(fog.aliveCount(), 0u);
        for (const ParticleInstance& p : fog.instances()) {
            ASSERT_LE(std::hypot(p.x - camera.x, p.z - camera.z), desc.radius + slack) << when;
            ASSERT_FLOAT_EQ(p.y, desc.waterLevel + desc.heightAboveWater);
        }
    };
    // 12 units/s for 30 s: longer than a lifespan, 18 radii.
    for (int f = 0; f < 1800; ++f) {
        camera.x += 0.2f;
        fog.update(kFrame, camera);
        if (f >= 5) {
            expectAllOnTheDisc("while flying");
        }
    }
    EXPECT_GT(fog.recycleCount(), 0u);
    camera += glm::vec3(-500.0f, 0.0f, 2000.0f);
    fog.update(kFrame, camera);
    expectAllOnTheDisc("after a jump");
}

TEST(FogSimulationTest, SpawnRateIsPerSecondAtAnyFrameRate) {
    const FogDesc desc; // 2 per second, 20 s lifespan
    const glm::vec3 camera{0.0f, 3.0f, 0.0f};
    for (const float frame : {1.0f / 30.0f, 1.0f / 60.0f, 1.0f / 144.0f}) {
        FogSimulation fog(desc, camera);
        const int frames = int(std::lround(10.0f / frame));
        for (int f = 0; f < frames; ++f) {
            fog.update(frame, camera);
        }
        // 10 s at 2/s: 20 spawns (the 20th is due exactly at 10 s, so allow float rounding).
        EXPECT_NEAR(double(fog.spawnCount()), 20.0, 1.0) << frame;
        for (int f = 0; f < 3 * frames; ++f) {
            fog.update(frame, camera);
        }
        // Steady state after 40 s: rate * lifespan alive.
        EXPECT_NEAR(double(fog.aliveCount()), desc.spawnRate * desc.lifespan, 1.0) << frame;
    }
}

TEST(FogSimulationTest, ParticlesSitOverTheWaterDriftFadeAndDie) {
    const FogDesc desc{.maxAlive = 500, .spawnRate = 10.0f};
    const glm::vec3 camera{4.0f, 3.0f, -2.0f};
    FogSimulation fog(desc, camera);
    for (int f = 0; f < 60 * 25; ++f) {
        fog.update(kFrame, camera);
        const auto instances = fog.instances();
        const auto life = fog.remainingLife();
        for (std::size_t i = 0; i < instances.size(); ++i) {
            const ParticleInstance& p = instances[i];
            ASSERT_FLOAT_EQ(p.y, desc.waterLevel + desc.heightAboveWater);
            ASSERT_GT(life[i], 0.0f);
            ASSERT_LE(life[i], desc.lifespan);
            const float age = desc.lifespan - life[i];
            // Drifted at most maxDriftSpeed * age from a point inside the spawn disc.
            const float d = std::hypot(p.x - camera.x, p.z - camera.z);
            ASSERT_LE(d, desc.radius + desc.maxDriftSpeed * age + 1e-3f);
            const float expectedAlpha =
                std::clamp(std::min(age / desc.fadeIn, life[i] / desc.fadeOut), 0.0f, 1.0f);
            ASSERT_NEAR(p.alpha, expectedAlpha, 1e-4f);
            if (i > 0) {
                ASSERT_LE(life[i - 1], life[i]); // oldest first
            }
        }
    }
    // After 25 s with a 20 s lifespan the first spawns have died: 200 alive, not 250.
    EXPECT_NEAR(double(fog.aliveCount()), desc.spawnRate * desc.lifespan, 1.0);
}

TEST(FogSimulationTest, SpawnsFollowTheDistribution) {
    // No drift and a long life: positions are exactly the spawn points.
    const glm::vec3 camera{-6.0f, 3.0f, 9.0f};
    for (const auto distribution :
         {SpawnDistribution::UniformDisc, SpawnDistribution::CentreBiased}) {
        const FogDesc desc{.maxAlive = 100000,
                           .spawnRate = 100000.0f,
                           .lifespan = 100.0f,
                           .distribution = distribution,
                           .maxDriftSpeed = 0.0f};
        FogSimulation fog(desc, camera);
        fog.update(1.0f, camera);
        ASSERT_EQ(fog.aliveCount(), 100000u);
        std::vector<glm::vec2> offsets;
        for (const ParticleInstance& p : fog.instances()) {
            offsets.push_back({p.x - camera.x, p.z - camera.z});
        }
        expectSpawnStatistics(offsets, desc.radius, distribution);
    }
}

TEST(FogSimulationTest, TwoHalfStepsEqualOneFullStep) {
    // A rate that is not a round multiple of the step, so no spawn or death falls exactly on a
    // step boundary (where float rounding alone decides which step it belongs to).
    const FogDesc desc{.spawnRate = 7.3137f, .seed = 11};
    const glm::vec3 camera{1.0f, 2.0f, 3.0f};
    FogSimulation full(desc, camera);
    FogSimulation half(desc, camera);
    for (int step = 0; step < 300; ++step) { // 30 s: spawns and deaths in every phase
        full.update(0.1f, camera);
        half.update(0.05f, camera);
        half.update(0.05f, camera);
    }
    ASSERT_EQ(full.aliveCount(), half.aliveCount());
    ASSERT_GT(full.aliveCount(), 100u);
    for (std::size_t i = 0; i < full.aliveCount(); ++i) {
        const ParticleInstance& a = full.instances()[i];
        const ParticleInstance& b = half.instances()[i];
        ASSERT_NEAR(a.x, b.x, 1e-3f) << i;
        ASSERT_NEAR(a.z, b.z, 1e-3f) << i;
        ASSERT_NEAR(a.alpha, b.alpha, 1e-3f) << i;
        ASSERT_NEAR(full.remainingLife()[i], half.remainingLife()[i], 1e-3f) << i;
    }
}

TEST(FogSimulationTest, SameSeedSameParticlesDifferentSeedDifferentParticles) {
    const glm::vec3 camera{0.0f, 3.0f, 0.0f};
    FogSimulation a(FogDesc{.spawnRate = 50.0f, .seed = 3}, camera);
    FogSimulation b(FogDesc{.spawnRate = 50.0f, .seed = 3}, camera);
    FogSimulation c(FogDesc{.spawnRate = 50.0f, .seed = 4}, camera);
    for (int f = 0; f < 120; ++f) {
        a.update(kFrame, camera);
        b.update(kFrame, camera);
        c.update(kFrame, camera);
    }
    ASSERT_EQ(a.aliveCount(), b.aliveCount());
    ASSERT_EQ(a.aliveCount(), c.aliveCount());
    ASSERT_GT(a.aliveCount(), 50u);
    int different = 0;
    for (std::size_t i = 0; i < a.aliveCount(); ++i) {
        ASSERT_EQ(a.instances()[i].x, b.instances()[i].x);
        ASSERT_EQ(a.instances()[i].z, b.instances()[i].z);
        different += a.instances()[i].x != c.instances()[i].x ? 1 : 0;
    }
    EXPECT_EQ(different, int(a.aliveCount()));
}

TEST(FogSimulationTest, PrewarmStartsInSteadyState) {
    const FogDesc desc{.prewarm = true};
    const FogSimulation fog(desc, {0.0f, 3.0f, 0.0f});
    EXPECT_NEAR(double(fog.aliveCount()), desc.spawnRate * desc.lifespan, 1.0);
    EXPECT_EQ(FogSimulation(FogDesc{}).aliveCount(), 0u);
}

TEST(FogSimulationTest, ValidateNamesTheField) {
    const auto message = [](const FogDesc& desc) {
        try {
            desc.validate();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(message(FogDesc{.spawnRate = -1.0f}), "weather.fog.spawnRate must be >= 0, got -1");
    EXPECT_EQ(message(FogDesc{.maxAlive = 0}), "weather.fog.maxAlive must be > 0, got 0");
    EXPECT_EQ(message(FogDesc{.lifespan = 0.0f}), "weather.fog.lifespan must be > 0, got 0");
    EXPECT_EQ(message(FogDesc{}), "");
}

} // namespace
} // namespace terrain
