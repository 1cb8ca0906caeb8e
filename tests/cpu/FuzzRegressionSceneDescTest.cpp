// Inputs the fuzzers of tests/fuzz found (docs/fuzzing.md); each input is also kept in
// tests/fuzz/corpus/<target>/ under the name given here.
#include <terrain/Error.hpp>
#include <terrain/SceneDesc.hpp>

#include <gtest/gtest.h>

#include <string>

namespace terrain {
namespace {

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
    EXPECT_NE(errorOf([&] { desc.set("water.grid", "64"); }).find("terrain.heightmap"),
              std::string::npos);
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

} // namespace
} // namespace terrain
