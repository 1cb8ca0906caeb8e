#include "core/SplatMap.hpp"

#include "core/Rgba8.hpp"

#include <terrain/Error.hpp>

#include <string>
#include <utility>

namespace terrain::detail {

Image loadSplatWeights(const std::filesystem::path& path) {
    Image image = Image::load(path);
    if (image.channels() < 3) {
        throw Error(ErrorCode::BadData,
                    "terrain.splatMap '" + path.string() +
                        "': needs 3 or 4 channels (sand, grass, rock[, snow] weights), got " +
                        std::to_string(image.channels()));
    }
    return rgba8(std::move(image), 0); // no snow in an RGB map
}

} // namespace terrain::detail
