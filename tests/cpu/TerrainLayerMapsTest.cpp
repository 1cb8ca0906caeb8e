// The layered material's procedural detail maps: seamless, valid normals, each layer its own.
#include "core/TerrainLayerMaps.hpp"
#include "core/ProceduralTextures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace terrain::detail {
namespace {

constexpr int kSize = 64;

int at(const Image& image, int x, int y, int c) {
    return image
        .u8()[(std::size_t(y) * std::size_t(image.width()) + std::size_t(x)) * 4 + std::size_t(c)];
}

// Mean absolute difference of every channel between columns x0 and x1.
double columnStep(const Image& image, int x0, int x1) {
    double sum = 0.0;
    for (int y = 0; y < image.height(); ++y) {
        for (int c = 0; c < 4; ++c) {
            sum += std::abs(at(image, x0, y, c) - at(image, x1, y, c));
        }
    }
    return sum / (image.height() * 4);
}

TEST(TerrainLayerMapsTest, EachLayerTilesWithoutASeam) {
    for (const Image& map : proceduralTerrainLayerMaps(kSize)) {
        double interior = 0.0;
        for (int x = 1; x < kSize; ++x) {
            interior += columnStep(map, x - 1, x);
        }
        interior /= kSize - 1;
        // Across the wrap (last column to first) the map changes no more than between any two
        // neighbouring columns inside it; a map that did not tile jumps there.
        EXPECT_LT(columnStep(map, kSize - 1, 0), interior * 1.6 + 1.0);
        Image turned(kSize, kSize, 4, PixelType::U8);
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize; ++x) {
                for (int c = 0; c < 4; ++c) {
                    turned.u8()[(std::size_t(x) * kSize + std::size_t(y)) * 4 + std::size_t(c)] =
                        std::uint8_t(at(map, x, y, c));
                }
            }
        }
        double rows = 0.0;
        for (int x = 1; x < kSize; ++x) {
            rows += columnStep(turned, x - 1, x);
        }
        EXPECT_LT(columnStep(turned, kSize - 1, 0), rows / (kSize - 1) * 1.6 + 1.0);
    }
}

TEST(TerrainLayerMapsTest, NormalsAreUnitTiltsAndHeightsSpanTheRange) {
    const std::vector<Image> maps = proceduralTerrainLayerMaps(kSize);
    ASSERT_EQ(maps.size(), std::size_t(kTerrainLayerCount));
    for (std::size_t layer = 0; layer < maps.size(); ++layer) {
        const Image& map = maps[layer];
        EXPECT_EQ(map.channels(), 4);
        EXPECT_EQ(map.pixelType(), PixelType::U8);
        int lo = 255;
        int hi = 0;
        double tilt = 0.0;
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize; ++x) {
                const double nx = at(map, x, y, 0) / 127.5 - 1.0;
                const double ny = at(map, x, y, 1) / 127.5 - 1.0;
                EXPECT_LE(nx * nx + ny * ny, 1.0 + 0.02) << "layer " << layer;
                tilt += std::hypot(nx, ny);
                lo = std::min(lo, at(map, x, y, 3));
                hi = std::max(hi, at(map, x, y, 3));
            }
        }
        EXPECT_GT(hi - lo, 80) << "layer " << layer << ": its height decides transitions";
        EXPECT_GT(tilt / (kSize * kSize), 0.01) << "layer " << layer << " has no relief";
    }
    // Rock is the roughest layer, snow the smoothest.
    auto meanTilt = [&](TerrainLayer layer) {
        const Image& map = maps[std::size_t(layer)];
        double t = 0.0;
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize; ++x) {
                t += std::hypot(at(map, x, y, 0) / 127.5 - 1.0, at(map, x, y, 1) / 127.5 - 1.0);
            }
        }
        return t;
    };
    EXPECT_GT(meanTilt(TerrainLayer::Rock), meanTilt(TerrainLayer::Snow) * 2.0);
}

TEST(TerrainLayerMapsTest, SameOnEveryCall) {
    const std::vector<Image> a = proceduralTerrainLayerMaps(32);
    const std::vector<Image> b = proceduralTerrainLayerMaps(32);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_TRUE(std::equal(a[i].u8().begin(), a[i].u8().end(), b[i].u8().begin()));
    }
    EXPECT_EQ(terrainLayerFileName(2), "layer-rock.png");
}

} // namespace
} // namespace terrain::detail
