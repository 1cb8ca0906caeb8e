#include "core/GdalHeightSource.hpp"

#include <terrain/Error.hpp>
#include <terrain/Log.hpp>

#include "core/BilinearOverValid.hpp"
#include "core/DescCheck.hpp"
#include "core/Gdal.hpp"

#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace terrain::detail {

namespace {

using DatasetPtr = std::unique_ptr<GDALDataset, void (*)(GDALDataset*)>;

DatasetPtr adopt(GDALDataset* dataset) {
    return DatasetPtr(dataset, [](GDALDataset* d) {
        if (d != nullptr) {
            GDALClose(d);
        }
    });
}

// The smallest pixel and the widest raster the world frame (float metres) can place.
constexpr double kMinSpacingMetres = 1e-3;
constexpr double kMaxExtentMetres = 1e8;

[[noreturn]] void fail(const std::string& name, const std::string& what) {
    throw Error(ErrorCode::BadData, "heightfield '" + name + "': " + what);
}

std::string wktOf(const OGRSpatialReference& srs) {
    char* text = nullptr;
    const char* options[] = {"FORMAT=WKT2_2019", nullptr};
    srs.exportToWkt(&text, options);
    std::string wkt = text != nullptr ? text : "";
    CPLFree(text);
    return wkt;
}

int epsgOf(const OGRSpatialReference& srs) {
    const char* authority = srs.GetAuthorityName(nullptr);
    const char* code = srs.GetAuthorityCode(nullptr);
    if (authority != nullptr && code != nullptr && std::string_view(authority) == "EPSG") {
        return std::atoi(code);
    }
    return 0;
}

// What kind of CRS this is, in words (for a message).
const char* kindOf(const OGRSpatialReference& srs) {
    return srs.IsGeocentric()   ? "geocentric"
           : srs.IsProjected()  ? "projected"
           : srs.IsGeographic() ? "geographic"
           : srs.IsVertical()   ? "vertical"
                                : "local or engineering";
}

// A CRS that carries the EPSG code of a CRS of another kind (a corrupt GeoTIFF's
// GeographicTypeGeoKey naming a geocentric CRS builds a geographic CRS labelled EPSG:4342) is
// refused: PROJ 9.1 looks the code up while it searches for operations from such a CRS and
// crashes on the mismatch (a null dereference in ObjectUsage::domains; gdalinfo crashes on the
// same file).
void checkIdentifier(const OGRSpatialReference& srs, const std::string& name) {
    const int code = epsgOf(srs);
    if (code == 0) {
        return;
    }
    OGRSpatialReference registered;
    if (registered.importFromEPSG(code) != OGRERR_NONE) {
        return; // a code the database does not know: nothing to look up, nothing to mismatch
    }
    if (registered.IsGeocentric() != srs.IsGeocentric() ||
        registered.IsProjected() != srs.IsProjected() ||
        registered.IsGeographic() != srs.IsGeographic()) {
        fail(name, std::string("its CRS is ") + kindOf(srs) + " but carries the code EPSG:" +
                       std::to_string(code) + " of a " + kindOf(registered) +
                       " CRS; give it a consistent CRS with gdal_edit.py -a_srs");
    }
}

// GDAL reads a raster a block at a time, and allocates a whole block (of every band, for a
// pixel-interleaved file) before it decodes one: a corrupt GeoTIFF of a few pixels can declare
// tiles of billions (a 3 GB allocation, found by fuzz_heightfield_gdal), so the block is held
// against terrain.heightfield.maxBytes as the raster is (when the raster itself is within it).
void checkBlockSize(GDALDataset& ds, GDALRasterBand& band, const HeightfieldDesc& desc,
                    const std::string& name) {
    int bx = 0;
    int by = 0;
    band.GetBlockSize(&bx, &by);
    const char* interleave = ds.GetMetadataItem("INTERLEAVE", "IMAGE_STRUCTURE");
    const bool pixel = interleave != nullptr && std::string_view(interleave) == "PIXEL";
    const int bands = pixel ? std::max(ds.GetRasterCount(), 1) : 1;
    const std::uint64_t bytes = std::uint64_t(std::max(bx, 0)) * std::uint64_t(std::max(by, 0)) *
                                std::uint64_t(GDALGetDataTypeSizeBytes(band.GetRasterDataType())) *
                                std::uint64_t(bands);
    const std::size_t limit = desc.byteLimit();
    // A raster over the limit is refused in memory by its size, with that message, and streamed
    // a tile at a time, which the limit does not bound; this is for the raster within it.
    const std::uint64_t raster =
        std::uint64_t(ds.GetRasterXSize()) * std::uint64_t(ds.GetRasterYSize()) * sizeof(float);
    if (raster <= limit && bytes > limit) {
        throw Error(
            ErrorCode::LimitExceeded,
            "heightfield '" + name + "': its blocks of " + std::to_string(bx) + "x" +
                std::to_string(by) + " samples (of " + std::to_string(bands) +
                (bands == 1 ? " band" : " interleaved bands") + ") need " + std::to_string(bytes) +
                " bytes each, more than terrain.heightfield.maxBytes (" + std::to_string(limit) +
                "); keep only the band it needs (gdal_translate -b N) or write it in smaller "
                "blocks (gdal_translate -co TILED=YES)");
    }
}

// Metres per unit of a band's height values, from its unit string (GDAL's GetUnitType); empty
// means metres. An unknown unit is logged and taken as metres rather than refused: DEMs often
// carry free text there ("elevation").
double verticalUnitMetres(const std::string& unit, const std::string& name) {
    std::string u;
    for (char c : unit) {
        u += char(std::tolower(static_cast<unsigned char>(c)));
    }
    if (u.empty() || u == "m" || u == "metre" || u == "meter" || u == "metres" || u == "meters") {
        return 1.0;
    }
    if (u == "ft" || u == "foot" || u == "feet" || u == "international foot") {
        return 0.3048;
    }
    if (u == "us survey foot" || u == "us-ft" || u == "ftus" || u == "us_survey_foot") {
        return 1200.0 / 3937.0;
    }
    if (u == "cm" || u == "centimetre" || u == "centimeter") {
        return 0.01;
    }
    if (u == "mm" || u == "millimetre" || u == "millimeter") {
        return 0.001;
    }
    if (u == "km" || u == "kilometre" || u == "kilometer") {
        return 1000.0;
    }
    log(LogLevel::Warning, "heightfield '" + name + "': unknown height unit '" + unit +
                               "', read as metres (terrain.heightfield.verticalScale converts)");
    return 1.0;
}

// The projected CRS a geographic raster centred at (lon, lat) is resampled into: the UTM zone of
// the centre on the source's own datum, or UPS near the poles where UTM is not defined.
OGRSpatialReference metricFrameFor(const OGRSpatialReference& geographic, double lon, double lat,
                                   const std::string& name) {
    // Longitudes from -360 to 360 cover both the -180..180 and the 0..360 conventions.
    if (!(std::abs(lat) <= 90.0 && std::abs(lon) <= 360.0)) {
        fail(name, "its centre at longitude " + formatValue(lon) + ", latitude " +
                       formatValue(lat) + " degrees is not on the globe; fix its geotransform " +
                       "with gdal_translate -a_ullr");
    }
    OGRSpatialReference frame;
    frame.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    const bool wgs84 = epsgOf(geographic) == 4326;
    const bool north = lat >= 0.0;
    if (std::abs(lat) <= 84.0) {
        const int zone = std::clamp(int(std::floor((lon + 180.0) / 6.0)) + 1, 1, 60);
        if (wgs84) {
            frame.importFromEPSG((north ? 32600 : 32700) + zone);
            return frame;
        }
        if (frame.CopyGeogCSFrom(&geographic) != OGRERR_NONE ||
            frame.SetUTM(zone, north ? TRUE : FALSE) != OGRERR_NONE) {
            fail(name, "its geographic CRS cannot be projected to UTM zone " +
                           std::to_string(zone) + "; reproject it with gdalwarp -t_srs");
        }
        return frame;
    }
    if (wgs84) {
        frame.importFromEPSG(north ? 32661 : 32761);
        return frame;
    }
    if (frame.CopyGeogCSFrom(&geographic) != OGRERR_NONE ||
        frame.SetPS(north ? 90.0 : -90.0, 0.0, 0.994, 2000000.0, 2000000.0) != OGRERR_NONE) {
        fail(name, "its geographic CRS cannot be projected to polar stereographic; reproject it "
                   "with gdalwarp -t_srs");
    }
    return frame;
}

// A virtual dataset (no pixels copied) made by one of GDAL's utilities from `args`.
template <typename Options, typename NewOptions, typename FreeOptions, typename Run>
DatasetPtr gdalUtility(std::vector<const char*> args, NewOptions newOptions,
                       FreeOptions freeOptions, Run run, const std::string& name) {
    args.push_back(nullptr);
    Options* options = newOptions(const_cast<char**>(args.data()), nullptr);
    if (options == nullptr) {
        fail(name, "GDAL refused the options of its resampling: " + GdalErrorScope::lastMessage());
    }
    int usageError = 0;
    GDALDatasetH result = run(options, &usageError);
    freeOptions(options);
    return adopt(GDALDataset::FromHandle(result));
}

// A warped VRT of band `band` of `source`, read as CRS `from`, in `frame`: bilinear, float, NaN
// outside the source.
// The band is picked first by a one-band VRT (gdalwarp's own band option is newer than GDAL 3.6),
// returned in `oneBand`, which must outlive the warp that reads through it.
DatasetPtr warpInto(GDALDataset& source, int band, const OGRSpatialReference& from,
                    const OGRSpatialReference& frame, const std::string& name,
                    DatasetPtr& oneBand) {
    const std::string bandText = std::to_string(band);
    GDALDatasetH input = GDALDataset::ToHandle(&source);
    oneBand = gdalUtility<GDALTranslateOptions>(
        {"-of", "VRT", "-b", bandText.c_str()}, GDALTranslateOptionsNew, GDALTranslateOptionsFree,
        [&](GDALTranslateOptions* o, int* usage) { return GDALTranslate("", input, o, usage); },
        name);
    if (!oneBand) {
        fail(name, "band " + bandText + " cannot be read: " + GdalErrorScope::lastMessage());
    }
    const std::string fromWkt = wktOf(from);
    const std::string wkt = wktOf(frame);
    GDALDatasetH single = GDALDataset::ToHandle(oneBand.get());
    DatasetPtr warped = gdalUtility<GDALWarpAppOptions>(
        {"-of", "VRT", "-s_srs", fromWkt.c_str(), "-t_srs", wkt.c_str(), "-r", "bilinear", "-ot",
         "Float32", "-dstnodata", "nan"},
        GDALWarpAppOptionsNew, GDALWarpAppOptionsFree,
        [&](GDALWarpAppOptions* o, int* usage) {
            return GDALWarp("", nullptr, 1, &single, o, usage);
        },
        name);
    if (!warped) {
        fail(name, "its geographic CRS cannot be transformed to a metric frame (" +
                       GdalErrorScope::lastMessage() + "); reproject it with gdalwarp -t_srs");
    }
    return warped;
}

class GdalHeightSource final : public HeightfieldSource {
public:
    GdalHeightSource(DatasetPtr file, const HeightfieldDesc& desc, const std::string& name)
        : m_file(std::move(file))
        , m_grid(nullptr, [](GDALDataset*) {}) {
        m_info.name = name;
        m_info.type = PixelType::F32;
        GDALDataset& ds = *m_file;
        double gt[6] = {0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
        const bool hasTransform = ds.GetGeoTransform(gt) == CE_None;
        if (!hasTransform) {
            fail(name, "it has a CRS but no geotransform, so its pixel size is unknown; add one "
                       "with gdal_translate -a_ullr");
        }
        if (gt[2] != 0.0 || gt[4] != 0.0) {
            fail(name, "its geotransform is rotated (terms " + formatValue(gt[2]) + ", " +
                           formatValue(gt[4]) +
                           "); warp it north-up first: gdalwarp in.tif out.tif");
        }
        if (!std::isfinite(gt[1]) || !std::isfinite(gt[5]) || gt[1] == 0.0 || gt[5] == 0.0 ||
            !std::isfinite(gt[0]) || !std::isfinite(gt[3])) {
            fail(name, "its pixel size " + formatValue(gt[1]) + " x " + formatValue(gt[5]) +
                           " is zero or not finite; fix its geotransform with gdal_translate "
                           "-a_ullr");
        }
        chooseBand(ds, desc, name);
        checkBlockSize(ds, *m_sourceBand, desc, name);

        Georeference geo;
        geo.sourceGeotransform = {gt[0], gt[1], gt[2], gt[3], gt[4], gt[5]};
        const double centreX = gt[0] + 0.5 * double(ds.GetRasterXSize()) * gt[1];
        const double centreY = gt[3] + 0.5 * double(ds.GetRasterYSize()) * gt[5];
        geo.originInSource = {centreX, centreY};
        const OGRSpatialReference* srs = ds.GetSpatialRef();
        GDALDataset* grid = &ds;
        double unit = 1.0;
        OGRSpatialReference source;
        std::optional<OGRSpatialReference> frame; // set when resampled
        if (srs != nullptr) {
            checkIdentifier(*srs, name);
            geo.sourceCrsWkt = wktOf(*srs);
            geo.sourceEpsg = epsgOf(*srs);
            if (srs->IsGeographic()) {
                source = *srs;
                // Heights are the band's, not a third axis: a 3D geographic CRS (EPSG:4979,
                // 4329) is warped as its 2D self, which PROJ finds operations for quickly.
                if (source.GetAxesCount() == 3) {
                    source.DemoteTo2D(nullptr);
                }
                source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
                frame = metricFrameFor(source, centreX, centreY, name);
                m_grid = warpInto(ds, m_bandIndex, source, *frame, name, m_oneBand);
                grid = m_grid.get();
                m_band = grid->GetRasterBand(1);
                geo.resampled = true;
                geo.gridCrsWkt = wktOf(*frame);
                geo.gridEpsg = epsgOf(*frame);
                unit = frame->GetLinearUnits();
            } else if (srs->IsProjected() || srs->IsLocal()) {
                unit = srs->GetLinearUnits();
                geo.gridCrsWkt = geo.sourceCrsWkt;
                geo.gridEpsg = geo.sourceEpsg;
            } else {
                fail(name, "its CRS is neither projected nor geographic, so it cannot be turned "
                           "into metres; reproject it with gdalwarp -t_srs");
            }
            if (!(std::isfinite(unit) && unit > 0.0)) {
                fail(name, "its CRS has no usable linear unit; reproject it with gdalwarp -t_srs");
            }
        }
        double g[6] = {0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
        if (grid->GetGeoTransform(g) != CE_None) {
            fail(name, "its resampled grid has no geotransform");
        }
        const int w = grid->GetRasterXSize();
        const int h = grid->GetRasterYSize();
        m_flipColumns = g[1] < 0.0;
        m_flipRows = g[5] > 0.0; // south-up: row 0 is the southern row
        // The grid's geotransform as the heightfield stores it: north-up, west to east.
        if (m_flipColumns) {
            g[0] += double(w) * g[1];
            g[1] = -g[1];
        }
        if (m_flipRows) {
            g[3] += double(h) * g[5];
            g[5] = -g[5];
        }
        geo.gridGeotransform = {g[0], g[1], g[2], g[3], g[4], g[5]};
        geo.originInGrid = {g[0] + 0.5 * double(w) * g[1], g[3] + 0.5 * double(h) * g[5]};
        if (frame) {
            // The origin is the resampled grid's centre: say where that is in the source's
            // longitude and latitude.
            const std::unique_ptr<OGRCoordinateTransformation> back(
                OGRCreateCoordinateTransformation(&*frame, &source));
            double x = geo.originInGrid.x;
            double y = geo.originInGrid.y;
            if (!back || !back->Transform(1, &x, &y)) {
                fail(name, "its resampled grid cannot be transformed back to its own CRS");
            }
            geo.originInSource = {x, y};
        }
        geo.gridUnitMetres = unit;
        m_info.width = w;
        m_info.height = h;
        m_info.spacing = {std::abs(g[1]) * unit, std::abs(g[5]) * unit};
        // The world frame is float metres: a pixel size that rounds to 0 there (a corrupt
        // header's 1e-300) or an extent beyond what a float holds would give a field of no size
        // or of infinite size.
        const double widest =
            std::max(double(w - 1) * m_info.spacing.x, double(h - 1) * m_info.spacing.y);
        if (!(m_info.spacing.x >= kMinSpacingMetres && m_info.spacing.y >= kMinSpacingMetres &&
              widest <= kMaxExtentMetres)) {
            fail(name, "its pixel size " + formatValue(m_info.spacing.x) + " x " +
                           formatValue(m_info.spacing.y) + " m (an extent of " +
                           formatValue(widest) + " m) is outside what a terrain can be: " +
                           "pixels of at least 1 mm, at most 1e8 m across; fix its geotransform " +
                           "with gdal_translate -a_ullr");
        }

        int hasNodata = 0;
        m_nodata = m_band->GetNoDataValue(&hasNodata);
        m_hasNodata = hasNodata != 0 && !std::isnan(m_nodata);
        // The band's own scale and offset (e.g. decimetres in an Int16) and its unit.
        int hasScale = 0;
        int hasOffset = 0;
        const double scale = m_sourceBand->GetScale(&hasScale);
        const double offset = m_sourceBand->GetOffset(&hasOffset);
        m_scale = hasScale != 0 ? scale : 1.0;
        m_offset = hasOffset != 0 ? offset : 0.0;
        geo.verticalUnitMetres = verticalUnitMetres(m_sourceBand->GetUnitType(), name);
        m_scale *= geo.verticalUnitMetres;
        m_offset *= geo.verticalUnitMetres;
        m_info.georeference = std::move(geo);
    }

    void readRows(int firstRow, int rowCount, std::span<float> out) override {
        const int w = m_info.width;
        const int h = m_info.height;
        const int sourceRow = m_flipRows ? h - firstRow - rowCount : firstRow;
        GdalErrorScope errors;
        const CPLErr status = m_band->RasterIO(GF_Read, 0, sourceRow, w, rowCount, out.data(), w,
                                               rowCount, GDT_Float32, 0, 0, nullptr);
        if (status != CE_None) {
            fail(m_info.name, "reading rows " + std::to_string(firstRow) + ".." +
                                  std::to_string(firstRow + rowCount - 1) + " failed: " +
                                  GdalErrorScope::lastMessage() + " (is the file truncated?)");
        }
        const std::size_t count = std::size_t(rowCount) * std::size_t(w);
        for (std::size_t k = 0; k < count; ++k) {
            out[k] = rawValue(out[k]);
        }
        if (m_flipColumns) {
            for (int r = 0; r < rowCount; ++r) {
                std::reverse(out.begin() + std::ptrdiff_t(r) * w,
                             out.begin() + std::ptrdiff_t(r + 1) * w);
            }
        }
        if (m_flipRows) {
            for (int top = 0, bottom = rowCount - 1; top < bottom; ++top, --bottom) {
                std::swap_ranges(out.begin() + std::ptrdiff_t(top) * w,
                                 out.begin() + std::ptrdiff_t(top + 1) * w,
                                 out.begin() + std::ptrdiff_t(bottom) * w);
            }
        }
    }

    void readGridPoints(int column0, int row0, int step, int columns, int rows,
                        std::span<float> out) override {
        GDALRasterBand* band = bandFor(step);
        const Taps across =
            taps(column0, step, columns, m_info.width, band->GetXSize(), m_flipColumns);
        const Taps down = taps(row0, step, rows, m_info.height, band->GetYSize(), m_flipRows);
        const int windowWidth = across.last - across.first + 1;
        const int windowHeight = down.last - down.first + 1;
        std::vector<float> window(std::size_t(windowWidth) * std::size_t(windowHeight));
        GdalErrorScope errors;
        // One read of the window when it is about the points' size (an overview that matches the
        // step); a row at a time when it is much bigger (no overview that coarse), so memory
        // stays that of the points and GDAL's block cache serves the rows of one block.
        const bool whole =
            double(windowWidth) * double(windowHeight) <= 16.0 * double(columns) * double(rows);
        if (whole) {
            readWindow(band, across.first, down.first, windowWidth, windowHeight, window.data());
        } else {
            std::vector<char> needed(std::size_t(windowHeight), 0);
            for (const Tap& t : down.taps) {
                needed[std::size_t(t.i0 - down.first)] = 1;
                needed[std::size_t(t.i1 - down.first)] = 1;
            }
            for (int r = 0; r < windowHeight; ++r) {
                if (needed[std::size_t(r)] != 0) {
                    readWindow(band, across.first, down.first + r, windowWidth, 1,
                               window.data() + std::size_t(r) * std::size_t(windowWidth));
                }
            }
        }
        for (float& v : window) {
            v = rawValue(v);
        }
        for (int b = 0; b < rows; ++b) {
            const Tap& y = down.taps[std::size_t(b)];
            const float* top = window.data() + std::size_t(y.i0 - down.first) * windowWidth;
            const float* bottom = window.data() + std::size_t(y.i1 - down.first) * windowWidth;
            float* to = out.data() + std::size_t(b) * std::size_t(columns);
            for (int a = 0; a < columns; ++a) {
                const Tap& x = across.taps[std::size_t(a)];
                to[a] = bilinearOverValid(top[x.i0 - across.first], top[x.i1 - across.first],
                                          bottom[x.i0 - across.first], bottom[x.i1 - across.first],
                                          x.t, y.t);
            }
        }
    }

    int overviewStep() const override {
        int best = 1;
        for (int k = 0; k < m_band->GetOverviewCount(); ++k) {
            GDALRasterBand* o = m_band->GetOverview(k);
            if (o != nullptr && o->GetXSize() >= 2 && o->GetYSize() >= 2) {
                const double factor = std::max(double(m_info.width) / double(o->GetXSize()),
                                               double(m_info.height) / double(o->GetYSize()));
                // An overview serves the power-of-two steps at or above its factor.
                int step = 1;
                while (double(step) * 2.0 <= factor * 1.01) {
                    step *= 2;
                }
                best = std::max(best, step);
            }
        }
        return best;
    }

private:
    // Where a grid point falls in a band's pixels: between pixel centres i0 and i1 (equal at
    // the border), t of the way to i1.
    struct Tap {
        int i0 = 0;
        int i1 = 0;
        float t = 0.0f;
    };
    struct Taps {
        std::vector<Tap> taps;
        int first = 0; // the band pixels the taps span
        int last = 0;
    };

    // The taps of `count` grid points first, first + step, ... along an axis of `size` samples,
    // in a band of `bandSize` pixels over the same extent (an overview is coarser); `flip` when
    // the file's pixels run the other way.
    static Taps taps(int first, int step, int count, int size, int bandSize, bool flip) {
        Taps t;
        t.taps.resize(std::size_t(count));
        t.first = bandSize - 1;
        t.last = 0;
        const double scale = double(bandSize) / double(size);
        for (int k = 0; k < count; ++k) {
            int p = std::clamp(first + k * step, 0, size - 1);
            p = flip ? size - 1 - p : p;
            // Pixel centres: sample p covers [p, p + 1) of the extent.
            const double u = std::clamp((double(p) + 0.5) * scale - 0.5, 0.0, double(bandSize - 1));
            Tap& tap = t.taps[std::size_t(k)];
            tap.i0 = int(std::floor(u));
            tap.i1 = std::min(tap.i0 + 1, bandSize - 1);
            tap.t = float(u - double(tap.i0));
            if (flip) {
                // Read the other way round, so that t runs with the grid.
                std::swap(tap.i0, tap.i1);
                tap.t = tap.i0 == tap.i1 ? 0.0f : 1.0f - tap.t;
            }
            t.first = std::min({t.first, tap.i0, tap.i1});
            t.last = std::max({t.last, tap.i0, tap.i1});
        }
        return t;
    }

    // The band a step reads: the coarsest overview whose pixels are at most `step` samples
    // apart (GDAL's rounding up of overview sizes makes factors a little under their nominal
    // 2, 4, ...), or the full-resolution band.
    GDALRasterBand* bandFor(int step) const {
        GDALRasterBand* best = m_band;
        double bestFactor = 1.0;
        for (int k = 0; k < m_band->GetOverviewCount(); ++k) {
            GDALRasterBand* o = m_band->GetOverview(k);
            if (o == nullptr || o->GetXSize() < 2 || o->GetYSize() < 2) {
                continue;
            }
            const double fx = double(m_info.width) / double(o->GetXSize());
            const double fy = double(m_info.height) / double(o->GetYSize());
            const double factor = std::max(fx, fy);
            if (factor <= double(step) * 1.01 && factor > bestFactor) {
                best = o;
                bestFactor = factor;
            }
        }
        return best;
    }

    void readWindow(GDALRasterBand* band, int x, int y, int width, int height, float* to) const {
        if (band->RasterIO(GF_Read, x, y, width, height, to, width, height, GDT_Float32, 0, 0,
                           nullptr) != CE_None) {
            fail(m_info.name,
                 "reading pixels " + std::to_string(x) + ".." + std::to_string(x + width - 1) +
                     " of rows " + std::to_string(y) + ".." + std::to_string(y + height - 1) +
                     (band == m_band ? std::string() : " of an overview") +
                     " failed: " + GdalErrorScope::lastMessage() + " (is the file truncated?)");
        }
    }

    // A file value as readRows returns it: NaN for nodata, the band's scale and offset applied.
    float rawValue(float v) const {
        if (m_hasNodata && v == float(m_nodata)) {
            return std::numeric_limits<float>::quiet_NaN();
        }
        return m_scale == 1.0 && m_offset == 0.0 ? v : v * float(m_scale) + float(m_offset);
    }

    void chooseBand(GDALDataset& ds, const HeightfieldDesc& desc, const std::string& name) {
        const int bands = ds.GetRasterCount();
        if (bands == 0) {
            fail(name, "it has no raster band; a DEM needs one band of heights");
        }
        if (desc.band > bands) {
            throw Error(ErrorCode::BadData, "terrain.heightfield.band: '" + name + "' has " +
                                                std::to_string(bands) + " band(s); band " +
                                                std::to_string(desc.band) + " is not one of them");
        }
        if (desc.band == 0 && bands > 1) {
            // Colour bands are a picture given as a DEM by mistake; other bands (several
            // elevation layers, say) are read from the first unless told otherwise.
            const GDALColorInterp interp = ds.GetRasterBand(1)->GetColorInterpretation();
            if (interp == GCI_RedBand || interp == GCI_PaletteIndex || interp == GCI_GrayIndex) {
                if (interp != GCI_GrayIndex ||
                    ds.GetRasterBand(2)->GetColorInterpretation() == GCI_AlphaBand) {
                    fail(name, "it has " + std::to_string(bands) + " bands of colour (" +
                                   GDALGetColorInterpretationName(interp) +
                                   ", ...): it looks like a picture, not elevation; choose a "
                                   "band with terrain.heightfield.band or use it as "
                                   "terrain.colourTexture");
                }
            }
        }
        m_bandIndex = desc.band == 0 ? 1 : desc.band;
        m_sourceBand = ds.GetRasterBand(m_bandIndex);
        m_band = m_sourceBand;
    }

    // Declared in reading order, destroyed in reverse: the warp before what it reads.
    DatasetPtr m_file;
    DatasetPtr m_oneBand{nullptr, [](GDALDataset*) {}}; // the chosen band as a VRT, resampled
    DatasetPtr m_grid; // the warped VRT over m_oneBand when resampled
    GDALRasterBand* m_sourceBand = nullptr;
    GDALRasterBand* m_band = nullptr; // the band read: m_sourceBand or the warped one
    int m_bandIndex = 1;
    bool m_flipRows = false;
    bool m_flipColumns = false;
    double m_nodata = 0.0;
    bool m_hasNodata = false;
    double m_scale = 1.0;
    double m_offset = 0.0;
};

} // namespace

std::unique_ptr<HeightfieldSource> openGdalHeightSource(const std::filesystem::path& path,
                                                        const HeightfieldDesc& desc) {
    ensureGdalRegistered();
    GdalErrorScope errors;
    // Vector too, so that a container without bands (netCDF or HDF with several variables) or
    // a vector file given as a heightmap gets its own message rather than OpenImageIO's.
    DatasetPtr file =
        adopt(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!file) {
        return nullptr;
    }
    if (file->GetRasterCount() == 0) {
        const std::string name = path.string();
        char** subdatasets = file->GetMetadata("SUBDATASETS");
        if (CSLCount(subdatasets) > 0) {
            const char* first = CSLFetchNameValue(subdatasets, "SUBDATASET_1_NAME");
            fail(name, "it has no raster band of its own but " +
                           std::to_string(CSLCount(subdatasets) / 2) +
                           " subdatasets; give one of them as the heightmap, e.g. " +
                           (first != nullptr ? first : "its first"));
        }
        fail(name, file->GetLayerCount() > 0
                       ? "it is vector data, not a raster; a DEM needs one band of heights"
                       : "it has no raster band; a DEM needs one band of heights");
    }
    double gt[6];
    const bool georeferenced =
        file->GetGeoTransform(gt) == CE_None || file->GetSpatialRef() != nullptr;
    if (!georeferenced) {
        return nullptr;
    }
    return std::make_unique<GdalHeightSource>(std::move(file), desc, path.string());
}

} // namespace terrain::detail
