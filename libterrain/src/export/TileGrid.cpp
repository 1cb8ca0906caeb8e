#include "export/TileGrid.hpp"

#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace terrain::detail {

bool TileGrid::anyValid() const {
    return std::find(state.begin(), state.end(), GridPoint::Valid) != state.end();
}

void placeTileGrid(const TileScheme& scheme, const SchemeRect& rect, int cells, TileGrid& out) {
    out.cells = cells;
    const int n = cells + 1;
    const std::size_t count = std::size_t(n) * std::size_t(n);
    out.scheme.resize(count);
    out.world.resize(count);
    for (int r = 0; r < n; ++r) {
        // Row 0 is the north side; (1 - t) * a + t * b gives both ends exactly.
        const double tv = double(r) / double(cells);
        const double y = (1.0 - tv) * rect.north + tv * rect.south;
        for (int c = 0; c < n; ++c) {
            const double tu = double(c) / double(cells);
            out.scheme[out.index(r, c)] = {(1.0 - tu) * rect.west + tu * rect.east, y};
        }
    }
    scheme.toWorld(out.scheme, out.world);
}

void sampleTileHeights(const TileScheme& scheme, const TileSamples& samples, TileGrid& out) {
    const std::size_t count = out.world.size();
    out.height.assign(count, 0.0);
    out.state.assign(count, GridPoint::Outside);
    const double ox = samples.origin().x;
    const double oz = samples.origin().y;
    const double sx = samples.spacing().x;
    const double sz = samples.spacing().y;
    // A window of level L holds every 2^L-th sample: a point blends the four of those around it.
    const int step = samples.step();
    // Only the scheme's region of samples is data; beyond it is Outside like beyond the field.
    const SampleRegion& region = scheme.region();
    // The last cell's first column and row: one step before the region's end, rounded up to the
    // points held (past the field's border those repeat it).
    const int lastJ = ((region.j1 + step - 1) / step - 1) * step;
    const int lastI = ((region.i1 + step - 1) / step - 1) * step;
    // A point a rounding error beyond the border is on it (the scheme's boundary maps back
    // there only to within a few ulps of a metre).
    constexpr double kEdge = 1e-6;
    for (std::size_t k = 0; k < count; ++k) {
        const glm::dvec2 p = out.world[k];
        double u = (p.x - ox) / sx;
        double v = (p.y - oz) / sz;
        if (!(u >= region.j0 - kEdge && v >= region.i0 - kEdge && u <= region.j1 + kEdge &&
              v <= region.i1 + kEdge)) {
            continue; // NaN (off the map) lands here too
        }
        u = std::clamp(u, double(region.j0), double(region.j1));
        v = std::clamp(v, double(region.i0), double(region.i1));
        // Dividing by a power of two is exact, so step 1 is the plain bilinear of the samples.
        const int j0 = std::min(int(u / step) * step, lastJ);
        const int i0 = std::min(int(v / step) * step, lastI);
        const double fu = (u - j0) / step;
        const double fv = (v - i0) / step;
        // Only samples with weight count: a point exactly on a row blends no sample beside it.
        bool hole = false;
        double sum = 0.0;
        for (int di = 0; di <= 1; ++di) {
            for (int dj = 0; dj <= 1; ++dj) {
                const double weight = (di != 0 ? fv : 1.0 - fv) * (dj != 0 ? fu : 1.0 - fu);
                if (weight > 0.0) {
                    const int i = i0 + di * step;
                    const int j = j0 + dj * step;
                    hole = hole || samples.isHole(i, j);
                    sum += weight * samples.sample(i, j);
                }
            }
        }
        out.state[k] = hole ? GridPoint::Hole : GridPoint::Valid;
        out.height[k] = hole ? 0.0 : sum;
    }
}

TileSamples tileSourceSamples(const HeightTileSource& source, const TileGrid& placed) {
    const HeightTileSourceInfo& info = source.info();
    double u0 = std::numeric_limits<double>::max();
    double v0 = u0;
    double u1 = std::numeric_limits<double>::lowest();
    double v1 = u1;
    for (const glm::dvec2 p : placed.world) {
        if (std::isfinite(p.x) && std::isfinite(p.y)) {
            const double u = (p.x - double(info.origin.x)) / double(info.spacing.x);
            const double v = (p.y - double(info.origin.y)) / double(info.spacing.y);
            u0 = std::min(u0, u);
            u1 = std::max(u1, u);
            v0 = std::min(v0, v);
            v1 = std::max(v1, v);
        }
    }
    if (u0 > u1) {
        u0 = u1 = v0 = v1 = 0.0; // every point off the map: nothing will be sampled
    }
    // The grid's cell in samples (the narrower way: a geodetic tile is narrower east-west).
    const double cellSamples = std::min(u1 - u0, v1 - v0) / double(placed.cells);
    int level = cellSamples >= 2.0 ? int(std::floor(std::log2(cellSamples))) : 0;
    level = std::min(level, info.levels - 1);
    while (level > 0 && ((info.width - 1) >> level < 1 || (info.height - 1) >> level < 1)) {
        --level;
    }
    const double lastColumn = info.width - 1.0;
    const double lastRow = info.height - 1.0;
    return TileSamples::window(source, level, std::clamp(u0, 0.0, lastColumn),
                               std::clamp(v0, 0.0, lastRow), std::clamp(u1, 0.0, lastColumn),
                               std::clamp(v1, 0.0, lastRow));
}

void sampleTileGrid(const TileScheme& scheme, const Heightfield& field, const SchemeRect& rect,
                    int cells, TileGrid& out) {
    placeTileGrid(scheme, rect, cells, out);
    sampleTileHeights(scheme, TileSamples(field), out);
}

} // namespace terrain::detail
