#include <terrain/Error.hpp>
#include <terrain/HeightTileCacheDesc.hpp>
#include <terrain/TerrainDesc.hpp>

#include "core/DescCheck.hpp"

#include <cmath>
#include <string>

namespace terrain {

void TerrainDesc::validate() const {
    heightfield.validate();
    if (heightmap.empty()) {
        island.validate();
    }
    using namespace detail;
    checkPositive("terrain.detailLevel", detailLevel);
    checkRange("terrain.ambient", ambient, 0.0f, 1.0f);
    checkRange("terrain.diffuse", diffuse, 0.0f, 1.0f);
    checkRange("terrain.specular", specular, 0.0f, 1.0f);
    checkRange("terrain.shininess", shininess, 1.0f, 4096.0f);
    checkFinite("terrain.coastHeight", coastHeight);
    checkFinite("terrain.snowHeight", snowHeight);
    checkPositive("terrain.layerMapScale", layerMapScale);
    lodTree.validate();
    lod.validate();
    streaming.validate();
    if (streaming.enabled) {
        const int tile = streaming.tileSize == 0 ? 128 : streaming.tileSize;
        const int patch =
            lodTree.patchSize == 0 ? LodQuadtreeDesc::kDefaultPatchSize : lodTree.patchSize;
        if (tile < patch) {
            throw Error(ErrorCode::InvalidValue,
                        "terrain.streaming.tileSize: " + std::to_string(tile) +
                            " is smaller than terrain.lodTree.patchSize " + std::to_string(patch) +
                            "; a tile must hold whole patches");
        }
    }
}

void TerrainStreamingDesc::validate() const {
    const bool power = tileSize > 0 && (tileSize & (tileSize - 1)) == 0;
    if (tileSize != 0 && (!power || tileSize < 16 || tileSize > 1024)) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.streaming.tileSize: " + std::to_string(tileSize) +
                        " is invalid; use a power of two in 16..1024, or 0 for 128");
    }
    // The memory cache's own checks name the same keys.
    HeightTileCacheDesc{.cpuBytes = cpuBytes, .threads = threads, .residentLevels = residentLevels}
        .validate();
    if (uploadsPerFrame < 1 || uploadsPerFrame > 4096) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.streaming.uploadsPerFrame: " + std::to_string(uploadsPerFrame) +
                        " is invalid; use 1..4096");
    }
    if (fadeFrames < 0 || fadeFrames > 240) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.streaming.fadeFrames: " + std::to_string(fadeFrames) +
                        " is invalid; use 0..240 (0: no fade)");
    }
}

} // namespace terrain
