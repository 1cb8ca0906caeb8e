#include "core/TerrainLayerMaps.hpp"

#include "core/ProceduralTextures.hpp"
#include "core/Rgba8.hpp"

#include <terrain/Error.hpp>

#include <future>
#include <string>
#include <utility>

namespace terrain::detail {

std::filesystem::path terrainLayerFileName(int layer) {
    return std::string("layer-") + terrainLayerName(TerrainLayer(layer)) + ".png";
}

std::vector<Image> proceduralTerrainLayerMaps(int size) {
    // One thread a layer: the four 256^2 maps take about 200 ms on one core of a 2 GHz Xeon,
    // time every Terrain's creation (and so the first frame) waits for.
    std::vector<std::future<Image>> pending;
    for (int layer = 0; layer < kTerrainLayerCount; ++layer) {
        pending.push_back(
            std::async(std::launch::async, terrainLayerTexture, TerrainLayer(layer), size));
    }
    std::vector<Image> maps;
    for (std::future<Image>& map : pending) {
        maps.push_back(map.get());
    }
    return maps;
}

namespace {

// RGBA8 from any 8- or 16-bit image of 3 or 4 channels.
Image asLayerMap(Image image, const std::filesystem::path& path) {
    if (image.channels() < 3) {
        throw Error(ErrorCode::BadData,
                    "terrain.layerMapFolder: '" + path.string() +
                        "' needs 3 or 4 channels (normal x, normal y, shade[, height]), got " +
                        std::to_string(image.channels()));
    }
    return rgba8(std::move(image), 128); // an RGB map's height is flat
}

} // namespace

std::vector<Image> loadTerrainLayerMaps(const std::filesystem::path& folder) {
    std::vector<Image> maps;
    for (int layer = 0; layer < kTerrainLayerCount; ++layer) {
        const std::filesystem::path path = folder / terrainLayerFileName(layer);
        Image image;
        try {
            image = Image::load(path);
        } catch (const Error& error) {
            throw Error(error.code(), "terrain.layerMapFolder: " + std::string(error.what()));
        }
        image = asLayerMap(std::move(image), path);
        if (image.width() != image.height()) {
            throw Error(ErrorCode::BadData, "terrain.layerMapFolder: '" + path.string() + "' is " +
                                                std::to_string(image.width()) + "x" +
                                                std::to_string(image.height()) +
                                                ", not square (the maps tile)");
        }
        if (!maps.empty() && image.width() != maps[0].width()) {
            throw Error(ErrorCode::BadData, "terrain.layerMapFolder: '" + path.string() + "' is " +
                                                std::to_string(image.width()) + "^2 where '" +
                                                (folder / terrainLayerFileName(0)).string() +
                                                "' is " + std::to_string(maps[0].width()) +
                                                "^2; all four need one size");
        }
        maps.push_back(std::move(image));
    }
    return maps;
}

} // namespace terrain::detail
