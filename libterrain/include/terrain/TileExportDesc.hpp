#pragma once

#include <terrain/SceneDesc.hpp>

#include <functional>

namespace terrain {

// How exportTiles cuts a heightfield into a pyramid of tiles for web globes and GIS viewers
// (docs/tiles.md). Every tile is a grid of kTileCells x kTileCells cells sampled from the
// heightfield, simplified with its border locked to its level's error budget.
struct TileExportDesc {
    enum class Format {
        // 3D Tiles 1.1: tileset.json with implicit quadtree tiling, subtrees, one glb per tile
        // (KHR_mesh_quantization). Georeferenced input is placed on the WGS84 globe through the
        // root's transform; a plain image stays in a local frame (metres, z up).
        ThreeDTiles,
        // quantized-mesh-1.0 (layer.json, {z}/{x}/{y}.terrain) in the geodetic TMS scheme
        // (EPSG:4326, two root tiles). Needs a georeferenced heightfield.
        QuantizedMesh,
    };
    Format format = Format::ThreeDTiles;
    // The scene the terrain comes from: water.level for the water mask and the water content,
    // the terrain's colour for the tiles' material.
    SceneDesc scene{};
    // Deepest level written, -1: the level whose tiles are as fine as the heightfield's samples
    // (the "finest level" in stats). Deeper than that is an error: the source has no detail
    // there.
    int maxLevel = -1;
    // Geometric error of the finest level, metres (0: half a sample spacing). Each
    // coarser level doubles it (3D Tiles); quantized-mesh levels use the error CesiumJS expects
    // of each level instead, never above it.
    float maxError = 0.0f;
    // The rectangle of samples cut into tiles: rows i and columns j as in TerrainMeshDesc, zero
    // sizes meaning "to the end of the field" (default: all of it). The tiles keep the field's
    // world frame and georeference, so a region's tiles land where the whole field's would.
    int firstRow = 0;
    int firstColumn = 0;
    int rows = 0;
    int columns = 0;
    // Writes only the tiles of shard `shardIndex` of `shardCount` (0 <= index < count): a
    // deterministic share, so N runs with shards 0..N-1 write together exactly what one run
    // writes. The index files (tileset.json and subtrees, or layer.json) are written by the run
    // that finds every tile of every shard in place, last and atomically.
    int shardIndex = 0;
    int shardCount = 1;
    // 3D Tiles: EXT_meshopt_compression of the tiles' vertex and index data.
    bool compress = false;
    // 3D Tiles: water as a second content of each tile with terrain below water.level;
    // quantized-mesh: the water mask extension.
    bool water = false;
    // quantized-mesh: the oct-encoded vertex normals extension (default true).
    bool normals = true;
    // Threads that build tiles (0: std::thread::hardware_concurrency()).
    int threads = 0;
    // fsync every file before it is renamed into place (see GltfExportDesc::syncToDisk).
    bool syncToDisk = false;
    // Called now and then with the share of the work done, 0..1, from the calling thread.
    std::function<void(double)> progress{};

    static constexpr int kTileCells = 256;
    static constexpr int kMaxLevel = 24;
    // Throws Error naming the field (tiles.<field>) when a value is out of range.
    void validate() const;
};

} // namespace terrain
