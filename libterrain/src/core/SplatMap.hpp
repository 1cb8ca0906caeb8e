#pragma once

#include <terrain/Image.hpp>

#include <filesystem>

namespace terrain::detail {

// TerrainDesc::splatMap read as RGBA8 weights of sand, grass, rock and snow: 8- or 16-bit, RGB
// or RGBA; an RGB map has no snow (alpha 0, where GL would read 1 for a missing channel).
// Throws Error naming the file (and the key) when it cannot be read or has under 3 channels.
Image loadSplatWeights(const std::filesystem::path& path);

} // namespace terrain::detail
