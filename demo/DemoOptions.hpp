#pragma once

#include "SceneArguments.hpp"

#include <terrain/Backend.hpp>
#include <terrain/SceneDesc.hpp>

#include <filesystem>
#include <optional>
#include <string>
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
    // --frames N: headless renders N frames (default 1) at a fixed dt of 1/60 s; a window closes
    // after N frames (default: when the user closes it).
    std::optional<int> frames;
    std::optional<double> time;       // --time T: simulated seconds at the first frame
    std::optional<CameraPose> camera; // --camera X,Y,Z,YAW,PITCH
    std::filesystem::path screenshot; // --screenshot FILE.png (last frame)
    bool stats = false;               // --stats: one JSON object at the end
    SceneArguments scene;             // --config, --heightmap, --look, --set
    bool printConfig = false;         // --print-config
    std::filesystem::path path;       // --path FILE: camera path to play back
    std::filesystem::path record;     // --record FILE: window mode records a camera path
    terrain::TerrainDebugView debugView = terrain::TerrainDebugView::None; // --debug-view
};

// Parses argv (without the program name). Throws terrain::Error with a one-line message naming
// the flag on bad input; never exits.
DemoOptions parseDemoOptions(const std::vector<std::string>& args);

// The --help text, generated from the option declarations.
std::string demoUsage();

} // namespace demo
