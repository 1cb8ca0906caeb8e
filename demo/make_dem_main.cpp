// terrain-make-dem: writes a procedural DEM as a georeferenced GeoTIFF, so users and tests have
// real-shaped elevation data in metres (a CRS, a geotransform, nodata) without third-party files.
// The island generator makes the shape; its water line becomes sea level 0.
#include "CliApp.hpp"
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
    int size = 1025;           // samples per side
    double pixel = 30.0;       // metres
    double relief = 1200.0;    // metres of the highest peak above sea level
    int epsg = 32632;          // a projected CRS in metres
    double easting = 500000.0; // of the north-west corner
    double northing = 5000000.0;
    std::optional<double> nodataBelow; // heights below this become nodata (the sea, say)
    std::uint32_t seed = 1;
    bool help = false;
};

const char* const kDescription =
    "terrain-make-dem: write a procedural DEM (the island generator's shape, sea level 0) as a\n"
    "tiled, deflated Float32 GeoTIFF with overviews.\n";

// Every option, in the order --help lists them; the checks throw terrain::Error naming the option.
void declareOptions(CLI::App& app, Options& o) {
    demo::useToolConventions(app, o.help);
    app.add_option("OUT.tif", o.out, "the GeoTIFF to write")->type_name("")->required();
    app.add_option_function<std::string>(
           "--size",
           [&o](const std::string& text) {
               o.size = int(demo::parseWhole("--size", text, 2, 32769));
           },
           "samples per side (default 1025)")
        ->type_name("N");
    app.add_option_function<std::string>(
           "--pixel",
           [&o](const std::string& text) {
               o.pixel = demo::parseNumber("--pixel", text);
               if (!(o.pixel > 0.0)) {
                   throw terrain::Error("--pixel: must be a positive number of metres, got " +
                                        text);
               }
           },
           "pixel size (default 30)")
        ->type_name("METRES");
    app.add_option_function<std::string>(
           "--relief",
           [&o](const std::string& text) {
               o.relief = demo::parseNumber("--relief", text);
               if (!(o.relief > 0.0)) {
                   throw terrain::Error("--relief: must be a positive number of metres, got " +
                                        text);
               }
           },
           "height of the highest peak above sea level (default 1200)")
        ->type_name("METRES");
    app.add_option_function<std::string>(
           "--epsg",
           [&o](const std::string& text) {
               o.epsg = int(demo::parseWhole("--epsg", text, 1, 999999));
           },
           "projected CRS of the grid (default 32632, UTM zone 32N)")
        ->type_name("CODE");
    app.add_option_function<std::string>(
           "--corner",
           [&o](const std::string& text) {
               const auto v = demo::parseNumbers("--corner", text, 2, "EASTING,NORTHING");
               o.easting = v[0];
               o.northing = v[1];
           },
           "easting and northing of the north-west corner\n(default 500000,5000000)")
        ->type_name("E,N");
    app.add_option_function<std::string>(
           "--nodata-below",
           [&o](const std::string& text) {
               o.nodataBelow = demo::parseNumber("--nodata-below", text);
           },
           "samples below M metres become nodata (-9999)")
        ->type_name("M");
    app.add_option_function<std::string>(
           "--seed",
           [&o](const std::string& text) {
               o.seed = std::uint32_t(demo::parseWhole("--seed", text, 0, 0xffffffffLL));
           },
           "noise seed (default 1)")
        ->type_name("S");
}

// Throws terrain::Error on a bad argument or a missing output file (not with --help).
Options parse(const std::vector<std::string>& args) {
    Options o;
    CLI::App app(kDescription, "terrain-make-dem");
    declareOptions(app, o);
    demo::parseArguments(app, args);
    return o;
}

std::string usage() {
    Options unused;
    CLI::App app(kDescription, "terrain-make-dem");
    declareOptions(app, unused);
    return app.help();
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
        throw terrain::Error("'" + o.out.string() +
                             "': cannot be created: " + CPLGetLastErrorMsg());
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
            std::fputs(usage().c_str(), stdout);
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
