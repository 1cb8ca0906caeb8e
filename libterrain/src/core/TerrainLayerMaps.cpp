#include "core/TerrainLayerMaps.hpp"

#include "core/ProceduralTextures.hpp"

#include <terrain/Error.hpp>

#include <string>

namespace terrain::detail {

std::filesystem::path terrainLayerFileName(int layer) {
    return std::string("layer-") + terrainLayerName(TerrainLayer(layer)) + ".png";
}

std::vector<Image> proceduralTerrainLayerMaps(int size) {
    std::vector<Image> maps;
    for (int layer = 0; layer < kTerrainLayerCount; ++layer) {
        maps.push_back(terrainLayerTexture(TerrainLayer(layer), size));
    }
    return maps;
}

namespace {

// RGBA8 from any 8- or 16-bit image of 3 or 4 channels; an RGB map gets a flat height.
Image asLayerMap(Image image, const std::filesystem::path& path) {
    if (image.channels() < 3) {
        throw Error(ErrorCode::BadData,
                    "terrain.layerMapFolder: '" + path.string() +
                        "' needs 3 or 4 channels (normal x, normal y, shade[, height]), got " +
                        std::to_string(image.channels()));
    }
    if (image.pixelType() != PixelType::U8) {
        image = image.converted(PixelType::U8);
    }
    if (image.channels() == 4) {
        return image;
    }
    Image rgba(image.width(), image.height(), 4, PixelType::U8);
    auto in = image.u8();
    auto out = rgba.u8();
    const std::size_t pixels = std::size_t(image.width()) * std::size_t(image.height());
    for (std::size_t i = 0; i < pixels; ++i) {
        out[i * 4 + 0] = in[i * 3 + 0];
        out[i * 4 + 1] = in[i * 3 + 1];
        out[i * 4 + 2] = in[i * 3 + 2];
        out[i * 4 + 3] = 128;
    }
    return rgba;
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
