#pragma once

#include <terrain/HeightfieldDesc.hpp>
#include <terrain/HeightfieldSource.hpp>

#include <filesystem>
#include <memory>

namespace terrain::detail {

// Opens `path` through GDAL when it is georeferenced (it has a geotransform or a CRS), reading
// band desc.band. Returns nullptr when GDAL cannot open it or it carries neither, so a plain
// image goes to OpenImageIO. Throws Error naming the file for a georeferenced raster it cannot
// use: a rotated geotransform, a zero or non-finite pixel size, no such band, a CRS that cannot
// be turned into metres.
//
// Heights come back in metres (the band's scale, offset and unit applied), nodata as NaN, rows
// north first. A geographic CRS is resampled (bilinear) into the UTM zone of the raster's centre
// (UPS beyond 84 degrees of latitude) through a warped VRT; a projected one keeps its grid.
std::unique_ptr<HeightfieldSource> openGdalHeightSource(const std::filesystem::path& path,
                                                        const HeightfieldDesc& desc);

} // namespace terrain::detail
