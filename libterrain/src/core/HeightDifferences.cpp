#include "core/HeightDifferences.hpp"

#include "core/HugePages.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace terrain::detail {

namespace {

// Calls visit(index, alongX, alongZ) for every sample, row by row.
template <class Visit>
void forEachDifference(const Heightfield& field, Visit&& visit) {
    const int w = field.width();
    const int h = field.height();
    const float* heights = field.heights().data();
    for (int i = 0; i < h; ++i) {
        const float* row = heights + std::size_t(i) * std::size_t(w);
        const float* down = heights + std::size_t(std::max(i - 1, 0)) * std::size_t(w);
        const float* up = heights + std::size_t(std::min(i + 1, h - 1)) * std::size_t(w);
        const std::size_t base = std::size_t(i) * std::size_t(w);
        visit(base, row[0] - row[std::min(1, w - 1)], down[0] - up[0]);
        for (int j = 1; j + 1 < w; ++j) {
            visit(base + std::size_t(j), row[j - 1] - row[j + 1], down[j] - up[j]);
        }
        if (w > 1) {
            visit(base + std::size_t(w - 1), row[w - 2] - row[w - 1], down[w - 1] - up[w - 1]);
        }
    }
}

// Rounded to the nearest integer, halves away from zero (|v| <= 32767).
std::int16_t nearest(float v) {
    return std::int16_t(v + (v >= 0.0f ? 0.5f : -0.5f));
}

} // namespace

HeightDifferences heightDifferences(const Heightfield& field) {
    HeightDifferences out;
    float largest = 0.0f;
    forEachDifference(field, [&](std::size_t, float x, float z) {
        largest = std::max(largest, std::max(std::fabs(x), std::fabs(z)));
    });
    out.scale = largest > 0.0f ? largest : 1.0f;
    const float toTexel = 32767.0f / out.scale;
    out.count = field.heights().size() * 2;
    out.texels.reset(new std::int16_t[out.count]);
    adviseHugePages(out.texels.get(), out.count * sizeof(std::int16_t)); // before the writes
    std::int16_t* texels = out.texels.get();
    forEachDifference(field, [&](std::size_t k, float x, float z) {
        texels[2 * k] = nearest(x * toTexel);
        texels[2 * k + 1] = nearest(z * toTexel);
    });
    return out;
}

} // namespace terrain::detail
