// The fragment normals' one-tap texture: each sample's central differences, whose bilinear
// interpolation is the central difference of the bilinear heights (what four taps of the heights
// gave), to within the texels' 16-bit rounding.
#include "core/HeightDifferences.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace terrain::test {
namespace {

// GL's bilinear filter with GL_CLAMP_TO_EDGE at texel-space position (u, v) (sample centres at
// the integers) of a w x h grid of `channels`-channel values, channel `c`.
template <class T>
double bilinear(const std::vector<T>& values, int w, int h, int channels, int c, double u,
                double v) {
    const int i0 = int(std::floor(v));
    const int j0 = int(std::floor(u));
    const double fu = u - j0;
    const double fv = v - i0;
    auto at = [&](int i, int j) {
        i = std::clamp(i, 0, h - 1);
        j = std::clamp(j, 0, w - 1);
        return double(values[(std::size_t(i) * std::size_t(w) + std::size_t(j)) * channels + c]);
    };
    const double top = at(i0, j0) * (1.0 - fu) + at(i0, j0 + 1) * fu;
    const double bottom = at(i0 + 1, j0) * (1.0 - fu) + at(i0 + 1, j0 + 1) * fu;
    return top * (1.0 - fv) + bottom * fv;
}

std::vector<std::int16_t> texelsOf(const detail::HeightDifferences& d) {
    return {d.texels.get(), d.texels.get() + d.count};
}

Heightfield randomField(int w, int h, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> height(-40.0f, 900.0f);
    std::vector<float> samples(std::size_t(w) * std::size_t(h));
    for (float& s : samples) {
        s = height(random);
    }
    return Heightfield::fromSamples(w, h, std::move(samples));
}

TEST(HeightDifferences, TheirBilinearTapIsTheFourTapCentralDifferenceEverywhere) {
    const int w = 37;
    const int h = 23;
    const Heightfield field = randomField(w, h, 7);
    const std::vector<float> heights(field.heights().begin(), field.heights().end());
    const detail::HeightDifferences d = detail::heightDifferences(field);
    const std::vector<std::int16_t> texels = texelsOf(d);
    ASSERT_EQ(texels.size(), heights.size() * 2);
    const double unit = d.scale / 32767.0;
    std::mt19937 random(11);
    // Over the whole field, borders included, where the clamp decides the outer neighbours.
    std::uniform_real_distribution<double> u(0.0, w - 1.0);
    std::uniform_real_distribution<double> v(0.0, h - 1.0);
    for (int k = 0; k < 2000; ++k) {
        const double gu = k < 4 ? (k % 2) * (w - 1.0) : u(random);
        const double gv = k < 4 ? (k / 2) * (h - 1.0) : v(random);
        const double alongX = bilinear(heights, w, h, 1, 0, gu - 1.0, gv) -
                              bilinear(heights, w, h, 1, 0, gu + 1.0, gv);
        const double alongZ = bilinear(heights, w, h, 1, 0, gu, gv - 1.0) -
                              bilinear(heights, w, h, 1, 0, gu, gv + 1.0);
        EXPECT_NEAR(bilinear(texels, w, h, 2, 0, gu, gv) * unit, alongX, unit)
            << "at (" << gu << ", " << gv << ")";
        EXPECT_NEAR(bilinear(texels, w, h, 2, 1, gu, gv) * unit, alongZ, unit)
            << "at (" << gu << ", " << gv << ")";
    }
}

TEST(HeightDifferences, TheScaleIsTheLargestDifferenceWhichTakesTheFullRange) {
    // Heights 0, 1, 4 along x: the differences (clamped) 0-1, 0-4, 1-4 = -1, -4, -3.
    const std::vector<float> samples{0.0f, 1.0f, 4.0f, 0.0f, 1.0f, 4.0f};
    const Heightfield field = Heightfield::fromSamples(3, 2, samples);
    const detail::HeightDifferences d = detail::heightDifferences(field);
    EXPECT_FLOAT_EQ(d.scale, 4.0f);
    const std::vector<std::int16_t> texels = texelsOf(d);
    ASSERT_EQ(texels.size(), 12u);
    const std::vector<std::int16_t> alongX{texels[0], texels[2], texels[4]};
    EXPECT_EQ(alongX, (std::vector<std::int16_t>{-8192, -32767, -24575}));
    for (std::size_t k = 1; k < texels.size(); k += 2) {
        EXPECT_EQ(texels[k], 0) << "rows are equal: no difference along z";
    }
}

TEST(HeightDifferences, AFlatFieldHasNoDifferencesAndScaleOne) {
    const Heightfield field = Heightfield::fromSamples(4, 4, std::vector<float>(16, 12.5f));
    const detail::HeightDifferences d = detail::heightDifferences(field);
    EXPECT_FLOAT_EQ(d.scale, 1.0f);
    const std::vector<std::int16_t> texels = texelsOf(d);
    EXPECT_EQ(texels.size(), 32u);
    EXPECT_TRUE(std::all_of(texels.begin(), texels.end(), [](std::int16_t t) { return t == 0; }));
}

} // namespace
} // namespace terrain::test
