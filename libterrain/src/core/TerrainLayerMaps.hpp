#pragma once

#include <terrain/Image.hpp>

#include <filesystem>
#include <vector>

namespace terrain::detail {

// The layered material's four detail maps (sand, grass, rock, snow; ProceduralTextures.hpp says
// what their channels hold), RGBA8, one square size.

// The library's own, as terrain-make-assets writes them: `size` texels a side, made on one
// thread per layer.
std::vector<Image> proceduralTerrainLayerMaps(int size);

// TerrainDesc::layerMapFolder's: layer-sand.png, layer-grass.png, layer-rock.png and
// layer-snow.png (any image Image reads, 8- or 16-bit, RGB or RGBA; an RGB map's height is a flat
// 0.5). Throws Error naming the key and the file when one is missing, unreadable, not square or
// of another size than the first.
std::vector<Image> loadTerrainLayerMaps(const std::filesystem::path& folder);

// The file name of a layer's map in such a folder ("layer-rock.png").
std::filesystem::path terrainLayerFileName(int layer);

} // namespace terrain::detail
