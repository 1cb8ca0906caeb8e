// Inputs the fuzzers of tests/fuzz found (docs/fuzzing.md); each input is also kept in
// tests/fuzz/corpus/<target>/ under the name given here.
#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Image.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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

} // namespace
} // namespace terrain
