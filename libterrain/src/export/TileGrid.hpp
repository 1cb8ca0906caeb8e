#pragma once
// A tile's regular grid of (cells + 1)^2 points over its scheme rectangle, row 0 along the
// north side, column 0 along the west side, each mapped onto the heightfield and sampled there.
// Neighbouring tiles compute their shared side's points from the same doubles, so they get the
// same heights bit for bit: what makes their edges match.

#include "export/TileSamples.hpp"
#include "export/TileScheme.hpp"

#include <cstdint>
#include <vector>

namespace terrain::detail {

enum class GridPoint : std::uint8_t {
    Valid,   // on the field, every sample it blends is data
    Hole,    // on the field, blending a hole sample
    Outside, // off the field's samples (or off its map)
};

struct TileGrid {
    int cells = 0;
    std::vector<glm::dvec2> scheme; // (cells + 1)^2, row-major
    std::vector<glm::dvec2> world;  // world (x, z) of each point (NaN when off the map)
    std::vector<double> height;     // world height (0 where not Valid)
    std::vector<GridPoint> state;

    int side() const { return cells + 1; }
    std::size_t index(int row, int column) const { return std::size_t(row) * side() + column; }
    // True when some point is Valid.
    bool anyValid() const;
};

// The grid's points over `rect` of `scheme` and where they lie in the world, into `out`
// (reused): what decides which source samples the tile needs.
void placeTileGrid(const TileScheme& scheme, const SchemeRect& rect, int cells, TileGrid& out);
// The placed grid's heights and states from `samples` (bilinear in double precision between
// the points samples holds), inside the scheme's region of samples.
void sampleTileHeights(const TileScheme& scheme, const TileSamples& samples, TileGrid& out);
// What a placed grid is sampled from when the field is a tile source: the window around its
// points of the coarsest level whose points are no farther apart than the grid's (so the tile
// loses nothing its cells could show), never so coarse that the level has fewer than 2 x 2
// points inside the field. Neighbouring tiles of one level read the same level.
TileSamples tileSourceSamples(const HeightTileSource& source, const TileGrid& placed);
// Both, from a heightfield in memory.
void sampleTileGrid(const TileScheme& scheme, const Heightfield& field, const SchemeRect& rect,
                    int cells, TileGrid& out);

} // namespace terrain::detail
