// Tiled export from a HeightTileSource, for rasters bigger than memory: each tile reads the
// window of the source level its grid needs. Its finest tiles are the in-memory export's byte for
// byte, coarse tiles read overviews, neighbours still share their edges exactly, every level
// stays within its announced error, and shards add up to one run.
#include "TileTestSupport.hpp"

#include <terrain/Error.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/TileExport.hpp>

#include "export/FieldFrame.hpp"
#include "export/TileGrid.hpp"
#include "export/TileMesher.hpp"
#include "export/TilePyramid.hpp"
#include "export/TileScheme.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>

namespace terrain::test {
namespace {

TEST(TileExportFromSource, TheFinestTilesAreTheInMemoryExportsByteForByte) {
    ScratchDir scratch;
    const auto field = std::make_shared<const Heightfield>(
        Heightfield::load(writeHillDem(scratch, {.holes = false, .tiled = true})));
    const auto source = HeightTileSource::fromHeightfield(field);
    for (const auto format :
         {TileExportDesc::Format::ThreeDTiles, TileExportDesc::Format::QuantizedMesh}) {
        const bool quantized = format == TileExportDesc::Format::QuantizedMesh;
        TileExportDesc desc;
        desc.format = format;
        desc.threads = 2;
        const fs::path memory = scratch / (quantized ? "qm-memory" : "3d-memory");
        const fs::path streamed = scratch / (quantized ? "qm-streamed" : "3d-streamed");
        const TileExportStats inMemory = exportTiles(memory, *field, desc);
        const TileExportStats fromSource = exportTiles(streamed, *source, desc);
        EXPECT_TRUE(fromSource.wroteIndex);
        EXPECT_EQ(fromSource.tiles, inMemory.tiles);
        EXPECT_EQ(fromSource.finestLevel, inMemory.finestLevel);
        EXPECT_EQ(inMemory.holeSamples, std::optional<std::size_t>(0));
        EXPECT_FALSE(fromSource.holeSamples.has_value()) << "a source's holes are not counted";
        // The finest level reads full resolution through the same arithmetic.
        const std::string finest = std::to_string(inMemory.finestLevel);
        const fs::path prefix = quantized ? fs::path(finest) : fs::path("tiles") / finest;
        const auto a = filesUnder(memory / prefix);
        const auto b = filesUnder(streamed / prefix);
        EXPECT_GT(a.size(), 3u);
        EXPECT_TRUE(a == b) << "level " << finest << " differs";
        EXPECT_DOUBLE_EQ(fromSource.measuredError.back(), inMemory.measuredError.back());
    }
}

TEST(TileExportFromSource, ARasterOverTheMemoryLimitExportsWithinEveryLevelsAnnouncedError) {
    ScratchDir scratch;
    const fs::path dem = writeHillDem(scratch, {.tiled = true});
    HeightfieldDesc small;
    small.maxBytes = 256 << 10; // the 600 x 520 floats take 1.2 MB
    EXPECT_THROW((void)Heightfield::load(dem, small), Error);
    const auto source = HeightTileSource::open(dem, small);
    for (const auto format :
         {TileExportDesc::Format::ThreeDTiles, TileExportDesc::Format::QuantizedMesh}) {
        TileExportDesc desc;
        desc.format = format;
        desc.threads = 2;
        desc.water = true;
        const fs::path out = scratch / "out";
        const TileExportStats stats = exportTiles(out, *source, desc);
        EXPECT_TRUE(stats.wroteIndex);
        EXPECT_GT(stats.tiles, 5u);
        ASSERT_EQ(stats.measuredError.size(), std::size_t(stats.maxLevel) + 1);
        for (std::size_t level = 0; level < stats.measuredError.size(); ++level) {
            EXPECT_LE(stats.measuredError[level], stats.announcedError[level]) << "level " << level;
            // Measured against real samples, not trivially zero. (quantized-mesh's coarse
            // levels, where the DEM is a few cells of a tile of ground, can measure 0: only
            // triangles made of data points alone are measured.)
            if (format == TileExportDesc::Format::ThreeDTiles ||
                level + 1 == stats.measuredError.size()) {
                EXPECT_GT(stats.measuredError[level], 0.0) << "level " << level;
            }
        }
        EXPECT_TRUE(fs::exists(
            out / (format == TileExportDesc::Format::ThreeDTiles ? "tileset.json" : "layer.json")));
        fs::remove_all(out);
    }
}

// One tile as exportTiles makes it from a source: placed, its window read, sampled, meshed.
struct SourceTile {
    detail::TileMesh mesh;
    int step = 0;
    std::size_t points = 0;
};

SourceTile sourceTile(const HeightTileSource& source, const detail::TileScheme& scheme,
                      const detail::TilePyramidPlan& plan, const detail::TileId& id,
                      bool quantized) {
    detail::TileGrid grid;
    detail::placeTileGrid(scheme, scheme.tileRect(id), TileExportDesc::kTileCells, grid);
    const detail::TileSamples samples = detail::tileSourceSamples(source, grid);
    detail::sampleTileHeights(scheme, samples, grid);
    SourceTile tile;
    detail::meshTile(grid, scheme, samples, {plan.budget[std::size_t(id.level)], quantized},
                     tile.mesh);
    tile.step = samples.step();
    tile.points = samples.pointCount();
    return tile;
}

TEST(TileExportFromSource, CoarseTilesReadAnOverviewWindowAndFineTilesFullResolution) {
    ScratchDir scratch;
    const auto source =
        HeightTileSource::open(writeHillDem(scratch, {.holes = false, .tiled = true}));
    const detail::FieldFrame frame(source->info());
    const auto scheme = detail::TileScheme::localFrame(frame, detail::SampleRegion::whole(frame));
    const detail::TilePyramidPlan plan = detail::planTilePyramid(*scheme, frame, TileExportDesc{});
    ASSERT_EQ(plan.maxLevel, 2); // 18 km / 2^2 = 4.5 km a tile, 17.6 m a cell < 30 m
    // The root's 256 cells are 70 m, 2.3 samples: overview level 1 (60 m), a window of about
    // 300 x 260 of its points, not the 600 x 520 samples.
    const SourceTile root = sourceTile(*source, *scheme, plan, {0, 0, 0}, false);
    EXPECT_EQ(root.step, 2);
    EXPECT_LT(root.points, 310u * 270u);
    EXPECT_FALSE(root.mesh.empty());
    const auto range = plan.ranges[2];
    const SourceTile fine =
        sourceTile(*source, *scheme, plan, {2, range.x0 + 1, range.y0 + 1}, false);
    EXPECT_EQ(fine.step, 1);
    EXPECT_LT(fine.points, 160u * 140u); // a quarter of the field a side, and a margin
}

TEST(TileExportFromSource, NeighbouringTilesShareTheirEdgeVerticesExactlyAtEveryLevel) {
    ScratchDir scratch;
    const auto source = HeightTileSource::open(writeHillDem(scratch, {.tiled = true}));
    const detail::FieldFrame frame(source->info());
    for (const bool geodetic : {false, true}) {
        const auto whole = detail::SampleRegion::whole(frame);
        const auto scheme = geodetic ? detail::TileScheme::geodetic(frame, whole, "dem")
                                     : detail::TileScheme::localFrame(frame, whole);
        TileExportDesc desc;
        desc.format =
            geodetic ? TileExportDesc::Format::QuantizedMesh : TileExportDesc::Format::ThreeDTiles;
        const detail::TilePyramidPlan plan = detail::planTilePyramid(*scheme, frame, desc);
        std::set<int> steps;
        // The finest level and a coarser one whose tiles read an overview.
        for (const int level : {plan.maxLevel, plan.maxLevel - 1}) {
            const auto range = plan.ranges[std::size_t(level)];
            if (range.x1 <= range.x0 || range.y1 <= range.y0) {
                continue;
            }
            const int x = range.x0;
            const int y = range.y0;
            const SourceTile a = sourceTile(*source, *scheme, plan, {level, x, y}, geodetic);
            const SourceTile east = sourceTile(*source, *scheme, plan, {level, x + 1, y}, geodetic);
            const SourceTile north =
                sourceTile(*source, *scheme, plan, {level, x, y + 1}, geodetic);
            EXPECT_EQ(a.step, east.step);
            steps.insert(a.step);
            const auto rect = scheme->tileRect({level, x, y});
            const auto aEast = sideVertices(a.mesh, 0, rect.east);
            EXPECT_GT(aEast.size(), 10u) << "geodetic " << geodetic << " level " << level;
            EXPECT_EQ(aEast, sideVertices(east.mesh, 0, rect.east)) << "level " << level;
            EXPECT_EQ(sideVertices(a.mesh, 1, rect.north), sideVertices(north.mesh, 1, rect.north))
                << "level " << level;
        }
        EXPECT_TRUE(steps.count(1) == 1) << "the finest level reads full resolution";
    }
}

TEST(TileExportFromSource, ShardsTogetherWriteExactlyWhatOneRunWrites) {
    ScratchDir scratch;
    const auto source =
        HeightTileSource::open(writeHillDem(scratch, {.half = true, .tiled = true}));
    TileExportDesc desc;
    desc.threads = 2;
    desc.water = true;
    exportTiles(scratch / "whole", *source, desc);
    desc.shardCount = 2;
    for (int shard = 0; shard < 2; ++shard) {
        desc.shardIndex = shard;
        const TileExportStats stats = exportTiles(scratch / "sharded", *source, desc);
        EXPECT_EQ(stats.wroteIndex, shard == 1);
    }
    const auto whole = filesUnder(scratch / "whole");
    EXPECT_GT(whole.size(), 6u);
    EXPECT_TRUE(whole == filesUnder(scratch / "sharded")) << "the shards' files differ";
}

} // namespace
} // namespace terrain::test
