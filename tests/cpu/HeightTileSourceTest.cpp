// Height tiles at levels of detail: from a heightfield in memory, from GeoTIFFs the test writes
// (level 0 the samples themselves, coarser levels from the file's overviews), and from the
// procedural island; shared edges, clamped borders, holes, bad input, threads.
#include "BadInputSupport.hpp"
#include "support/GdalRaster.hpp"

#include <terrain/Error.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace terrain::test {
namespace {

constexpr int kSourceTile = 32;

// 300 x 200 samples of a smooth hill with a few holes, as samples and as the field they give.
std::vector<float> holedHill() {
    std::vector<float> s = hillSamples(300, 200, 10.0f, 400.0f);
    for (int k : {0, 301, 12345, 30000, 59999}) {
        s[std::size_t(k)] = std::nanf("");
    }
    return s;
}

// The source sample a tile sample stands for (HeightTileSource.hpp), clamped into the field.
std::pair<int, int> sampleOf(const HeightTileSourceInfo& info, const HeightTileKey& key, int a,
                             int b) {
    const int step = HeightTileSourceInfo::step(key.level);
    const int column = std::clamp((key.x * info.tileSize + a - 1) * step, 0, info.width - 1);
    const int row = std::clamp((key.z * info.tileSize + b - 1) * step, 0, info.height - 1);
    return {column, row};
}

// Every tile of every level of `source`.
std::vector<HeightTileKey> everyTile(const HeightTileSourceInfo& info) {
    std::vector<HeightTileKey> keys;
    for (int level = 0; level < info.levels; ++level) {
        for (int z = 0; z < info.tilesZ(level); ++z) {
            for (int x = 0; x < info.tilesX(level); ++x) {
                keys.push_back({level, x, z});
            }
        }
    }
    return keys;
}

void expectSameHeight(float expected, float actual, const std::string& where) {
    if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(actual)) << where;
    } else {
        EXPECT_EQ(expected, actual) << where;
    }
}

TEST(HeightTileSource, TilingCoversTheFieldWithOneTopTile) {
    const auto field = std::make_shared<Heightfield>(
        Heightfield::fromSamples(300, 200, holedHill(), {.horizontalScale = 2.0f}));
    const auto source = HeightTileSource::fromHeightfield(field, kSourceTile);
    const HeightTileSourceInfo& info = source->info();
    EXPECT_EQ(info.width, 300);
    EXPECT_EQ(info.height, 200);
    EXPECT_EQ(info.tileSize, kSourceTile);
    // 299 quads across: 32, 64, 128, 256 are too few, 512 covers them.
    EXPECT_EQ(info.levels, 5);
    EXPECT_EQ(info.tilesX(0), 10); // ceil(299 / 32)
    EXPECT_EQ(info.tilesZ(0), 7);  // ceil(199 / 32)
    EXPECT_EQ(info.tilesX(4), 1);
    EXPECT_EQ(info.tilesZ(4), 1);
    EXPECT_EQ(info.spacing, glm::vec2(2.0f));
    EXPECT_EQ(info.minHeight, field->minHeight());
    EXPECT_EQ(info.maxHeight, field->maxHeight());
    const HeightTile top = source->read({4, 0, 0});
    EXPECT_EQ(top.samples, kSourceTile + 3);
    EXPECT_EQ(top.heights.size(), std::size_t(35 * 35));
}

TEST(HeightTileSource, HeightfieldTilesHoldItsSamplesAtTheirGridPoints) {
    const std::vector<float> samples = holedHill();
    const auto field = std::make_shared<Heightfield>(Heightfield::fromSamples(300, 200, samples));
    const auto source = HeightTileSource::fromHeightfield(field, kSourceTile);
    const HeightTileSourceInfo& info = source->info();
    for (const HeightTileKey& key : everyTile(info)) {
        const HeightTile tile = source->read(key);
        float low = 1e30f;
        float high = -1e30f;
        for (int b = 0; b < tile.samples; ++b) {
            for (int a = 0; a < tile.samples; ++a) {
                const auto [j, i] = sampleOf(info, key, a, b);
                const float expected = samples[std::size_t(i) * 300 + std::size_t(j)];
                expectSameHeight(expected, tile.at(a, b),
                                 "tile " + std::to_string(key.level) + "/" + std::to_string(key.x) +
                                     "/" + std::to_string(key.z) + " sample " + std::to_string(a) +
                                     "," + std::to_string(b));
                if (!std::isnan(expected) && a >= 1 && b >= 1 && a <= kSourceTile + 1 &&
                    b <= kSourceTile + 1) {
                    low = std::min(low, expected);
                    high = std::max(high, expected);
                }
            }
        }
        EXPECT_EQ(tile.minHeight, low);
        EXPECT_EQ(tile.maxHeight, high);
    }
    // The holes at (0, 0) and (1, 1) are in tile 0/0/0 at samples (1, 1) and (2, 2).
    const HeightTile corner = source->read({0, 0, 0});
    EXPECT_TRUE(std::isnan(corner.at(1, 1)));
    EXPECT_TRUE(std::isnan(corner.at(2, 2)));
    EXPECT_GE(corner.holes, 2u);
}

TEST(HeightTileSource, NeighboursShareTheirEdgesAndParentsEveryOtherPoint) {
    const auto field = std::make_shared<Heightfield>(
        Heightfield::fromSamples(300, 200, hillSamples(300, 200, 0.0f, 50.0f)));
    const auto source = HeightTileSource::fromHeightfield(field, kSourceTile);
    const HeightTile a = source->read({1, 0, 0});
    const HeightTile east = source->read({1, 1, 0});
    const HeightTile south = source->read({1, 0, 1});
    const HeightTile parent = source->read({2, 0, 0});
    for (int k = 0; k < a.samples; ++k) {
        // a's last grid point column (tileSize + 1) is east's first (1), and the aprons overlap.
        EXPECT_EQ(a.at(kSourceTile + 1, k), east.at(1, k));
        EXPECT_EQ(a.at(kSourceTile + 2, k), east.at(2, k));
        EXPECT_EQ(a.at(kSourceTile, k), east.at(0, k));
        EXPECT_EQ(a.at(k, kSourceTile + 1), south.at(k, 1));
    }
    // Grid point g of level 1 is grid point g / 2 of level 2 when g is even.
    for (int b = 1; b <= kSourceTile + 1; b += 2) {
        for (int c = 1; c <= kSourceTile + 1; c += 2) {
            EXPECT_EQ(a.at(c, b), parent.at(1 + (c - 1) / 2, 1 + (b - 1) / 2));
        }
    }
}

TEST(HeightTileSource, KeysOutsideTheTilingAndBadTileSizesAreErrors) {
    const auto field = std::make_shared<Heightfield>(
        Heightfield::fromSamples(300, 200, hillSamples(300, 200, 0.0f, 50.0f)));
    const auto source = HeightTileSource::fromHeightfield(field, kSourceTile);
    for (const HeightTileKey key :
         {HeightTileKey{5, 0, 0}, HeightTileKey{0, 10, 0}, HeightTileKey{0, 0, 7},
          HeightTileKey{-1, 0, 0}, HeightTileKey{0, -1, 0}}) {
        try {
            (void)source->read(key);
            ADD_FAILURE() << "read a tile outside the tiling";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("is outside its 5 levels"), std::string::npos)
                << e.what();
        }
    }
    for (int size : {8, 48, 2048, -32}) {
        try {
            (void)HeightTileSource::fromHeightfield(field, size);
            ADD_FAILURE() << "accepted tile size " << size;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("tile size " + std::to_string(size) +
                                                 " is not a power of two in 16..1024"),
                      std::string::npos)
                << e.what();
        }
    }
}

// A tiled, deflated GeoTIFF with overviews, as terrain-make-dem writes: 90 m pixels, nodata.
RasterSpec tiledDem(std::vector<float> samples) {
    RasterSpec spec;
    spec.width = 300;
    spec.height = 200;
    spec.samples = std::move(samples);
    spec.geotransform = {500000.0, 90.0, 0.0, 4200000.0, 0.0, -90.0};
    spec.nodata = -9999.0;
    spec.creationOptions = {"TILED=YES", "BLOCKXSIZE=64", "BLOCKYSIZE=64", "COMPRESS=DEFLATE"};
    spec.overviews = {2, 4, 8};
    for (float& v : spec.samples) {
        v = std::isnan(v) ? -9999.0f : v;
    }
    return spec;
}

TEST(HeightTileSource, GeoTiffLevelZeroTilesAreItsSamples) {
    const ScratchDir dir;
    writeRaster(dir / "dem.tif", tiledDem(holedHill()));
    const Heightfield field = Heightfield::load(dir / "dem.tif");
    const auto source = HeightTileSource::open(dir / "dem.tif", {}, kSourceTile);
    const HeightTileSourceInfo& info = source->info();
    EXPECT_EQ(info.spacing, field.spacing());
    EXPECT_EQ(info.origin, field.origin());
    ASSERT_TRUE(info.georeference.has_value());
    EXPECT_EQ(info.georeference->gridEpsg, 32632);
    for (int z = 0; z < info.tilesZ(0); ++z) {
        for (int x = 0; x < info.tilesX(0); ++x) {
            const HeightTile tile = source->read({0, x, z});
            for (int b = 0; b < tile.samples; ++b) {
                for (int a = 0; a < tile.samples; ++a) {
                    const auto [j, i] = sampleOf(info, tile.key, a, b);
                    expectSameHeight(field.isHole(i, j) ? std::nanf("") : field.sample(i, j),
                                     tile.at(a, b),
                                     "sample " + std::to_string(j) + "," + std::to_string(i));
                }
            }
        }
    }
}

TEST(HeightTileSource, GeoTiffCoarseLevelsInterpolateItsOverviewsAtTheGridPoints) {
    // A plane: averaging keeps it, so an overview read at the right place gives the plane's
    // height at each grid point exactly, and half a pixel off shows as a slope's worth of error.
    std::vector<float> plane(300 * 200);
    for (int i = 0; i < 200; ++i) {
        for (int j = 0; j < 300; ++j) {
            plane[std::size_t(i) * 300 + std::size_t(j)] =
                100.0f + 0.5f * float(j) + 0.25f * float(i);
        }
    }
    const ScratchDir dir;
    writeRaster(dir / "plane.tif", tiledDem(plane));
    const auto source = HeightTileSource::open(dir / "plane.tif", {}, kSourceTile);
    const HeightTileSourceInfo& info = source->info();
    for (int level = 1; level <= 2; ++level) {
        const int step = HeightTileSourceInfo::step(level);
        for (int z = 0; z < info.tilesZ(level); ++z) {
            for (int x = 0; x < info.tilesX(level); ++x) {
                const HeightTile tile = source->read({level, x, z});
                for (int b = 0; b < tile.samples; ++b) {
                    for (int a = 0; a < tile.samples; ++a) {
                        const auto [j, i] = sampleOf(info, tile.key, a, b);
                        // Away from the border, where the clamped overview is not the plane.
                        if (j < step || i < step || j > 299 - step || i > 199 - step) {
                            continue;
                        }
                        EXPECT_NEAR(tile.at(a, b), 100.0f + 0.5f * float(j) + 0.25f * float(i),
                                    1e-3f)
                            << "level " << level << " sample " << j << "," << i;
                    }
                }
            }
        }
    }
}

TEST(HeightTileSource, GeoTiffCoarseLevelsReadTheOverviewsNotTheSamples) {
    const ScratchDir dir;
    writeRaster(dir / "dem.tif", tiledDem(hillSamples(300, 200, 0.0f, 50.0f)));
    fillOverview(dir / "dem.tif", 0, 777.0f); // the factor-2 overview
    const auto source = HeightTileSource::open(dir / "dem.tif", {}, kSourceTile);
    const HeightTile level1 = source->read({1, 1, 1});
    EXPECT_EQ(level1.minHeight, 777.0f);
    EXPECT_EQ(level1.maxHeight, 777.0f);
    const HeightTile level0 = source->read({0, 1, 1});
    EXPECT_LE(level0.maxHeight, 50.0f);
}

TEST(HeightTileSource, AFileIsNotReadWholeToEstimateItsRange) {
    const ScratchDir dir;
    RasterSpec spec = tiledDem(hillSamples(300, 200, 5.0f, 50.0f));
    writeRaster(dir / "overviews.tif", spec);
    spec.overviews.clear();
    writeRaster(dir / "plain.tif", spec);
    // With overviews the top tile is cheap: read for an estimate within the true range.
    const auto cheap = HeightTileSource::open(dir / "overviews.tif", {}, kSourceTile);
    EXPECT_TRUE(cheap->info().heightRangeKnown);
    EXPECT_GE(cheap->info().minHeight, 5.0f);
    EXPECT_LE(cheap->info().maxHeight, 50.0f);
    EXPECT_GT(cheap->info().maxHeight, 40.0f);
    // Without, the top tile of 300 x 200 samples at a step of 16 would read all of them.
    const auto plain = HeightTileSource::open(dir / "plain.tif", {}, kSourceTile);
    EXPECT_FALSE(plain->info().heightRangeKnown);
    // Its tiles still read, every 16th sample of the full resolution.
    const HeightTile top = plain->read({4, 0, 0});
    EXPECT_GT(top.maxHeight, 40.0f);
    EXPECT_LE(top.maxHeight, 50.0f);
}

TEST(HeightTileSource, ReadsFromSeveralThreadsAtOnceGiveTheSameTiles) {
    const ScratchDir dir;
    writeRaster(dir / "dem.tif", tiledDem(holedHill()));
    const auto source = HeightTileSource::open(dir / "dem.tif", {}, kSourceTile);
    const std::vector<HeightTileKey> keys = everyTile(source->info());
    std::vector<HeightTile> alone;
    for (const HeightTileKey& key : keys) {
        alone.push_back(source->read(key));
    }
    std::vector<HeightTile> together(keys.size());
    {
        std::vector<std::jthread> threads;
        for (int t = 0; t < 4; ++t) {
            threads.emplace_back([&, t] {
                for (std::size_t k = std::size_t(t); k < keys.size(); k += 4) {
                    together[k] = source->read(keys[k]);
                }
            });
        }
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
        ASSERT_EQ(alone[k].heights.size(), together[k].heights.size());
        for (std::size_t s = 0; s < alone[k].heights.size(); ++s) {
            expectSameHeight(alone[k].heights[s], together[k].heights[s],
                             "tile " + std::to_string(k));
        }
    }
}

TEST(HeightTileSource, FileErrorsNameTheFile) {
    const ScratchDir dir;
    writeRaster(dir / "dem.tif", tiledDem(holedHill()));
    try {
        (void)HeightTileSource::open(dir / "dem.tif", {.normalize = true}, kSourceTile);
        ADD_FAILURE() << "normalised a streamed raster";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("terrain.heightfield.normalize"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("dem.tif"), std::string::npos);
    }
    EXPECT_THROW((void)HeightTileSource::open(dir / "missing.tif"), Error);
}

TEST(HeightTileSource, AFileTruncatedUnderAnOpenSourceFailsItsReadsNamingTheFile) {
    const ScratchDir dir;
    RasterSpec spec = tiledDem(hillSamples(300, 200, 0.0f, 50.0f));
    writeRaster(dir / "dem.tif", spec);
    const auto source = HeightTileSource::open(dir / "dem.tif", {}, kSourceTile);
    // The full-resolution tiles come first in the file, its overviews after them: cutting it to
    // a tenth leaves the header (read already) and loses most tiles.
    std::filesystem::resize_file(dir / "dem.tif", std::filesystem::file_size(dir / "dem.tif") / 10);
    int failures = 0;
    for (int z = 0; z < source->info().tilesZ(0); ++z) {
        for (int x = 0; x < source->info().tilesX(0); ++x) {
            try {
                (void)source->read({0, x, z});
            } catch (const Error& e) {
                ++failures;
                EXPECT_NE(std::string(e.what()).find("dem.tif"), std::string::npos) << e.what();
            }
        }
    }
    EXPECT_GT(failures, 0);
}

TEST(HeightTileSource, IslandTilesAreTheGeneratedIslandsShape) {
    const IslandDesc desc{.seed = 3, .width = 257};
    const Heightfield field = generateIsland(desc);
    const auto source = HeightTileSource::island(desc, kSourceTile);
    EXPECT_EQ(source->info().width, 257);
    EXPECT_EQ(source->info().spacing, field.spacing());
    // The same shape up to the normalisation: tile heights are a * field + b, with a and b from
    // the island's lowest and highest samples.
    const HeightTile tile = source->read({0, 3, 3});
    const HeightTileSourceInfo& info = source->info();
    std::vector<std::pair<float, float>> pairs;
    for (int b = 0; b < tile.samples; ++b) {
        for (int a = 0; a < tile.samples; ++a) {
            const auto [j, i] = sampleOf(info, tile.key, a, b);
            pairs.emplace_back(field.sample(i, j), tile.at(a, b));
        }
    }
    const auto [lo, hi] = std::minmax_element(pairs.begin(), pairs.end());
    ASSERT_GT(hi->first - lo->first, 0.1f);
    const float scale = (hi->second - lo->second) / (hi->first - lo->first);
    for (const auto& [f, t] : pairs) {
        EXPECT_NEAR(t, lo->second + (f - lo->first) * scale, 1e-4f);
    }
    // Sizes generateIsland refuses are only tiles here.
    const auto big = HeightTileSource::island({.width = 100001}, 128);
    EXPECT_EQ(big->info().levels, 11);
    const HeightTile far = big->read({0, 390, 390});
    EXPECT_EQ(far.holes, 0u);
}

} // namespace
} // namespace terrain::test
