// Tiled export (3D Tiles 1.1 and quantized-mesh-1.0) of DEMs the test writes through GDAL:
// neighbouring tiles share their edges, every tile's error against the source samples stays
// within what its level announces, shards add up to one whole run byte for byte, and bad
// options or a full disk leave no index naming a missing tile.
#include "TileTestSupport.hpp"

#include <terrain/Heightfield.hpp>
#include <terrain/TileExport.hpp>

#include "export/TileGrid.hpp"
#include "export/TileMesher.hpp"
#include "export/TilePyramid.hpp"
#include "export/TileScheme.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

namespace terrain::test {
namespace {

using detail::TileId;

// The hill DEM with its block of nodata, loaded; `half` for the tests that export many times.
Heightfield demWithHole(const ScratchDir& scratch, bool half = false) {
    return Heightfield::load(writeHillDem(scratch, {.half = half}));
}

TEST(TileExport, ThreeDTilesPyramidHasAnIndexSubtreesAndATileForEveryAvailableContent) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch);
    TileExportDesc desc;
    desc.threads = 2;
    const TileExportStats stats = exportTiles(scratch / "3dtiles", field, desc);
    EXPECT_TRUE(stats.wroteIndex);
    EXPECT_EQ(stats.finestLevel, 2); // 18 km / 2^2 = 4.5 km a tile, 17.6 m a cell < 30 m
    EXPECT_EQ(stats.maxLevel, 2);
    EXPECT_EQ(stats.tiles, 1u + 4u + 16u);
    EXPECT_EQ(stats.holeSamples, 40u * 50u);

    const auto tileset = nlohmann::json::parse(readBytes(scratch / "3dtiles/tileset.json"));
    EXPECT_EQ(tileset["asset"]["version"], "1.1");
    const auto& root = tileset["root"];
    EXPECT_EQ(root["implicitTiling"]["subdivisionScheme"], "QUADTREE");
    EXPECT_EQ(root["implicitTiling"]["availableLevels"], 3);
    ASSERT_TRUE(root.contains("transform")); // georeferenced: onto the globe
    // The transform's translation is the origin on WGS84: about 6.37e6 m from the centre.
    const auto& t = root["transform"];
    const double r = std::sqrt(double(t[12]) * double(t[12]) + double(t[13]) * double(t[13]) +
                               double(t[14]) * double(t[14]));
    EXPECT_NEAR(r, 6.368e6, 1e4);
    EXPECT_TRUE(fs::exists(scratch / "3dtiles/subtrees/0/0/0.subtree"));
    // Not drawing the tileset at all errs by the terrain's size (9 km half-width), so viewers
    // keep it in sight from afar; the root's own error is the announced level-0 error.
    EXPECT_GE(double(tileset["geometricError"]), 9000.0);
    EXPECT_DOUBLE_EQ(double(root["geometricError"]), stats.announcedError[0]);
    for (int level = 0; level <= 2; ++level) {
        for (int y = 0; y < (1 << level); ++y) {
            for (int x = 0; x < (1 << level); ++x) {
                const fs::path tile = scratch / "3dtiles/tiles" / std::to_string(level) /
                                      std::to_string(x) / (std::to_string(y) + ".glb");
                EXPECT_TRUE(fs::is_regular_file(tile)) << tile;
            }
        }
    }
    // Nothing but the pyramid: no temporary file left behind.
    for (const auto& [name, bytes] : filesUnder(scratch / "3dtiles")) {
        EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
    }
}

TEST(TileExport, EveryLevelsMeasuredErrorIsWithinWhatItAnnounces) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch);
    for (const auto format :
         {TileExportDesc::Format::ThreeDTiles, TileExportDesc::Format::QuantizedMesh}) {
        TileExportDesc desc;
        desc.format = format;
        desc.threads = 2;
        const TileExportStats stats = exportTiles(scratch / "out", field, desc);
        ASSERT_EQ(stats.measuredError.size(), std::size_t(stats.maxLevel) + 1);
        ASSERT_EQ(stats.announcedError.size(), stats.measuredError.size());
        for (std::size_t level = 0; level < stats.measuredError.size(); ++level) {
            EXPECT_LE(stats.measuredError[level], stats.announcedError[level]) << "level " << level;
        }
        // The finest level is measured against real samples and is not trivially zero: the
        // simplification used some of its budget.
        EXPECT_GT(stats.measuredError.back(), 0.0);
        fs::remove_all(scratch / "out");
    }
}

// The measure itself on a case worked by hand: a flat triangle pair over a field with one
// raised sample is off by exactly that sample's height.
TEST(TileExport, TheErrorMeasureFindsTheWorstSample) {
    std::vector<float> samples(5 * 5, 0.0f);
    samples[2 * 5 + 3] = 7.5f;
    const Heightfield field = Heightfield::fromSamples(5, 5, samples);
    const glm::dvec2 o{field.origin()};
    const double w = field.worldWidth();
    const double d = field.worldDepth();
    const std::vector<glm::dvec2> world{o, {o.x + w, o.y}, {o.x, o.y + d}, {o.x + w, o.y + d}};
    const std::vector<double> height{0.0, 0.0, 0.0, 0.0};
    const std::vector<std::uint32_t> indices{2, 3, 1, 2, 1, 0};
    EXPECT_DOUBLE_EQ(detail::measureMeshError(world, height, indices, {}, field), 7.5);
    // A triangle left out (its vertex flagged) does not count.
    EXPECT_DOUBLE_EQ(
        detail::measureMeshError(world, height, indices, {false, false, false, true}, field), 0.0);
}

// Tiles side by side at one level have the same vertices along their shared side, bit for bit
// (before the formats quantize them), and the same number: no cracks.
TEST(TileExport, NeighbouringTilesShareTheirEdgeVerticesExactly) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch);
    for (const bool geodetic : {false, true}) {
        const auto whole = detail::SampleRegion::whole(field);
        const auto scheme = geodetic ? detail::TileScheme::geodetic(field, whole, "dem")
                                     : detail::TileScheme::localFrame(field, whole);
        TileExportDesc desc;
        desc.format =
            geodetic ? TileExportDesc::Format::QuantizedMesh : TileExportDesc::Format::ThreeDTiles;
        const detail::TilePyramidPlan plan = detail::planTilePyramid(*scheme, field, desc);
        const int level = plan.maxLevel;
        const auto range = plan.ranges[std::size_t(level)];
        ASSERT_GT(range.x1, range.x0);
        ASSERT_GT(range.y1, range.y0);
        auto mesh = [&](int x, int y) {
            detail::TileGrid grid;
            detail::sampleTileGrid(*scheme, field, scheme->tileRect({level, x, y}),
                                   TileExportDesc::kTileCells, grid);
            detail::TileMesh m;
            detail::meshTile(grid, *scheme, field, {plan.budget[std::size_t(level)], geodetic}, m);
            return m;
        };
        const int x = range.x0;
        const int y = range.y0;
        const detail::TileMesh a = mesh(x, y);
        const detail::TileMesh east = mesh(x + 1, y);
        const detail::TileMesh north = mesh(x, y + 1);
        const double eastSide = scheme->tileRect({level, x, y}).east;
        const double northSide = scheme->tileRect({level, x, y}).north;
        const auto aEast = sideVertices(a, 0, eastSide);
        const auto aNorth = sideVertices(a, 1, northSide);
        EXPECT_GT(aEast.size(), 100u) << "geodetic " << geodetic;
        EXPECT_EQ(aEast, sideVertices(east, 0, eastSide)) << "geodetic " << geodetic;
        EXPECT_EQ(aNorth, sideVertices(north, 1, northSide)) << "geodetic " << geodetic;
        // The simplification did remove vertices inside, or locking the border proves little.
        EXPECT_LT(a.output.size(), 257u * 257u);
    }
}

TEST(TileExport, ShardsTogetherWriteExactlyWhatOneRunWrites) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch, true);
    for (const auto format :
         {TileExportDesc::Format::ThreeDTiles, TileExportDesc::Format::QuantizedMesh}) {
        TileExportDesc desc;
        desc.format = format;
        desc.water = true;
        desc.threads = 2;
        // Fewer levels of quantized-mesh: sharding is the same at every level.
        desc.maxLevel = format == TileExportDesc::Format::QuantizedMesh ? 9 : -1;
        fs::remove_all(scratch / "whole");
        fs::remove_all(scratch / "sharded");
        exportTiles(scratch / "whole", field, desc);
        const std::string index =
            format == TileExportDesc::Format::ThreeDTiles ? "tileset.json" : "layer.json";
        desc.shardCount = 3;
        for (int shard = 0; shard < 3; ++shard) {
            desc.shardIndex = shard;
            const TileExportStats stats = exportTiles(scratch / "sharded", field, desc);
            // Only the last one finds every tile in place and writes the index.
            EXPECT_EQ(stats.wroteIndex, shard == 2) << "shard " << shard;
            EXPECT_EQ(fs::exists(scratch / "sharded" / index), shard == 2);
            EXPECT_GT(stats.tiles, 0u);
        }
        const auto whole = filesUnder(scratch / "whole");
        const auto sharded = filesUnder(scratch / "sharded");
        EXPECT_GT(whole.size(), 6u);
        EXPECT_EQ(whole.size(), sharded.size());
        EXPECT_TRUE(whole == sharded) << "the shards' files differ from one run's";
    }
}

TEST(TileExport, QuantizedMeshLayerListsWhatIsWritten) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch);
    TileExportDesc desc;
    desc.format = TileExportDesc::Format::QuantizedMesh;
    desc.water = true;
    desc.threads = 2;
    const TileExportStats stats = exportTiles(scratch / "qm", field, desc);
    const auto layer = nlohmann::json::parse(readBytes(scratch / "qm/layer.json"));
    EXPECT_EQ(layer["format"], "quantized-mesh-1.0");
    EXPECT_EQ(layer["projection"], "EPSG:4326");
    EXPECT_EQ(layer["scheme"], "tms");
    ASSERT_EQ(layer["available"].size(), std::size_t(stats.maxLevel) + 1);
    // Level 0: both root tiles.
    EXPECT_EQ(layer["available"][0][0]["startX"], 0);
    EXPECT_EQ(layer["available"][0][0]["endX"], 1);
    std::size_t listed = 0;
    for (std::size_t level = 0; level < layer["available"].size(); ++level) {
        for (const auto& r : layer["available"][level]) {
            for (int y = r["startY"]; y <= int(r["endY"]); ++y) {
                for (int x = r["startX"]; x <= int(r["endX"]); ++x) {
                    ++listed;
                    const fs::path tile = scratch / "qm" / std::to_string(level) /
                                          std::to_string(x) / (std::to_string(y) + ".terrain");
                    EXPECT_TRUE(fs::is_regular_file(tile)) << tile;
                }
            }
        }
    }
    EXPECT_EQ(listed, stats.tiles);
    // 9 E, 45 N at level 12: column 2048 + 9 / (180 / 4096) = 2252, row 2048 + 45 / ... = 3072.
    const std::string deepest = std::to_string(stats.maxLevel);
    EXPECT_TRUE(fs::exists(scratch / "qm" / deepest));
    EXPECT_GE(stats.maxLevel, 11);
}

// A region's tiles cover only its samples, in the field's frame: its pyramid is smaller, its
// hole count is the region's, and its root lies inside the whole field's root.
TEST(TileExport, ARegionIsTiledInTheFieldsFrame) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch);
    TileExportDesc desc;
    desc.threads = 2;
    desc.firstRow = 60;
    desc.firstColumn = 299;
    desc.rows = 201;
    desc.columns = 301; // 6 km x 9 km around the block of nodata, the eastern half
    const TileExportStats stats = exportTiles(scratch / "region", field, desc);
    EXPECT_EQ(stats.maxLevel, 1);
    EXPECT_EQ(stats.holeSamples, 40u * 50u);
    const auto box = nlohmann::json::parse(
        readBytes(scratch / "region/tileset.json"))["root"]["boundingVolume"]["box"];
    // Centre east of the field's centre (columns 299..599 of 600), half-width 4.5 km.
    EXPECT_NEAR(double(box[3]), 0.5 * 300 * 30.0, 30.0);
    EXPECT_GT(double(box[0]), 2000.0);
    TileExportDesc bad = desc;
    bad.columns = 400;
    expectErrorNaming([&] { exportTiles(scratch / "bad", field, bad); },
                      {"tiles.region", "columns 299..698", "600"});
    EXPECT_FALSE(fs::exists(scratch / "bad"));
}

TEST(TileExport, BadOptionsAndPlainImagesForQuantizedMeshAreClearErrors) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch);
    TileExportDesc deep;
    deep.maxLevel = 9;
    expectErrorNaming([&] { exportTiles(scratch / "a", field, deep); },
                      {"tiles.maxLevel", "beyond the source's resolution", "level 2"});
    TileExportDesc shard;
    shard.shardIndex = 3;
    shard.shardCount = 2;
    expectErrorNaming([&] { exportTiles(scratch / "b", field, shard); }, {"tiles.shard", "3/2"});
    std::vector<float> flat(9 * 9, 1.0f);
    const Heightfield plain = Heightfield::fromSamples(9, 9, flat, {}, "plain.png");
    TileExportDesc qm;
    qm.format = TileExportDesc::Format::QuantizedMesh;
    expectErrorNaming(
        [&] { exportTiles(scratch / "c", plain, qm); },
        {"tiles: the heightfield is a plain image", "quantized-mesh needs a georeferenced raster"});
    expectErrorNaming([&] { exportTiles("/proc/no-such-dir/tiles", field, {}); },
                      {"tiles: cannot create the output folder", "/proc/no-such-dir/tiles"});
    // None of them wrote anything.
    EXPECT_FALSE(fs::exists(scratch / "a" / "tileset.json"));
    EXPECT_FALSE(fs::exists(scratch / "b"));
    EXPECT_FALSE(fs::exists(scratch / "c" / "layer.json"));
}

TEST(TileExport, AFullDiskPartWayLeavesNoIndex) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch);
    TileExportDesc desc;
    desc.threads = 1;
    // 16 KB per file: the subtree would fit, but the tiles are bigger, and the first tile's
    // write fails as a full disk's would.
    const std::string message =
        errorUnderFileSizeLimit(16 * 1024, [&] { exportTiles(scratch / "full", field, desc); });
    EXPECT_NE(message.find("tiles: writing"), std::string::npos) << message;
    EXPECT_NE(message.find("is the disk full?"), std::string::npos) << message;
    // What it wrote is taken back: the folder it made is gone again.
    EXPECT_FALSE(fs::exists(scratch / "full")) << "a failed export left files behind";
}

TEST(TileExport, AFailedExportIntoAnExistingFolderLeavesWhatWasThere) {
    ScratchDir scratch;
    const Heightfield field = demWithHole(scratch, true);
    fs::create_directories(scratch / "out");
    writeBytes(scratch / "out" / "notes.txt", "kept");
    const std::string message =
        errorUnderFileSizeLimit(16 * 1024, [&] { exportTiles(scratch / "out", field, {}); });
    EXPECT_NE(message.find("is the disk full?"), std::string::npos) << message;
    const auto left = filesUnder(scratch / "out");
    ASSERT_EQ(left.size(), 1u) << left.begin()->first;
    EXPECT_EQ(left.at("notes.txt"), "kept");
    EXPECT_EQ(std::distance(fs::recursive_directory_iterator(scratch / "out"),
                            fs::recursive_directory_iterator()),
              1)
        << "folders the export made are left";
}

} // namespace
} // namespace terrain::test
