#include "ExportOptions.hpp"

#include "CliParse.hpp"

#include <terrain/Error.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace demo {
namespace {

using terrain::Error;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

} // namespace

ExportOptions parseExportOptions(const std::vector<std::string>& args) {
    ExportOptions o;
    int detailFlags = 0;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& flag = args[i];
        auto value = [&]() -> const std::string& { return flagValue(args, i); };
        if (flag == "--help" || flag == "-h") {
            o.help = true;
        } else if (flag == "--config") {
            o.config = value();
        } else if (flag == "--heightmap") {
            o.heightmap = value();
        } else if (flag == "--out") {
            o.out = value();
        } else if (flag == "--water") {
            o.water = true;
        } else if (flag == "--time") {
            o.time = parseNumber(flag, value());
        } else if (flag == "--lod") {
            o.lod = int(parseWhole(flag, value(), 0, 16));
            ++detailFlags;
        } else if (flag == "--max-error") {
            const double e = parseNumber(flag, value());
            if (!(e > 0.0)) {
                throw Error("--max-error: must be > 0 world units, got " + args[i]);
            }
            o.maxError = float(e);
            ++detailFlags;
        } else if (flag == "--max-triangles") {
            o.maxTriangles = std::size_t(parseWhole(flag, value(), 1, 1LL << 40));
            ++detailFlags;
        } else if (flag == "--quantize") {
            o.quantize = true;
        } else if (flag == "--compress") {
            // Compressing float attributes saves little; the codecs are meant for quantized
            // data, so --compress always writes both extensions.
            o.compress = true;
            o.quantize = true;
        } else if (flag == "--no-textures") {
            o.textures = false;
        } else if (flag == "--sync") {
            o.sync = true;
        } else if (flag == "--region") {
            const std::string& text = value();
            const auto parts = split(text, ',');
            if (parts.size() != 4) {
                throw Error("--region: '" + text + "' is not X0,Z0,X1,Z1");
            }
            std::array<float, 4> r{};
            for (std::size_t k = 0; k < 4; ++k) {
                r[k] = float(parseNumber("--region", parts[k]));
            }
            if (!(r[0] < r[2]) || !(r[1] < r[3])) {
                throw Error("--region: '" + text + "' needs X0 < X1 and Z0 < Z1");
            }
            o.region = r;
        } else if (flag == "--set") {
            const std::string& text = value();
            const auto eq = text.find('=');
            if (eq == std::string::npos || eq == 0) {
                throw Error("--set: '" + text + "' is not key.path=value");
            }
            o.sets.emplace_back(text.substr(0, eq), text.substr(eq + 1));
        } else {
            throw Error("unknown option '" + flag + "' (see --help)");
        }
    }
    if (o.help) {
        return o;
    }
    if (!o.config.empty() && !o.heightmap.empty()) {
        throw Error("--config and --heightmap exclude each other (use --config with "
                    "--set terrain.heightmap=FILE)");
    }
    if (detailFlags > 1) {
        throw Error("--lod, --max-error and --max-triangles exclude each other; give one");
    }
    if (o.out.empty()) {
        throw Error("--out FILE.glb|FILE.gltf is required (see --help)");
    }
    const std::string ext = lower(o.out.extension().string());
    if (ext != ".glb" && ext != ".gltf") {
        throw Error("--out: '" + o.out.string() + "' must end in .glb or .gltf");
    }
    return o;
}

std::string exportUsage() {
    return R"(terrain-export: write libterrain's terrain (and water) as a glTF 2.0 asset.

Usage: terrain-export [--config FILE | --heightmap FILE] --out FILE.glb|FILE.gltf [options]

Input (default: the procedural island of the default scene):
  --config FILE           scene JSON (docs/configuration.md)
  --heightmap FILE        a DEM (GeoTIFF, .hgt, .asc, VRT, ...: metres, with its CRS) or a
                          height image (8/16-bit, float); the rest of the scene is the default
  --set key.path=value    override one configuration key (repeatable), e.g. --set water.grid=200
Output:
  --out FILE.glb          one binary file with everything embedded
  --out FILE.gltf         JSON plus FILE.bin and PNG images beside it
  --water                 also export the water surface (node "water")
  --time T                seconds at which the waves and the water texture are evaluated (0)
  --region X0,Z0,X1,Z1    only this world rectangle of the terrain (snapped to samples)
  --lod N                 keep every 2^N-th sample row and column (0 = full resolution)
  --max-error E           simplify until the geometric error E, world units (meshoptimizer)
  --max-triangles N       simplify to about N terrain triangles
  --quantize              KHR_mesh_quantization: int16 positions, int8 normals, uint16 uvs
  --compress              --quantize plus EXT_meshopt_compression (smallest; needs a viewer
                          that decodes it, e.g. three.js with MeshoptDecoder)
  --no-textures           no images; materials get a flat average colour
  --sync                  fsync the files before renaming them into place, so that even a
                          power loss right after leaves the old or the new file (slower: the
                          disk's write speed; without it only a crash can, docs/export.md)
  --help                  this text

Prints one line: vertices, triangles, bytes, seconds (and a progress bar on a terminal).
Exit status: 0 on success, 2 on bad arguments or input (no output file is touched then).
)";
}

} // namespace demo
