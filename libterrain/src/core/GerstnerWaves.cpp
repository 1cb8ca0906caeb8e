#include <terrain/GerstnerWaves.hpp>

#include <terrain/Error.hpp>

#include "core/FastMath.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

// The GLSL arrays are sized by this file (valid C and GLSL: one #define); including it here makes
// a mismatch with kMaxGerstnerWaves a compile error instead of a silent drift (docs/waves.md).
#include "../../../shaders/gerstner_limits.glsl"
static_assert(GERSTNER_MAX_WAVES == terrain::kMaxGerstnerWaves,
              "shaders/gerstner_limits.glsl and kMaxGerstnerWaves must agree");
static_assert((GERSTNER_MAX_WAVES & (GERSTNER_MAX_WAVES - 1)) == 0,
              "shaders/gerstner.glsl masks a wave's index with GERSTNER_MAX_WAVES - 1");
#undef GERSTNER_MAX_WAVES

namespace terrain {
namespace {

// Per-wave constants of the displacement and of its partial derivatives, computed once per call
// so the per-vertex loops are multiply-adds only. With theta = kx x + kz z + phase:
//   P = (x + sum qaX cos, sum amp sin, z + sum qaZ cos)
//   dP/dx = (1 - sum qakXX sin, sum akX cos, -sum qakXZ sin)
//   dP/dz = (-sum qakXZ sin, sum akZ cos, 1 - sum qakZZ sin)
struct WaveTerms {
    float kx, kz;              // k D, rad per world unit
    float phase;               // phase - w t reduced to [-pi, pi], rad
    float amp;                 // A
    float qaX, qaZ;            // Q A D
    float akX, akZ;            // A k D
    float qakXX, qakXZ, qakZZ; // Q A k Dx Dx, Q A k Dx Dz, Q A k Dz Dz
};

int makeTerms(const std::vector<GerstnerWave>& waves, double time, WaveTerms* terms) {
    int count = 0;
    for (const GerstnerWave& wave : waves) {
        const float k = wave.waveNumber();
        const float dx = wave.direction.x;
        const float dz = wave.direction.y;
        const float qa = wave.steepness * wave.amplitude;
        terms[count++] = WaveTerms{.kx = k * dx,
                                   .kz = k * dz,
                                   .phase = wave.phaseAt(time),
                                   .amp = wave.amplitude,
                                   .qaX = qa * dx,
                                   .qaZ = qa * dz,
                                   .akX = wave.amplitude * k * dx,
                                   .akZ = wave.amplitude * k * dz,
                                   .qakXX = qa * k * dx * dx,
                                   .qakXZ = qa * k * dx * dz,
                                   .qakZZ = qa * k * dz * dz};
    }
    return count;
}

// An angle reduced to [-pi, pi] in double, branch-free (vectorisable), so that fastSinCos gets a
// small float argument however far the grid is from the origin.
inline float reduceAngle(double angle) {
    constexpr double kInvTwoPi = 0.5 / std::numbers::pi;
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    constexpr double kRoundMagic = 6755399441055744.0; // 1.5 * 2^52
    const double turns = (angle * kInvTwoPi + kRoundMagic) - kRoundMagic;
    return float(angle - turns * kTwoPi);
}

// The unit normal dP/dz x dP/dx from the five derivative sums (see WaveTerms).
inline void normalFromSums(float sumXX, float slopeX, float sumXZ, float slopeZ, float sumZZ,
                           float& nx, float& ny, float& nz) {
    const float oneMinusXX = 1.0f - sumXX;
    const float oneMinusZZ = 1.0f - sumZZ;
    const float x = -(slopeX * oneMinusZZ + sumXZ * slopeZ);
    const float y = oneMinusXX * oneMinusZZ - sumXZ * sumXZ;
    const float z = -(slopeZ * oneMinusXX + slopeX * sumXZ);
    // Only a folded surface (sum of Q k A over the waves > 1) can make the normal vanish; the
    // tiny bias keeps the result finite there instead of NaN and changes nothing elsewhere.
    const float inverseLength = detail::fastInverseSqrt(x * x + y * y + z * z + 1e-30f);
    nx = x * inverseLength;
    ny = y * inverseLength;
    nz = z * inverseLength;
}

void checkOutput(std::span<float> array, const char* field, std::size_t needed) {
    if (array.size() < needed) {
        throw Error(ErrorCode::InvalidValue,
                    std::string("GerstnerGridOutput.") + field + " holds " +
                        std::to_string(array.size()) + " floats; the grid needs " +
                        std::to_string(needed) + " (GerstnerGrid::vertexCount())");
    }
}

// Columns per block: the block's sin/cos tables for all waves (2 * 16 * 128 floats) and its
// accumulators stay in L1 while every row reuses them.
constexpr int kBlock = 128;

} // namespace

GerstnerWaves GerstnerWaves::referencePreset(float amplitude) {
    // waveFreq = 2 pi / 20 is k, so the wavelength is 20; waveSpeed = 1 is w in rad/s.
    const GerstnerWave alongX{.direction = {1.0f, 0.0f},
                              .wavelength = 20.0f,
                              .amplitude = amplitude,
                              .steepness = 1.0f,
                              .angularFrequency = 1.0f};
    GerstnerWave alongZ = alongX;
    alongZ.direction = {0.0f, 1.0f};
    return GerstnerWaves{.waves = {alongX, alongZ}};
}

void GerstnerWaves::stepAmplitude(int steps) {
    for (GerstnerWave& wave : waves) {
        wave.amplitude = std::max(0.0f, wave.amplitude + float(steps) * kWaveAmplitudeStep);
    }
}

void GerstnerWaves::validate() const {
    if (waves.size() > std::size_t(kMaxGerstnerWaves)) {
        throw Error(ErrorCode::InvalidValue,
                    "waves holds " + std::to_string(waves.size()) +
                        " waves: at most kMaxGerstnerWaves = " + std::to_string(kMaxGerstnerWaves));
    }
    for (std::size_t i = 0; i < waves.size(); ++i) {
        waves[i].validate("waves[" + std::to_string(i) + "]");
    }
}

GerstnerSample GerstnerWaves::evaluate(float x, float z, double time) const {
    validate();
    WaveTerms terms[kMaxGerstnerWaves];
    const int count = makeTerms(waves, time, terms);
    float dispX = 0.0f, height = 0.0f, dispZ = 0.0f;
    float sumXX = 0.0f, slopeX = 0.0f, sumXZ = 0.0f, slopeZ = 0.0f, sumZZ = 0.0f;
    for (int w = 0; w < count; ++w) {
        const WaveTerms& t = terms[w];
        const float theta = reduceAngle(double(t.kx) * x + double(t.kz) * z + t.phase);
        const float s = std::sin(theta);
        const float c = std::cos(theta);
        dispX += t.qaX * c;
        height += t.amp * s;
        dispZ += t.qaZ * c;
        sumXX += t.qakXX * s;
        slopeX += t.akX * c;
        sumXZ += t.qakXZ * s;
        slopeZ += t.akZ * c;
        sumZZ += t.qakZZ * s;
    }
    GerstnerSample sample;
    sample.position = {x + dispX, height, z + dispZ};
    normalFromSums(sumXX, slopeX, sumXZ, slopeZ, sumZZ, sample.normal.x, sample.normal.y,
                   sample.normal.z);
    return sample;
}

void GerstnerWaves::evaluateGrid(const GerstnerGrid& grid, double time,
                                 const GerstnerGridOutput& out) const {
    validate();
    grid.validate();
    const std::size_t needed = grid.vertexCount();
    checkOutput(out.x, "x", needed);
    checkOutput(out.y, "y", needed);
    checkOutput(out.z, "z", needed);
    checkOutput(out.nx, "nx", needed);
    checkOutput(out.ny, "ny", needed);
    checkOutput(out.nz, "nz", needed);

    WaveTerms terms[kMaxGerstnerWaves];
    const int count = makeTerms(waves, time, terms);
    const int side = grid.verticesPerSide();
    const float level = grid.level;
    const double step = double(grid.extent) / grid.gridSize;
    const double x0 = double(grid.centre.x) - 0.5 * double(grid.extent);
    const double z0 = double(grid.centre.y) - 0.5 * double(grid.extent);

    // theta = kx x + (kz z + phase) is separable on a grid: sin and cos of the column part come
    // from a table made once per block, those of the row part once per row, and each vertex
    // combines them by the angle-addition formulas. That is exact (to rounding) and leaves the
    // inner loop four multiplies for sin/cos plus eight multiply-adds for the sums.
    alignas(64) float xs[kBlock];
    alignas(64) float sinCol[kMaxGerstnerWaves][kBlock];
    alignas(64) float cosCol[kMaxGerstnerWaves][kBlock];
    alignas(64) float accX[kBlock], accY[kBlock], accZ[kBlock];
    alignas(64) float accXX[kBlock], accSX[kBlock], accXZ[kBlock], accSZ[kBlock], accZZ[kBlock];
    float sinRow[kMaxGerstnerWaves];
    float cosRow[kMaxGerstnerWaves];

    for (int c0 = 0; c0 < side; c0 += kBlock) {
        const int cols = std::min(kBlock, side - c0);
        // Whole multiples of 8 lanes keep the loops free of scalar tails; the extra lanes are
        // computed and never stored.
        const int lanes = std::min(kBlock, (cols + 7) & ~7);
        for (int l = 0; l < lanes; ++l) {
            xs[l] = float(x0 + double(c0 + l) * step);
        }
        for (int w = 0; w < count; ++w) {
            const double kx = terms[w].kx;
            float* sinOut = sinCol[w];
            float* cosOut = cosCol[w];
            for (int l = 0; l < lanes; ++l) {
                detail::fastSinCos(reduceAngle(kx * double(xs[l])), sinOut[l], cosOut[l]);
            }
        }
        for (int j = 0; j < side; ++j) {
            const float z = float(z0 + double(j) * step);
            for (int w = 0; w < count; ++w) {
                detail::fastSinCos(reduceAngle(double(terms[w].kz) * z + terms[w].phase), sinRow[w],
                                   cosRow[w]);
            }
            for (int l = 0; l < lanes; ++l) {
                accX[l] = accY[l] = accZ[l] = 0.0f;
                accXX[l] = accSX[l] = accXZ[l] = accSZ[l] = accZZ[l] = 0.0f;
            }
            for (int w = 0; w < count; ++w) {
                const WaveTerms t = terms[w];
                const float sb = sinRow[w];
                const float cb = cosRow[w];
                const float* sa = sinCol[w];
                const float* ca = cosCol[w];
                for (int l = 0; l < lanes; ++l) {
                    const float s = sa[l] * cb + ca[l] * sb; // sin(a + b)
                    const float c = ca[l] * cb - sa[l] * sb; // cos(a + b)
                    accX[l] += t.qaX * c;
                    accY[l] += t.amp * s;
                    accZ[l] += t.qaZ * c;
                    accXX[l] += t.qakXX * s;
                    accSX[l] += t.akX * c;
                    accXZ[l] += t.qakXZ * s;
                    accSZ[l] += t.akZ * c;
                    accZZ[l] += t.qakZZ * s;
                }
            }
            // Two stores of three arrays each: few enough pairs of output pointers that the
            // compiler vectorises with a run-time overlap check (six at once exceed its limit).
            const std::size_t base = std::size_t(j) * std::size_t(side) + std::size_t(c0);
            float* outX = out.x.data() + base;
            float* outY = out.y.data() + base;
            float* outZ = out.z.data() + base;
            for (int l = 0; l < cols; ++l) {
                outX[l] = xs[l] + accX[l];
                outY[l] = level + accY[l];
                outZ[l] = z + accZ[l];
            }
            float* outNx = out.nx.data() + base;
            float* outNy = out.ny.data() + base;
            float* outNz = out.nz.data() + base;
            for (int l = 0; l < cols; ++l) {
                normalFromSums(accXX[l], accSX[l], accXZ[l], accSZ[l], accZZ[l], outNx[l], outNy[l],
                               outNz[l]);
            }
        }
    }
}

} // namespace terrain
