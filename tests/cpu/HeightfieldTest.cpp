#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/Image.hpp>
#include <terrain/IslandGenerator.hpp>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace terrain {
namespace {

namespace fs = std::filesystem;

class HeightfieldTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("terrain-heightfield-test-" + std::to_string(::getpid()) + "-" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

// Expects fn() to throw terrain::Error whose message contains every given fragment.
template <typename Fn>
void expectError(Fn&& fn, std::initializer_list<std::string> fragments) {
    try {
        fn();
        ADD_FAILURE() << "no terrain::Error thrown";
    } catch (const Error& e) {
        const std::string message = e.what();
        for (const std::string& f : fragments) {
            EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
        }
    }
}

TEST_F(HeightfieldTest, EightBitPngUsesReferenceDefaults) {
    const int w = 5;
    const int h = 3;
    Image image(w, h, 1, PixelType::U8);
    auto px = image.u8();
    for (int k = 0; k < w * h; ++k) {
        px[std::size_t(k)] = std::uint8_t(k * 17);
    }
    image.save(dir / "u8.png");
    const Heightfield field = Heightfield::load(dir / "u8.png");
    ASSERT_EQ(field.width(), w);
    ASSERT_EQ(field.height(), h);
    EXPECT_EQ(field.sourceType(), PixelType::U8);
    EXPECT_FLOAT_EQ(field.spacing().x, 0.05f);
    EXPECT_FLOAT_EQ(field.verticalScale(), 5.0f / 255.0f);
    EXPECT_FLOAT_EQ(field.offset(), -2.4f);
    for (int i = 0; i < h; ++i) {
        for (int j = 0; j < w; ++j) {
            const float step = float((i * w + j) * 17);
            EXPECT_NEAR(field.sample(i, j), step * 5.0f / 255.0f - 2.4f, 1e-5f) << i << "," << j;
        }
    }
    EXPECT_NEAR(field.minHeight(), -2.4f, 1e-6f);
    EXPECT_NEAR(field.maxHeight(), float(14 * 17) * 5.0f / 255.0f - 2.4f, 1e-5f);
}

TEST_F(HeightfieldTest, RgbImageUsesTheFirstChannel) {
    Image image(4, 2, 3, PixelType::U8);
    auto px = image.u8();
    for (int k = 0; k < 8; ++k) {
        px[std::size_t(k) * 3 + 0] = std::uint8_t(255 - k * 30);
        px[std::size_t(k) * 3 + 1] = 7;
        px[std::size_t(k) * 3 + 2] = 200;
    }
    const Heightfield field = Heightfield::fromImage(image);
    for (int k = 0; k < 8; ++k) {
        EXPECT_NEAR(field.heights()[std::size_t(k)], float(255 - k * 30) * 5.0f / 255.0f - 2.4f,
                    1e-5f);
    }
}

TEST_F(HeightfieldTest, SixteenBitPngKeepsFullPrecision) {
    const int w = 3;
    const int h = 4;
    Image image(w, h, 1, PixelType::U16);
    auto px = image.u16();
    const std::uint16_t values[] = {0, 1, 2, 255, 256, 1000, 30000, 40001, 65533, 65534, 65535, 7};
    std::copy(std::begin(values), std::end(values), px.begin());
    image.save(dir / "u16.png");
    const Heightfield field = Heightfield::load(dir / "u16.png");
    EXPECT_EQ(field.sourceType(), PixelType::U16);
    for (int k = 0; k < w * h; ++k) {
        // One 16-bit step is 7.6e-5 world units: neighbouring steps must stay distinct.
        EXPECT_NEAR(field.heights()[std::size_t(k)], float(values[k]) * 5.0f / 65535.0f - 2.4f,
                    2e-6f);
    }
    EXPECT_GT(field.sample(0, 1), field.sample(0, 0));
    EXPECT_NEAR(field.maxHeight(), 2.6f, 1e-5f);
    EXPECT_NEAR(field.minHeight(), -2.4f, 1e-6f);
}

TEST_F(HeightfieldTest, FloatTiffAndExrKeepSourceUnits) {
    const int w = 6;
    const int h = 2;
    Image image(w, h, 1, PixelType::F32);
    auto px = image.f32();
    for (int k = 0; k < w * h; ++k) {
        px[std::size_t(k)] = -412.5f + float(k) * 1234.25f; // metres, below and above sea level
    }
    for (const char* name : {"f32.tif", "f32.exr"}) {
        image.save(dir / name);
        const Heightfield field = Heightfield::load(dir / name);
        EXPECT_EQ(field.sourceType(), PixelType::F32) << name;
        EXPECT_FLOAT_EQ(field.verticalScale(), 1.0f);
        EXPECT_FLOAT_EQ(field.offset(), 0.0f);
        for (int k = 0; k < w * h; ++k) {
            EXPECT_FLOAT_EQ(field.heights()[std::size_t(k)], px[std::size_t(k)]) << name;
        }
    }
}

TEST_F(HeightfieldTest, ExplicitScaleOffsetAndNormalisation) {
    const std::vector<float> samples = {10.0f, 20.0f, 30.0f, 50.0f};
    const Heightfield scaled = Heightfield::fromSamples(
        2, 2, samples, {.horizontalScale = 2.0f, .verticalScale = 0.5f, .offset = 1.0f});
    EXPECT_FLOAT_EQ(scaled.sample(1, 1), 26.0f);
    EXPECT_FLOAT_EQ(scaled.worldWidth(), 2.0f);
    const Heightfield zeroOffset = Heightfield::fromSamples(2, 2, samples, {.offset = 0.0f});
    EXPECT_FLOAT_EQ(zeroOffset.sample(0, 0), 10.0f);

    const Heightfield normalized = Heightfield::fromSamples(
        2, 2, samples, {.normalize = true, .normalizedLow = 0.0f, .normalizedHigh = 100.0f});
    EXPECT_FLOAT_EQ(normalized.minHeight(), 0.0f);
    EXPECT_FLOAT_EQ(normalized.maxHeight(), 100.0f);
    EXPECT_FLOAT_EQ(normalized.sample(0, 1), 25.0f);

    Image u8(2, 2, 1, PixelType::U8);
    std::fill(u8.u8().begin(), u8.u8().end(), std::uint8_t(100));
    u8.u8()[3] = 200;
    const Heightfield normalizedU8 = Heightfield::fromImage(u8, {.normalize = true});
    EXPECT_FLOAT_EQ(normalizedU8.minHeight(), -2.4f);
    EXPECT_NEAR(normalizedU8.maxHeight(), 2.6f, 1e-6f);
}

TEST_F(HeightfieldTest, ReferenceHeightmap) {
    const fs::path path = fs::path(TERRAIN_SEED_ASSETS_DIR) / "heightmap.bmp";
    if (!fs::exists(path)) {
        GTEST_SKIP() << path << " not present (a fresh clone has no ../shared)";
    }
    const Image image = Image::load(path);
    const Heightfield field = Heightfield::load(path);
    ASSERT_EQ(field.width(), 256);
    ASSERT_EQ(field.height(), 256);
    EXPECT_EQ(field.sourceType(), PixelType::U8);
    // Expected values come from the pixels themselves: first channel of each pixel.
    int lo = 255;
    int hi = 0;
    const auto px = image.u8();
    for (int k = 0; k < 256 * 256; ++k) {
        const int v = px[std::size_t(k) * std::size_t(image.channels())];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    EXPECT_LT(lo, hi);
    EXPECT_NEAR(field.minHeight(), float(lo) * 5.0f / 255.0f - 2.4f, 1e-5f);
    EXPECT_NEAR(field.maxHeight(), float(hi) * 5.0f / 255.0f - 2.4f, 1e-5f);
    EXPECT_NEAR(field.worldWidth(), 255 * 0.05f, 1e-4f);
    for (int i = 0; i < 256; i += 37) {
        for (int j = 0; j < 256; j += 41) {
            const int v =
                px[(std::size_t(i) * 256 + std::size_t(j)) * std::size_t(image.channels())];
            EXPECT_NEAR(field.sample(i, j), float(v) * 5.0f / 255.0f - 2.4f, 1e-5f);
        }
    }
}

TEST_F(HeightfieldTest, InfiniteSamplesNameTheFirstBadSample) {
    std::vector<float> samples(7 * 5, 1.0f);
    samples[2 * 7 + 3] = std::numeric_limits<float>::quiet_NaN(); // a hole, not an error
    samples[4 * 7 + 1] = std::numeric_limits<float>::infinity();
    expectError([&] { Heightfield::fromSamples(7, 5, samples, {}, "dem-tile"); },
                {"dem-tile", "row 4", "column 1", "infinite"});

    Image image(3, 2, 1, PixelType::F32);
    image.f32()[4] = -std::numeric_limits<float>::infinity();
    image.save(dir / "inf.exr");
    expectError([&] { Heightfield::load(dir / "inf.exr"); },
                {"inf.exr", "row 1", "column 1", "infinite"});
}

// A hole is filled with the mean of its valid neighbours; that mean must stay inside the range of
// the valid samples even where float arithmetic would not (a found by fuzzing: neighbours near
// FLT_MAX overflowed the sum, and (3a)/3 rounds past a).
TEST_F(HeightfieldTest, FilledHolesStayInsideTheValidRange) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const float value : {3.0e38f, -3.0e38f, 0.1f, 1.0f / 3.0f, 7.77777e-20f}) {
        std::vector<float> samples(5 * 5, value);
        for (const int k : {6, 7, 8, 11, 12, 13, 16, 17, 18}) {
            samples[std::size_t(k)] = nan; // a 3x3 hole: its centre is filled from filled ones
        }
        const Heightfield field = Heightfield::fromSamples(5, 5, samples, {}, "fill");
        ASSERT_EQ(field.holeCount(), 9u);
        EXPECT_EQ(field.minHeight(), value);
        EXPECT_EQ(field.maxHeight(), value);
        for (const float h : field.heights()) {
            EXPECT_EQ(h, value) << "a filled sample left the valid range " << value;
        }
    }
}

TEST_F(HeightfieldTest, TooSmallAndTooLargeAreErrors) {
    expectError([] { Heightfield::fromImage(Image(), {}, "blank"); }, {"blank", "0x0", "empty"});
    expectError([] { Heightfield::fromSamples(0, 0, std::span<const float>(), {}, "nothing"); },
                {"nothing", "empty"});
    Image one(1, 1, 1, PixelType::U8);
    one.save(dir / "one.png");
    expectError([&] { Heightfield::load(dir / "one.png"); }, {"one.png", "1x1", "at least 2"});
    expectError([] { Heightfield::fromImage(Image(1, 9, 1, PixelType::U16), {}, "thin"); },
                {"thin", "1x9"});
    expectError([] { Heightfield::fromImage(Image(9, 1, 1, PixelType::U16), {}, "flat"); },
                {"flat", "9x1"});
    expectError(
        [] {
            Heightfield::fromImage(Image(64, 64, 1, PixelType::U8), {.maxBytes = 64 * 64 * 4 - 1},
                                   "big");
        },
        {"big", "64x64", "limit", "maxBytes"});
    EXPECT_NO_THROW(
        Heightfield::fromImage(Image(64, 64, 1, PixelType::U8), {.maxBytes = 64 * 64 * 4}));
    // The default limit refuses a claimed 65536^2 field before allocating 16 GiB.
    expectError(
        [] { Heightfield::fromSamples(65536, 65536, std::span<const float>(), {}, "huge"); },
        {"huge", "limit"});
    expectError([] { Heightfield::fromSamples(3, 3, std::vector<float>(8), {}, "short"); },
                {"short", "8 samples", "9"});
}

TEST_F(HeightfieldTest, ScalesThatOverflowTheFloatRangeAreErrorsNotInfiniteHeights) {
    const std::vector<float> s = {0.0f, 1.0f, -3e37f, 2e38f};
    expectError([&] { Heightfield::fromSamples(2, 2, s, {.verticalScale = 10.0f}, "dem"); },
                {"dem", "verticalScale 10", "beyond the float range"});
    // Finite heights whose difference overflows would still make NaN normals.
    const std::vector<float> wide = {-3e38f, 0.0f, 0.0f, 3e38f};
    expectError([&] { Heightfield::fromSamples(2, 2, wide, {}, "wide"); },
                {"wide", "beyond the float range"});
    // A finite normalizing scale (3e8) whose product with the samples is not.
    const std::vector<float> big = {1e30f, 2e30f, 1e30f, 1e30f};
    expectError(
        [&] {
            Heightfield::fromSamples(
                2, 2, big, {.normalize = true, .normalizedLow = -1.0f, .normalizedHigh = 3e38f},
                "big");
        },
        {"big", "normalizedLow", "beyond the float range"});
    // Large but representable stays accepted, and exact.
    const Heightfield ok = Heightfield::fromSamples(2, 2, s, {.verticalScale = 1.0f});
    EXPECT_EQ(ok.maxHeight(), 2e38f);
    EXPECT_EQ(ok.minHeight(), -3e37f);
}

TEST_F(HeightfieldTest, InvalidDescNamesTheField) {
    const std::vector<float> s(4, 0.0f);
    expectError([&] { Heightfield::fromSamples(2, 2, s, {.horizontalScale = -1.0f}); },
                {"terrain.heightfield.horizontalScale"});
    expectError([&] { Heightfield::fromSamples(2, 2, s, {.verticalScale = -0.5f}); },
                {"terrain.heightfield.verticalScale"});
    expectError(
        [&] {
            Heightfield::fromSamples(2, 2, s, {.offset = std::numeric_limits<float>::quiet_NaN()});
        },
        {"terrain.heightfield.offset"});
    expectError(
        [&] {
            Heightfield::fromSamples(
                2, 2, s, {.normalize = true, .normalizedLow = 3.0f, .normalizedHigh = 3.0f});
        },
        {"terrain.heightfield.normalizedHigh"});
}

TEST_F(HeightfieldTest, NonSquareOddSizeMapping) {
    const int w = 7;
    const int h = 4;
    std::vector<float> samples(std::size_t(w * h));
    for (int k = 0; k < w * h; ++k) {
        samples[std::size_t(k)] = float(k % 5) - 1.5f;
    }
    const Heightfield field = Heightfield::fromSamples(w, h, samples, {.horizontalScale = 0.25f});
    EXPECT_EQ(field.width(), 7);
    EXPECT_EQ(field.height(), 4);
    EXPECT_FLOAT_EQ(field.worldWidth(), 1.5f);
    EXPECT_FLOAT_EQ(field.worldDepth(), 0.75f);
    EXPECT_EQ(field.worldMax(), glm::vec3(1.5f, 2.5f, 0.75f));
    EXPECT_EQ(field.worldMin(), glm::vec3(0.0f, -1.5f, 0.0f));
    // Row i is z, column j is x; sample(i, j) is element i * width + j.
    EXPECT_EQ(field.position(3, 5), glm::vec3(1.25f, samples[3 * 7 + 5], 0.75f));
    EXPECT_EQ(field.uv(3, 5), glm::vec2(5.0f / 6.0f, 1.0f));
    EXPECT_EQ(field.uv(0, 0), glm::vec2(0.0f, 0.0f));
}

TEST_F(HeightfieldTest, BilinearHeightIsExactOnBilinearSurfaces) {
    // f(x, z) = 1 + 0.5x - 2z + 0.75xz is reproduced exactly by bilinear interpolation.
    auto f = [](float x, float z) { return 1.0f + 0.5f * x - 2.0f * z + 0.75f * x * z; };
    const int w = 9;
    const int h = 6;
    const float s = 0.5f;
    std::vector<float> samples(std::size_t(w * h));
    for (int i = 0; i < h; ++i) {
        for (int j = 0; j < w; ++j) {
            samples[std::size_t(i * w + j)] = f(float(j) * s, float(i) * s);
        }
    }
    const Heightfield field = Heightfield::fromSamples(w, h, samples, {.horizontalScale = s});
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> ux(0.0f, field.worldWidth());
    std::uniform_real_distribution<float> uz(0.0f, field.worldDepth());
    for (int n = 0; n < 200; ++n) {
        const float x = ux(rng);
        const float z = uz(rng);
        EXPECT_NEAR(field.heightAt(x, z), f(x, z), 1e-4f) << x << "," << z;
    }
    EXPECT_FLOAT_EQ(field.heightAt(2.0f, 1.5f), field.sample(3, 4));
    // Outside the field the query clamps to the nearest border point.
    EXPECT_NEAR(field.heightAt(-3.0f, 1.25f), f(0.0f, 1.25f), 1e-5f);
    EXPECT_NEAR(field.heightAt(100.0f, 100.0f), f(field.worldWidth(), field.worldDepth()), 1e-5f);
    EXPECT_NEAR(field.heightAt(1.75f, -1.0f), f(1.75f, 0.0f), 1e-5f);
    EXPECT_TRUE(std::isfinite(field.heightAt(std::numeric_limits<float>::quiet_NaN(), 0.0f)));
}

TEST_F(HeightfieldTest, NormalsOfATiltedPlane) {
    // y = 0.3x - 0.6z: the normal is normalize(-0.3, 1, 0.6) everywhere, borders included.
    const int w = 8;
    const int h = 5;
    const float s = 0.2f;
    std::vector<float> samples(std::size_t(w * h));
    for (int i = 0; i < h; ++i) {
        for (int j = 0; j < w; ++j) {
            samples[std::size_t(i * w + j)] = 0.3f * float(j) * s - 0.6f * float(i) * s;
        }
    }
    const Heightfield field = Heightfield::fromSamples(w, h, samples, {.horizontalScale = s});
    const glm::vec3 expected = glm::normalize(glm::vec3(-0.3f, 1.0f, 0.6f));
    for (int i = 0; i < h; ++i) {
        for (int j = 0; j < w; ++j) {
            const glm::vec3 n = field.normal(i, j);
            EXPECT_NEAR(n.x, expected.x, 1e-5f);
            EXPECT_NEAR(n.y, expected.y, 1e-5f);
            EXPECT_NEAR(n.z, expected.z, 1e-5f);
        }
    }
    const glm::vec3 q = field.normalAt(0.77f, 0.31f);
    EXPECT_NEAR(q.x, expected.x, 1e-5f);
    EXPECT_NEAR(q.z, expected.z, 1e-5f);
    const glm::vec3 outside = field.normalAt(-5.0f, 50.0f);
    EXPECT_NEAR(outside.y, expected.y, 1e-5f);
}

TEST_F(HeightfieldTest, GeneratedIslandMatchesTheReferenceExtents) {
    const Heightfield island = generateIsland();
    EXPECT_EQ(island.width(), 257);
    EXPECT_EQ(island.height(), 257);
    EXPECT_NEAR(island.spacing().x, 0.05f, 1e-7f);
    EXPECT_NEAR(island.worldWidth(), 12.8f, 1e-4f);
    EXPECT_FLOAT_EQ(island.minHeight(), -2.4f);
    EXPECT_FLOAT_EQ(island.maxHeight(), 2.6f);
    // An island: the border is sea floor, some land is above the water level (-1.0), and a good
    // part of the field is under water.
    int under = 0;
    for (float h : island.heights()) {
        under += h < -1.0f ? 1 : 0;
    }
    const double underShare = double(under) / double(island.heights().size());
    EXPECT_GT(underShare, 0.2);
    EXPECT_LT(underShare, 0.8);
    for (int k = 0; k < 257; ++k) {
        EXPECT_LT(island.sample(0, k), -1.0f);
        EXPECT_LT(island.sample(256, k), -1.0f);
        EXPECT_LT(island.sample(k, 0), -1.0f);
    }
    EXPECT_GT(island.heightAt(6.4f, 6.4f), -1.0f);
}

TEST_F(HeightfieldTest, GeneratedIslandIsSeededAndThreadIndependent) {
    const IslandDesc desc{.seed = 42, .width = 97, .height = 61, .threads = 1};
    const Heightfield a = generateIsland(desc);
    IslandDesc parallel = desc;
    parallel.threads = 4;
    const Heightfield b = generateIsland(parallel);
    ASSERT_EQ(a.heights().size(), b.heights().size());
    EXPECT_TRUE(std::equal(a.heights().begin(), a.heights().end(), b.heights().begin()));
    IslandDesc other = desc;
    other.seed = 43;
    const Heightfield c = generateIsland(other);
    EXPECT_FALSE(std::equal(a.heights().begin(), a.heights().end(), c.heights().begin()));
    EXPECT_EQ(a.width(), 97);
    EXPECT_EQ(a.height(), 61);
    EXPECT_THROW(generateIsland({.width = 1}), Error);
    expectError([] { generateIsland({.ridgeWeight = 2.0f}); }, {"terrain.island.ridgeWeight"});
}

} // namespace
} // namespace terrain
