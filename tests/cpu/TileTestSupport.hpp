#pragma once
// What the tiled-export tests share: the DEM they export (written through GDAL), every file an
// export wrote, and the vertices of a tile's mesh along one side.
#include "BadInputSupport.hpp"
#include "support/GdalRaster.hpp"

#include "export/TileMesher.hpp"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

namespace terrain::test {

struct HillDemOptions {
    bool half = false;  // 300 x 260 samples instead of 600 x 520
    bool holes = true;  // a block of nodata
    bool tiled = false; // tiled, deflated, with overviews 2, 4 and 8 (as a COG has them)
};

// Samples of 30 m in UTM 32N (about 45 N, 9 E): a hill from -4 m (a shore under the default
// water) to 900 m with ridges on it, and a block of nodata 40 rows by 50 columns. Returns the
// file's path.
inline fs::path writeHillDem(const ScratchDir& scratch, const HillDemOptions& options = {}) {
    RasterSpec spec;
    spec.width = options.half ? 300 : 600;
    spec.height = options.half ? 260 : 520;
    spec.samples = hillSamples(spec.width, spec.height, -4.0f, 900.0f);
    const int holeColumn = options.half ? 220 : 420;
    for (int i = 0; i < spec.height; ++i) {
        for (int j = 0; j < spec.width; ++j) {
            float& s = spec.samples[std::size_t(i) * spec.width + j];
            s += 25.0f * std::sin(float(j) * 0.05f) * std::cos(float(i) * 0.037f);
            if (options.holes && i >= 100 && i < 140 && j >= holeColumn && j < holeColumn + 50) {
                s = -9999.0f;
            }
        }
    }
    spec.nodata = -9999.0;
    spec.geotransform = {480000.0, 30.0, 0.0, 4990000.0, 0.0, -30.0};
    spec.crs = "EPSG:32632";
    if (options.tiled) {
        spec.creationOptions = {"TILED=YES", "COMPRESS=DEFLATE"};
        spec.overviews = {2, 4, 8};
    }
    const fs::path path = scratch / (options.holes ? "dem.tif" : "dem-whole.tif");
    writeRaster(path, spec);
    return path;
}

// Every file under `dir`, by its path relative to it.
inline std::map<std::string, std::string> filesUnder(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (entry.is_regular_file()) {
            files[fs::relative(entry.path(), dir).string()] = readBytes(entry.path());
        }
    }
    return files;
}

// The output positions of the vertices of `m` on the side where scheme coordinate `axis`
// equals `value`.
inline std::set<std::array<double, 3>> sideVertices(const detail::TileMesh& m, int axis,
                                                    double value) {
    std::set<std::array<double, 3>> points;
    for (std::size_t k = 0; k < m.output.size(); ++k) {
        if (m.scheme[k][axis] == value) {
            points.insert({m.output[k].x, m.output[k].y, m.output[k].z});
        }
    }
    return points;
}

} // namespace terrain::test
