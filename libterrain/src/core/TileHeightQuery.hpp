#pragma once

#include <terrain/HeightTileCache.hpp>
#include <terrain/Heightfield.hpp>

namespace terrain::detail {

// The ground height at world (x, z) of a streamed field: bilinear over the finest tile of
// `cache` in memory there (the level-0 tile or its nearest resident ancestor), clamped to the
// field's border as Heightfield::heightAt is. Where that tile has a hole, `coarse` (the coarse
// copy, whose holes are filled) answers. What camera collision and rain's ground queries use, so
// they meet the ground the streamed terrain draws once its tiles are in, not the coarse copy.
float heightFromTiles(const HeightTileCache& cache, const Heightfield& coarse, float x, float z);

} // namespace terrain::detail
