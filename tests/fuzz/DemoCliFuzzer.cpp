// bytes -> argv (one argument per line) -> terrain-demo's parser, then the effective SceneDesc
// (--heightmap, every --set). Expected failures are terrain::Error (the program prints it and
// exits 2); anything else is a finding.
#include "DemoOptions.hpp"
#include "FuzzSupport.hpp"

#include <terrain/Error.hpp>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    demo::DemoOptions options;
    try {
        options = demo::parseDemoOptions(terrain::fuzz::splitArguments(data, size));
    } catch (const terrain::Error&) {
        return 0;
    }
    // --config names a file: reading whatever path the fuzzer wrote (a FIFO, /dev/zero) would
    // test the machine, not the parser; fuzz_scene_json covers the file's contents.
    options.scene.config.clear();
    try {
        const terrain::SceneDesc desc = demo::sceneDescFor(options.scene);
        // --print-config writes exactly this.
        (void)desc.toJson();
    } catch (const terrain::Error&) {
    }
    return 0;
}
