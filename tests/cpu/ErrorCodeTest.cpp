// terrain::Error carries a code, so programs and tests can tell kinds of failure apart without
// matching message text; a wrapped error (a config naming its file around a field's error) keeps
// the code of the error it wraps.
#include <terrain/Error.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/SceneDesc.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace terrain {
namespace {

namespace fs = std::filesystem;

template <class Fn>
ErrorCode codeOf(Fn&& fn) {
    try {
        fn();
    } catch (const Error& e) {
        return e.code();
    }
    ADD_FAILURE() << "no terrain::Error thrown";
    return ErrorCode::Unspecified;
}

TEST(ErrorCode, EachKindOfFailureHasItsCode) {
    const fs::path dir =
        fs::temp_directory_path() / ("terrain-error-code-" + std::to_string(getpid()));
    fs::create_directories(dir);
    // A field out of range, directly and through a config file and --set.
    SceneDesc desc;
    desc.water.grid = 0;
    EXPECT_EQ(codeOf([&] { desc.validate(); }), ErrorCode::InvalidValue);
    EXPECT_EQ(codeOf([] { SceneDesc::fromJson(R"({"shadow": {"pcfRadius": 9}})"); }),
              ErrorCode::InvalidValue);
    EXPECT_EQ(codeOf([] { SceneDesc::fromJson(R"({"water": {"waves": [{"steepness": 2}]}})"); }),
              ErrorCode::InvalidValue);
    EXPECT_EQ(codeOf([] { SceneDesc().set("water.nonsense", "1"); }), ErrorCode::InvalidValue);
    // A file that is not there; a file that is not JSON.
    EXPECT_EQ(codeOf([&] { SceneDesc::load(dir / "missing.json"); }), ErrorCode::Io);
    std::ofstream(dir / "broken.json") << "{ not json";
    EXPECT_EQ(codeOf([&] { SceneDesc::load(dir / "broken.json"); }), ErrorCode::BadData);
    // A heightfield beyond its byte budget.
    const std::vector<float> samples(64 * 64, 1.0f);
    EXPECT_EQ(codeOf([&] { Heightfield::fromSamples(64, 64, samples, {.maxBytes = 1024}); }),
              ErrorCode::LimitExceeded);
    // An image that is not one.
    std::ofstream(dir / "fake.png") << "not a png";
    EXPECT_EQ(codeOf([&] { Heightfield::load(dir / "fake.png"); }), ErrorCode::BadData);
    fs::remove_all(dir);
}

} // namespace
} // namespace terrain
