#include "DemoOptions.hpp"

#include "CliApp.hpp"
#include "CliParse.hpp"

#include <terrain/Error.hpp>

namespace demo {
namespace {

using terrain::Error;

const char* const kDescription = "terrain-demo: fly over libterrain's island.\n";

const char* const kFooter = R"(In a window (when there is a display):
  W A S D        move (smooth acceleration)       mouse   look       scroll  zoom
  - +            wave height                      N       weather    L       lighting
  M              light cube                       F       fullscreen Escape  exit
  P              screenshot                       R       reload the configuration
  H or F1        help (printed to the terminal)

Exit status: 0 on success, 2 on bad arguments or input.)";

int parseInt(const std::string& flag, const std::string& text, int low, int high) {
    return int(parseWhole(flag, text, low, high));
}

terrain::TerrainDebugView parseDebugView(const std::string& text) {
    if (text == "none") {
        return terrain::TerrainDebugView::None;
    }
    if (text == "wireframe") {
        return terrain::TerrainDebugView::Wireframe;
    }
    if (text == "lod") {
        return terrain::TerrainDebugView::LodLevels;
    }
    throw Error("--debug-view: '" + text + "' is not none, wireframe or lod");
}

// Every option, in the order --help lists them. Each value goes through its converter, which
// throws terrain::Error naming the option and the text.
void declareOptions(CLI::App& app, DemoOptions& o) {
    useToolConventions(app, o.help);
    app.footer(kFooter);
    app.add_flag("--headless", o.headless,
                 "render without a window (chosen automatically without a display)");
    app.add_option_function<std::string>(
           "--backend",
           [&o](const std::string& text) {
               try {
                   o.backend = terrain::parseBackend(text);
               } catch (const Error& error) {
                   throw Error(std::string("--backend: ") + error.what());
               }
           },
           "GL back-end (default: glfw in a window, else egl, else osmesa)")
        ->type_name("egl|osmesa|glfw");
    app.add_option_function<std::string>(
           "--size",
           [&o](const std::string& text) {
               const auto parts = split(text, 'x');
               if (parts.size() != 2) {
                   throw Error("--size: '" + text + "' is not WIDTHxHEIGHT (e.g. 800x600)");
               }
               o.width = parseInt("--size", parts[0], 1, 16384);
               o.height = parseInt("--size", parts[1], 1, 16384);
           },
           "frame size in pixels (default 800x600)")
        ->type_name("WxH");
    app.add_option_function<std::string>(
           "--frames",
           [&o](const std::string& text) { o.frames = parseInt("--frames", text, 1, 100000000); },
           "frames to render, then exit; headless at a fixed dt of 1/60 s\n"
           "(default 1), in a window at the real frame rate (default: until Escape)")
        ->type_name("N");
    app.add_option_function<std::string>(
           "--time", [&o](const std::string& text) { o.time = parseNumber("--time", text); },
           "simulated seconds at the first frame (default 0)")
        ->type_name("T");
    app.add_option_function<std::string>(
           "--camera",
           [&o](const std::string& text) {
               const auto v = parseNumbers("--camera", text, 5, "X,Y,Z,YAW,PITCH");
               o.camera =
                   CameraPose{float(v[0]), float(v[1]), float(v[2]), float(v[3]), float(v[4])};
           },
           "camera pose (degrees; default the reference's start pose)")
        ->type_name("X,Y,Z,YAW,PITCH");
    app.add_option_function<std::string>(
           "--screenshot",
           [&o](const std::string& text) {
               o.screenshot = text;
               if (o.screenshot.extension() != ".png") {
                   throw Error("--screenshot: '" + text + "' must end in .png");
               }
           },
           "headless: write the last frame (default terrain-demo.png)")
        ->type_name("FILE.png");
    app.add_flag("--stats", o.stats,
                 "print one JSON object at the end: frames, median and p95 frame ms,\n"
                 "backend, GL renderer, triangles drawn");
    addSceneOptions(app, o.scene);
    app.add_flag("--print-config", o.printConfig,
                 "write the effective configuration as JSON to stdout and exit");
    app.add_option("--path", o.path,
                   "headless: play back a recorded camera path\n"
                   "(one \"t x y z yaw pitch\" line per key)")
        ->type_name("FILE");
    app.add_option("--record", o.record, "window mode: record the camera path to FILE")
        ->type_name("FILE");
    app.add_option_function<std::string>(
           "--debug-view", [&o](const std::string& text) { o.debugView = parseDebugView(text); },
           "draw the terrain as lines or coloured by LOD level")
        ->type_name("none|wireframe|lod");
}

} // namespace

DemoOptions parseDemoOptions(const std::vector<std::string>& args) {
    DemoOptions o;
    CLI::App app(kDescription, "terrain-demo");
    declareOptions(app, o);
    parseArguments(app, args);
    return o;
}

std::string demoUsage() {
    DemoOptions unused;
    CLI::App app(kDescription, "terrain-demo");
    declareOptions(app, unused);
    return app.help();
}

} // namespace demo
