#pragma once

#include "SceneArguments.hpp"

#include <terrain/TileExportDesc.hpp>

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace demo {

// Everything terrain-export's command line can say.
struct ExportOptions {
    bool help = false;
    SceneArguments scene;        // --config, --heightmap (not both), --set
    std::filesystem::path out;   // --out FILE.glb|FILE.gltf (one of --out and --tiles)
    std::filesystem::path tiles; // --tiles DIR: a tile pyramid instead of one file
    enum class TileFormat { ThreeDTiles, QuantizedMesh };
    TileFormat format = TileFormat::ThreeDTiles; // --format 3dtiles|quantized-mesh
    int maxLevel = -1;                           // --max-level N (-1: the source's finest)
    int shardIndex = 0;                          // --shard I/N
    int shardCount = 1;
    bool water = false;           // --water
    double time = 0.0;            // --time T, seconds
    int lod = 0;                  // --lod N
    float maxError = 0.0f;        // --max-error E, world units (0: off)
    std::size_t maxTriangles = 0; // --max-triangles N (0: off)
    bool quantize = false;        // --quantize (also set by --compress)
    bool compress = false;        // --compress: EXT_meshopt_compression of quantized data
    bool textures = true;         // --no-textures turns off
    bool sync = false;            // --sync: fsync the files before the renames
    // --region X0,Z0,X1,Z1: world rectangle (x0 < x1, z0 < z1), snapped to samples.
    std::optional<std::array<float, 4>> region;
};

// Parses argv (without the program name). Throws terrain::Error with a one-line message naming
// the flag on bad input: unknown flags, missing values, malformed numbers, conflicting flags
// (--config with --heightmap, more than one of --lod/--max-error/--max-triangles, single-file
// options with --tiles), neither or both of --out and --tiles, an --out that does not end in .glb
// or .gltf, a shard like 3/2. Never exits.
ExportOptions parseExportOptions(const std::vector<std::string>& args);

// What --tiles' options ask of terrain::exportTiles: format, levels, error, shard, compression,
// water, sync. The scene, the region (which needs the field) and progress are the caller's.
terrain::TileExportDesc tileExportDescFor(const ExportOptions& options);
// The --help text, generated from the option declarations.
std::string exportUsage();

} // namespace demo
