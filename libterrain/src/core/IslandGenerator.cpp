#include <terrain/Error.hpp>
#include <terrain/IslandGenerator.hpp>

#include "core/HugePages.hpp"
#include "core/IslandShape.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace terrain {

void IslandDesc::validate() const {
    auto check = [](bool ok, const char* field, const std::string& what) {
        if (!ok) {
            throw Error(ErrorCode::InvalidValue,
                        std::string("terrain.island.") + field + ": " + what);
        }
    };
    check(width == 0 || width >= 2, "width",
          std::to_string(width) + " is invalid; use at least 2 samples, or 0 for 257");
    check(height == 0 || height >= 2, "height",
          std::to_string(height) + " is invalid; use at least 2 rows, or 0 for the width");
    check(std::isfinite(worldSize) && worldSize >= 0.0f, "worldSize",
          "must be a positive world extent, or 0 for 12.8");
    check(std::isfinite(minHeight), "minHeight", "must be a finite number");
    check(std::isfinite(maxHeight) && maxHeight > minHeight, "maxHeight",
          "must be finite and above minHeight");
    check(octaves >= 0 && octaves <= 24, "octaves",
          std::to_string(octaves) + " is invalid; use 1..24, or 0 for 8");
    check(std::isfinite(featureSize) && featureSize >= 0.0f, "featureSize",
          "must be a positive wavelength, or 0 for worldSize / 3");
    check(ridgeWeight >= 0.0f && ridgeWeight <= 1.0f, "ridgeWeight", "must be within 0..1");
    check(threads >= 0, "threads", "must be 0 (all cores) or a positive count");
}

Heightfield generateIsland(const IslandDesc& desc) {
    const detail::IslandShape shape(desc);
    const int w = shape.width();
    const int h = shape.height();
    const HeightfieldDesc fieldDesc{.horizontalScale = shape.spacing(),
                                    .normalize = true,
                                    .normalizedLow = desc.minHeight,
                                    .normalizedHigh = desc.maxHeight};
    // The size check runs before the big allocation below.
    const long long bytes = static_cast<long long>(w) * h * 4;
    if (static_cast<unsigned long long>(bytes) > HeightfieldDesc::kDefaultMaxBytes) {
        throw Error(ErrorCode::LimitExceeded,
                    "terrain.island.width/height: " + std::to_string(w) + "x" + std::to_string(h) +
                        " exceeds the heightfield memory limit of " +
                        std::to_string(HeightfieldDesc::kDefaultMaxBytes) + " bytes");
    }
    std::vector<float> samples = detail::hugePageVector<float>(std::size_t(w) * std::size_t(h));
    shape.fillRows(0, h, samples);
    return Heightfield::fromSamples(w, h, std::move(samples), fieldDesc, "generated island");
}

} // namespace terrain
