#include <terrain/Error.hpp>
#include <terrain/HeightfieldSource.hpp>
#include <terrain/Image.hpp>

#include "core/GdalHeightSource.hpp"
#include "core/ImageHeightSource.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace terrain {

std::unique_ptr<HeightfieldSource> HeightfieldSource::open(const std::filesystem::path& path,
                                                           const HeightfieldDesc& desc) {
    desc.validate();
    // GDAL first, by content rather than extension: a .tif may be a GeoTIFF or a plain TIFF, a
    // .png may have a world file. Plain images keep OpenImageIO and the reference's mapping.
    if (std::unique_ptr<HeightfieldSource> raster = detail::openGdalHeightSource(path, desc)) {
        return raster;
    }
    // A decoded image has at most 16 bytes per pixel (4 float channels), the heights 4: allow the
    // decode 4x the height limit. The pixel limit is the heights' own: an 8-bit grey header that
    // claims 100000x100000 is 10 GB decoded but 40 GB of heights, and must be refused before the
    // decode allocates anything.
    const std::size_t limit = desc.byteLimit();
    const std::size_t imageLimit =
        limit > std::numeric_limits<std::size_t>::max() / 4 ? limit : limit * 4;
    Image image =
        Image::load(path, ImageLoadOptions{.maxBytes = imageLimit,
                                           .maxPixels = limit / sizeof(float),
                                           .limitSetting = HeightfieldDesc::kMaxBytesSetting});
    return detail::imageHeightSource(std::move(image), path.string(),
                                     desc.band == 0 ? 0 : desc.band - 1);
}

void HeightfieldSource::readGridPoints(int column0, int row0, int step, int columns, int rows,
                                       std::span<float> out) {
    // One row at a time: what every source can do, and what a plain image (decoded whole into
    // memory anyway) costs nothing for.
    std::vector<float> row(std::size_t(m_info.width));
    for (int b = 0; b < rows; ++b) {
        const int i = std::clamp(row0 + b * step, 0, m_info.height - 1);
        readRows(i, 1, row);
        float* to = out.data() + std::size_t(b) * std::size_t(columns);
        for (int a = 0; a < columns; ++a) {
            to[a] = row[std::size_t(std::clamp(column0 + a * step, 0, m_info.width - 1))];
        }
    }
}

} // namespace terrain
