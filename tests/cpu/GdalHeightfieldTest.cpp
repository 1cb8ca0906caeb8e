// Real elevation data through GDAL: rasters the test writes itself with known CRSs,
// geotransforms, types and nodata, read back at true scale in the world frame.
#include "BadInputSupport.hpp"
#include "support/GdalRaster.hpp"

#include <terrain/Heightfield.hpp>
#include <terrain/HeightfieldSource.hpp>
#include <terrain/Image.hpp>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <numbers>
#include <string>

namespace terrain::test {
namespace {

// A 101 x 81 UTM raster with 90 m pixels and heights -1..88 m: the DEM.
RasterSpec utmDem() {
    RasterSpec spec;
    spec.width = 101;
    spec.height = 81;
    spec.samples = hillSamples(spec.width, spec.height, -1.0f, 88.0f);
    spec.geotransform = {500000.0, 90.0, 0.0, 4200000.0, 0.0, -90.0};
    spec.crs = "EPSG:32632";
    return spec;
}

// WGS84 ellipsoid: the length of a parallel arc and of a meridian arc, in metres.
constexpr double kA = 6378137.0;
constexpr double kE2 = 0.00669437999014;
double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}
double parallelArc(double latitude, double dLongitude) {
    const double s = std::sin(radians(latitude));
    return kA / std::sqrt(1.0 - kE2 * s * s) * std::cos(radians(latitude)) * radians(dLongitude);
}
double meridianArc(double lat0, double lat1) {
    const int steps = 100;
    double sum = 0.0;
    for (int k = 0; k < steps; ++k) {
        const double s = std::sin(radians(lat0 + (lat1 - lat0) * (k + 0.5) / steps));
        sum += kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s * s, 1.5);
    }
    return sum * radians(lat1 - lat0) / steps;
}

// Valid samples along the middle row and the middle column.
std::pair<int, int> validAcrossTheMiddle(const Heightfield& f) {
    int across = 0;
    int down = 0;
    for (int j = 0; j < f.width(); ++j) {
        across += f.isHole(f.height() / 2, j) ? 0 : 1;
    }
    for (int i = 0; i < f.height(); ++i) {
        down += f.isHole(i, f.width() / 2) ? 0 : 1;
    }
    return {across, down};
}

TEST(GdalHeightfield, ProjectedDemIsInMetresAroundTheCentreOfItsExtent) {
    const ScratchDir dir;
    const RasterSpec spec = utmDem();
    writeRaster(dir / "utm.tif", spec);
    const Heightfield f = Heightfield::load(dir / "utm.tif");
    EXPECT_EQ(f.width(), 101);
    EXPECT_EQ(f.height(), 81);
    EXPECT_FLOAT_EQ(f.spacing().x, 90.0f);
    EXPECT_FLOAT_EQ(f.spacing().y, 90.0f);
    // 100 and 80 cells of 90 m, centred on the origin.
    EXPECT_FLOAT_EQ(f.worldWidth(), 9000.0f);
    EXPECT_FLOAT_EQ(f.worldDepth(), 7200.0f);
    EXPECT_FLOAT_EQ(f.worldMin().x, -4500.0f);
    EXPECT_FLOAT_EQ(f.worldMin().z, -3600.0f);
    EXPECT_FLOAT_EQ(f.worldMax().x, 4500.0f);
    // Heights in metres, exactly.
    EXPECT_EQ(f.minHeight(), -1.0f);
    EXPECT_EQ(f.maxHeight(), 88.0f);
    EXPECT_EQ(f.sample(40, 50), 88.0f);
    EXPECT_EQ(f.holeCount(), 0u);
    ASSERT_TRUE(f.georeference());
    const Georeference& g = *f.georeference();
    EXPECT_EQ(g.sourceEpsg, 32632);
    EXPECT_EQ(g.gridEpsg, 32632);
    EXPECT_FALSE(g.resampled);
    EXPECT_DOUBLE_EQ(g.originInSource.x, 500000.0 + 101 * 90.0 / 2);
    EXPECT_DOUBLE_EQ(g.originInSource.y, 4200000.0 - 81 * 90.0 / 2);
    EXPECT_NE(g.sourceCrsWkt.find("UTM zone 32N"), std::string::npos) << g.sourceCrsWkt;
    // +x east, +z south: the north-west sample is at (-x, -z).
    EXPECT_EQ(f.position(0, 0), glm::vec3(-4500.0f, f.sample(0, 0), -3600.0f));
}

TEST(GdalHeightfield, FeetAreMetresInTheWorld) {
    const ScratchDir dir;
    RasterSpec spec = utmDem();
    // NAD83 / California zone 5 in US survey feet; heights in international feet.
    spec.crs = "EPSG:2229";
    spec.geotransform = {6500000.0, 100.0, 0.0, 1900000.0, 0.0, -100.0};
    spec.unit = "ft";
    writeRaster(dir / "feet.tif", spec);
    const Heightfield f = Heightfield::load(dir / "feet.tif");
    EXPECT_NEAR(f.spacing().x, 100.0 * 1200.0 / 3937.0, 1e-4);
    EXPECT_NEAR(f.worldWidth(), 100 * 100.0 * 1200.0 / 3937.0, 1e-2);
    EXPECT_NEAR(f.maxHeight(), 88.0f * 0.3048f, 1e-4f);
    EXPECT_NEAR(f.georeference()->gridUnitMetres, 1200.0 / 3937.0, 1e-12);
    EXPECT_DOUBLE_EQ(f.georeference()->verticalUnitMetres, 0.3048);
}

TEST(GdalHeightfield, NonSquarePixelsKeepTheirSpacing) {
    const ScratchDir dir;
    RasterSpec spec = utmDem();
    spec.geotransform = {500000.0, 30.0, 0.0, 4200000.0, 0.0, -60.0};
    writeRaster(dir / "oblong.tif", spec);
    const Heightfield f = Heightfield::load(dir / "oblong.tif");
    EXPECT_FLOAT_EQ(f.spacing().x, 30.0f);
    EXPECT_FLOAT_EQ(f.spacing().y, 60.0f);
    EXPECT_FLOAT_EQ(f.worldWidth(), 3000.0f);
    EXPECT_FLOAT_EQ(f.worldDepth(), 4800.0f);
    // Normals see the real slopes: differences over 2 x 30 m along x, 2 x 60 m along z.
    const int i = 30;
    const int j = 60;
    const float dx = (f.sample(i, j + 1) - f.sample(i, j - 1)) / 60.0f;
    const float dz = (f.sample(i + 1, j) - f.sample(i - 1, j)) / 120.0f;
    const glm::vec3 expected = glm::normalize(glm::vec3(-dx, 1.0f, -dz));
    const glm::vec3 n = f.normal(i, j);
    EXPECT_NEAR(n.x, expected.x, 1e-5f);
    EXPECT_NEAR(n.z, expected.z, 1e-5f);
}

TEST(GdalHeightfield, SouthUpRastersComeOutNorthFirst) {
    const ScratchDir dir;
    RasterSpec north = utmDem();
    writeRaster(dir / "north.tif", north);
    RasterSpec south = north;
    // The same terrain stored bottom row first, with a geotransform that says so.
    for (int i = 0; i < north.height; ++i) {
        std::copy_n(north.samples.begin() + std::ptrdiff_t(i) * north.width, north.width,
                    south.samples.begin() + std::ptrdiff_t(north.height - 1 - i) * north.width);
    }
    south.geotransform = {500000.0, 90.0, 0.0, 4200000.0 - 81 * 90.0, 0.0, 90.0};
    writeRaster(dir / "south.tif", south);
    const Heightfield a = Heightfield::load(dir / "north.tif");
    const Heightfield b = Heightfield::load(dir / "south.tif");
    ASSERT_EQ(a.width(), b.width());
    for (int i = 0; i < a.height(); ++i) {
        for (int j = 0; j < a.width(); ++j) {
            ASSERT_EQ(a.sample(i, j), b.sample(i, j)) << i << ", " << j;
        }
    }
    EXPECT_EQ(b.georeference()->gridGeotransform, a.georeference()->gridGeotransform);
    EXPECT_EQ(b.georeference()->originInSource, a.georeference()->originInSource);
}

TEST(GdalHeightfield, NodataIsAHoleWithFiniteFilledHeightsAndNormals) {
    const ScratchDir dir;
    RasterSpec spec = utmDem();
    spec.type = "Int16";
    spec.nodata = -32768.0;
    for (float& v : spec.samples) {
        v = std::round(v);
    }
    // A 10 x 6 rectangle of nodata, one sample deep inside the hill.
    for (int i = 20; i < 26; ++i) {
        for (int j = 30; j < 40; ++j) {
            spec.samples[std::size_t(i) * 101 + std::size_t(j)] = -32768.0f;
        }
    }
    writeRaster(dir / "holes.tif", spec);
    const Heightfield f = Heightfield::load(dir / "holes.tif");
    EXPECT_EQ(f.holeCount(), 60u);
    EXPECT_TRUE(f.isHole(20, 30));
    EXPECT_FALSE(f.isHole(19, 30));
    EXPECT_TRUE(f.cellIsHole(19, 29)); // a corner (20, 30) is a hole
    EXPECT_FALSE(f.cellIsHole(18, 29));
    // The sentinel is not a height: the range is the valid samples'.
    EXPECT_EQ(f.minHeight(), -1.0f);
    EXPECT_EQ(f.maxHeight(), 88.0f);
    for (int i = 0; i < f.height(); ++i) {
        for (int j = 0; j < f.width(); ++j) {
            const glm::vec3 n = f.normal(i, j);
            ASSERT_TRUE(std::isfinite(f.sample(i, j)) && std::isfinite(n.x + n.y + n.z))
                << i << ", " << j;
            // Filled from the border: within the valid range, no spike.
            ASSERT_GE(f.sample(i, j), f.minHeight());
            ASSERT_LE(f.sample(i, j), f.maxHeight());
        }
    }
}

// A hill of 100..2500 m in 5 arc-second pixels from 46 N, 9 E, `samples` a side, in `crs`.
RasterSpec geographicHill(int samples, const std::string& crs) {
    RasterSpec spec;
    spec.width = samples;
    spec.height = samples;
    spec.samples = hillSamples(spec.width, spec.height, 100.0f, 2500.0f);
    spec.geotransform = {9.0, 1.0 / 720.0, 0.0, 46.0, 0.0, -1.0 / 720.0};
    spec.crs = crs;
    return spec;
}

TEST(GdalHeightfield, GeographicDemIsResampledIntoTheUtmZoneOfItsCentre) {
    const ScratchDir dir;
    // 1 x 1 degree at 45..46 N, 9..10 E.
    writeRaster(dir / "geographic.tif", geographicHill(721, "EPSG:4326"));
    const Heightfield f = Heightfield::load(dir / "geographic.tif");
    const Georeference& g = *f.georeference();
    EXPECT_TRUE(g.resampled);
    EXPECT_EQ(g.sourceEpsg, 4326);
    EXPECT_EQ(g.gridEpsg, 32632); // 9..10 E is UTM zone 32
    EXPECT_NEAR(g.originInSource.x, 9.5, 0.01);
    EXPECT_NEAR(g.originInSource.y, 45.5, 0.01);
    // The valid samples across the middle span the degree of longitude and of latitude.
    const auto [across, down] = validAcrossTheMiddle(f);
    const double width = double(across) * f.spacing().x;
    const double depth = double(down) * f.spacing().y;
    EXPECT_NEAR(width / parallelArc(45.5, 1.0), 1.0, 0.005) << width;
    EXPECT_NEAR(depth / meridianArc(45.0, 46.0), 1.0, 0.005) << depth;
    // Outside the source's footprint (the grid's corners) there is no data.
    EXPECT_GT(f.holeCount(), 0u);
    EXPECT_GE(f.minHeight(), 100.0f - 1e-3f);
    EXPECT_LE(f.maxHeight(), 2500.0f + 1e-3f);
}

// A DEM in a 3D geographic CRS (EPSG:4979, WGS 84 with ellipsoidal height) is resampled like
// one in its 2D self: into a 2D UTM frame (heights are the band's, not a third axis), and
// GDAL's warp reads it from the 2D CRS, for which PROJ finds the operation quickly.
TEST(GdalHeightfield, AThreeDimensionalGeographicDemIsResampledFromItsTwoDimensionalCrs) {
    const ScratchDir dir;
    writeRaster(dir / "geographic3d.tif", geographicHill(181, "EPSG:4979"));
    const Heightfield f = Heightfield::load(dir / "geographic3d.tif");
    const Georeference& g = *f.georeference();
    EXPECT_TRUE(g.resampled);
    EXPECT_EQ(g.sourceEpsg, 4979);
    OGRSpatialReference grid;
    ASSERT_EQ(grid.importFromWkt(g.gridCrsWkt.c_str()), OGRERR_NONE);
    EXPECT_TRUE(grid.IsProjected());
    EXPECT_EQ(grid.GetAxesCount(), 2) << g.gridCrsWkt;
    EXPECT_NEAR(g.originInSource.x, 9.125, 0.01);
    EXPECT_NEAR(g.originInSource.y, 45.875, 0.01);
    const auto [across, down] = validAcrossTheMiddle(f);
    EXPECT_NEAR(double(across) * f.spacing().x / parallelArc(45.875, 0.25), 1.0, 0.01);
    EXPECT_GE(f.minHeight(), 100.0f - 1e-3f);
    EXPECT_LE(f.maxHeight(), 2500.0f + 1e-3f);
}

TEST(GdalHeightfield, SrtmHgtTilesAreRead) {
    const ScratchDir dir;
    RasterSpec spec;
    spec.width = 1201;
    spec.height = 1201;
    spec.samples = hillSamples(spec.width, spec.height, 0.0f, 900.0f);
    for (float& v : spec.samples) {
        v = std::round(v);
    }
    spec.type = "Int16";
    spec.geotransform = {9.0 - 0.5 / 1200.0,  1.0 / 1200.0, 0.0,
                         46.0 + 0.5 / 1200.0, 0.0,          -1.0 / 1200.0};
    spec.crs = "EPSG:4326";
    spec.driver = "SRTMHGT";
    writeRaster(dir / "N45E009.hgt", spec);
    const Heightfield f = Heightfield::load(dir / "N45E009.hgt");
    ASSERT_TRUE(f.georeference());
    EXPECT_TRUE(f.georeference()->resampled);
    const auto [across, down] = validAcrossTheMiddle(f);
    EXPECT_NEAR(double(across) * f.spacing().x / parallelArc(45.5, 1.0), 1.0, 0.005);
    EXPECT_NEAR(double(down) * f.spacing().y / meridianArc(45.0, 46.0), 1.0, 0.005);
}

TEST(GdalHeightfield, BandScaleOffsetAndExaggerationApply) {
    const ScratchDir dir;
    RasterSpec spec = utmDem();
    spec.type = "Int16";
    for (float& v : spec.samples) {
        v = std::round(v * 10.0f); // decimetres
    }
    spec.bandScale = 0.1;
    spec.bandOffset = 5.0;
    writeRaster(dir / "decimetres.tif", spec);
    const Heightfield f = Heightfield::load(dir / "decimetres.tif");
    EXPECT_NEAR(f.maxHeight(), 93.0f, 1e-4f);
    EXPECT_NEAR(f.minHeight(), 4.0f, 1e-4f);
    const Heightfield doubled =
        Heightfield::load(dir / "decimetres.tif", {.verticalExaggeration = 2.0f});
    EXPECT_NEAR(doubled.maxHeight(), 186.0f, 1e-4f);
    EXPECT_FLOAT_EQ(doubled.verticalExaggeration(), 2.0f);
}

TEST(GdalHeightfield, TiledCompressedGeoTiffReadsLikeAStripedOne) {
    const ScratchDir dir;
    RasterSpec spec = utmDem();
    writeRaster(dir / "striped.tif", spec);
    spec.creationOptions = {"TILED=YES", "BLOCKXSIZE=32", "BLOCKYSIZE=32", "COMPRESS=DEFLATE"};
    writeRaster(dir / "tiled.tif", spec);
    const Heightfield a = Heightfield::load(dir / "striped.tif");
    const Heightfield b = Heightfield::load(dir / "tiled.tif");
    ASSERT_EQ(a.heights().size(), b.heights().size());
    EXPECT_TRUE(std::equal(a.heights().begin(), a.heights().end(), b.heights().begin()));
}

// Found by fuzz_heightfield_gdal: a corrupt GeoTIFF header's pixel size of ~1e-300 passed the
// "not zero" check and became a spacing of 0 in the float world frame.
TEST(GdalHeightfield, PixelSizesTheWorldFrameCannotHoldAreErrors) {
    ScratchDir scratch;
    for (const double pixel : {1e-300, 1e-5, 1e7}) {
        RasterSpec spec = utmDem();
        spec.geotransform = {500000.0, pixel, 0.0, 4200000.0, 0.0, -pixel};
        const fs::path path = scratch / "tiny.tif";
        writeRaster(path, spec);
        expectErrorNaming([&] { (void)Heightfield::load(path); },
                          {path.string(), "pixel size", "outside what a terrain can be"});
    }
}

// Found by fuzz_heightfield_gdal: a geographic raster centred at longitude -1e47 overflowed the
// UTM zone's int (undefined behaviour) instead of being refused.
TEST(GdalHeightfield, AGeographicExtentOffTheGlobeIsAnError) {
    ScratchDir scratch;
    for (const std::array<double, 2> corner : {std::array<double, 2>{-1e47, 45.0}, {9.0, 95.0}}) {
        RasterSpec spec = utmDem();
        spec.crs = "EPSG:4326";
        spec.geotransform = {corner[0], 0.001, 0.0, corner[1], 0.0, -0.001};
        const fs::path path = scratch / "off.tif";
        writeRaster(path, spec);
        expectErrorNaming([&] { (void)Heightfield::load(path); },
                          {path.string(), "is not on the globe"});
    }
}

TEST(GdalHeightfield, AGeotransformWithoutCrsIsMetres) {
    const ScratchDir dir;
    RasterSpec spec = utmDem();
    spec.crs.clear();
    writeRaster(dir / "nocrs.tif", spec);
    const Heightfield f = Heightfield::load(dir / "nocrs.tif");
    ASSERT_TRUE(f.georeference());
    EXPECT_TRUE(f.georeference()->sourceCrsWkt.empty());
    EXPECT_FLOAT_EQ(f.worldWidth(), 9000.0f);
}

TEST(GdalHeightfield, PlainImagesKeepTheReferenceMapping) {
    const ScratchDir dir;
    Image image(5, 4, 1, PixelType::U16);
    image.u16()[7] = 65535;
    image.save(dir / "plain.tif");
    const auto source = HeightfieldSource::open(dir / "plain.tif");
    EXPECT_FALSE(source->info().georeference);
    EXPECT_EQ(source->info().type, PixelType::U16);
    const Heightfield f = Heightfield::load(dir / "plain.tif");
    EXPECT_FALSE(f.georeference());
    EXPECT_EQ(f.origin(), glm::vec2(0.0f));
    EXPECT_FLOAT_EQ(f.spacing().x, 0.05f);
    EXPECT_NEAR(f.maxHeight(), 2.6f, 1e-6f);
}

TEST(GdalHeightfield, TheSourceSeamReadsRowsNorthFirstWithNanForNodata) {
    const ScratchDir dir;
    RasterSpec spec = utmDem();
    spec.nodata = -9999.0;
    spec.samples[5] = -9999.0f;
    writeRaster(dir / "seam.tif", spec);
    const auto source = HeightfieldSource::open(dir / "seam.tif");
    const HeightfieldSourceInfo& info = source->info();
    EXPECT_EQ(info.width, 101);
    EXPECT_EQ(info.spacing, glm::dvec2(90.0, 90.0));
    std::vector<float> rows(2 * 101);
    source->readRows(0, 2, rows);
    EXPECT_TRUE(std::isnan(rows[5]));
    EXPECT_EQ(rows[101], spec.samples[101]);
}

} // namespace
} // namespace terrain::test
