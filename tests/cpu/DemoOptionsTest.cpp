// terrain-demo's command line (CLI11): every flag in both spellings, the bad inputs that must be
// exit-2 errors, and the generated --help.
#if defined(TERRAIN_HAVE_DEMO_OPTIONS)

#include "DemoOptions.hpp"
#include "CliHelpSupport.hpp"
#include "SceneArguments.hpp"

#include <terrain/Error.hpp>
#include <terrain/SceneDesc.hpp>

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace {

using demo::parseDemoOptions;

std::string errorOf(const std::vector<std::string>& args) {
    try {
        parseDemoOptions(args);
    } catch (const terrain::Error& e) {
        return e.what();
    }
    return "no error";
}

void expectSamePose(const demo::DemoOptions& a, const demo::DemoOptions& b) {
    ASSERT_TRUE(a.camera.has_value());
    ASSERT_TRUE(b.camera.has_value());
    EXPECT_EQ(a.camera->x, b.camera->x);
    EXPECT_EQ(a.camera->y, b.camera->y);
    EXPECT_EQ(a.camera->z, b.camera->z);
    EXPECT_EQ(a.camera->yaw, b.camera->yaw);
    EXPECT_EQ(a.camera->pitch, b.camera->pitch);
}

TEST(DemoOptionsTest, ParsesEveryFlag) {
    const demo::DemoOptions o = parseDemoOptions({"--headless",
                                                  "--backend",
                                                  "osmesa",
                                                  "--size",
                                                  "160x120",
                                                  "--frames",
                                                  "3",
                                                  "--time",
                                                  "2.5",
                                                  "--camera",
                                                  "1,2,3,45,-10",
                                                  "--screenshot",
                                                  "a.png",
                                                  "--stats",
                                                  "--config",
                                                  "s.json",
                                                  "--heightmap",
                                                  "h.tif",
                                                  "--set",
                                                  "water.grid=200",
                                                  "--set",
                                                  "camera.yaw=50",
                                                  "--print-config",
                                                  "--path",
                                                  "p.txt",
                                                  "--record",
                                                  "r.txt",
                                                  "--debug-view",
                                                  "lod"});
    EXPECT_TRUE(o.headless);
    EXPECT_EQ(o.backend, terrain::Backend::OsMesa);
    EXPECT_EQ(o.width, 160);
    EXPECT_EQ(o.height, 120);
    EXPECT_EQ(o.frames, 3);
    EXPECT_EQ(o.time, 2.5);
    ASSERT_TRUE(o.camera.has_value());
    EXPECT_EQ(o.camera->z, 3.0f);
    EXPECT_EQ(o.camera->pitch, -10.0f);
    EXPECT_EQ(o.screenshot, "a.png");
    EXPECT_TRUE(o.stats);
    EXPECT_EQ(o.scene.config, "s.json");
    EXPECT_EQ(o.scene.heightmap, "h.tif");
    ASSERT_EQ(o.scene.sets.size(), 2u);
    EXPECT_EQ(o.scene.sets[0].first, "water.grid");
    EXPECT_EQ(o.scene.sets[1].second, "50");
    EXPECT_TRUE(o.printConfig);
    EXPECT_EQ(o.path, "p.txt");
    EXPECT_EQ(o.record, "r.txt");
    EXPECT_EQ(o.debugView, terrain::TerrainDebugView::LodLevels);
    EXPECT_TRUE(parseDemoOptions({"--help"}).help);
    EXPECT_TRUE(parseDemoOptions({"-h"}).help);
    // Nothing given: the defaults (and no --frames, so a window runs until closed).
    const demo::DemoOptions none = parseDemoOptions({});
    EXPECT_FALSE(none.frames.has_value());
    EXPECT_EQ(none.width, 800);
    EXPECT_FALSE(none.camera.has_value());
}

TEST(DemoOptionsTest, ValueAfterEqualsSignOrAsTheNextArgument) {
    expectSamePose(parseDemoOptions({"--camera=1,2,3,4,5"}),
                   parseDemoOptions({"--camera", "1,2,3,4,5"}));
    // A value that starts with '-' is still the option's value.
    expectSamePose(parseDemoOptions({"--camera=-3,3,-3,45,-10"}),
                   parseDemoOptions({"--camera", "-3,3,-3,45,-10"}));
    const demo::DemoOptions o = parseDemoOptions(
        {"--size=64x48", "--frames=7", "--time=-1.5", "--backend=egl", "--debug-view=wireframe",
         "--set=water.grid=64", "--set", "terrain.island.seed=3", "--screenshot=x.png"});
    EXPECT_EQ(o.width, 64);
    EXPECT_EQ(o.height, 48);
    EXPECT_EQ(o.frames, 7);
    EXPECT_EQ(o.time, -1.5);
    EXPECT_EQ(o.backend, terrain::Backend::Egl);
    EXPECT_EQ(o.debugView, terrain::TerrainDebugView::Wireframe);
    // --set=key=value: the first '=' ends the option's name, the rest is its value.
    ASSERT_EQ(o.scene.sets.size(), 2u);
    EXPECT_EQ(o.scene.sets[0].first, "water.grid");
    EXPECT_EQ(o.scene.sets[0].second, "64");
    EXPECT_EQ(o.scene.sets[1].first, "terrain.island.seed");
    EXPECT_EQ(o.screenshot, "x.png");
    // Given twice, the last value counts (every --set counts, in order).
    EXPECT_EQ(parseDemoOptions({"--frames", "2", "--frames=5"}).frames, 5);
}

// --look reference is SceneDesc::withReferenceLook, applied before every --set.
TEST(DemoOptionsTest, LookReferenceGivesTheReferenceLookBeforeTheSets) {
    EXPECT_EQ(demo::sceneDescFor(parseDemoOptions({}).scene), terrain::SceneDesc());
    const terrain::SceneDesc reference =
        demo::sceneDescFor(parseDemoOptions({"--look", "reference"}).scene);
    EXPECT_EQ(reference, terrain::SceneDesc().withReferenceLook());
    const terrain::SceneDesc overridden =
        demo::sceneDescFor(parseDemoOptions({"--set", "post.hdr=true", "--look=reference"}).scene);
    EXPECT_TRUE(overridden.post.hdr) << "--set applies after --look, wherever it is written";
    EXPECT_FALSE(overridden.skybox.clouds);
    EXPECT_NE(errorOf({"--look", "fancy"}).find("--look"), std::string::npos);
}

TEST(DemoOptionsTest, BadInputIsAnErrorNamingTheFlagAndTheText) {
    auto has = [](const std::vector<std::string>& args, const std::string& part) {
        const std::string message = errorOf(args);
        EXPECT_NE(message.find(part), std::string::npos) << message;
    };
    has({"--bogus"}, "unknown option '--bogus'");
    has({"--bogus=1"}, "unknown option '--bogus=1'");
    has({"--headless", "stray"}, "unexpected argument 'stray'");
    has({"--frames"}, "--frames needs a value");
    has({"--camera="}, "--camera needs a value");
    has({"--size", "0x10"}, "--size: 0 is out of range 1..16384");
    has({"--size=800"}, "--size: '800' is not WIDTHxHEIGHT");
    has({"--frames", "many"}, "--frames: 'many' is not a whole number");
    has({"--frames=0"}, "--frames: 0 is out of range");
    has({"--time", "soon"}, "--time: 'soon' is not a number");
    has({"--camera", "1,2,3"}, "--camera: '1,2,3' is not X,Y,Z,YAW,PITCH");
    has({"--camera=1,2,x,4,5"}, "--camera: 'x' is not a number");
    has({"--screenshot", "a.jpg"}, "--screenshot: 'a.jpg' must end in .png");
    has({"--set", "water.grid"}, "--set: 'water.grid' is not key.path=value");
    has({"--set==3"}, "--set: '=3' is not key.path=value");
    has({"--backend", "vulkan"}, "--backend: GL back-end 'vulkan' is unknown");
    has({"--debug-view=lines"}, "--debug-view: 'lines' is not none, wireframe or lod");
    // An unknown option is an error even beside --help.
    has({"--help", "--bogus"}, "unknown option '--bogus'");
}

TEST(DemoOptionsTest, HelpListsEveryOptionAndTheDocsDescribeThem) {
    const std::string help = demo::demoUsage();
    const std::set<std::string> expected = {
        "-h",     "--help",         "--headless",   "--backend", "--size",       "--frames",
        "--time", "--camera",       "--screenshot", "--stats",   "--config",     "--heightmap",
        "--set",  "--print-config", "--path",       "--record",  "--debug-view", "--look"};
    EXPECT_EQ(terrain::test::optionsInHelp(help), expected) << help;
    EXPECT_NE(help.find("Usage: terrain-demo [OPTIONS]"), std::string::npos) << help;
    EXPECT_NE(help.find("Exit status: 0 on success, 2 on bad arguments or input."),
              std::string::npos)
        << help;
    // Every option the parser knows has its row in docs/demo.md.
    const std::string page = terrain::test::docsPage("demo.md");
    ASSERT_FALSE(page.empty());
    for (const std::string& name : terrain::test::optionsInHelp(help)) {
        EXPECT_TRUE(terrain::test::documents(page, name)) << name << " is not in docs/demo.md";
    }
}

} // namespace

#endif
