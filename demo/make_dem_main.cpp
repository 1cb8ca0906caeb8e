// terrain-make-dem: writes a procedural DEM as a georeferenced GeoTIFF, so users and tests have
// real-shaped elevation data in metres (a CRS, a geotransform, nodata) without third-party files.
// The island generator makes the shape; its water line becomes sea level 0.
#include "CliParse.hpp"

#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>

#include "core/AtomicFile.hpp"

#include <cpl_conv.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace {

struct Options {
    std::filesystem::path out;
    int size = 1025;            // samples per side
    double pixel = 30.0;        // metres
    double relief = 1200.0;     // metres of the highest peak above sea level
    int epsg = 32632;           // a projected CRS in metres
    double easting = 500000.0;  // of the north-west corner
    double northing = 5000000.0;
    std::optional<double> nodataBelow; // heights below this become nodata (the sea, say)
    std::uint32_t seed = 1;
    bool help = false;
};

const char* kUsage =
    "usage: terrain-make-dem OUT.tif [--size N] [--pixel METRES] [--relief METRES]\n"
    "                        [--epsg CODE] [--corner EASTING,NORTHING] [--nodata-below METRES]\n"
    "                        [--seed S]\n"
    "Writes a procedural DEM (the island generator's shape, sea level 0) as a tiled, deflated\n"
    "Float32 GeoTIFF with overviews.\n"
    "  --size N              samples per side (default 1025)\n"
    "  --pixel METRES        pixel size (default 30)\n"
    "  --relief METRES       height of the highest peak above sea level (default 1200)\n"
    "  --epsg CODE           projected CRS of the grid (default 32632, UTM zone 32N)\n"
    "  --corner E,N          easting and northing of the north-west corner\n"
    "                        (default 500000,5000000)\n"
    "  --nodata-below M      samples below M metres become nodata (-9999)\n"
    "  --seed S              noise seed (default 1)\n";

Options parse(const std::vector<std::string>& args) {
    Options o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            o.help = true;
        } else if (a == "--size") {
            o.size = int(demo::parseWhole(a, demo::flagValue(args, i), 2, 32769));
        } else if (a == "--pixel") {
            o.pixel = demo::parseNumber(a, demo::flagValue(args, i));
            if (!(o.pixel > 0.0)) {
                throw terrain::Error("--pixel: must be a positive number of metres");
            }
        } else if (a == "--relief") {
            o.relief = demo::parseNumber(a, demo::flagValue(args, i));
            if (!(o.relief > 0.0)) {
                throw terrain::Error("--relief: must be a positive number of metres");
            }
        } else if (a == "--epsg") {
            o.epsg = int(demo::parseWhole(a, demo::flagValue(args, i), 1, 999999));
        } else if (a == "--corner") {
            const std::vector<std::string> parts = demo::split(demo::flagValue(args, i), ',');
            if (parts.size() != 2) {
                throw terrain::Error("--corner: give EASTING,NORTHING");
            }
            o.easting = demo::parseNumber(a, parts[0]);
            o.northing = demo::parseNumber(a, parts[1]);
        } else if (a == "--nodata-below") {
            o.nodataBelow = demo::parseNumber(a, demo::flagValue(args, i));
        } else if (a == "--seed") {
            o.seed = std::uint32_t(demo::parseWhole(a, demo::flagValue(args, i), 0, 0xffffffffLL));
        } else if (!a.empty() && a[0] == '-') {
            throw terrain::Error(a + ": unknown option (see --help)");
        } else if (o.out.empty()) {
            o.out = a;
        } else {
            throw terrain::Error("'" + a + "': only one output file");
        }
    }
    if (!o.help && o.out.empty()) {
        throw terrain::Error("no output file given (see --help)");
    }
    return o;
}

void write(const Options& o) {
    GDALAllRegister();
    OGRSpatialReference srs;
    if (srs.importFromEPSG(o.epsg) != OGRERR_NONE || !srs.IsProjected()) {
        throw terrain::Error("--epsg " + std::to_string(o.epsg) +
                             ": not a projected CRS GDAL knows (use one in metres, e.g. a UTM "
                             "zone such as 32632)");
    }
    // The island's heights run -2.4..2.6 with its water at -1: the water becomes sea level 0,
    // its highest peak `relief` metres.
    const terrain::Heightfield island = terrain::generateIsland({.seed = o.seed, .width = o.size});
    const double metresPerUnit = o.relief / (double(island.maxHeight()) + 1.0);
    constexpr float kNodata = -9999.0f;
    std::vector<float> metres(island.heights().size());
    for (std::size_t k = 0; k < metres.size(); ++k) {
        const float h = float((double(island.heights()[k]) + 1.0) * metresPerUnit);
        metres[k] = o.nodataBelow && h < *o.nodataBelow ? kNodata : h;
    }
    // A temporary file renamed at the end: a failure never leaves a partial DEM.
    terrain::AtomicFile file(o.out);
    CPLErrorReset();
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    const char* options[] = {"TILED=YES", "COMPRESS=DEFLATE", "PREDICTOR=3", "BIGTIFF=IF_SAFER",
                             nullptr};
    GDALDataset* ds = gtiff->Create(file.temporaryPath().c_str(), o.size, o.size, 1, GDT_Float32,
                                    const_cast<char**>(options));
    if (ds == nullptr) {
        throw terrain::Error("'" + o.out.string() + "': cannot be created: " + CPLGetLastErrorMsg());
    }
    double gt[6] = {o.easting, o.pixel, 0.0, o.northing, 0.0, -o.pixel};
    ds->SetGeoTransform(gt);
    ds->SetSpatialRef(&srs);
    GDALRasterBand* band = ds->GetRasterBand(1);
    if (o.nodataBelow) {
        band->SetNoDataValue(kNodata);
    }
    band->SetUnitType("m");
    bool ok = band->RasterIO(GF_Write, 0, 0, o.size, o.size, metres.data(), o.size, o.size,
                             GDT_Float32, 0, 0, nullptr) == CE_None;
    // Overviews down to about 256 samples, as a COG-style reader wants.
    std::vector<int> levels;
    for (int f = 2; o.size / f >= 256; f *= 2) {
        levels.push_back(f);
    }
    if (ok && !levels.empty()) {
        ok = ds->BuildOverviews("AVERAGE", int(levels.size()), levels.data(), 0, nullptr, nullptr,
                                nullptr) == CE_None;
    }
    // Closing writes what is cached; GDAL 3.6 reports a failure there only as an error state.
    GDALClose(ds);
    ok = ok && CPLGetLastErrorType() != CE_Failure;
    if (!ok) {
        throw terrain::Error("'" + o.out.string() + "': writing failed: " + CPLGetLastErrorMsg());
    }
    file.commit();
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Options o = parse(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help) {
            std::fputs(kUsage, stdout);
            return 0;
        }
        CPLPushErrorHandler(CPLQuietErrorHandler);
        write(o);
        std::printf("terrain-make-dem: wrote %s: %d x %d samples, %g m pixels, EPSG:%d\n",
                    o.out.string().c_str(), o.size, o.size, o.pixel, o.epsg);
        return 0;
    } catch (const terrain::Error& error) {
        std::fprintf(stderr, "terrain-make-dem: %s\n", error.what());
        return 2;
    }
}
