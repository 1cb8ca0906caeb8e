#include "export/TileMesher.hpp"

#include <terrain/Heightfield.hpp>

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace terrain::detail {

double measureMeshError(const std::vector<glm::dvec2>& world, const std::vector<double>& height,
                        const std::vector<std::uint32_t>& indices, const std::vector<bool>& skip,
                        const TileSamples& samples) {
    const double ox = samples.origin().x;
    const double oz = samples.origin().y;
    const double sx = samples.spacing().x;
    const double sz = samples.spacing().y;
    const int w = samples.width();
    const int h = samples.height();
    // The samples held: every step-th one (those inside the field).
    const int step = samples.step();
    auto up = [step](int k) { return (k + step - 1) / step * step; };
    double worst = 0.0;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t a = indices[t];
        const std::uint32_t b = indices[t + 1];
        const std::uint32_t c = indices[t + 2];
        if (!skip.empty() && (skip[a] || skip[b] || skip[c])) {
            continue;
        }
        // In sample coordinates (column u, row v), where the samples are the integer points.
        const glm::dvec2 pa{(world[a].x - ox) / sx, (world[a].y - oz) / sz};
        const glm::dvec2 pb{(world[b].x - ox) / sx, (world[b].y - oz) / sz};
        const glm::dvec2 pc{(world[c].x - ox) / sx, (world[c].y - oz) / sz};
        const double area = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
        if (area == 0.0) {
            continue;
        }
        const int u0 = up(std::max(0, int(std::ceil(std::min({pa.x, pb.x, pc.x}) - 1e-9))));
        const int u1 = std::min(w - 1, int(std::floor(std::max({pa.x, pb.x, pc.x}) + 1e-9)));
        const int v0 = up(std::max(0, int(std::ceil(std::min({pa.y, pb.y, pc.y}) - 1e-9))));
        const int v1 = std::min(h - 1, int(std::floor(std::max({pa.y, pb.y, pc.y}) + 1e-9)));
        // Points on an edge belong to both triangles; the relative tolerance keeps samples that
        // lie on a side exactly from falling between them by rounding.
        constexpr double kInside = -1e-9;
        for (int v = v0; v <= v1; v += step) {
            for (int u = u0; u <= u1; u += step) {
                const double wa = ((pb.x - u) * (pc.y - v) - (pc.x - u) * (pb.y - v)) / area;
                const double wb = ((pc.x - u) * (pa.y - v) - (pa.x - u) * (pc.y - v)) / area;
                const double wc = 1.0 - wa - wb;
                if (wa < kInside || wb < kInside || wc < kInside || samples.isHole(v, u)) {
                    continue;
                }
                const double mesh = wa * height[a] + wb * height[b] + wc * height[c];
                worst = std::max(worst, std::abs(mesh - samples.sample(v, u)));
            }
        }
    }
    return worst;
}

double measureMeshError(const std::vector<glm::dvec2>& world, const std::vector<double>& height,
                        const std::vector<std::uint32_t>& indices, const std::vector<bool>& skip,
                        const Heightfield& field) {
    return measureMeshError(world, height, indices, skip, TileSamples(field));
}

namespace {

// Cells whose four corners are drawn, two triangles each, counter-clockwise seen from above
// (row 0 north, column 0 west), over grid point indices.
std::vector<std::uint32_t> gridTriangles(const TileGrid& grid, const std::vector<bool>& drawn) {
    std::vector<std::uint32_t> indices;
    indices.reserve(std::size_t(grid.cells) * grid.cells * 6);
    for (int r = 0; r < grid.cells; ++r) {
        for (int c = 0; c < grid.cells; ++c) {
            const auto nw = std::uint32_t(grid.index(r, c));
            const auto ne = std::uint32_t(grid.index(r, c + 1));
            const auto sw = std::uint32_t(grid.index(r + 1, c));
            const auto se = std::uint32_t(grid.index(r + 1, c + 1));
            if (drawn[nw] && drawn[ne] && drawn[sw] && drawn[se]) {
                indices.insert(indices.end(), {sw, se, ne, sw, ne, nw});
            }
        }
    }
    return indices;
}

} // namespace

void meshTile(const TileGrid& grid, const TileScheme& scheme, const Heightfield& field,
              const TileMeshOptions& options, TileMesh& out) {
    meshTile(grid, scheme, TileSamples(field), options, out);
}

void meshTile(const TileGrid& grid, const TileScheme& scheme, const TileSamples& samples,
              const TileMeshOptions& options, TileMesh& out) {
    out = TileMesh{};
    const std::size_t points = grid.state.size();
    std::vector<bool> drawn(points);
    std::vector<bool> ground(points); // drawn ground off the data: not measured
    for (std::size_t k = 0; k < points; ++k) {
        const bool outside = grid.state[k] == GridPoint::Outside;
        drawn[k] = grid.state[k] == GridPoint::Valid || (outside && options.outsideIsGround);
        ground[k] = outside;
    }
    const std::vector<std::uint32_t> full = gridTriangles(grid, drawn);
    if (full.empty()) {
        return;
    }

    // meshoptimizer works in float: positions relative to the tile's centre point, world metres.
    const glm::dvec2 centre = grid.world[grid.index(grid.cells / 2, grid.cells / 2)];
    const glm::dvec2 anchor = std::isfinite(centre.x) ? centre : glm::dvec2(0.0);
    std::vector<float> positions(points * 3, 0.0f);
    for (std::size_t k = 0; k < points; ++k) {
        if (drawn[k]) {
            const glm::dvec2 p = grid.world[k];
            const bool onMap = std::isfinite(p.x) && std::isfinite(p.y);
            positions[k * 3 + 0] = onMap ? float(p.x - anchor.x) : 0.0f;
            positions[k * 3 + 1] = float(grid.height[k]);
            positions[k * 3 + 2] = onMap ? float(p.y - anchor.y) : 0.0f;
        }
    }
    std::vector<std::uint32_t> kept = full;
    double error = measureMeshError(grid.world, grid.height, full, ground, samples);
    if (options.errorBudget > 0.0) {
        const float scale = meshopt_simplifyScale(positions.data(), points, 3 * sizeof(float));
        std::vector<std::uint32_t> simplified(full.size());
        // meshoptimizer's error is a distance to the surface; the budget is vertical, which
        // is larger on slopes: at the same target the vertical error measured about twice it
        // (4-7 m for 3 m on 30 m DEMs). So the first try aims at 0.4 of the budget, which
        // mostly fits at once; measure, and tighten until the real error fits.
        double target = 0.4 * options.errorBudget;
        for (int attempt = 0; attempt < 6 && scale > 0.0f; ++attempt, target *= 0.6) {
            float resultError = 0.0f;
            const std::size_t count =
                meshopt_simplify(simplified.data(), full.data(), full.size(), positions.data(),
                                 points, 3 * sizeof(float), 0, float(target / scale),
                                 meshopt_SimplifyLockBorder, &resultError);
            simplified.resize(count);
            const double measured =
                measureMeshError(grid.world, grid.height, simplified, ground, samples);
            if (measured <= options.errorBudget || measured <= error) {
                kept = simplified;
                error = std::max(measured, 0.0);
                break;
            }
            simplified.resize(full.size());
        }
    }
    out.measuredError = error;

    // Keep the used grid points, in first-use order.
    std::vector<std::uint32_t> remap(points, std::numeric_limits<std::uint32_t>::max());
    out.indices.reserve(kept.size());
    for (std::uint32_t k : kept) {
        if (remap[k] == std::numeric_limits<std::uint32_t>::max()) {
            remap[k] = std::uint32_t(out.scheme.size());
            out.scheme.push_back(grid.scheme[k]);
            out.world.push_back(grid.world[k]);
            out.height.push_back(grid.height[k]);
            out.output.push_back(scheme.outputPosition(grid.scheme[k], grid.height[k]));
            const glm::dvec2 p = grid.world[k];
            out.normals.push_back(grid.state[k] == GridPoint::Valid
                                      ? samples.normalAt(float(p.x), float(p.y))
                                      : glm::vec3(0.0f, 1.0f, 0.0f));
        }
        out.indices.push_back(remap[k]);
    }
}

} // namespace terrain::detail
