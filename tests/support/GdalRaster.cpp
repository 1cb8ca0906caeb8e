#include "support/GdalRaster.hpp"

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <mutex>

namespace terrain::test {

void writeRaster(const std::filesystem::path& path, const RasterSpec& spec) {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDriver* out = GetGDALDriverManager()->GetDriverByName(spec.driver.c_str());
    ASSERT_NE(out, nullptr) << spec.driver;
    const GDALDataType type = GDALGetDataTypeByName(spec.type.c_str());
    GDALDataset* ds = mem->Create("", spec.width, spec.height, spec.bands, type, nullptr);
    ASSERT_NE(ds, nullptr);
    double gt[6];
    std::copy(spec.geotransform.begin(), spec.geotransform.end(), gt);
    ds->SetGeoTransform(gt);
    if (!spec.crs.empty()) {
        OGRSpatialReference srs;
        ASSERT_EQ(srs.SetFromUserInput(spec.crs.c_str()), OGRERR_NONE) << spec.crs;
        ds->SetSpatialRef(&srs);
    }
    for (int b = 1; b <= spec.bands; ++b) {
        GDALRasterBand* band = ds->GetRasterBand(b);
        if (spec.nodata) {
            band->SetNoDataValue(*spec.nodata);
        }
        if (spec.colourBands) {
            band->SetColorInterpretation(GDALColorInterp(GCI_RedBand + (b - 1) % 3));
        }
        if (spec.bandScale != 1.0 || spec.bandOffset != 0.0) {
            band->SetScale(spec.bandScale);
            band->SetOffset(spec.bandOffset);
        }
        if (!spec.unit.empty()) {
            band->SetUnitType(spec.unit.c_str());
        }
        std::vector<float> copy = spec.samples;
        ASSERT_EQ(band->RasterIO(GF_Write, 0, 0, spec.width, spec.height, copy.data(), spec.width,
                                 spec.height, GDT_Float32, 0, 0, nullptr),
                  CE_None);
    }
    std::vector<const char*> options;
    for (const std::string& o : spec.creationOptions) {
        options.push_back(o.c_str());
    }
    options.push_back(nullptr);
    GDALDataset* file = out->CreateCopy(path.c_str(), ds, FALSE, const_cast<char**>(options.data()),
                                        nullptr, nullptr);
    GDALClose(ds);
    ASSERT_NE(file, nullptr) << path << ": " << CPLGetLastErrorMsg();
    if (!spec.overviews.empty()) {
        std::vector<int> factors = spec.overviews;
        const CPLErr built =
            file->BuildOverviews(spec.overviewResampling.c_str(), int(factors.size()),
                                 factors.data(), 0, nullptr, nullptr, nullptr);
        EXPECT_EQ(built, CE_None) << path << ": " << CPLGetLastErrorMsg();
    }
    GDALClose(file);
}

void fillOverview(const std::filesystem::path& path, int index, float value) {
    GDALDataset* ds = GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_UPDATE);
    ASSERT_NE(ds, nullptr) << path;
    GDALRasterBand* overview = ds->GetRasterBand(1)->GetOverview(index);
    ASSERT_NE(overview, nullptr) << path << " has no overview " << index;
    std::vector<float> values(std::size_t(overview->GetXSize()) * overview->GetYSize(), value);
    EXPECT_EQ(overview->RasterIO(GF_Write, 0, 0, overview->GetXSize(), overview->GetYSize(),
                                 values.data(), overview->GetXSize(), overview->GetYSize(),
                                 GDT_Float32, 0, 0, nullptr),
              CE_None);
    GDALClose(ds);
}

std::vector<float> hillSamples(int width, int height, float low, float high) {
    std::vector<float> s(std::size_t(width) * std::size_t(height));
    for (int i = 0; i < height; ++i) {
        for (int j = 0; j < width; ++j) {
            const float x = float(j) / float(width - 1) - 0.5f;
            const float z = float(i) / float(height - 1) - 0.5f;
            const float hill = std::exp(-(x * x + z * z) * 8.0f);
            s[std::size_t(i) * std::size_t(width) + std::size_t(j)] = low + (high - low) * hill;
        }
    }
    // Exactly low and high somewhere, so the range is known exactly.
    s[0] = low;
    s[std::size_t(height / 2) * std::size_t(width) + std::size_t(width / 2)] = high;
    return s;
}

} // namespace terrain::test
