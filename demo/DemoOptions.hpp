#pragma once

#include <terrain/Backend.hpp>
#include <terrain/SceneDesc.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace demo {

struct CameraPose {
    float x = 0, y = 0, z = 0, yaw = 0, pitch = 0;
};

// Everything terrain-demo's command line can say.
struct DemoOptions {
    bool help = false;
    bool headless = false;                   // --headless (also chosen without a display)
    std::optional<terrain::Backend> backend; // --backend egl|osmesa|glfw
    int width = 800;                         // --size WxH
    int height = 600;
    int frames = 1;                   // --frames N (headless), fixed dt 1/60 s
    std::optional<double> time;       // --time T: simulated seconds at the first frame
    std::optional<CameraPose> camera; // --camera X,Y,Z,YAW,PITCH
    std::filesystem::path screenshot; // --screenshot FILE.png (last frame)
    bool stats = false;               // --stats: one JSON object at the end
    std::filesystem::path config;     // --config FILE.json
    std::filesystem::path heightmap;  // --heightmap FILE (overrides terrain.heightmap)
    std::vector<std::pair<std::string, std::string>> sets; // --set key.path=value, in order
    bool printConfig = false;                              // --print-config
    std::filesystem::path path;                            // --path FILE: camera path to play back
    std::filesystem::path record; // --record FILE: window mode records a camera path
    terrain::TerrainDebugView debugView = terrain::TerrainDebugView::None; // --debug-view
};

// Parses argv (without the program name). Throws terrain::Error with a one-line message naming
// the flag on bad input.
DemoOptions parseDemoOptions(const std::vector<std::string>& args);

// The effective scene description: --config (or the defaults), then --heightmap, then each
// --set in order. Throws terrain::Error naming the file or key.
terrain::SceneDesc sceneDescFor(const DemoOptions& options);

// The --help text.
std::string demoUsage();

} // namespace demo
