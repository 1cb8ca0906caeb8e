#pragma once

namespace terrain {

// Which part of a Heightfield a TerrainMesh covers and how it is built. The region is a rectangle
// of samples (rows i, columns j); zero sizes mean "to the end of the field".
struct TerrainMeshDesc {
    // First sample row of the region (default 0).
    int firstRow = 0;
    // First sample column of the region (default 0).
    int firstColumn = 0;
    // Sample rows in the region, >= 2 (default 0 -> every row from firstRow on).
    int rows = 0;
    // Sample columns in the region, >= 2 (default 0 -> every column from firstColumn on).
    int columns = 0;
    // Worker threads (default 0 -> all hardware threads for meshes of >= 2^20 vertices, else 1).
    int threads = 0;

    // Threads are only worth starting above this many vertices (the default's threshold).
    static constexpr long long kParallelVertices = 1 << 20;

    // Throws Error naming the field for negative values or a size of 1; the region is checked
    // against the field by TerrainMesh.
    void validate() const;
};

} // namespace terrain
