#include "export/TileGrid.hpp"

#include <terrain/Heightfield.hpp>

#include <algorithm>
#include <cmath>

namespace terrain::detail {

bool TileGrid::anyValid() const {
    return std::find(state.begin(), state.end(), GridPoint::Valid) != state.end();
}

void sampleTileGrid(const TileScheme& scheme, const Heightfield& field, const SchemeRect& rect,
                    int cells, TileGrid& out) {
    out.cells = cells;
    const int n = cells + 1;
    const std::size_t count = std::size_t(n) * std::size_t(n);
    out.scheme.resize(count);
    out.world.resize(count);
    out.height.assign(count, 0.0);
    out.state.assign(count, GridPoint::Outside);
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

    const double ox = field.origin().x;
    const double oz = field.origin().y;
    const double sx = field.spacing().x;
    const double sz = field.spacing().y;
    // Only the scheme's region of samples is data; beyond it is Outside like beyond the field.
    const SampleRegion& region = scheme.region();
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
        const int j0 = std::min(int(u), region.j1 - 1);
        const int i0 = std::min(int(v), region.i1 - 1);
        const double fu = u - j0;
        const double fv = v - i0;
        // Only samples with weight count: a point exactly on a row blends no sample beside it.
        bool hole = false;
        double sum = 0.0;
        for (int di = 0; di <= 1; ++di) {
            for (int dj = 0; dj <= 1; ++dj) {
                const double weight = (di != 0 ? fv : 1.0 - fv) * (dj != 0 ? fu : 1.0 - fu);
                if (weight > 0.0) {
                    hole = hole || field.isHole(i0 + di, j0 + dj);
                    sum += weight * double(field.sample(i0 + di, j0 + dj));
                }
            }
        }
        out.state[k] = hole ? GridPoint::Hole : GridPoint::Valid;
        out.height[k] = hole ? 0.0 : sum;
    }
}

} // namespace terrain::detail
