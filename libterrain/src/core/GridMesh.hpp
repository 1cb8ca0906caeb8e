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

} // namespace terrain::detail
