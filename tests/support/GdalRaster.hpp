#pragma once

// Rasters the tests make themselves through GDAL: a real-shaped DEM with a known CRS,
// geotransform, type, nodata and layout, so no third-party data is needed.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace terrain::test {

struct RasterSpec {
    int width = 0;
    int height = 0;
    // Row-major samples, row 0 first (as stored in the file).
    std::vector<float> samples;
    // GDAL geotransform: x = gt[0] + col * gt[1] + row * gt[2], y = gt[3] + col * gt[4] + row *
    // gt[5].
    std::array<double, 6> geotransform{0.0, 1.0, 0.0, 0.0, 0.0, -1.0};
    // "EPSG:32632", a WKT, a PROJ string; empty: no CRS at all.
    std::string crs = "EPSG:32632";
    // GDAL type name: Float32, Int16, UInt16, Byte, Float64.
    std::string type = "Float32";
    std::optional<double> nodata;
    int bands = 1;            // the samples go to every band
    bool colourBands = false; // mark bands red, green, blue
    std::string driver = "GTiff";
    std::vector<std::string> creationOptions; // e.g. TILED=YES, COMPRESS=DEFLATE
    double bandScale = 1.0;
    double bandOffset = 0.0;
    std::string unit; // band unit type ("ft"); empty: none
    // Overview factors GDAL builds after writing (e.g. 2, 4, 8), with this resampling.
    std::vector<int> overviews;
    std::string overviewResampling = "AVERAGE";
};

// Writes `spec` to `path` (through a MEM dataset and CreateCopy, so drivers that cannot Create,
// such as SRTMHGT, work too). Fails the test with GDAL's message on error.
void writeRaster(const std::filesystem::path& path, const RasterSpec& spec);

// Fills overview `index` of band 1 of the raster at `path` with `value`: a test can then tell
// whether a read came from that overview.
void fillOverview(const std::filesystem::path& path, int index, float value);

// A smooth real-shaped hill: heights in metres from `low` to `high` over a width x height grid.
std::vector<float> hillSamples(int width, int height, float low, float high);

} // namespace terrain::test
