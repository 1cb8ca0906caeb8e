// The DEM rows of the bad-input catalogue (docs/bad-input.md): rasters GDAL opens but libterrain
// cannot use, each a clear error naming the file and what is wrong.
#include "BadInputSupport.hpp"
#include "support/GdalRaster.hpp"

#include <terrain/Heightfield.hpp>
#include <terrain/HeightfieldSource.hpp>

#include <gdal_priv.h>

namespace terrain::test {
namespace {

RasterSpec smallDem() {
    RasterSpec spec;
    spec.width = 16;
    spec.height = 12;
    spec.samples = hillSamples(16, 12, 0.0f, 100.0f);
    spec.geotransform = {500000.0, 30.0, 0.0, 4200000.0, 0.0, -30.0};
    return spec;
}

// A VRT (GDAL's XML raster) with the given geotransform and bands, for headers no driver
// writes: a zero pixel size, no band at all.
void writeVrt(const fs::path& path, const std::string& geotransform, int bands, int size = 8) {
    std::string xml = "<VRTDataset rasterXSize=\"" + std::to_string(size) + "\" rasterYSize=\"" +
                      std::to_string(size) + "\"><SRS>EPSG:32632</SRS><GeoTransform>" +
                      geotransform + "</GeoTransform>";
    for (int b = 1; b <= bands; ++b) {
        xml += "<VRTRasterBand dataType=\"Float32\" band=\"" + std::to_string(b) + "\"/>";
    }
    writeBytes(path, xml + "</VRTDataset>\n");
}

// No band of its own: vector data given as a heightmap, and a netCDF holding two variables
// (a raster only through its subdatasets).
TEST(BadInputDem, NoBand) {
    const ScratchDir dir;
    writeBytes(dir / "roads.geojson",
               R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},)"
               R"( "geometry": {"type": "Point", "coordinates": [9.5, 45.5]}}]})");
    expectErrorNaming([&] { Heightfield::load(dir / "roads.geojson"); },
                      {"roads.geojson", "vector data, not a raster"});

    GDALAllRegister();
    GDALDriver* netcdf = GetGDALDriverManager()->GetDriverByName("netCDF");
    ASSERT_NE(netcdf, nullptr);
    {
        std::unique_ptr<GDALDataset> nc(
            netcdf->CreateMultiDimensional((dir / "two.nc").c_str(), nullptr, nullptr));
        ASSERT_NE(nc, nullptr);
        auto root = nc->GetRootGroup();
        auto y = root->CreateDimension("y", "", "", 4);
        auto x = root->CreateDimension("x", "", "", 5);
        const auto type = GDALExtendedDataType::Create(GDT_Float32);
        ASSERT_NE(root->CreateMDArray("elevation", {y, x}, type), nullptr);
        ASSERT_NE(root->CreateMDArray("slope", {y, x}, type), nullptr);
    }
    expectErrorNaming([&] { Heightfield::load(dir / "two.nc"); },
                      {"two.nc", "2 subdatasets", "NETCDF:"});
}

TEST(BadInputDem, ABandThatIsNotThereOrAPictureGivenAsADem) {
    const ScratchDir dir;
    RasterSpec two = smallDem();
    two.bands = 2;
    writeRaster(dir / "two.tif", two);
    expectErrorNaming([&] { Heightfield::load(dir / "two.tif", {.band = 3}); },
                      {"two.tif", "terrain.heightfield.band", "2 band(s)", "band 3"});
    EXPECT_EQ(Heightfield::load(dir / "two.tif", {.band = 2}).maxHeight(), 100.0f);
    RasterSpec rgb = smallDem();
    rgb.bands = 3;
    rgb.type = "Byte";
    rgb.colourBands = true;
    writeRaster(dir / "photo.tif", rgb);
    expectErrorNaming([&] { Heightfield::load(dir / "photo.tif"); },
                      {"photo.tif", "3 bands of colour", "terrain.heightfield.band"});
    // Asked for by number, a colour band is read.
    EXPECT_NO_THROW(Heightfield::load(dir / "photo.tif", {.band = 1}));
}

TEST(BadInputDem, EverySampleNodata) {
    const ScratchDir dir;
    RasterSpec spec = smallDem();
    spec.nodata = -9999.0;
    std::fill(spec.samples.begin(), spec.samples.end(), -9999.0f);
    writeRaster(dir / "empty.tif", spec);
    expectErrorNaming([&] { Heightfield::load(dir / "empty.tif"); },
                      {"empty.tif", "every one of its 192 samples is nodata"});
}

TEST(BadInputDem, ZeroOrNonFinitePixelSize) {
    const ScratchDir dir;
    writeVrt(dir / "zero.vrt", "500000, 0, 0, 4200000, 0, -30", 1);
    expectErrorNaming([&] { Heightfield::load(dir / "zero.vrt"); },
                      {"zero.vrt", "pixel size 0 x -30", "zero or not finite"});
    writeVrt(dir / "nan.vrt", "500000, nan, 0, 4200000, 0, -30", 1);
    expectErrorNaming([&] { Heightfield::load(dir / "nan.vrt"); },
                      {"nan.vrt", "zero or not finite"});
}

TEST(BadInputDem, RotatedGeotransform) {
    const ScratchDir dir;
    RasterSpec spec = smallDem();
    spec.geotransform = {500000.0, 30.0, 5.0, 4200000.0, 5.0, -30.0};
    writeRaster(dir / "rotated.tif", spec);
    expectErrorNaming([&] { Heightfield::load(dir / "rotated.tif"); },
                      {"rotated.tif", "rotated", "gdalwarp"});
}

TEST(BadInputDem, ACrsThatCannotBeTurnedIntoMetres) {
    const ScratchDir dir;
    RasterSpec spec = smallDem();
    spec.crs = "EPSG:4978"; // geocentric: neither projected nor geographic
    writeRaster(dir / "geocentric.tif", spec);
    expectErrorNaming([&] { Heightfield::load(dir / "geocentric.tif"); },
                      {"geocentric.tif", "cannot be turned into metres"});
}

TEST(BadInputDem, TruncatedGeoTiff) {
    const ScratchDir dir;
    RasterSpec spec = smallDem();
    spec.width = 200;
    spec.height = 200;
    spec.samples = hillSamples(200, 200, 0.0f, 100.0f);
    writeRaster(dir / "cut.tif", spec);
    truncateToHalf(dir / "cut.tif");
    expectErrorNaming([&] { Heightfield::load(dir / "cut.tif"); }, {"cut.tif", "truncated"});
}

TEST(BadInputDem, HeaderClaimingAMillionByAMillionSamples) {
    const ScratchDir dir;
    // Sparse and tiled: a header and empty tile tables, a few hundred KB, for 2 TB of samples.
    GDALAllRegister();
    const char* options[] = {"SPARSE_OK=TRUE", "TILED=YES", "BLOCKXSIZE=4096", "BLOCKYSIZE=4096",
                             nullptr};
    GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(
        (dir / "huge.tif").c_str(), 1000000, 1000000, 1, GDT_Int16, const_cast<char**>(options));
    ASSERT_NE(ds, nullptr);
    double gt[6] = {0.0, 30.0, 0.0, 0.0, 0.0, -30.0};
    ds->SetGeoTransform(gt);
    GDALClose(ds);
    expectErrorNaming([&] { Heightfield::load(dir / "huge.tif"); },
                      {"huge.tif", "1000000x1000000", "limit", "terrain.heightfield.maxBytes"});
}

TEST(BadInputDem, AHorizontalScaleForAGeoreferencedRaster) {
    const ScratchDir dir;
    writeRaster(dir / "dem.tif", smallDem());
    expectErrorNaming([&] { Heightfield::load(dir / "dem.tif", {.horizontalScale = 2.0f}); },
                      {"terrain.heightfield.horizontalScale", "dem.tif", "georeferenced"});
}

} // namespace
} // namespace terrain::test
