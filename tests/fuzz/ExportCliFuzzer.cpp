// bytes -> argv (one argument per line) -> terrain-export's parser, then the effective SceneDesc
// (--heightmap, every --set) as terrain-export makes it. Expected failures are terrain::Error (the
// program prints it and exits 2); anything else is a finding.
#include "ExportOptions.hpp"
#include "FuzzSupport.hpp"

#include <terrain/Error.hpp>

#include <cstddef>
#include <cstdint>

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
    if (options.out.empty()) {
        terrain::fuzz::finding("parseExportOptions accepted a command line without --out");
    }
    // As in fuzz_demo_cli, --config is left out: fuzz_scene_json covers the file's contents.
    options.scene.config.clear();
    try {
        (void)demo::sceneDescFor(options.scene);
    } catch (const terrain::Error&) {
    }
    return 0;
}
