// bytes -> argv (one argument per line) -> terrain-export's parser, then the effective SceneDesc
// (--heightmap, every --set) as terrain-export makes it, and for --tiles the TileExportDesc the
// options make, which must validate. Expected failures are terrain::Error (the program prints it
// and exits 2); anything else is a finding.
#include "ExportOptions.hpp"
#include "FuzzSupport.hpp"

#include <terrain/Error.hpp>
#include <terrain/TileExportDesc.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    demo::ExportOptions options;
    try {
        options = demo::parseExportOptions(terrain::fuzz::splitArguments(data, size));
    } catch (const terrain::Error&) {
        return 0;
    }
    if (options.help) {
        return 0;
    }
    if (options.out.empty() == options.tiles.empty()) {
        terrain::fuzz::finding("parseExportOptions accepted neither or both of --out and --tiles");
    }
    if (!options.tiles.empty()) {
        // What terrain-export hands the library: accepted options must be valid ones.
        const terrain::TileExportDesc tiles = demo::tileExportDescFor(options);
        try {
            tiles.validate();
        } catch (const terrain::Error& e) {
            terrain::fuzz::finding(std::string("accepted --tiles options fail validation: ") +
                                   e.what());
        }
    }
    // As in fuzz_demo_cli, --config is left out: fuzz_scene_json covers the file's contents.
    options.scene.config.clear();
    try {
        (void)demo::sceneDescFor(options.scene);
    } catch (const terrain::Error&) {
    }
    return 0;
}
