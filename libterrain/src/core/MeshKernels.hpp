#pragma once

// The tight loops behind TerrainMesh, exposed to the benchmarks (normals alone) and to tests.

#include <terrain/Heightfield.hpp>
#include <terrain/TerrainVertex.hpp>

#include <cstdint>

namespace terrain::detail {

// A resolved rectangle of samples inside a field.
struct GridRegion {
    int firstRow;
    int firstColumn;
    int rows;
    int columns;
};

// Per-build constants shared by all rows: world x and texture u of each region column.
struct ColumnTables {
    const float* x; // columns values: float(j) * horizontalScale
    const float* u; // columns values: float(j) / float(width - 1)
};

// Writes region rows [rowBegin, rowEnd) of interleaved vertices to out (row-major, region-local).
void writeVertexRows(const Heightfield& field, const GridRegion& region, const ColumnTables& tables,
                     int rowBegin, int rowEnd, TerrainVertex* out);

// Writes only the unit normals of region rows [rowBegin, rowEnd) as 3 floats per vertex.
void writeNormalRows(const Heightfield& field, const GridRegion& region, int rowBegin, int rowEnd,
                     float* out);

// Writes the 6 indices of every quad in quad rows [quadRowBegin, quadRowEnd) of a grid with
// `columns` vertices per row; out points at the first index of quad row quadRowBegin.
void writeIndexRows(int columns, int quadRowBegin, int quadRowEnd, std::uint32_t* out);

} // namespace terrain::detail
