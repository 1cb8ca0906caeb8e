#include "core/TileHeightQuery.hpp"

#include "core/BilinearOverValid.hpp"

#include <terrain/HeightTileSource.hpp>

#include <algorithm>
#include <cmath>

namespace terrain::detail {

float heightFromTiles(const HeightTileCache& cache, const Heightfield& coarse, float x, float z) {
    const HeightTileSourceInfo& info = cache.source().info();
    // Source sample coordinates, clamped into the field.
    const float u = std::clamp((x - info.origin.x) / info.spacing.x, 0.0f, float(info.width - 1));
    const float v = std::clamp((z - info.origin.y) / info.spacing.y, 0.0f, float(info.height - 1));
    const HeightTileKey finest{0, std::min(int(u) / info.tileSize, info.tilesX(0) - 1),
                               std::min(int(v) / info.tileSize, info.tilesZ(0) - 1)};
    const auto tile = cache.nearestResident(finest);
    if (!tile) {
        return coarse.heightAt(x, z);
    }
    // The point in the tile's samples: grid points every 2^level samples, one of apron first.
    const float step = float(HeightTileSourceInfo::step(tile->key.level));
    const float a = u / step - float(tile->key.x * info.tileSize) + 1.0f;
    const float b = v / step - float(tile->key.z * info.tileSize) + 1.0f;
    const int last = tile->samples - 2;
    const int a0 = std::clamp(int(std::floor(a)), 0, last);
    const int b0 = std::clamp(int(std::floor(b)), 0, last);
    const float h = bilinearOverValid(
        tile->at(a0, b0), tile->at(a0 + 1, b0), tile->at(a0, b0 + 1), tile->at(a0 + 1, b0 + 1),
        std::clamp(a - float(a0), 0.0f, 1.0f), std::clamp(b - float(b0), 0.0f, 1.0f));
    return std::isnan(h) ? coarse.heightAt(x, z) : h;
}

} // namespace terrain::detail
