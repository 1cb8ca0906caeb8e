#include "core/MeshKernels.hpp"

#include <algorithm>
#include <cmath>

namespace terrain::detail {

namespace {

// The rows above and below sample row i (clamped: one-sided differences at the border) and the
// reciprocal of their world distance.
struct RowStencil {
    const float* up;
    const float* mid;
    const float* down;
    float invDz;
};

RowStencil rowStencil(const Heightfield& field, int i) {
    const int h = field.height();
    const int w = field.width();
    const int iu = i > 0 ? i - 1 : i;
    const int id = i < h - 1 ? i + 1 : i;
    const float* base = field.heights().data();
    return {base + std::size_t(iu) * std::size_t(w), base + std::size_t(i) * std::size_t(w),
            base + std::size_t(id) * std::size_t(w), 1.0f / (float(id - iu) * field.spacing().y)};
}

// Calls emit(j, height, nx, ny, nz) for every column j in [c0, c1) of one row. The border columns
// are peeled off so the interior loop has no branches.
template <typename Emit>
inline void normalRow(const RowStencil& s, int w, float invDx1, int c0, int c1, Emit&& emit) {
    const float* __restrict up = s.up;
    const float* __restrict mid = s.mid;
    const float* __restrict down = s.down;
    const float invDz = s.invDz;
    const float invDx2 = 0.5f * invDx1;
    auto one = [&](int j, float dx) {
        const float dz = (down[j] - up[j]) * invDz;
        const float inv = 1.0f / std::sqrt(dx * dx + dz * dz + 1.0f);
        emit(j, mid[j], -dx * inv, inv, -dz * inv);
    };
    int j = c0;
    if (j == 0 && j < c1) {
        one(0, (mid[1] - mid[0]) * invDx1);
        ++j;
    }
    const int interiorEnd = std::min(c1, w - 1);
    for (; j < interiorEnd; ++j) {
        one(j, (mid[j + 1] - mid[j - 1]) * invDx2);
    }
    if (j == w - 1 && j < c1) {
        one(j, (mid[w - 1] - mid[w - 2]) * invDx1);
    }
}

} // namespace

void writeVertexRows(const Heightfield& field, const GridRegion& region, const ColumnTables& tables,
                     int rowBegin, int rowEnd, TerrainVertex* out) {
    const int w = field.width();
    const float invDx1 = 1.0f / field.spacing().x;
    const float invRows = 1.0f / float(field.height() - 1);
    const int c0 = region.firstColumn;
    const int c1 = region.firstColumn + region.columns;
    for (int r = rowBegin; r < rowEnd; ++r) {
        const int i = region.firstRow + r;
        const RowStencil stencil = rowStencil(field, i);
        const float z = field.origin().y + float(i) * field.spacing().y;
        const float v = float(i) * invRows;
        TerrainVertex* __restrict row = out + std::size_t(r) * std::size_t(region.columns) - c0;
        const float* __restrict xs = tables.x - c0;
        const float* __restrict us = tables.u - c0;
        normalRow(stencil, w, invDx1, c0, c1,
                  [&](int j, float height, float nx, float ny, float nz) {
                      TerrainVertex& vert = row[j];
                      vert.position = {xs[j], height, z};
                      vert.normal = {nx, ny, nz};
                      vert.uv = {us[j], v};
                  });
    }
}

void writeNormalRows(const Heightfield& field, const GridRegion& region, int rowBegin, int rowEnd,
                     float* out) {
    const int w = field.width();
    const float invDx1 = 1.0f / field.spacing().x;
    const int c0 = region.firstColumn;
    const int c1 = region.firstColumn + region.columns;
    for (int r = rowBegin; r < rowEnd; ++r) {
        const RowStencil stencil = rowStencil(field, region.firstRow + r);
        float* __restrict row = out + (std::size_t(r) * std::size_t(region.columns) - c0) * 3;
        normalRow(stencil, w, invDx1, c0, c1, [&](int j, float, float nx, float ny, float nz) {
            row[std::size_t(j) * 3 + 0] = nx;
            row[std::size_t(j) * 3 + 1] = ny;
            row[std::size_t(j) * 3 + 2] = nz;
        });
    }
}

void writeIndexRows(int columns, int quadRowBegin, int quadRowEnd, std::uint32_t* out) {
    std::uint32_t* __restrict p = out;
    const auto cols = std::uint32_t(columns);
    for (int r = quadRowBegin; r < quadRowEnd; ++r) {
        const std::uint32_t base = std::uint32_t(r) * cols;
        for (std::uint32_t c = 0; c + 1 < cols; ++c) {
            const std::uint32_t a = base + c;
            const std::uint32_t b = a + 1;
            const std::uint32_t below = a + cols;
            p[0] = a;
            p[1] = below;
            p[2] = b;
            p[3] = b;
            p[4] = below;
            p[5] = below + 1;
            p += 6;
        }
    }
}

} // namespace terrain::detail
