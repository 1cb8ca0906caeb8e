// bytes -> argv (one argument per line) -> terrain-export's parser, then every --set applied to
// the default SceneDesc as terrain-export does. Expected failures are terrain::Error (the program
// prints it and exits 2); anything else is a finding.
#include "ExportOptions.hpp"
#include "FuzzSupport.hpp"

#include <terrain/Error.hpp>
#include <terrain/SceneDesc.hpp>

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
    try {
        terrain::SceneDesc desc;
        if (!options.heightmap.empty()) {
            desc.terrain.heightmap = options.heightmap;
        }
        for (const auto& [key, value] : options.sets) {
            desc.set(key, value);
        }
    } catch (const terrain::Error&) {
    }
    return 0;
}
