// Mipmap levels filtered on the CPU: GL's level sizes, area-weighted means (no texel dropped on
// an odd side), sRGB colour averaged as light, every pixel type.
#include "core/MipChain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace terrain::test {
namespace {

Image grey8(int width, int height, std::vector<std::uint8_t> values) {
    Image image(width, height, 1, PixelType::U8);
    std::copy(values.begin(), values.end(), image.u8().begin());
    return image;
}

TEST(MipChain, LevelsHalveEachSideRoundingDownToOneByOne) {
    const std::vector<Image> chain = detail::mipChainBelow(Image(37, 8, 3, PixelType::U8), false);
    const std::vector<std::pair<int, int>> expected{{18, 4}, {9, 2}, {4, 1}, {2, 1}, {1, 1}};
    ASSERT_EQ(chain.size(), expected.size());
    for (std::size_t i = 0; i < chain.size(); ++i) {
        EXPECT_EQ(chain[i].width(), expected[i].first) << "level " << i + 1;
        EXPECT_EQ(chain[i].height(), expected[i].second) << "level " << i + 1;
        EXPECT_EQ(chain[i].channels(), 3);
        EXPECT_EQ(chain[i].pixelType(), PixelType::U8);
    }
    EXPECT_TRUE(detail::mipChainBelow(Image(1, 1, 1, PixelType::U8), false).empty());
}

TEST(MipChain, AnEvenSideAveragesTwoByTwoBoxes) {
    // 4x2: the boxes {10, 20, 30, 40} and {0, 0, 0, 255}.
    const Image level = grey8(4, 2, {10, 20, 0, 0, 30, 40, 0, 255});
    const Image next = detail::nextMipLevel(level, false);
    ASSERT_EQ(next.width(), 2);
    ASSERT_EQ(next.height(), 1);
    EXPECT_EQ(next.u8()[0], 25);
    EXPECT_EQ(next.u8()[1], 64); // 63.75 rounded
}

TEST(MipChain, AnOddSideWeighsThreeTexelsSoNoColumnIsDropped) {
    // 3x1 -> 1x1: each texel a third. Rounding 3 down to 1 by 2x2 boxes would lose the 255.
    const Image next = detail::nextMipLevel(grey8(3, 1, {0, 0, 255}), false);
    ASSERT_EQ(next.width(), 1);
    EXPECT_EQ(next.u8()[0], 85);
    // 5 -> 2: the middle texel is shared half and half between the two.
    const Image five = detail::nextMipLevel(grey8(5, 1, {100, 100, 200, 0, 0}), false);
    ASSERT_EQ(five.width(), 2);
    EXPECT_EQ(five.u8()[0], 120); // (100 + 100 + 0.5 * 200) / 2.5
    EXPECT_EQ(five.u8()[1], 40);  // (0.5 * 200 + 0 + 0) / 2.5
}

TEST(MipChain, SrgbColourAveragesAsLightAndAlphaAsStored) {
    // Three white texels and one black: 0.75 of the light is sRGB 225, not the stored mean 191.
    Image level(2, 2, 4, PixelType::U8);
    const std::vector<std::uint8_t> texels{255, 255, 255, 255, 255, 255, 255, 255,
                                           255, 255, 255, 255, 0,   0,   0,   0};
    std::copy(texels.begin(), texels.end(), level.u8().begin());
    const Image srgb = detail::nextMipLevel(level, true);
    EXPECT_EQ(srgb.u8()[0], 225);
    EXPECT_EQ(srgb.u8()[2], 225);
    EXPECT_EQ(srgb.u8()[3], 191); // alpha: 191.25
    const Image linear = detail::nextMipLevel(level, false);
    EXPECT_EQ(linear.u8()[0], 191);
    // A uniform sRGB colour stays exactly itself through the decode and encode.
    Image flat(4, 4, 3, PixelType::U8);
    for (std::size_t i = 0; i < flat.u8().size(); ++i) {
        flat.u8()[i] = std::uint8_t(17 + 40 * (i % 3));
    }
    const Image flatNext = detail::nextMipLevel(flat, true);
    for (std::size_t i = 0; i < flatNext.u8().size(); ++i) {
        EXPECT_EQ(flatNext.u8()[i], std::uint8_t(17 + 40 * (i % 3))) << "byte " << i;
    }
}

TEST(MipChain, SixteenBitAndFloatLevelsKeepTheirTypeAndMean) {
    Image u16(2, 2, 1, PixelType::U16);
    const std::vector<std::uint16_t> words{0, 65535, 65535, 65535};
    std::copy(words.begin(), words.end(), u16.u16().begin());
    const Image u16Next = detail::nextMipLevel(u16, true); // sRGB applies to 8-bit only
    ASSERT_EQ(u16Next.pixelType(), PixelType::U16);
    EXPECT_EQ(u16Next.u16()[0], 49151); // 49151.25

    Image f32(2, 2, 2, PixelType::F32);
    const std::vector<float> values{-1.0f, 10.0f, 3.0f, 20.0f, 0.5f, 30.0f, 1.5f, 40.0f};
    std::copy(values.begin(), values.end(), f32.f32().begin());
    const Image f32Next = detail::nextMipLevel(f32, false);
    ASSERT_EQ(f32Next.pixelType(), PixelType::F32);
    EXPECT_FLOAT_EQ(f32Next.f32()[0], 1.0f);
    EXPECT_FLOAT_EQ(f32Next.f32()[1], 25.0f);
}

} // namespace
} // namespace terrain::test
