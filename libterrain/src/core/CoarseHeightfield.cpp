#include "core/CoarseHeightfield.hpp"

#include <terrain/HeightTileSource.hpp>

#include "core/BilinearOverValid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace terrain::detail {

Heightfield coarseHeightfield(const HeightTileCache& cache, int residentLevels) {
    const HeightTileSourceInfo& i = cache.source().info();
    const int level = std::max(0, i.levels - residentLevels);
    const int step = HeightTileSourceInfo::step(level);
    const int nx = (i.width - 1 + step - 1) / step + 1;
    const int nz = (i.height - 1 + step - 1) / step + 1;
    auto heightAt = [&](double column, double row) {
        const double u = column / double(step);
        const double v = row / double(step);
        const int gu = int(std::floor(u));
        const int gv = int(std::floor(v));
        const int tx = std::min(gu / i.tileSize, i.tilesX(level) - 1);
        const int tz = std::min(gv / i.tileSize, i.tilesZ(level) - 1);
        const std::shared_ptr<const HeightTile> tile = cache.find({level, tx, tz});
        const int a = gu - tx * i.tileSize + 1;
        const int b = gv - tz * i.tileSize + 1;
        const float fu = float(u - double(gu));
        const float fv = float(v - double(gv));
        return bilinearOverValid(tile->at(a, b), tile->at(a + 1, b), tile->at(a, b + 1),
                                 tile->at(a + 1, b + 1), fu, fv);
    };
    std::vector<float> heights(std::size_t(nx) * std::size_t(nz));
    for (int r = 0; r < nz; ++r) {
        const double row = double(r) * double(i.height - 1) / double(nz - 1);
        for (int c = 0; c < nx; ++c) {
            const double column = double(c) * double(i.width - 1) / double(nx - 1);
            heights[std::size_t(r) * std::size_t(nx) + std::size_t(c)] = heightAt(column, row);
        }
    }
    const glm::vec2 extent = glm::vec2(float(i.width - 1), float(i.height - 1)) * i.spacing;
    const glm::vec2 spacing = extent / glm::vec2(float(nx - 1), float(nz - 1));
    return Heightfield::fromWorldGrid(nx, nz, std::move(heights), spacing, i.origin, i.georeference,
                                      i.name + " (resident levels)");
}

} // namespace terrain::detail
