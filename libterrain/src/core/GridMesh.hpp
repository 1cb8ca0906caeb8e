#pragma once

#include <cstdint>
#include <vector>

namespace terrain::detail {

// The (quads + 1)^2 points of a square grid, row-major, as (x, z) pairs: point (i, j) at
// offset + span * (i, j) / quads, so the corners are offset and offset + span exactly.
std::vector<float> gridPoints(int quads, float offset, float span);

// The grid's triangles over those points: two per quad, counter-clockwise seen from +Y (x right,
// z toward the viewer). Index is std::uint16_t (at most 255 quads a side) or std::uint32_t.
template <class Index>
std::vector<Index> gridTriangles(int quads);

// The grid's 4 * quads border points (indices into gridPoints' points) in order around it: from
// (0, 0) along z = 0 to (quads, 0), along x = quads to (quads, quads), back along z = quads and
// along x = 0, so that a wall hanging below each step faces outward.
std::vector<int> gridBorder(int quads);

// A skirt round the grid: border point k (gridBorder's order) has a copy at vertex first + k that
// hangs below it, and each border step a wall of two triangles down to the copies, facing out of
// the grid (counter-clockwise seen from outside). It closes the gap where a neighbouring grid
// places the shared edge at other heights.
template <class Index>
std::vector<Index> skirtTriangles(int quads, Index first);

} // namespace terrain::detail
