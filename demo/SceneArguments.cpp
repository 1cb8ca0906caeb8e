#include "SceneArguments.hpp"

#include <terrain/Error.hpp>

#include <CLI/CLI.hpp>

namespace demo {

void addSceneOptions(CLI::App& app, SceneArguments& into) {
    app.add_option("--config", into.config, "scene configuration (keys: docs/configuration.md)")
        ->type_name("FILE.json");
    app.add_option("--heightmap", into.heightmap,
                   "a DEM (GeoTIFF, .hgt, .asc, VRT, ...: metres, with its CRS) or a\n"
                   "height image (8/16-bit or float), instead of the procedural island")
        ->type_name("FILE");
    app.add_option("--look", into.look,
                   "modern (default: HDR, Preetham sky, haze, FXAA) or reference (the\n"
                   "reference program's shading), applied before --set")
        ->type_name("modern|reference")
        ->check(CLI::IsMember({"modern", "reference"}));
    app.add_option_function<std::vector<std::string>>(
           "--set",
           [&into](const std::vector<std::string>& texts) {
               for (const std::string& text : texts) {
                   const auto eq = text.find('=');
                   if (eq == std::string::npos || eq == 0) {
                       throw terrain::Error("--set: '" + text + "' is not key.path=value");
                   }
                   into.sets.emplace_back(text.substr(0, eq), text.substr(eq + 1));
               }
           },
           "override one configuration key, after --config and --heightmap;\n"
           "repeatable, applied in order, e.g. --set water.grid=200")
        ->type_name("KEY.PATH=VALUE")
        // Every --set counts, in order; each takes one value, so a second word is no --set.
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->allow_extra_args(false);
}

terrain::SceneDesc sceneDescFor(const SceneArguments& arguments) {
    terrain::SceneDesc desc = arguments.config.empty() ? terrain::SceneDesc()
                                                       : terrain::SceneDesc::load(arguments.config);
    if (!arguments.heightmap.empty()) {
        desc.terrain.heightmap = arguments.heightmap;
    }
    if (arguments.look == "reference") {
        desc = desc.withReferenceLook();
    }
    for (const auto& [key, value] : arguments.sets) {
        desc.set(key, value);
    }
    return desc;
}

} // namespace demo
