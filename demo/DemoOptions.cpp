#include "DemoOptions.hpp"

#include "CliParse.hpp"

#include <terrain/Error.hpp>

#include <charconv>
#include <cmath>
#include <sstream>

namespace demo {
namespace {

using terrain::Error;

int parseInt(const std::string& flag, const std::string& text, int low, int high) {
    return int(parseWhole(flag, text, low, high));
}

} // namespace

DemoOptions parseDemoOptions(const std::vector<std::string>& args) {
    DemoOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& flag = args[i];
        auto value = [&]() -> const std::string& { return flagValue(args, i); };
        if (flag == "--help" || flag == "-h") {
            o.help = true;
        } else if (flag == "--headless") {
            o.headless = true;
        } else if (flag == "--backend") {
            o.backend = terrain::parseBackend(value());
        } else if (flag == "--size") {
            const std::string& text = value();
            const auto parts = split(text, 'x');
            if (parts.size() != 2) {
                throw Error("--size: '" + text + "' is not WIDTHxHEIGHT (e.g. 800x600)");
            }
            o.width = parseInt("--size", parts[0], 1, 16384);
            o.height = parseInt("--size", parts[1], 1, 16384);
        } else if (flag == "--frames") {
            o.frames = parseInt(flag, value(), 1, 100000000);
        } else if (flag == "--time") {
            o.time = parseNumber(flag, value());
        } else if (flag == "--camera") {
            const std::string& text = value();
            const auto parts = split(text, ',');
            if (parts.size() != 5) {
                throw Error("--camera: '" + text + "' is not X,Y,Z,YAW,PITCH");
            }
            CameraPose pose;
            float* fields[5] = {&pose.x, &pose.y, &pose.z, &pose.yaw, &pose.pitch};
            for (std::size_t k = 0; k < 5; ++k) {
                *fields[k] = float(parseNumber("--camera", parts[k]));
            }
            o.camera = pose;
        } else if (flag == "--screenshot") {
            o.screenshot = value();
            if (o.screenshot.extension() != ".png") {
                throw Error("--screenshot: '" + o.screenshot.string() + "' must end in .png");
            }
        } else if (flag == "--stats") {
            o.stats = true;
        } else if (flag == "--config") {
            o.config = value();
        } else if (flag == "--heightmap") {
            o.heightmap = value();
        } else if (flag == "--set") {
            const std::string& text = value();
            const auto eq = text.find('=');
            if (eq == std::string::npos || eq == 0) {
                throw Error("--set: '" + text + "' is not key.path=value");
            }
            o.sets.emplace_back(text.substr(0, eq), text.substr(eq + 1));
        } else if (flag == "--print-config") {
            o.printConfig = true;
        } else if (flag == "--path") {
            o.path = value();
        } else if (flag == "--record") {
            o.record = value();
        } else if (flag == "--debug-view") {
            const std::string& text = value();
            if (text == "none") {
                o.debugView = terrain::TerrainDebugView::None;
            } else if (text == "wireframe") {
                o.debugView = terrain::TerrainDebugView::Wireframe;
            } else if (text == "lod") {
                o.debugView = terrain::TerrainDebugView::LodLevels;
            } else {
                throw Error("--debug-view: '" + text + "' is not none, wireframe or lod");
            }
        } else {
            throw Error("unknown option '" + flag + "' (see --help)");
        }
    }
    return o;
}

terrain::SceneDesc sceneDescFor(const DemoOptions& options) {
    terrain::SceneDesc desc =
        options.config.empty() ? terrain::SceneDesc() : terrain::SceneDesc::load(options.config);
    if (!options.heightmap.empty()) {
        desc.terrain.heightmap = options.heightmap;
    }
    for (const auto& [key, value] : options.sets) {
        desc.set(key, value);
    }
    return desc;
}

std::string demoUsage() {
    return R"(terrain-demo: fly over libterrain's island.

Usage: terrain-demo [options]

In a window (when there is a display):
  W A S D        move (smooth acceleration)       mouse   look       scroll  zoom
  - +            wave height                      N       weather    L       lighting
  M              light cube                       F       fullscreen Escape  exit
  P              screenshot                       R       reload the configuration
  H or F1        help (printed to the terminal)

Options:
  --headless              render without a window (chosen automatically without a display)
  --backend egl|osmesa|glfw
                          GL back-end (default: glfw in a window, else egl, else osmesa)
  --size WxH              frame size in pixels (default 800x600)
  --frames N              headless: frames to render at a fixed dt of 1/60 s (default 1)
  --time T                simulated seconds at the first frame (default 0)
  --camera X,Y,Z,YAW,PITCH
                          camera pose (degrees; default the reference's start pose)
  --screenshot FILE.png   write the last frame (headless default: terrain-demo.png)
  --stats                 print one JSON object at the end: frames, median and p95 frame ms,
                          backend, GL renderer, triangles drawn
  --config FILE.json      scene configuration (keys: docs/configuration.md)
  --heightmap FILE        a DEM (GeoTIFF, .hgt, .asc, VRT, ...: metres, framed whole) or a
                          height image (8/16-bit or float), instead of the procedural island
  --set key.path=value    override one configuration key (repeatable), e.g. --set water.grid=200
  --print-config          write the effective configuration as JSON to stdout and exit
  --path FILE             play back a recorded camera path (one "t x y z yaw pitch" per line)
  --record FILE           window mode: record the camera path to FILE
  --debug-view none|wireframe|lod
                          draw the terrain as lines or coloured by LOD level
  --help                  this text

Exit status: 0 on success, 2 on bad arguments or input.
)";
}

} // namespace demo
