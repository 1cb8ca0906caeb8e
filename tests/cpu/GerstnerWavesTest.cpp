#include "core/FastMath.hpp"
#include "support/GerstnerTestWaves.hpp"

#include <terrain/Error.hpp>
#include <terrain/GerstnerWaves.hpp>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace terrain::test {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

GerstnerWaves makeWaves(int count) {
    return makeTestWaves(count);
}

struct GridArrays {
    explicit GridArrays(const GerstnerGrid& grid)
        : x(grid.vertexCount())
        , y(x.size())
        , z(x.size())
        , nx(x.size())
        , ny(x.size())
        , nz(x.size()) {}
    GerstnerGridOutput output() { return {x, y, z, nx, ny, nz}; }
    std::vector<float> x, y, z, nx, ny, nz;
};

// Rest position of grid vertex index i along one axis, computed as the library documents it.
float restCoordinate(const GerstnerGrid& grid, float centre, int i) {
    const double step = double(grid.extent) / grid.gridSize;
    return float(double(centre) - 0.5 * double(grid.extent) + double(i) * step);
}

std::string errorOf(const GerstnerWaves& waves) {
    try {
        waves.validate();
    } catch (const Error& error) {
        return error.what();
    }
    return "(no error)";
}

TEST(GerstnerWavesTest, ZeroAmplitudeGivesTheFlatGrid) {
    for (GerstnerWaves waves : {GerstnerWaves::referencePreset(0.0f), makeWaves(5)}) {
        for (GerstnerWave& wave : waves.waves) {
            wave.amplitude = 0.0f;
        }
        const GerstnerGrid grid{.gridSize = 20, .extent = 50.0f, .centre = {3.0f, -4.0f}};
        GridArrays arrays(grid);
        waves.evaluateGrid(grid, 12.5, arrays.output());
        const int side = grid.verticesPerSide();
        for (int j = 0; j < side; ++j) {
            for (int i = 0; i < side; ++i) {
                const std::size_t v = std::size_t(j * side + i);
                ASSERT_EQ(arrays.x[v], restCoordinate(grid, 3.0f, i));
                ASSERT_EQ(arrays.y[v], grid.level);
                ASSERT_EQ(arrays.z[v], restCoordinate(grid, -4.0f, j));
                ASSERT_EQ(arrays.nx[v], 0.0f);
                ASSERT_EQ(arrays.ny[v], 1.0f);
                ASSERT_EQ(arrays.nz[v], 0.0f);
            }
        }
        const GerstnerSample point = waves.evaluate(7.25f, -1.5f, 3.0);
        EXPECT_EQ(point.position, glm::vec3(7.25f, 0.0f, -1.5f));
        EXPECT_EQ(point.normal, glm::vec3(0.0f, 1.0f, 0.0f));
    }
}

TEST(GerstnerWavesTest, NormalsAreUnitAndMatchCentralDifferencesOfPositions) {
    for (int count : {1, 2, 5, 16}) {
        GerstnerWaves waves = count == 2 ? GerstnerWaves::referencePreset(0.9f) : makeWaves(count);
        for (double t : {0.0, 2.3, 47.0}) {
            for (float x = -17.0f; x <= 17.0f; x += 4.3f) {
                for (float z = -13.0f; z <= 15.0f; z += 3.7f) {
                    const GerstnerSample sample = waves.evaluate(x, z, t);
                    ASSERT_NEAR(glm::length(sample.normal), 1.0f, 1e-5f);
                    // The surface is parametric in the rest position: its tangents are the
                    // partial derivatives of the displaced position, its normal dP/dz x dP/dx.
                    const float h = 1e-2f;
                    const glm::vec3 dPdx = (waves.evaluate(x + h, z, t).position -
                                            waves.evaluate(x - h, z, t).position) /
                                           (2.0f * h);
                    const glm::vec3 dPdz = (waves.evaluate(x, z + h, t).position -
                                            waves.evaluate(x, z - h, t).position) /
                                           (2.0f * h);
                    const glm::vec3 numeric = glm::normalize(glm::cross(dPdz, dPdx));
                    ASSERT_NEAR(sample.normal.x, numeric.x, 1e-3f) << count << " waves at " << x;
                    ASSERT_NEAR(sample.normal.y, numeric.y, 1e-3f) << count << " waves at " << x;
                    ASSERT_NEAR(sample.normal.z, numeric.z, 1e-3f) << count << " waves at " << x;
                }
            }
        }
    }
}

TEST(GerstnerWavesTest, NormalIsNotTheHeightfieldApproximation) {
    // With steep waves the horizontal motion tilts the normal; a height-only normal
    // (-dy/dx, 1, -dy/dz) would pass a weaker test, so show the two differ where it matters.
    const GerstnerWaves waves = GerstnerWaves::referencePreset(2.5f);
    const float x = 3.0f, z = 1.0f, h = 1e-2f;
    const GerstnerSample sample = waves.evaluate(x, z, 0.0);
    const float dydx =
        (waves.evaluate(x + h, z, 0.0).position.y - waves.evaluate(x - h, z, 0.0).position.y) /
        (2.0f * h);
    const float dydz =
        (waves.evaluate(x, z + h, 0.0).position.y - waves.evaluate(x, z - h, 0.0).position.y) /
        (2.0f * h);
    const glm::vec3 heightOnly = glm::normalize(glm::vec3(-dydx, 1.0f, -dydz));
    EXPECT_GT(glm::length(sample.normal - heightOnly), 0.05f);
}

TEST(GerstnerWavesTest, ReferencePresetReproducesTheReportFormula) {
    const GerstnerWaves preset = GerstnerWaves::referencePreset(1.0f);
    ASSERT_EQ(preset.waves.size(), 2u);
    EXPECT_FLOAT_EQ(preset.waves[0].waveNumber(), 2.0f * kPi / 20.0f);
    EXPECT_EQ(preset.waves[0].omega(), 1.0f);
    EXPECT_EQ(preset.waves[0].direction, glm::vec2(1.0f, 0.0f));
    EXPECT_EQ(preset.waves[1].direction, glm::vec2(0.0f, 1.0f));
    EXPECT_EQ(GerstnerWaves::referencePreset().waves[0].amplitude, 0.0f) << "waveAmp default";

    const double k = 2.0 * std::numbers::pi / 20.0;
    const double w = 1.0;
    for (float amplitude : {0.1f, 1.0f, 2.5f}) {
        const GerstnerWaves waves = GerstnerWaves::referencePreset(amplitude);
        const double a = amplitude;
        for (double t : {0.0, 1.7, 100.25}) {
            for (float x : {-200.0f, -63.5f, 0.0f, 4.0f, 17.25f, 199.0f}) {
                for (float z : {-150.0f, -2.0f, 0.0f, 33.3f, 200.0f}) {
                    const GerstnerSample s = waves.evaluate(x, z, t);
                    // x' = x + A cos(kx - wt), y = A sin(kx - wt) + A sin(kz - wt),
                    // z' = z + A cos(kz - wt): the report's section 4.1, in double.
                    const double ex = x + a * std::cos(k * x - w * t);
                    const double ey = a * std::sin(k * x - w * t) + a * std::sin(k * z - w * t);
                    const double ez = z + a * std::cos(k * z - w * t);
                    ASSERT_NEAR(s.position.x, ex, 2e-5) << x << ", " << z << ", t " << t;
                    ASSERT_NEAR(s.position.y, ey, 1e-5) << x << ", " << z << ", t " << t;
                    ASSERT_NEAR(s.position.z, ez, 2e-5) << x << ", " << z << ", t " << t;
                }
            }
        }
        // The reference grid (GRID = 100 over [-200, 200] at waterLevel -1) in bulk, too.
        const GerstnerGrid grid;
        GridArrays arrays(grid);
        waves.evaluateGrid(grid, 3.5, arrays.output());
        for (int j = 0; j <= 100; j += 7) {
            for (int i = 0; i <= 100; i += 3) {
                const double x = -200.0 + 4.0 * i;
                const double z = -200.0 + 4.0 * j;
                const std::size_t v = std::size_t(j * 101 + i);
                ASSERT_NEAR(arrays.x[v], x + a * std::cos(k * x - w * 3.5), 2e-5);
                ASSERT_NEAR(arrays.y[v],
                            -1.0 + a * std::sin(k * x - w * 3.5) + a * std::sin(k * z - w * 3.5),
                            1e-5);
                ASSERT_NEAR(arrays.z[v], z + a * std::cos(k * z - w * 3.5), 2e-5);
            }
        }
    }
}

TEST(GerstnerWavesTest, BulkGridEqualsSinglePointEvaluation) {
    struct Case {
        int waves;
        GerstnerGrid grid;
    };
    // gridSize 300 spans three column blocks, one of them partial; 1 and 13 are odd sizes.
    const Case cases[] = {
        {1, {.gridSize = 13, .extent = 30.0f}},
        {2, {.gridSize = 100}},
        {7, {.gridSize = 300, .extent = 120.0f, .centre = {40.0f, -25.0f}, .level = 2.0f}},
        {16, {.gridSize = 1, .extent = 5.0f}},
        {16, {.gridSize = 64, .extent = 64.0f, .centre = {-1000.0f, 500.0f}}},
    };
    for (const Case& c : cases) {
        const GerstnerWaves waves =
            c.waves == 2 ? GerstnerWaves::referencePreset(1.3f) : makeWaves(c.waves);
        for (double t : {0.0, 5.5, 1234.5}) {
            GridArrays arrays(c.grid);
            waves.evaluateGrid(c.grid, t, arrays.output());
            const int side = c.grid.verticesPerSide();
            for (int j = 0; j < side; ++j) {
                for (int i = 0; i < side; ++i) {
                    const float x = restCoordinate(c.grid, c.grid.centre.x, i);
                    const float z = restCoordinate(c.grid, c.grid.centre.y, j);
                    const GerstnerSample s = waves.evaluate(x, z, t);
                    const std::size_t v = std::size_t(j * side + i);
                    // Float rounding of the coordinate itself plus 1e-5 for the sums.
                    const float tolX = 1e-5f + 2e-7f * std::abs(x);
                    const float tolZ = 1e-5f + 2e-7f * std::abs(z);
                    ASSERT_NEAR(arrays.x[v], s.position.x, tolX) << c.waves << " waves, " << i;
                    ASSERT_NEAR(arrays.y[v], s.position.y + c.grid.level, 1e-5f) << i << "," << j;
                    ASSERT_NEAR(arrays.z[v], s.position.z, tolZ) << i << "," << j;
                    ASSERT_NEAR(arrays.nx[v], s.normal.x, 1e-5f) << i << "," << j;
                    ASSERT_NEAR(arrays.ny[v], s.normal.y, 1e-5f) << i << "," << j;
                    ASSERT_NEAR(arrays.nz[v], s.normal.z, 1e-5f) << i << "," << j;
                }
            }
        }
    }
}

TEST(GerstnerWavesTest, ValidationNamesTheField) {
    auto withWave = [](auto change) {
        GerstnerWaves waves = makeWaves(3);
        change(waves.waves[1]);
        return errorOf(waves);
    };
    EXPECT_EQ(errorOf(makeWaves(3)), "(no error)");
    EXPECT_EQ(errorOf(makeWaves(kMaxGerstnerWaves)), "(no error)");
    EXPECT_EQ(errorOf(GerstnerWaves{}), "(no error)");
    EXPECT_NE(withWave([](GerstnerWave& w) { w.steepness = 1.5f; }).find("waves[1].steepness"),
              std::string::npos);
    EXPECT_NE(withWave([](GerstnerWave& w) { w.steepness = -0.1f; }).find("waves[1].steepness"),
              std::string::npos);
    EXPECT_NE(withWave([](GerstnerWave& w) { w.amplitude = -0.5f; }).find("waves[1].amplitude"),
              std::string::npos);
    EXPECT_NE(withWave([](GerstnerWave& w) { w.wavelength = 0.0f; }).find("waves[1].wavelength"),
              std::string::npos);
    EXPECT_NE(withWave([](GerstnerWave& w) { w.wavelength = NAN; }).find("waves[1].wavelength"),
              std::string::npos);
    EXPECT_NE(withWave([](GerstnerWave& w) {
                  w.direction = {0.0f, 0.0f};
              }).find("waves[1].direction is zero"),
              std::string::npos);
    EXPECT_NE(withWave([](GerstnerWave& w) {
                  w.direction = {1.0f, 1.0f};
              }).find("waves[1].direction length"),
              std::string::npos);
    EXPECT_NE(withWave([](GerstnerWave& w) {
                  w.deepWater = false;
                  w.angularFrequency = -1.0f;
              }).find("waves[1].angularFrequency"),
              std::string::npos);
    EXPECT_NE(withWave([](GerstnerWave& w) { w.phase = INFINITY; }).find("waves[1].phase"),
              std::string::npos);
    EXPECT_NE(errorOf(makeWaves(kMaxGerstnerWaves + 1)).find("waves holds 17"), std::string::npos);
    // A single wave names itself, and deep water ignores angularFrequency.
    try {
        GerstnerWave{.wavelength = -3.0f}.validate();
        ADD_FAILURE() << "negative wavelength accepted";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("GerstnerWave.wavelength = -3"),
                  std::string::npos);
    }
    EXPECT_NO_THROW((GerstnerWave{.angularFrequency = -1.0f, .deepWater = true}.validate()));
    // Evaluation refuses invalid waves rather than clamping them.
    GerstnerWaves tooSteep = makeWaves(2);
    tooSteep.waves[0].steepness = 2.0f;
    EXPECT_THROW(tooSteep.evaluate(0.0f, 0.0f, 0.0), Error);
}

TEST(GerstnerWavesTest, GridAndOutputErrorsNameTheFieldAndWriteNothing) {
    const GerstnerWaves waves = GerstnerWaves::referencePreset(1.0f);
    GerstnerGrid grid{.gridSize = 4};
    GridArrays arrays(grid);
    std::vector<float> shortArray(grid.vertexCount() - 1, 42.0f);
    GerstnerGridOutput output = arrays.output();
    output.nz = shortArray;
    try {
        waves.evaluateGrid(grid, 0.0, output);
        ADD_FAILURE() << "short output accepted";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("GerstnerGridOutput.nz holds 24"),
                  std::string::npos);
    }
    for (float value : arrays.x) {
        ASSERT_EQ(value, 0.0f) << "nothing is written when the call fails";
    }
    grid.gridSize = 0;
    try {
        grid.validate();
        ADD_FAILURE() << "gridSize 0 accepted";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("GerstnerGrid.gridSize = 0"), std::string::npos);
    }
    EXPECT_THROW((GerstnerGrid{.extent = 0.0f}.validate()), Error);
}

TEST(GerstnerWavesTest, AmplitudeKeysStepByATenthAndStopAtZero) {
    GerstnerWaves waves = GerstnerWaves::referencePreset();
    waves.stepAmplitude(+1);
    waves.stepAmplitude(+1);
    EXPECT_FLOAT_EQ(waves.waves[0].amplitude, 0.2f);
    EXPECT_EQ(waves.waves[0].amplitude, waves.waves[1].amplitude);
    waves.stepAmplitude(-1);
    EXPECT_FLOAT_EQ(waves.waves[1].amplitude, 0.1f);
    waves.stepAmplitude(-1);
    waves.stepAmplitude(-1);
    waves.stepAmplitude(-5);
    EXPECT_EQ(waves.waves[0].amplitude, 0.0f) << "the - key never goes below 0";
    EXPECT_EQ(waves.waves[1].amplitude, 0.0f);
    waves.stepAmplitude(+3);
    EXPECT_NEAR(waves.waves[0].amplitude, 0.3f, 1e-6f);
}

TEST(GerstnerWavesTest, DeepWaterDispersionAndLongRunTimes) {
    const GerstnerWave deep{.wavelength = 12.0f, .amplitude = 0.4f, .deepWater = true};
    const float k = 2.0f * kPi / 12.0f;
    EXPECT_FLOAT_EQ(deep.omega(), std::sqrt(9.81f * k));
    EXPECT_FLOAT_EQ(deep.phaseSpeed(), std::sqrt(9.81f / k));
    // The phase is reduced in double: a week later (minus whole periods) the surface is the
    // same, which a float w t could not give.
    const GerstnerWaves waves{.waves = {deep}};
    const double period = 2.0 * std::numbers::pi / double(deep.omega());
    const double later = std::floor(604800.0 / period) * period + 1.25;
    const GerstnerSample now = waves.evaluate(3.0f, 4.0f, 1.25);
    const GerstnerSample then = waves.evaluate(3.0f, 4.0f, later);
    EXPECT_NEAR(now.position.y, then.position.y, 1e-4f);
    EXPECT_NEAR(now.position.x, then.position.x, 1e-4f);
    EXPECT_NEAR(now.normal.x, then.normal.x, 1e-4f);
    EXPECT_LE(std::abs(deep.phaseAt(later)), kPi);
}

TEST(GerstnerWavesTest, FastSinCosIsWithinOneMillionthOfStd) {
    double worst = 0.0;
    auto check = [&](float x) {
        float s = 0.0f, c = 0.0f;
        detail::fastSinCos(x, s, c);
        worst = std::max(worst, std::abs(double(s) - std::sin(double(x))));
        worst = std::max(worst, std::abs(double(c) - std::cos(double(x))));
    };
    for (int i = -200000; i <= 200000; ++i) {
        check(float(i) * 1e-4f); // dense over [-20, 20], every quadrant boundary
    }
    for (int i = -100000; i <= 100000; ++i) {
        check(float(i) * (detail::kFastSinCosMaxArgument / 100000.0f) + 0.123f);
    }
    for (float x : {0.0f, -0.0f, kPi / 4.0f, kPi / 2.0f, kPi, 1e-30f}) {
        check(x);
    }
    EXPECT_LT(worst, 1e-6);
    RecordProperty("worstAbsError", testing::PrintToString(worst));
}

} // namespace
} // namespace terrain::test

namespace terrain::test {
namespace {

TEST(GerstnerWavesTest, FastInverseSqrtIsWithinOneTenMillionthRelative) {
    double worst = 0.0;
    for (float v = 1e-30f; v < 1e30f; v *= 1.0007f) {
        const double exact = 1.0 / std::sqrt(double(v));
        worst = std::max(worst, std::abs(double(detail::fastInverseSqrt(v)) - exact) / exact);
    }
    EXPECT_LT(worst, 1e-7);
    EXPECT_EQ(detail::fastInverseSqrt(1.0f), 1.0f);
    EXPECT_EQ(detail::fastInverseSqrt(4.0f), 0.5f);
    RecordProperty("worstRelativeError", testing::PrintToString(worst));
}

} // namespace
} // namespace terrain::test
