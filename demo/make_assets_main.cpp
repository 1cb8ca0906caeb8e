// terrain-make-assets: writes the project's own default inputs into a folder (assets/ in the
// repository): the procedural island as a 16-bit PNG heightmap, the water ripple and detail
// noise textures, and the layered terrain material's four detail maps (layer-*.png, what
// terrain.layerMapFolder reads). The library needs none of them at run time (it generates the same
// data); they are for users who want files to edit, and for the file-loading path of the demo and
// exporter.
#include "CliApp.hpp"

#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>

#include "core/ProceduralTextures.hpp"
#include "core/TerrainLayerMaps.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::filesystem::path folder;
    bool help = false;
    CLI::App app(
        "terrain-make-assets: write the island heightmap, the water and detail textures and the "
        "terrain's layer maps.\n",
        "terrain-make-assets");
    demo::useToolConventions(app, help);
    app.add_option("FOLDER", folder, "an existing folder (assets/ in the repository)")
        ->type_name("")
        ->required();
    try {
        demo::parseArguments(app, std::vector<std::string>(argv + 1, argv + argc));
        if (help) {
            std::fputs(app.help().c_str(), stdout);
            return 0;
        }
        std::error_code ec;
        if (!std::filesystem::is_directory(folder, ec)) {
            throw terrain::Error("folder '" + folder.string() + "' does not exist");
        }
        // The island at the reference's size and units: 8-bit steps of 5/255 above -2.4 would
        // lose detail, so 16-bit steps of 5/65535 (HeightfieldDesc's 16-bit default) are used.
        const terrain::Heightfield island = terrain::generateIsland({});
        terrain::Image heightmap(island.width(), island.height(), 1, terrain::PixelType::U16);
        auto out = heightmap.u16();
        for (std::size_t i = 0; i < out.size(); ++i) {
            const float step = (island.heights()[i] + 2.4f) / 5.0f * 65535.0f;
            out[i] = std::uint16_t(std::clamp(step, 0.0f, 65535.0f) + 0.5f);
        }
        heightmap.save(folder / "island-heightmap.png");
        terrain::detail::rippleTexture(128, 7).save(folder / "water.png");
        terrain::detail::detailNoiseTexture(256, 3).save(folder / "detail.png");
        const std::vector<terrain::Image> layers = terrain::detail::proceduralTerrainLayerMaps(256);
        std::string names = "island-heightmap.png, water.png, detail.png";
        for (std::size_t i = 0; i < layers.size(); ++i) {
            const std::filesystem::path name = terrain::detail::terrainLayerFileName(int(i));
            layers[i].save(folder / name);
            names += ", " + name.string();
        }
        std::printf("wrote %s to %s\n", names.c_str(), folder.c_str());
        return 0;
    } catch (const terrain::Error& error) {
        std::fprintf(stderr, "terrain-make-assets: %s\n", error.what());
        return 2;
    }
}
