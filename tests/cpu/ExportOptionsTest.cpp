// terrain-export's command line (CLI11): every flag in both spellings, the bad inputs that must
// be exit-2 errors, and the generated --help.
#if defined(TERRAIN_HAVE_EXPORT_OPTIONS)

#include "ExportOptions.hpp"
#include "CliHelpSupport.hpp"

#include <terrain/Error.hpp>

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace {

using demo::parseExportOptions;

std::string errorOf(const std::vector<std::string>& args) {
    try {
        parseExportOptions(args);
    } catch (const terrain::Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(ExportOptionsTest, ParsesEveryFlag) {
    const demo::ExportOptions o = parseExportOptions(
        {"--heightmap", "h.png", "--out", "x.GLB", "--water", "--time", "2.5", "--max-triangles",
         "1000", "--quantize", "--no-textures", "--region", "0,1.5,6,7", "--set", "water.grid=200",
         "--set", "terrain.island.seed=3"});
    EXPECT_EQ(o.scene.heightmap, "h.png");
    EXPECT_EQ(o.out, "x.GLB");
    EXPECT_TRUE(o.water);
    EXPECT_EQ(o.time, 2.5);
    EXPECT_EQ(o.maxTriangles, 1000u);
    EXPECT_TRUE(o.quantize);
    EXPECT_FALSE(o.compress);
    EXPECT_FALSE(o.textures);
    ASSERT_TRUE(o.region.has_value());
    EXPECT_EQ((*o.region)[1], 1.5f);
    EXPECT_EQ((*o.region)[3], 7.0f);
    ASSERT_EQ(o.scene.sets.size(), 2u);
    EXPECT_EQ(o.scene.sets[0].first, "water.grid");
    EXPECT_EQ(o.scene.sets[0].second, "200");
    const demo::ExportOptions lod =
        parseExportOptions({"--config", "s.json", "--out", "a.gltf", "--lod", "3"});
    EXPECT_EQ(lod.lod, 3);
    EXPECT_EQ(lod.scene.config, "s.json");
    EXPECT_TRUE(lod.textures);
    EXPECT_EQ(parseExportOptions({"--out", "a.glb", "--max-error", "0.01"}).maxError, 0.01f);
    EXPECT_TRUE(parseExportOptions({"--help"}).help);
    // --compress writes quantized data; --quantize alone stays uncompressed.
    const demo::ExportOptions compressed = parseExportOptions({"--out", "c.glb", "--compress"});
    EXPECT_TRUE(compressed.compress);
    EXPECT_TRUE(compressed.quantize);
    EXPECT_FALSE(parseExportOptions({"--out", "q.glb", "--quantize"}).compress);
    EXPECT_FALSE(compressed.sync);
    EXPECT_TRUE(parseExportOptions({"--out", "n.glb", "--sync"}).sync);
}

TEST(ExportOptionsTest, BadInputIsAnErrorNamingTheFlag) {
    auto has = [](const std::vector<std::string>& args, const std::string& part) {
        const std::string message = errorOf(args);
        EXPECT_NE(message.find(part), std::string::npos) << message;
    };
    has({}, "give one of --out FILE.glb|FILE.gltf and --tiles DIR");
    has({"--out", "x.glb", "--tiles", "d"}, "give one of --out");
    has({"--tiles", "d", "--shard", "3/2"}, "--shard: '3/2' needs 0 <= I < N");
    has({"--tiles", "d", "--shard", "2"}, "--shard: '2' is not I/N");
    has({"--tiles", "d", "--shard", "0/0"}, "--shard");
    has({"--tiles", "d", "--format", "kml"}, "--format: 'kml' is not 3dtiles or quantized-mesh");
    has({"--tiles", "d", "--max-level", "25"}, "--max-level");
    has({"--tiles", "d", "--lod", "2"}, "--lod is for a single file (--out), not --tiles");
    has({"--tiles", "d", "--quantize"}, "--quantize is for a single file");
    has({"--out", "x.glb", "--format", "3dtiles"}, "are for --tiles");
    has({"--out", "x.glb", "--shard", "0/2"}, "are for --tiles");
    has({"--out", "x.obj"}, ".glb or .gltf");
    has({"--out"}, "--out needs a value");
    has({"--out="}, "--out needs a value");
    has({"--out", "x.glb", "--lod", "17"}, "--lod");
    has({"--out", "x.glb", "--lod", "two"}, "whole number");
    has({"--out", "x.glb", "--time", "soon"}, "--time");
    has({"--out", "x.glb", "--time", "inf"}, "--time");
    has({"--out", "x.glb", "--max-error", "0"}, "--max-error");
    has({"--out", "x.glb", "--max-triangles", "0"}, "--max-triangles");
    has({"--out", "x.glb", "--lod", "1", "--max-error", "0.1"}, "exclude");
    has({"--out", "x.glb", "--config", "a.json", "--heightmap", "h.png"}, "exclude");
    has({"--out", "x.glb", "--region", "1,2,3"}, "X0,Z0,X1,Z1");
    has({"--out", "x.glb", "--region", "3,2,1,4"}, "X0 < X1");
    has({"--out", "x.glb", "--set", "water.grid"}, "key.path=value");
    has({"--out", "x.glb", "--frobnicate"}, "unknown option '--frobnicate'");
    // A misspelt --out is named, not the missing --out.
    has({"--ouy", "x.glb"}, "unknown option '--ouy'");
    has({"--out", "x.glb", "y.glb"}, "unexpected argument 'y.glb'");
    has({"--out=x.glb", "--lod=two"}, "--lod: 'two' is not a whole number");
    has({"--out=x.glb", "--region=1,2,x,4"}, "--region: 'x' is not a number");
}

TEST(ExportOptionsTest, TilesTakeTheirOwnOptions) {
    const demo::ExportOptions o =
        parseExportOptions({"--heightmap", "dem.tif", "--tiles", "out", "--format=quantized-mesh",
                            "--max-level", "7", "--shard", "2/5", "--water", "--max-error", "1.5"});
    EXPECT_EQ(o.tiles, "out");
    EXPECT_TRUE(o.out.empty());
    EXPECT_EQ(o.format, demo::ExportOptions::TileFormat::QuantizedMesh);
    EXPECT_EQ(o.maxLevel, 7);
    EXPECT_EQ(o.shardIndex, 2);
    EXPECT_EQ(o.shardCount, 5);
    EXPECT_TRUE(o.water);
    EXPECT_EQ(o.maxError, 1.5f);
    // What terrain-export hands exportTiles.
    const terrain::TileExportDesc desc = demo::tileExportDescFor(o);
    EXPECT_EQ(desc.format, terrain::TileExportDesc::Format::QuantizedMesh);
    EXPECT_EQ(desc.maxLevel, 7);
    EXPECT_EQ(desc.shardIndex, 2);
    EXPECT_EQ(desc.shardCount, 5);
    EXPECT_TRUE(desc.water);
    EXPECT_EQ(desc.maxError, 1.5f);
    EXPECT_NO_THROW(desc.validate());
    const demo::ExportOptions plain = parseExportOptions({"--tiles=t", "--compress"});
    EXPECT_EQ(plain.format, demo::ExportOptions::TileFormat::ThreeDTiles);
    EXPECT_EQ(plain.maxLevel, -1);
    EXPECT_EQ(plain.shardCount, 1);
    EXPECT_TRUE(plain.compress);
}

TEST(ExportOptionsTest, ValueAfterEqualsSignOrAsTheNextArgument) {
    const demo::ExportOptions o =
        parseExportOptions({"--out=a.gltf", "--heightmap=h.tif", "--time=1.25", "--lod=2",
                            "--region=-1,-2,3,4", "--set=water.grid=64"});
    EXPECT_EQ(o.out, "a.gltf");
    EXPECT_EQ(o.scene.heightmap, "h.tif");
    EXPECT_EQ(o.time, 1.25);
    EXPECT_EQ(o.lod, 2);
    ASSERT_TRUE(o.region.has_value());
    EXPECT_EQ((*o.region)[0], -1.0f);
    EXPECT_EQ((*o.region)[3], 4.0f);
    ASSERT_EQ(o.scene.sets.size(), 1u);
    EXPECT_EQ(o.scene.sets[0].first, "water.grid");
    EXPECT_EQ(o.scene.sets[0].second, "64");
    const demo::ExportOptions spaced =
        parseExportOptions({"--out", "a.gltf", "--region", "-1,-2,3,4", "--max-triangles", "500"});
    EXPECT_EQ(spaced.region, o.region);
    EXPECT_EQ(parseExportOptions({"--out=a.glb", "--max-triangles=500"}).maxTriangles,
              spaced.maxTriangles);
    EXPECT_EQ(parseExportOptions({"--out=a.glb", "--max-error=0.5"}).maxError, 0.5f);
    // --help needs no --out, but a bad value beside it is still an error.
    EXPECT_TRUE(parseExportOptions({"--help"}).help);
    EXPECT_NE(errorOf({"--help", "--lod", "x"}).find("--lod"), std::string::npos);
}

TEST(ExportOptionsTest, HelpListsEveryOptionAndTheDocsDescribeThem) {
    const std::string help = demo::exportUsage();
    const std::set<std::string> expected = {
        "-h",          "--help",          "--config",   "--heightmap", "--set",
        "--out",       "--water",         "--time",     "--region",    "--lod",
        "--max-error", "--max-triangles", "--quantize", "--compress",  "--no-textures",
        "--sync",      "--tiles",         "--format",   "--max-level", "--shard",
        "--look"};
    EXPECT_EQ(terrain::test::optionsInHelp(help), expected) << help;
    EXPECT_NE(help.find("Usage: terrain-export [OPTIONS]"), std::string::npos) << help;
    const std::string page = terrain::test::docsPage("export.md");
    ASSERT_FALSE(page.empty());
    for (const std::string& name : terrain::test::optionsInHelp(help)) {
        EXPECT_TRUE(terrain::test::documents(page, name)) << name << " is not in docs/export.md";
    }
}

} // namespace

#endif
