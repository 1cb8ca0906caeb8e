#pragma once

#include <terrain/SceneDesc.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace demo {

// The scene inputs terrain-demo and terrain-export both take, with one meaning: --config
// FILE.json (or the default scene), then --heightmap FILE, then --look, then every --set
// key.path=value.
struct SceneArguments {
    std::filesystem::path config;    // --config FILE.json
    std::filesystem::path heightmap; // --heightmap FILE (overrides terrain.heightmap)
    std::string look = "modern";     // --look modern|reference (SceneDesc::withReferenceLook)
    std::vector<std::pair<std::string, std::string>> sets; // --set key.path=value, in order
};

// Declares --config, --heightmap, --look and --set on app; parsing fills `into`. A --set without
// '=' or with an empty key throws terrain::Error naming it.
void addSceneOptions(CLI::App& app, SceneArguments& into);

// The effective scene description (not validated, not fitted to its terrain). Throws
// terrain::Error naming the file or key.
terrain::SceneDesc sceneDescFor(const SceneArguments& arguments);

} // namespace demo
