#pragma once
// Which tiles a pyramid has, each level's error budget, and the share of a shard: everything
// about a tiled export that follows from the heightfield and the options alone, so every shard
// of a sharded run computes the same plan.

#include "export/TileScheme.hpp"

#include <terrain/TileExportDesc.hpp>

#include <vector>

namespace terrain::detail {

struct TilePyramidPlan {
    // The level whose tile cells are no larger than the source's sample spacing.
    int finestLevel = 0;
    int maxLevel = 0;
    // Per level: the error the simplification may introduce, metres.
    std::vector<double> budget;
    // Every tile over the data, level by level, rows south to north, columns west to east.
    std::vector<TileId> tiles;
    // Per level: the range of its tiles and where they start in `tiles`.
    std::vector<TileScheme::TileRange> ranges;
    std::vector<std::size_t> firstOfLevel;
    // Index of `id` in `tiles`, or -1 when the plan does not have it.
    long indexOf(const TileId& id) const;
};

// The geometric error CesiumJS assumes of a quantized-mesh tile at `level` (its
// getEstimatedLevelZeroGeometricErrorForAHeightmap for 65-sample tiles and two root tiles,
// halved per level): what a tile of that level must not exceed.
double quantizedMeshLevelError(int level);

// Throws Error naming tiles.maxLevel when it asks for more detail than the source has.
TilePyramidPlan planTilePyramid(const TileScheme& scheme, const FieldFrame& field,
                                const TileExportDesc& desc);

// Whether the k-th tile of the plan belongs to shard `index` of `count`: round robin, so each
// shard gets a share of every level (the deep levels are most of the work).
inline bool inShard(std::size_t k, int index, int count) {
    return k % std::size_t(count) == std::size_t(index);
}

} // namespace terrain::detail
