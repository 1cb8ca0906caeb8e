#include <terrain/Error.hpp>
#include <terrain/IslandGenerator.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace terrain {

namespace {

// Integer hash -> [-1, 1]; a few multiply-xorshift rounds are enough for value noise.
inline float latticeValue(std::int32_t x, std::int32_t y, std::uint32_t seed) {
    std::uint32_t h = std::uint32_t(x) * 0x8da6b343u ^ std::uint32_t(y) * 0xd8163841u ^ seed;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (2.0f / 16777215.0f) - 1.0f;
}

inline float fade(float t) {
    return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

// Value noise with a quintic fade, range [-1, 1].
inline float valueNoise(float x, float y, std::uint32_t seed) {
    const float fx = std::floor(x);
    const float fy = std::floor(y);
    const auto ix = std::int32_t(fx);
    const auto iy = std::int32_t(fy);
    const float tx = fade(x - fx);
    const float ty = fade(y - fy);
    const float a = latticeValue(ix, iy, seed);
    const float b = latticeValue(ix + 1, iy, seed);
    const float c = latticeValue(ix, iy + 1, seed);
    const float d = latticeValue(ix + 1, iy + 1, seed);
    const float top = a + (b - a) * tx;
    const float bottom = c + (d - c) * tx;
    return top + (bottom - top) * ty;
}

struct Params {
    std::uint32_t seed;
    int octaves;
    float invFeature;
    float ridgeWeight;
    float centreX;
    float centreZ;
    float invRadius;
};

// Unnormalised island height at world (x, z): blend of fBm and ridged noise in 0..1 times a
// radial fall-off whose radius is wobbled by low-frequency noise, so the coast is not a circle.
float islandValue(const Params& p, float x, float z) {
    float fbm = 0.0f;
    float ridged = 0.0f;
    float amplitude = 0.5f;
    float frequency = p.invFeature;
    float ridgeWeight = 1.0f;
    float norm = 0.0f;
    for (int o = 0; o < p.octaves; ++o) {
        // Offsetting each octave avoids the lattice origin lining up at every frequency.
        const float n =
            valueNoise(x * frequency + 17.3f * float(o), z * frequency - 9.1f * float(o),
                       p.seed + std::uint32_t(o) * 0x9e3779b9u);
        fbm += amplitude * n;
        float r = 1.0f - std::fabs(n);
        r *= r * ridgeWeight;
        ridgeWeight = std::clamp(r * 2.0f, 0.0f, 1.0f);
        ridged += amplitude * r;
        norm += amplitude;
        amplitude *= 0.5f;
        frequency *= 2.0f;
    }
    const float fbm01 = 0.5f + 0.5f * fbm / norm;
    const float ridged01 = ridged / norm;
    const float terrain = (1.0f - p.ridgeWeight) * fbm01 + p.ridgeWeight * ridged01;

    const float dx = (x - p.centreX) * p.invRadius;
    const float dz = (z - p.centreZ) * p.invRadius;
    const float wobble = 0.18f * valueNoise(x * p.invFeature * 0.7f + 3.7f,
                                            z * p.invFeature * 0.7f - 5.3f, p.seed ^ 0x5bd1e995u);
    const float r = std::sqrt(dx * dx + dz * dz) + wobble;
    // 1 in the middle, 0 from the radius on; smoothstep for a soft beach.
    const float t = std::clamp((1.0f - r) / 0.75f, 0.0f, 1.0f);
    const float falloff = t * t * (3.0f - 2.0f * t);
    return terrain * falloff;
}

} // namespace

void IslandDesc::validate() const {
    auto check = [](bool ok, const char* field, const std::string& what) {
        if (!ok) {
            throw Error(ErrorCode::InvalidValue,
                        std::string("terrain.island.") + field + ": " + what);
        }
    };
    check(width == 0 || width >= 2, "width",
          std::to_string(width) + " is invalid; use at least 2 samples, or 0 for 257");
    check(height == 0 || height >= 2, "height",
          std::to_string(height) + " is invalid; use at least 2 rows, or 0 for the width");
    check(std::isfinite(worldSize) && worldSize >= 0.0f, "worldSize",
          "must be a positive world extent, or 0 for 12.8");
    check(std::isfinite(minHeight), "minHeight", "must be a finite number");
    check(std::isfinite(maxHeight) && maxHeight > minHeight, "maxHeight",
          "must be finite and above minHeight");
    check(octaves >= 0 && octaves <= 24, "octaves",
          std::to_string(octaves) + " is invalid; use 1..24, or 0 for 8");
    check(std::isfinite(featureSize) && featureSize >= 0.0f, "featureSize",
          "must be a positive wavelength, or 0 for worldSize / 3");
    check(ridgeWeight >= 0.0f && ridgeWeight <= 1.0f, "ridgeWeight", "must be within 0..1");
    check(threads >= 0, "threads", "must be 0 (all cores) or a positive count");
}

Heightfield generateIsland(const IslandDesc& desc) {
    desc.validate();
    const int w = desc.width == 0 ? IslandDesc::kDefaultSize : desc.width;
    const int h = desc.height == 0 ? w : desc.height;
    const float worldSize = desc.worldSize == 0.0f ? IslandDesc::kDefaultWorldSize : desc.worldSize;
    const float scale = worldSize / float(w - 1);
    const float worldDepth = scale * float(h - 1);
    const float feature = desc.featureSize == 0.0f ? worldSize / 3.0f : desc.featureSize;
    const Params params{.seed = desc.seed,
                        .octaves = desc.octaves == 0 ? IslandDesc::kDefaultOctaves : desc.octaves,
                        .invFeature = 1.0f / feature,
                        .ridgeWeight = desc.ridgeWeight,
                        .centreX = 0.5f * worldSize,
                        .centreZ = 0.5f * worldDepth,
                        .invRadius = 2.0f / std::min(worldSize, worldDepth)};

    const HeightfieldDesc fieldDesc{.horizontalScale = scale,
                                    .normalize = true,
                                    .normalizedLow = desc.minHeight,
                                    .normalizedHigh = desc.maxHeight};
    // The size check runs before the big allocation below.
    const long long bytes = static_cast<long long>(w) * h * 4;
    if (static_cast<unsigned long long>(bytes) > HeightfieldDesc::kDefaultMaxBytes) {
        throw Error(ErrorCode::LimitExceeded,
                    "terrain.island.width/height: " + std::to_string(w) + "x" + std::to_string(h) +
                        " exceeds the heightfield memory limit of " +
                        std::to_string(HeightfieldDesc::kDefaultMaxBytes) + " bytes");
    }

    std::vector<float> samples(std::size_t(w) * std::size_t(h));
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const int threads = std::clamp(desc.threads == 0 ? int(hw) : desc.threads, 1, h);
    auto fillRows = [&](int first, int last) {
        for (int i = first; i < last; ++i) {
            float* row = samples.data() + std::size_t(i) * std::size_t(w);
            const float z = float(i) * scale;
            for (int j = 0; j < w; ++j) {
                row[j] = islandValue(params, float(j) * scale, z);
            }
        }
    };
    std::vector<std::jthread> workers;
    for (int t = 1; t < threads; ++t) {
        workers.emplace_back(fillRows, h * t / threads, h * (t + 1) / threads);
    }
    fillRows(0, h / threads);
    workers.clear();
    return Heightfield::fromSamples(w, h, std::move(samples), fieldDesc, "generated island");
}

} // namespace terrain
