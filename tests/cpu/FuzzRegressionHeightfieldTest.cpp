// Inputs the fuzzers of tests/fuzz found (docs/fuzzing.md); each input is also kept in
// tests/fuzz/corpus/<target>/ under the name given here.
#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Image.hpp>

#include "core/ByteReader.hpp"
#include "core/TiffStructure.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

namespace terrain {
namespace {

// fuzz_heightfield_image crash-pfm-denormal-span.pfm: a float source whose samples differ by a
// few denormals; normalize's scale overflowed to inf and every height became NaN (0 * inf).
TEST(FuzzRegressionHeightfield, NormalizeWithDenormalSpanGivesFiniteHeights) {
    const std::vector<float> samples = {0.0f, 3.4e-44f, 0.0f, 1.0e-45f};
    HeightfieldDesc desc;
    desc.normalize = true;
    const Heightfield field = Heightfield::fromSamples(2, 2, samples, desc);
    for (const float h : field.heights()) {
        EXPECT_TRUE(std::isfinite(h));
        EXPECT_FLOAT_EQ(h, desc.normalizedLow); // too narrow to scale: mapped as flat
    }
    EXPECT_LE(field.minHeight(), field.maxHeight());
    // A normal span still maps min..max onto normalizedLow..normalizedHigh.
    const std::vector<float> spread = {0.0f, 1.0f, 2.0f, 4.0f};
    const Heightfield wide = Heightfield::fromSamples(2, 2, spread, desc);
    EXPECT_FLOAT_EQ(wide.minHeight(), desc.normalizedLow);
    EXPECT_FLOAT_EQ(wide.maxHeight(), desc.normalizedHigh);
}

// fuzz_heightfield_image timeout slow-tiff-297-channels-claims-311mb.tif: a 473-byte TIFF of
// 2 x 131072 pixels of 297 float channels. Only four channels were counted against maxBytes
// (4 MiB exactly, so it passed), while OpenImageIO decoded all 297 through a 311 MB scratch
// buffer. Every stored channel counts now.
TEST(FuzzRegressionHeightfield, EveryStoredChannelCountsAgainstTheByteLimit) {
    const std::filesystem::path file = std::filesystem::path(TERRAIN_SOURCE_DIR) / "tests" /
                                       "fuzz" / "corpus" / "fuzz_heightfield_image" /
                                       "slow-tiff-297-channels-claims-311mb.tif";
    ImageLoadOptions options;
    options.maxBytes = std::size_t(4) << 20; // as the fuzz target reads it
    try {
        (void)Image::load(file, options);
        FAIL() << "the 297-channel TIFF loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
        EXPECT_THAT(e.what(),
                    ::testing::HasSubstr("2x131072 (all 297 channels) would need 297 MiB"));
    }
}

// fuzz_heightfield_image oom-tiff-rows-per-strip-claims-5.8gb.tif: a 162-byte deflated TIFF of
// 2 x 1026 floats whose RowsPerStrip is 721420389. OpenImageIO 2.4 rounds its scanline chunk up
// to whole strips without clamping to the image and allocated 721420389 rows of 8 bytes. The
// TIFF walk (core/TiffStructure) refuses the claim against maxBytes first; RowsPerStrip within
// the image, or the "one strip" default 2^32 - 1, claims nothing.
TEST(FuzzRegressionHeightfield, ATiffsRowsPerStripPastItsImageIsHeldAgainstTheByteLimit) {
    const std::filesystem::path file = std::filesystem::path(TERRAIN_SOURCE_DIR) / "tests" /
                                       "fuzz" / "corpus" / "fuzz_heightfield_image" /
                                       "oom-tiff-rows-per-strip-claims-5.8gb.tif";
    try {
        (void)Image::load(file);
        FAIL() << "the TIFF loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
        EXPECT_THAT(e.what(), ::testing::HasSubstr("its TIFF directory's RowsPerStrip, past the "
                                                   "image's rows, sizes a 5504 MiB read buffer"));
    }
    std::ifstream in(file, std::ios::binary);
    std::vector<char> chars{std::istreambuf_iterator<char>(in), {}};
    auto claimWith = [&](std::uint32_t rowsPerStrip) {
        // RowsPerStrip is the 8th entry of the directory at byte 8: its value at 8 + 2 + 7*12 + 8.
        std::vector<char> edited = chars;
        std::memcpy(edited.data() + 8 + 2 + 7 * 12 + 8, &rowsPerStrip, 4);
        return detail::tiffStructure(detail::ByteReader(std::as_bytes(std::span(edited))))
            .bufferBytes;
    };
    EXPECT_EQ(claimWith(721420389u), 721420389ull * 8);
    EXPECT_EQ(claimWith(2000u), 2000u * 8); // past the image, but small
    EXPECT_EQ(claimWith(1026u), 0u);        // the image in one strip
    EXPECT_EQ(claimWith(64u), 0u);
    EXPECT_EQ(claimWith(0xFFFFFFFFu), 0u); // the TIFF default: one strip
}

// fuzz_heightfield_image crash-tiff-row-errors-pass-16mb.tif: a 143-byte TIFF of 2 x 590082
// pixels in strips of 2 rows, compressed by a scheme libtiff does not know. Read whole, every
// strip failed and OpenImageIO appended a message for each until they passed 16 MB, where it
// aborts the process. Read in bands, the first broken band ends it with an Error.
TEST(FuzzRegressionHeightfield, AnImageOfManyBrokenRowsIsAnErrorNotAnAbort) {
    const std::filesystem::path file = std::filesystem::path(TERRAIN_SOURCE_DIR) / "tests" /
                                       "fuzz" / "corpus" / "fuzz_heightfield_image" /
                                       "crash-tiff-row-errors-pass-16mb.tif";
    try {
        (void)Image::load(file);
        FAIL() << "the TIFF loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::BadData);
        EXPECT_THAT(e.what(), ::testing::HasSubstr("pixel data cannot be read"));
        EXPECT_LT(std::string(e.what()).size(), std::size_t(1) << 20);
    }
}

// The corpus file of the GDAL target, by name (tests/fuzz/corpus/fuzz_heightfield_gdal/).
std::filesystem::path gdalCorpus(const char* name) {
    return std::filesystem::path(TERRAIN_SOURCE_DIR) / "tests" / "fuzz" / "corpus" /
           "fuzz_heightfield_gdal" / name;
}

// fuzz_heightfield_gdal, after 74125 executions of a long run: a 405-byte GeoTIFF whose
// GeographicTypeGeoKey is 4342, the code of a geocentric CRS (EST97), with an ellipsoid of its
// own; GDAL builds a geographic CRS labelled EPSG:4342, and PROJ 9.1 dereferenced a null pointer
// searching for operations from it to the UTM frame (a SEGV; gdalinfo crashes on the file too).
// Now refused, naming the code and the kinds.
TEST(FuzzRegressionHeightfield, AGeographicCrsCarryingAGeocentricCodeIsAnError) {
    HeightfieldDesc desc;
    desc.maxBytes = std::size_t(1) << 20; // as the fuzz target
    try {
        (void)Heightfield::load(gdalCorpus("crash-geographic-crs-with-a-geocentric-epsg-code.tif"),
                                desc);
        FAIL() << "the GeoTIFF loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::BadData);
        EXPECT_THAT(e.what(), ::testing::HasSubstr("crash-geographic-crs-with-a-geocentric"));
        EXPECT_THAT(e.what(), ::testing::HasSubstr("is geographic but carries the code EPSG:4342 "
                                                   "of a geocentric CRS"));
    }
}

// fuzz_heightfield_gdal, after 107802 executions of the same run: a GeoTIFF in EPSG:4329 (WGS 84
// 3D, in degrees-minutes-seconds-hemisphere) ran over 30 s under the sanitizers (1.5 s in a
// release build): every block of the warp into metres made its transformation again, each a
// slow PROJ search from the 3D CRS. Warped from its 2D self now: 0.14 s in a release build. It is
// all nodata, so the load ends in that error; the point is getting there.
TEST(FuzzRegressionHeightfield, AThreeDimensionalGeographicCrsIsWarpedAsItsTwoDimensionalSelf) {
    HeightfieldDesc desc;
    desc.maxBytes = std::size_t(1) << 20;
    try {
        (void)Heightfield::load(gdalCorpus("timeout-geographic-3d-crs-in-dms-hemisphere.tif"),
                                desc);
        FAIL() << "an all-nodata GeoTIFF loaded";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("is nodata or NaN"));
    }
}

// fuzz_heightfield_gdal, after 46960 executions of a run after the two fixes above: an
// 11778 x 5 float GeoTIFF of 65529 pixel-interleaved samples per pixel. Its raster passed
// maxBytes (one band of 235 KB), but GDAL allocates a whole block of every band before decoding
// one: 3 GB. A block is now held against maxBytes too.
TEST(FuzzRegressionHeightfield, ABlockOfManyInterleavedBandsIsHeldAgainstTheByteLimit) {
    HeightfieldDesc desc;
    desc.maxBytes = std::size_t(1) << 20;
    try {
        (void)Heightfield::load(
            gdalCorpus("oom-tiff-65529-interleaved-bands-claims-3gb-blocks.tif"), desc);
        FAIL() << "the GeoTIFF loaded";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
        EXPECT_THAT(e.what(), ::testing::HasSubstr("its blocks of 11778x1 samples (of 65529 "
                                                   "interleaved bands) need 3087202248 bytes"));
        EXPECT_THAT(e.what(), ::testing::HasSubstr("terrain.heightfield.maxBytes"));
    }
}

} // namespace
} // namespace terrain
