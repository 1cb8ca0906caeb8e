// terrain-demo: argument parsing and the choice of window or headless; the rest is the library.
#include "DemoOptions.hpp"
#include "Runs.hpp"

#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Terrain.hpp>

#include <cstdio>
#include <cstdlib>

namespace {

bool haveDisplay() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0');
}

} // namespace

int main(int argc, char** argv) {
    demo::DemoOptions options;
    try {
        options = demo::parseDemoOptions(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const terrain::Error& error) {
        std::fprintf(stderr, "terrain-demo: %s\n", error.what());
        return 2;
    }
    if (options.help) {
        std::fputs(demo::demoUsage().c_str(), stdout);
        return 0;
    }
    if (options.printConfig) {
        try {
            // What a run would use: the desc fitted to its terrain (loaded, no GL).
            const terrain::SceneDesc desc = demo::sceneDescFor(options.scene);
            const terrain::Heightfield field = terrain::Terrain::loadHeightfield(desc.terrain);
            std::fputs(desc.fittedTo(field).toJson().c_str(), stdout);
            return 0;
        } catch (const terrain::Error& error) {
            std::fprintf(stderr, "terrain-demo: %s\n", error.what());
            return 2;
        }
    }
    const bool headlessBackend = options.backend && *options.backend != terrain::Backend::Glfw;
    if (!options.headless && !headlessBackend && !haveDisplay()) {
        if (options.backend == terrain::Backend::Glfw) {
            std::fprintf(stderr,
                         "terrain-demo: --backend glfw needs a display (DISPLAY is not set)\n");
            return 2;
        }
        std::fprintf(stderr, "terrain-demo: no display found; rendering headless\n");
        options.headless = true;
    }
    try {
        return options.headless || headlessBackend ? demo::runHeadless(options)
                                                   : demo::runWindow(options);
    } catch (const terrain::Error& error) {
        std::fprintf(stderr, "terrain-demo: %s\n", error.what());
        return 2;
    }
}
