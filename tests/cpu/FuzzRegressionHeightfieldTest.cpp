// Inputs the fuzzers of tests/fuzz found (docs/fuzzing.md); each input is also kept in
// tests/fuzz/corpus/<target>/ under the name given here.
#include <terrain/Heightfield.hpp>

#include <gtest/gtest.h>

#include <cmath>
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

} // namespace
} // namespace terrain
