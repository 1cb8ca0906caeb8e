// A streamed field's ground queries (camera collision, rain) read the finest tile in memory.
#include "core/TileHeightQuery.hpp"
#include "core/CoarseHeightfield.hpp"

#include <terrain/HeightTileCache.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace terrain::test {
namespace {

constexpr int kQueryTile = 16;
constexpr int kSize = 129; // levels 0..3, 8 x 8 tiles at level 0

// Bumpy enough that every level differs from the next, in a world frame of its own.
std::shared_ptr<const Heightfield> bumpyField(bool withHole = false) {
    std::vector<float> s(std::size_t(kSize) * kSize);
    for (int i = 0; i < kSize; ++i) {
        for (int j = 0; j < kSize; ++j) {
            s[std::size_t(i) * kSize + std::size_t(j)] =
                40.0f * std::sin(float(j) * 0.37f) * std::cos(float(i) * 0.23f) + float(i + j);
        }
    }
    if (withHole) {
        s[std::size_t(40) * kSize + 50] = NAN;
    }
    return std::make_shared<Heightfield>(Heightfield::fromWorldGrid(
        kSize, kSize, std::move(s), {2.0f, 3.0f}, {-100.0f, 50.0f}, std::nullopt, "bumpy"));
}

// Asks for every level-0 tile and waits for them.
void loadFinest(HeightTileCache& cache) {
    const HeightTileSourceInfo& info = cache.source().info();
    for (int z = 0; z < info.tilesZ(0); ++z) {
        for (int x = 0; x < info.tilesX(0); ++x) {
            cache.request({0, x, z}, 0.0f);
        }
    }
    cache.waitIdle();
}

TEST(TileHeightQuery, WithTheFinestTilesInItIsTheFieldsOwnHeight) {
    const auto field = bumpyField();
    HeightTileCache cache(HeightTileSource::fromHeightfield(field, kQueryTile),
                          {.residentLevels = 1});
    const Heightfield coarse = detail::coarseHeightfield(cache, 1);
    loadFinest(cache);
    // Points inside, on sample lines, on tile edges and corners, at the far border and beyond
    // it (clamped, as Heightfield::heightAt is).
    const std::vector<std::pair<float, float>> points = {{-100.0f, 50.0f},
                                                         {-37.3f, 171.9f},
                                                         {-100.0f + 2.0f * 16, 50.0f + 3.0f * 48},
                                                         {-100.0f + 2.0f * 128, 50.0f + 3.0f * 128},
                                                         {-99.1f, 433.0f},
                                                         {-500.0f, -20.0f},
                                                         {400.0f, 1000.0f},
                                                         {61.7f, 222.2f}};
    for (const auto& [x, z] : points) {
        EXPECT_NEAR(detail::heightFromTiles(cache, coarse, x, z), field->heightAt(x, z), 1e-3f)
            << "at (" << x << ", " << z << ")";
    }
}

TEST(TileHeightQuery, BeforeTheFinestTilesArriveItIsTheirAncestorsHeight) {
    const auto field = bumpyField();
    HeightTileCache cache(HeightTileSource::fromHeightfield(field, kQueryTile),
                          {.residentLevels = 1});
    const Heightfield coarse = detail::coarseHeightfield(cache, 1);
    // Only the top tile (level 3, every 8th sample) is in memory: between its grid points the
    // bumps are gone, so the query differs from the field's own height...
    const float x = -100.0f + 2.0f * 37.0f;
    const float z = 50.0f + 3.0f * 61.0f;
    const float before = detail::heightFromTiles(cache, coarse, x, z);
    EXPECT_GT(std::abs(before - field->heightAt(x, z)), 1.0f);
    EXPECT_NEAR(before, coarse.heightAt(x, z), 1e-3f); // the coarse copy is that level's grid
    // ...and once that point's level-0 tile is read, it is the field's.
    cache.request({0, 37 / kQueryTile, 61 / kQueryTile}, 0.0f);
    cache.waitIdle();
    EXPECT_NEAR(detail::heightFromTiles(cache, coarse, x, z), field->heightAt(x, z), 1e-3f);
}

TEST(TileHeightQuery, OverAHoleInTheTileTheCoarseCopyAnswers) {
    const auto field = bumpyField(/*withHole=*/true);
    HeightTileCache cache(HeightTileSource::fromHeightfield(field, kQueryTile),
                          {.residentLevels = 1});
    const Heightfield coarse = detail::coarseHeightfield(cache, 1);
    loadFinest(cache);
    const float x = -100.0f + 2.0f * 50.0f;
    const float z = 50.0f + 3.0f * 40.0f;
    const float h = detail::heightFromTiles(cache, coarse, x, z);
    EXPECT_FALSE(std::isnan(h));
    EXPECT_FLOAT_EQ(h, coarse.heightAt(x, z));
    // A neighbouring sample is itself.
    EXPECT_NEAR(detail::heightFromTiles(cache, coarse, x + 4.0f, z), field->heightAt(x + 4.0f, z),
                1e-3f);
}

} // namespace
} // namespace terrain::test
