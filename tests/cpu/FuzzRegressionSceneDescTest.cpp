// Inputs the fuzzers of tests/fuzz found (docs/fuzzing.md); each input is also kept in
// tests/fuzz/corpus/<target>/ under the name given here.
#include <terrain/Error.hpp>
#include <terrain/SceneDesc.hpp>

#include <gtest/gtest.h>

#include <filesystem>

#include <string>

namespace terrain {
namespace {

namespace fs = std::filesystem;

template <class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

// fuzz_demo_cli crash-non-utf8-heightmap.txt: `--heightmap` with bytes that are not UTF-8, then
// --print-config (or any --set) made nlohmann::json throw its type_error out of toJson.
TEST(FuzzRegressionSceneDesc, NonUtf8PathThrowsErrorNamingTheKey) {
    SceneDesc desc;
    desc.terrain.heightmap = "non\xff\xff.png";
    EXPECT_NE(
        errorOf([&] { (void)desc.toJson(); }).find("terrain.heightmap: the path is not UTF-8"),
        std::string::npos);
    // Only JSON text needs UTF-8: another key can still be set, and descs still compare, with
    // such a path in them (both went through toJson once and failed on it).
    desc.set("water.grid", "64");
    EXPECT_EQ(desc.water.grid, 64);
    EXPECT_EQ(desc.terrain.heightmap, fs::path("non\xff\xff.png"));
    SceneDesc same = desc;
    EXPECT_EQ(desc, same);
    same.terrain.heightmap = "non\xff\xfe.png";
    EXPECT_FALSE(desc == same);
    same.terrain.heightmap = desc.terrain.heightmap;
    same.water.grid = 65;
    EXPECT_FALSE(desc == same);
}

// fuzz_export_cli crash-non-utf8-set-value.txt: a bare --set value that is not UTF-8 reached
// j.dump() in the error message, which threw nlohmann's type_error instead of an Error.
TEST(FuzzRegressionSceneDesc, NonUtf8SetValueThrowsErrorNamingTheKey) {
    SceneDesc desc;
    for (const char* key : {"terrain.island.seed", "terrain.heightmap", "camera.position"}) {
        EXPECT_NE(errorOf([&] {
                      desc.set(key, "\xfe\xff");
                  }).find(std::string("--set ") + key + ": the value is not UTF-8"),
                  std::string::npos)
            << key;
    }
    EXPECT_EQ(desc, SceneDesc{}); // nothing was changed by the refused values
}

// fuzz_scene_json crash-number-overflow.json, fuzz_demo_cli crash-set-number-overflow.txt: a
// number beyond a double makes nlohmann throw out_of_range, which is not a parse_error.
TEST(FuzzRegressionSceneDesc, NumberBeyondADoubleThrowsError) {
    EXPECT_NE(errorOf([] {
                  (void)SceneDesc::fromJson(R"({"camera": {"yaw": 1e999}})", "x.json");
              }).find("x.json: invalid JSON"),
              std::string::npos);
    SceneDesc desc;
    EXPECT_NE(errorOf([&] { desc.set("water.grid", "6e06660"); }).find("water.grid"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { desc.set("camera.yaw", "-1E1111111"); }).find("camera.yaw"),
              std::string::npos);
}

} // namespace
} // namespace terrain
