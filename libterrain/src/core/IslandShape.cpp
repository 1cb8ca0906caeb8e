#include "core/IslandShape.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

namespace terrain::detail {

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

} // namespace

// Blend of fBm and ridged noise in 0..1 at world (x, z), times a radial fall-off whose radius is
// wobbled by low-frequency noise, so the coast is not a circle.
float IslandShape::at(float column, float row) const {
    const float x = column * m_spacing;
    const float z = row * m_spacing;
    float fbm = 0.0f;
    float ridged = 0.0f;
    float amplitude = 0.5f;
    float frequency = m_invFeature;
    float ridgeWeight = 1.0f;
    float norm = 0.0f;
    for (int o = 0; o < m_octaves; ++o) {
        // Offsetting each octave avoids the lattice origin lining up at every frequency.
        const float n =
            valueNoise(x * frequency + 17.3f * float(o), z * frequency - 9.1f * float(o),
                       m_seed + std::uint32_t(o) * 0x9e3779b9u);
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
    const float terrain = (1.0f - m_ridgeWeight) * fbm01 + m_ridgeWeight * ridged01;

    const float dx = (x - m_centreX) * m_invRadius;
    const float dz = (z - m_centreZ) * m_invRadius;
    const float wobble = 0.18f * valueNoise(x * m_invFeature * 0.7f + 3.7f,
                                            z * m_invFeature * 0.7f - 5.3f, m_seed ^ 0x5bd1e995u);
    const float r = std::sqrt(dx * dx + dz * dz) + wobble;
    // 1 in the middle, 0 from the radius on; smoothstep for a soft beach.
    const float t = std::clamp((1.0f - r) / 0.75f, 0.0f, 1.0f);
    const float falloff = t * t * (3.0f - 2.0f * t);
    return terrain * falloff;
}

IslandShape::IslandShape(const IslandDesc& desc) {
    desc.validate();
    m_width = desc.width == 0 ? IslandDesc::kDefaultSize : desc.width;
    m_height = desc.height == 0 ? m_width : desc.height;
    const float worldSize = desc.worldSize == 0.0f ? IslandDesc::kDefaultWorldSize : desc.worldSize;
    m_spacing = worldSize / float(m_width - 1);
    const float worldDepth = m_spacing * float(m_height - 1);
    const float feature = desc.featureSize == 0.0f ? worldSize / 3.0f : desc.featureSize;
    m_seed = desc.seed;
    m_octaves = desc.octaves == 0 ? IslandDesc::kDefaultOctaves : desc.octaves;
    m_invFeature = 1.0f / feature;
    m_ridgeWeight = desc.ridgeWeight;
    m_centreX = 0.5f * worldSize;
    m_centreZ = 0.5f * worldDepth;
    m_invRadius = 2.0f / std::min(worldSize, worldDepth);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    m_threads = desc.threads == 0 ? int(cores) : desc.threads;
}

void IslandShape::fillRows(int firstRow, int rowCount, std::span<float> out) const {
    const int threads = std::clamp(m_threads, 1, std::max(1, rowCount));
    auto fill = [&](int first, int last) {
        for (int i = first; i < last; ++i) {
            float* row = out.data() + std::size_t(i) * std::size_t(m_width);
            const auto r = float(firstRow + i);
            for (int j = 0; j < m_width; ++j) {
                row[j] = at(float(j), r);
            }
        }
    };
    std::vector<std::jthread> workers;
    for (int t = 1; t < threads; ++t) {
        workers.emplace_back(fill, rowCount * t / threads, rowCount * (t + 1) / threads);
    }
    fill(0, rowCount / threads);
}

} // namespace terrain::detail
