// terrain-make-dem: writes a procedural DEM as a georeferenced GeoTIFF, so users and tests have
// real-shaped elevation data in metres (a CRS, a geotransform, nodata) without third-party files.
// The island generator makes the shape; its water line becomes sea level 0. Any size is written
// in bounded memory: the field is made and written a strip of rows at a time, twice over (once to
// find its highest point, which the relief is measured to, then to write), so a 32769^2 DEM
// needs a few strips and GDAL's block cache, not its 4 GB of samples.
#include "CliApp.hpp"
#include "CliParse.hpp"
#include "ProgressBar.hpp"

#include <terrain/Error.hpp>
#include <terrain/IslandDesc.hpp>

#include "core/AtomicFile.hpp"
#include "core/IslandShape.hpp"

#include <cpl_conv.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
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
    bool int16 = false;           // whole metres in Int16, as SRTM stores them, instead of Float32
    std::optional<bool> progress; // default: when stderr is a terminal
    bool help = false;
};

const char* const kDescription =
    "terrain-make-dem: write a procedural DEM (the island generator's shape, sea level 0) of any\n"
    "size as a tiled, deflated GeoTIFF with overviews, in bounded memory.\n";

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
    app.add_option_function<std::string>(
           "--type",
           [&o](const std::string& text) {
               if (text != "float32" && text != "int16") {
                   throw terrain::Error("--type: '" + text + "' is not float32 or int16");
               }
               o.int16 = text == "int16";
           },
           "sample type: float32 (default) or int16 (whole metres, nodata -32768)")
        ->type_name("T");
    app.add_flag_callback(
        "--progress", [&o] { o.progress = true; },
        "draw a progress bar on stderr (default: when it is a terminal)");
    app.add_flag_callback(
        "--quiet", [&o] { o.progress = false; }, "no progress bar");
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

// Rows made and written at a time: GDAL's tile height, so each strip fills whole tiles.
constexpr int kStripRows = 256;

// Heights as the island's normalisation maps them (generateIsland's -2.4..2.6, water at -1),
// then to metres: the water becomes sea level 0 and the highest sample `relief`. The same float
// arithmetic as Heightfield's normalisation, so a DEM small enough for generateIsland holds the
// values it would give.
struct MetreMapping {
    float scale = 0.0f;
    float offset = 0.0f;
    double metresPerUnit = 1.0;
    float operator()(float raw) const {
        return float((double(raw * scale + offset) + 1.0) * metresPerUnit);
    }
};

MetreMapping metreMapping(const terrain::detail::IslandShape& shape, double relief,
                          demo::ProgressBar& progress) {
    const terrain::IslandDesc island;
    float low = std::numeric_limits<float>::max();
    float high = std::numeric_limits<float>::lowest();
    std::vector<float> strip(std::size_t(shape.width()) * kStripRows);
    for (int row = 0; row < shape.height(); row += kStripRows) {
        const int rows = std::min(kStripRows, shape.height() - row);
        const std::span<float> part(strip.data(), std::size_t(rows) * std::size_t(shape.width()));
        shape.fillRows(row, rows, part);
        const auto [lo, hi] = std::minmax_element(part.begin(), part.end());
        low = std::min(low, *lo);
        high = std::max(high, *hi);
        progress.update(double(row + rows) / double(shape.height()));
    }
    MetreMapping m;
    const float span = high - low;
    m.scale = span > 0.0f ? (island.maxHeight - island.minHeight) / span : 0.0f;
    m.offset = island.minHeight - low * m.scale;
    const float top = high * m.scale + m.offset;
    m.metresPerUnit = relief / (double(top) + 1.0);
    return m;
}

using DatasetPtr = std::unique_ptr<GDALDataset, void (*)(GDALDataset*)>;

DatasetPtr create(const Options& o, const std::filesystem::path& path) {
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    // Predictor 3 is for floats, 2 (horizontal differences) for integers.
    const char* options[] = {"TILED=YES",
                             "BLOCKXSIZE=256",
                             "BLOCKYSIZE=256",
                             "COMPRESS=DEFLATE",
                             o.int16 ? "PREDICTOR=2" : "PREDICTOR=3",
                             "BIGTIFF=IF_SAFER",
                             nullptr};
    GDALDataset* ds = gtiff->Create(path.c_str(), o.size, o.size, 1,
                                    o.int16 ? GDT_Int16 : GDT_Float32, const_cast<char**>(options));
    return DatasetPtr(ds, [](GDALDataset* d) {
        if (d != nullptr) {
            GDALClose(d);
        }
    });
}

void write(const Options& o) {
    GDALAllRegister();
    // GDAL's block cache is what holds written tiles until they are compressed and flushed:
    // bounding it bounds the tool's memory at any size.
    GDALSetCacheMax64(GIntBig(128) << 20);
    OGRSpatialReference srs;
    if (srs.importFromEPSG(o.epsg) != OGRERR_NONE || !srs.IsProjected()) {
        throw terrain::Error("--epsg " + std::to_string(o.epsg) +
                             ": not a projected CRS GDAL knows (use one in metres, e.g. a UTM "
                             "zone such as 32632)");
    }
    if (o.int16 && o.relief > 32767.0) {
        // The sea floor goes down to about 0.4 relief, which fits whenever the peak does.
        throw terrain::Error("--relief: " + std::to_string(o.relief) +
                             " m does not fit --type int16, whose highest value is 32767");
    }
    const terrain::detail::IslandShape shape({.seed = o.seed, .width = o.size});
    demo::ProgressBar progress(stderr, "terrain-make-dem",
                               o.progress.value_or(isatty(fileno(stderr)) != 0));
    progress.stage("shaping", 0.0, 0.3);
    const MetreMapping metres = metreMapping(shape, o.relief, progress);

    // A temporary file renamed at the end: a failure never leaves a partial DEM.
    terrain::AtomicFile file(o.out);
    CPLErrorReset();
    DatasetPtr ds = create(o, file.temporaryPath());
    if (!ds) {
        throw terrain::Error("'" + o.out.string() +
                             "': cannot be created: " + CPLGetLastErrorMsg());
    }
    double gt[6] = {o.easting, o.pixel, 0.0, o.northing, 0.0, -o.pixel};
    ds->SetGeoTransform(gt);
    ds->SetSpatialRef(&srs);
    GDALRasterBand* band = ds->GetRasterBand(1);
    const double nodata = o.int16 ? -32768.0 : -9999.0;
    if (o.nodataBelow) {
        band->SetNoDataValue(nodata);
    }
    band->SetUnitType("m");
    progress.stage("writing", 0.3, 0.7);
    const std::size_t width = std::size_t(o.size);
    std::vector<float> strip(width * kStripRows);
    std::vector<float> out(strip.size());
    bool ok = true;
    for (int row = 0; ok && row < o.size; row += kStripRows) {
        const int rows = std::min(kStripRows, o.size - row);
        const std::size_t count = std::size_t(rows) * width;
        shape.fillRows(row, rows, std::span<float>(strip.data(), count));
        for (std::size_t k = 0; k < count; ++k) {
            float h = metres(strip[k]);
            if (o.int16) {
                // Whole metres; the island's relief is far inside Int16's range.
                h = std::round(h);
            }
            out[k] = o.nodataBelow && h < *o.nodataBelow ? float(nodata) : h;
        }
        // GDAL converts the floats to the band's type (whole values, so exactly for Int16).
        ok = band->RasterIO(GF_Write, 0, row, o.size, rows, out.data(), o.size, rows, GDT_Float32,
                            0, 0, nullptr) == CE_None;
        progress.update(double(row + rows) / double(o.size));
    }
    // Overviews down to about 256 samples, as a COG-style reader wants. GDAL builds them a
    // band of tiles at a time from the written file.
    std::vector<int> levels;
    for (int f = 2; o.size / f >= 256; f *= 2) {
        levels.push_back(f);
    }
    progress.stage("overviews", 0.7, 1.0);
    if (ok && !levels.empty()) {
        ok = ds->BuildOverviews("AVERAGE", int(levels.size()), levels.data(), 0, nullptr,
                                demo::ProgressBar::gdalCallback, &progress) == CE_None;
    }
    progress.update(1.0);
    progress.finish();
    // Closing writes what is cached; GDAL 3.6 reports a failure there only as an error state.
    ds.reset();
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
