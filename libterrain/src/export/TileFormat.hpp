#pragma once
// What differs between the tiled formats: how a tile is meshed and encoded, which files it
// makes, and the index files that name them. TileExport.cpp drives either through this.

#include "export/TileMesher.hpp"
#include "export/TilePyramid.hpp"

#include <terrain/TileExportDesc.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

namespace terrain::detail {

// Which contents a tile has, from its grid alone (so every shard agrees without meshing).
struct TileContent {
    bool terrain = false;
    bool water = false;
};

// One file of a tile, its path relative to the export's directory.
struct TileFile {
    std::filesystem::path path;
    std::vector<std::uint8_t> bytes;
};

// What the index files are made from: the plan, each planned tile's contents (same order as
// plan.tiles), per level the largest error measured, and the heights the tiles' grids reach.
struct TileIndexInputs {
    const TilePyramidPlan* plan = nullptr;
    std::vector<TileContent> contents;
    std::vector<double> measuredError;
    // Lowest and highest valid grid height over every planned tile (highest below lowest when
    // none has data): with the field's known range, what bounding volumes must hold. A tile
    // source knows its range only roughly before its tiles are read.
    double lowestHeight = std::numeric_limits<double>::max();
    double highestHeight = std::numeric_limits<double>::lowest();
};

class TileFormat {
public:
    virtual ~TileFormat() = default;

    static std::unique_ptr<TileFormat>
    threeDTiles(const TileScheme& scheme, const FieldFrame& field, const TileExportDesc& desc);
    static std::unique_ptr<TileFormat> quantizedMesh(const TileScheme& scheme,
                                                     const TileExportDesc& desc);

    virtual TileMeshOptions meshOptions(const TilePyramidPlan& plan, int level) const = 0;
    virtual TileContent contentOf(const TileGrid& grid) const = 0;
    // The files `content` makes for tile `id`, relative paths (what the index names).
    virtual std::vector<std::filesystem::path> contentPaths(const TileId& id,
                                                            const TileContent& content) const = 0;
    // Encodes the files of one tile whose grid has content.
    // Encodes the files of one tile with content; `inputs` has every tile's contents (for
    // quantized-mesh's child availability), not yet the measured errors.
    virtual std::vector<TileFile> encode(const TileId& id, const TileGrid& grid,
                                         const TileMesh& mesh, const TileContent& content,
                                         const TileIndexInputs& inputs) const = 0;
    // The largest error measured for a tile another run wrote, read back from its files
    // (3D Tiles keeps it in each glb; quantized-mesh needs none: its errors are CesiumJS's).
    virtual double measuredErrorOf(const std::filesystem::path& directory, const TileId& id,
                                   const TileContent& content) const = 0;
    // Per level, the error the index announces.
    virtual std::vector<double> announcedErrors(const TileIndexInputs& inputs) const = 0;
    // The index files, in the order they are written (the top-level index last).
    virtual std::vector<TileFile> index(const TileIndexInputs& inputs) const = 0;
};

} // namespace terrain::detail
