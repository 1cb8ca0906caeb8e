#pragma once

#include <terrain/TileExportDesc.hpp>
#include <terrain/TileExportStats.hpp>

#include <filesystem>

namespace terrain {

class Heightfield;
class HeightTileSource;

// Writes `field` as a tile pyramid into `directory` (created if missing) in desc.format:
// 3D Tiles 1.1 (tileset.json, subtrees/, tiles/) or quantized-mesh-1.0 (layer.json,
// {z}/{x}/{y}.terrain). Neighbouring tiles share their edge vertices exactly; each tile's error
// against the source samples is measured and stays within the error announced for its level.
//
// Every file is written to a temporary name and renamed into place; the index files come last,
// so a failed or interrupted export never leaves an index that names a missing tile. Throws Error
// naming the directory, file or field at fault.
TileExportStats exportTiles(const std::filesystem::path& directory, const Heightfield& field,
                            const TileExportDesc& desc = {});

// The same from a tile source, for a raster bigger than memory: each tile reads only the
// window of the source it covers, at the coarsest of the source's levels (its overviews) whose
// samples are no farther apart than the tile's grid points, and is measured against those
// samples. The finest tiles read full resolution; neighbours read the same level, so they still
// share their edge vertices exactly. Memory stays at a few windows per thread whatever the
// raster's size. Its stats leave holeSamples unknown (counting them would read every sample).
TileExportStats exportTiles(const std::filesystem::path& directory, const HeightTileSource& source,
                            const TileExportDesc& desc = {});

} // namespace terrain
