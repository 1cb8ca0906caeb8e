#include "ExportOptions.hpp"

#include "CliApp.hpp"
#include "CliParse.hpp"

#include <terrain/Error.hpp>

#include <algorithm>

namespace demo {
namespace {

using terrain::Error;

const char* const kDescription =
    "terrain-export: write libterrain's terrain (and water) as a glTF 2.0 asset (--out), or as\n"
    "a tile pyramid for web globes and GIS viewers (--tiles: 3D Tiles 1.1 or quantized-mesh).\n"
    "Input: the procedural island of the default scene, --config or --heightmap.\n";

const char* const kFooter =
    R"(Prints one line: vertices, triangles, bytes, seconds (and a progress bar on a terminal).
Exit status: 0 on success, 2 on bad arguments or input (no output file is touched then).)";

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

// What the options say before the checks that look at several of them.
struct Parsed {
    ExportOptions options;
    int detailFlags = 0; // how many of --lod, --max-error, --max-triangles were given
    bool noTextures = false;
    bool formatGiven = false;
};

// Every option, in the order --help lists them. Each value goes through its converter, which
// throws terrain::Error naming the option and the text.
void declareOptions(CLI::App& app, Parsed& p) {
    ExportOptions& o = p.options;
    useToolConventions(app, o.help);
    app.footer(kFooter);
    addSceneOptions(app, o.scene);
    CLI::Option* heightmap = app.get_option("--heightmap");
    heightmap->description(heightmap->get_description() +
                           "\n(not with --config: give --set terrain.heightmap=FILE there)");
    app.add_option("--out", o.out,
                   "FILE.glb: one binary file with everything embedded;\n"
                   "FILE.gltf: JSON plus FILE.bin and PNG images beside it")
        ->type_name("FILE.glb|FILE.gltf");
    app.add_option("--tiles", o.tiles,
                   "DIR: write a tile pyramid there instead of one file (docs/tiles.md);\n"
                   "the index (tileset.json or layer.json) is written last")
        ->type_name("DIR");
    app.add_option_function<std::string>(
           "--format",
           [&o, &p](const std::string& text) {
               p.formatGiven = true;
               const std::string f = lower(text);
               if (f == "3dtiles") {
                   o.format = ExportOptions::TileFormat::ThreeDTiles;
               } else if (f == "quantized-mesh") {
                   o.format = ExportOptions::TileFormat::QuantizedMesh;
               } else {
                   throw Error("--format: '" + text + "' is not 3dtiles or quantized-mesh");
               }
           },
           "with --tiles: 3dtiles (3D Tiles 1.1, default) or quantized-mesh\n"
           "(Cesium quantized-mesh-1.0; needs a georeferenced --heightmap)")
        ->type_name("3dtiles|quantized-mesh");
    app.add_option_function<std::string>(
           "--max-level",
           [&o](const std::string& text) {
               o.maxLevel = int(parseWhole("--max-level", text, 0, 24));
           },
           "with --tiles: deepest level (default: where tiles reach the source's samples)")
        ->type_name("N");
    app.add_option_function<std::string>(
           "--shard",
           [&o](const std::string& text) {
               const auto slash = text.find('/');
               if (slash == std::string::npos) {
                   throw Error("--shard: '" + text + "' is not I/N");
               }
               const long long i = parseWhole("--shard", text.substr(0, slash), 0, 1 << 20);
               const long long n = parseWhole("--shard", text.substr(slash + 1), 1, 1 << 20);
               if (i >= n) {
                   throw Error("--shard: '" + text + "' needs 0 <= I < N");
               }
               o.shardIndex = int(i);
               o.shardCount = int(n);
           },
           "with --tiles: write shard I of N (0 <= I < N), a deterministic share;\n"
           "N runs together write what one run writes")
        ->type_name("I/N");
    app.add_flag("--water", o.water, "also export the water surface (node \"water\")");
    app.add_option_function<std::string>(
           "--time", [&o](const std::string& text) { o.time = parseNumber("--time", text); },
           "seconds at which the waves and the water texture are evaluated (0)")
        ->type_name("T");
    app.add_option_function<std::string>(
           "--region",
           [&o](const std::string& text) {
               const auto v = parseNumbers("--region", text, 4, "X0,Z0,X1,Z1");
               const std::array<float, 4> r{float(v[0]), float(v[1]), float(v[2]), float(v[3])};
               if (!(r[0] < r[2]) || !(r[1] < r[3])) {
                   throw Error("--region: '" + text + "' needs X0 < X1 and Z0 < Z1");
               }
               o.region = r;
           },
           "only this world rectangle of the terrain (snapped to samples)")
        ->type_name("X0,Z0,X1,Z1");
    app.add_option_function<std::string>(
           "--lod",
           [&p](const std::string& text) {
               p.options.lod = int(parseWhole("--lod", text, 0, 16));
               ++p.detailFlags;
           },
           "keep every 2^N-th sample row and column (0 = full resolution);\n"
           "--lod, --max-error and --max-triangles exclude each other")
        ->type_name("N");
    app.add_option_function<std::string>(
           "--max-error",
           [&p](const std::string& text) {
               const double e = parseNumber("--max-error", text);
               if (!(e > 0.0)) {
                   throw Error("--max-error: must be > 0 world units, got " + text);
               }
               p.options.maxError = float(e);
               ++p.detailFlags;
           },
           "simplify until the geometric error E, world units (meshoptimizer);\n"
           "with --tiles: the finest level's error, metres")
        ->type_name("E");
    app.add_option_function<std::string>(
           "--max-triangles",
           [&p](const std::string& text) {
               p.options.maxTriangles =
                   std::size_t(parseWhole("--max-triangles", text, 1, 1LL << 40));
               ++p.detailFlags;
           },
           "simplify to about N terrain triangles")
        ->type_name("N");
    app.add_flag("--quantize", o.quantize,
                 "KHR_mesh_quantization: int16 positions, int8 normals, uint16 uvs");
    app.add_flag("--compress", o.compress,
                 "--quantize plus EXT_meshopt_compression (smallest; needs a viewer\n"
                 "that decodes it, e.g. three.js with MeshoptDecoder)");
    app.add_flag("--no-textures", p.noTextures, "no images; materials get a flat average colour");

    app.add_flag("--sync", o.sync,
                 "fsync the files before renaming them into place, so that even a\n"
                 "power loss right after leaves the old or the new file (slower: the\n"
                 "disk's write speed; without it only a crash can, docs/export.md)");
}

} // namespace

ExportOptions parseExportOptions(const std::vector<std::string>& args) {
    Parsed p;
    {
        CLI::App app(kDescription, "terrain-export");
        declareOptions(app, p);
        parseArguments(app, args);
    }
    ExportOptions& o = p.options;
    if (o.help) {
        return o;
    }
    // Compressing float attributes saves little; the codecs are meant for quantized data, so
    // --compress always writes both extensions.
    o.quantize = o.quantize || o.compress;
    o.textures = !p.noTextures;
    if (!o.scene.config.empty() && !o.scene.heightmap.empty()) {
        throw Error("--config and --heightmap exclude each other (use --config with "
                    "--set terrain.heightmap=FILE)");
    }
    if (p.detailFlags > 1) {
        throw Error("--lod, --max-error and --max-triangles exclude each other; give one");
    }
    if (o.out.empty() == o.tiles.empty()) {
        throw Error("give one of --out FILE.glb|FILE.gltf and --tiles DIR");
    }
    if (!o.tiles.empty()) {
        // Options of the single file that a tile pyramid has no use for.
        const std::pair<bool, const char*> singleFileOnly[] = {
            {o.time != 0.0, "--time"},

            {o.lod != 0, "--lod"},
            {o.maxTriangles != 0, "--max-triangles"},
            {o.quantize && !o.compress, "--quantize"},
            {p.noTextures, "--no-textures"}};
        for (const auto& [given, name] : singleFileOnly) {
            if (given) {
                throw Error(std::string(name) + " is for a single file (--out), not --tiles");
            }
        }
        return o;
    }
    if (o.maxLevel != -1 || o.shardCount != 1 || p.formatGiven) {
        throw Error("--format, --max-level and --shard are for --tiles");
    }
    const std::string ext = lower(o.out.extension().string());
    if (ext != ".glb" && ext != ".gltf") {
        throw Error("--out: '" + o.out.string() + "' must end in .glb or .gltf");
    }
    return o;
}

terrain::TileExportDesc tileExportDescFor(const ExportOptions& o) {
    terrain::TileExportDesc desc;
    desc.format = o.format == ExportOptions::TileFormat::QuantizedMesh
                      ? terrain::TileExportDesc::Format::QuantizedMesh
                      : terrain::TileExportDesc::Format::ThreeDTiles;
    desc.maxLevel = o.maxLevel;
    desc.maxError = o.maxError;
    desc.shardIndex = o.shardIndex;
    desc.shardCount = o.shardCount;
    desc.compress = o.compress;
    desc.water = o.water;
    desc.syncToDisk = o.sync;
    return desc;
}

std::string exportUsage() {
    Parsed unused;
    CLI::App app(kDescription, "terrain-export");
    declareOptions(app, unused);
    return app.help();
}

} // namespace demo
