// The Preetham daylight model (core/PreethamSky.hpp) against the paper's formulas and the sky's
// known shape, and the sun's transmittance through the air.
#include "core/PreethamSky.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace terrain::detail {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PreethamSky, ZenithLuminanceIsThePapersFormula) {
    // Sun 30 degrees above the horizon, T = 3: eq. (1) evaluated here in double precision.
    const double t = 3.0;
    const double theta = kPi / 3.0;
    const double chi = (4.0 / 9.0 - t / 120.0) * (kPi - 2.0 * theta);
    const double expected = (4.0453 * t - 4.9710) * std::tan(chi) - 0.2155 * t + 2.4192;
    const PreethamSky sky =
        PreethamSky::make({std::cos(kPi / 6.0), std::sin(kPi / 6.0), 0.0f}, 3.0f);
    EXPECT_NEAR(sky.zenith.x, expected, 1e-3);
    EXPECT_NEAR(sky.sunZenith, theta, 1e-5);
    // At the zenith the distribution's ratio is 1: the zenith's own value.
    const glm::vec3 up = sky.yxy({0.0f, 1.0f, 0.0f});
    EXPECT_NEAR(up.x, sky.zenith.x, 1e-3);
    EXPECT_NEAR(up.y, sky.zenith.y, 1e-5);
}

TEST(PreethamSky, BlueOverheadPalerAtTheHorizonBrightAtTheSun) {
    const glm::vec3 toSun = glm::normalize(glm::vec3(-9.0f, 4.5f, 9.0f));
    const PreethamSky sky = PreethamSky::make(toSun, 2.0f);
    const glm::vec3 zenith = sky.linearRgb({0.0f, 1.0f, 0.0f});
    const glm::vec3 horizon = sky.linearRgb(glm::normalize(glm::vec3(9.0f, 0.05f, -9.0f)));
    const glm::vec3 nearSun = sky.linearRgb(glm::normalize(toSun + glm::vec3(0.0f, 0.1f, 0.0f)));
    EXPECT_GT(zenith.b, 2.0f * zenith.r) << "a clear zenith is deep blue";
    EXPECT_LT(horizon.b / horizon.r, zenith.b / zenith.r) << "the horizon is paler";
    EXPECT_GT(nearSun.g, 2.0f * horizon.g) << "the sky brightens around the sun";
    // Hazier air: a paler zenith.
    const glm::vec3 hazy = PreethamSky::make(toSun, 8.0f).linearRgb({0.0f, 1.0f, 0.0f});
    EXPECT_LT(hazy.b / hazy.r, zenith.b / zenith.r);
}

TEST(PreethamSky, ASunBelowTheHorizonIsHeldAtTheModelsEdge) {
    const PreethamSky sky = PreethamSky::make({1.0f, -0.5f, 0.0f}, 2.5f);
    EXPECT_NEAR(sky.sunZenith, 89.0 * kPi / 180.0, 1e-5);
    EXPECT_GT(sky.toSun.y, 0.0f);
    EXPECT_NEAR(glm::length(sky.toSun), 1.0f, 1e-5f);
    const glm::vec3 c = sky.linearRgb({0.0f, 1.0f, 0.0f});
    EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
}

TEST(PreethamSky, WhiteBalanceMakesEqualEnergyWhite) {
    const glm::vec3 white = yxyToLinearRgb({1.0f, 1.0f / 3.0f, 1.0f / 3.0f}) * kSkyWhiteBalance;
    EXPECT_NEAR(white.r, 1.0f, 1e-3f);
    EXPECT_NEAR(white.g, 1.0f, 1e-3f);
    EXPECT_NEAR(white.b, 1.0f, 1e-3f);
    // D65 white to sRGB is (1, 1, 1) without it: the conversion's own matrix.
    const glm::vec3 d65 = yxyToLinearRgb({1.0f, 0.3127f, 0.3290f});
    EXPECT_NEAR(d65.r, 1.0f, 2e-3f);
    EXPECT_NEAR(d65.g, 1.0f, 2e-3f);
    EXPECT_NEAR(d65.b, 1.0f, 2e-3f);
}

TEST(PreethamSky, TheSunReddensAndDimsAsItSets) {
    const glm::vec3 high = sunTransmittance(0.0f, 2.0f);
    const glm::vec3 low = sunTransmittance(float(80.0 * kPi / 180.0), 2.0f);
    EXPECT_GT(high.r, 0.85f);
    EXPECT_GT(high.b, 0.6f);
    EXPECT_LT(low.g, high.g);
    EXPECT_GT(low.r / low.b, 2.0f * high.r / high.b) << "a low sun is red";
    EXPECT_LT(sunTransmittance(0.0f, 8.0f).g, high.g) << "hazier air lets less through";
}

// The sky's light on the ground against a fine integration of the same radiance, and its shape:
// blue from above, a larger share of the sun's as the sun sinks, the ground's bounce from below.
TEST(PreethamSky, SkyIrradianceIsTheHemispheresIntegral) {
    for (const float elevationDegrees : {10.0f, 19.0f, 45.0f, 80.0f}) {
        const float e = elevationDegrees * float(kPi) / 180.0f;
        const PreethamSky sky = PreethamSky::make({std::cos(e), std::sin(e), 0.2f}, 2.0f);
        const SkyIrradiance light = skyIrradiance(sky, 2.0f, 0.2f);
        constexpr int kN = 256;
        glm::dvec3 sum(0.0);
        for (int i = 0; i < kN; ++i) {
            const double theta = (i + 0.5) * 0.5 * kPi / kN;
            for (int j = 0; j < 2 * kN; ++j) {
                const double phi = (j + 0.5) * kPi / kN;
                const glm::vec3 direction(float(std::sin(theta) * std::cos(phi)),
                                          float(std::cos(theta)),
                                          float(std::sin(theta) * std::sin(phi)));
                sum += glm::dvec3(glm::max(sky.linearRgb(direction), glm::vec3(0.0f))) *
                       (std::cos(theta) * std::sin(theta) * (0.5 * kPi / kN) * (kPi / kN));
            }
        }
        const glm::vec3 t = sunTransmittance(sky.sunZenith, 2.0f);
        const double sunKlx = 128.0 * glm::dot(t, glm::vec3(0.2126f, 0.7152f, 0.0722f));
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(light.fromAbove[c], sum[c] / sunKlx, 0.01 * sum[c] / sunKlx)
                << elevationDegrees << " degrees, channel " << c;
        }
        EXPECT_GT(light.fromAbove.b, 1.5f * light.fromAbove.r) << "a clear sky's light is blue";
        EXPECT_GT(light.fromAbove.g, 0.1f);
        EXPECT_LT(light.fromAbove.g, 1.5f);
    }
    auto share = [](float elevationDegrees) {
        const float e = elevationDegrees * float(kPi) / 180.0f;
        return skyIrradiance(PreethamSky::make({std::cos(e), std::sin(e), 0.0f}, 2.0f), 2.0f, 0.2f)
            .fromAbove.g;
    };
    EXPECT_GT(share(10.0f), share(60.0f)) << "the sky's share grows as the sun sinks";
    const PreethamSky sky = PreethamSky::make({1.0f, 1.0f, 0.0f}, 2.0f);
    EXPECT_EQ(skyIrradiance(sky, 2.0f, 0.0f).fromBelow, glm::vec3(0.0f)) << "a black ground";
    const SkyIrradiance grey = skyIrradiance(sky, 2.0f, 0.2f);
    EXPECT_GT(grey.fromBelow.g, 0.0f);
    EXPECT_LT(grey.fromBelow.b, grey.fromAbove.b) << "the ground is dimmer than the sky";
}

} // namespace
} // namespace terrain::detail
