#pragma once

#include <terrain/HeightTileKey.hpp>

#include <cstddef>
#include <vector>

namespace terrain {

// The heights of one tile, as HeightTileSource::read returns them (see there for where its
// samples lie): samples x samples world heights, row-major (north row first), NaN at holes.
struct HeightTile {
    HeightTileKey key{};
    // Samples per side: the source's tileSize + 3 (the tile's tileSize + 1 grid points, which it
    // shares with its neighbours' edges, and one more on each side for normals).
    int samples = 0;
    std::vector<float> heights;
    // Lowest and highest valid height over the tile's own grid points (not the apron); both 0
    // when every one of them is a hole.
    float minHeight = 0.0f;
    float maxHeight = 0.0f;
    // Hole samples in `heights`, apron included.
    std::size_t holes = 0;

    float at(int a, int b) const {
        return heights[std::size_t(b) * std::size_t(samples) + std::size_t(a)];
    }
    // Memory the tile holds, for the caches' budgets.
    std::size_t bytes() const { return sizeof(HeightTile) + heights.capacity() * sizeof(float); }
};

} // namespace terrain
