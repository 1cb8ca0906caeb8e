// The bad-input catalogue (docs/bad-input.md), configuration: a config file and a --set override
// give the same terrain::Error, naming the file (or --set) and the key path, for every bad value.
#include "BadInputSupport.hpp"

#include <terrain/Heightfield.hpp>
#include <terrain/SceneDesc.hpp>

namespace terrain::test {
namespace {

// Loads `json` from a file in `dir` and expects an error naming the file and every part.
void expectConfigError(const ScratchDir& dir, const std::string& json,
                       std::initializer_list<std::string> parts) {
    const fs::path file = dir / "scene.json";
    writeBytes(file, json);
    SCOPED_TRACE(json);
    expectErrorNaming([&] { SceneDesc::load(file); }, {"config '" + file.string() + "'"});
    expectErrorNaming([&] { SceneDesc::load(file); }, parts);
}

// Applies one --set and expects an error naming the key and every part, leaving the desc as it
// was.
void expectSetError(const std::string& key, const std::string& value,
                    std::initializer_list<std::string> parts) {
    SceneDesc desc;
    const SceneDesc before = desc;
    SCOPED_TRACE(key + "=" + value);
    expectErrorNaming([&] { desc.set(key, value); }, {"--set " + key});
    expectErrorNaming([&] { desc.set(key, value); }, parts);
    EXPECT_EQ(desc, before) << "a failed --set changed the description";
}

TEST(BadInput, InvalidJson) {
    const ScratchDir dir;
    expectConfigError(dir, R"({"water": {"grid": )", {"invalid JSON"});
    expectConfigError(dir, R"({"water": {"grid": 5}} trailing)", {"invalid JSON"});
    expectConfigError(dir, "{'water': 1}", {"invalid JSON"});
    expectConfigError(dir, "[1, 2]", {"must be an object"});
}

TEST(BadInput, UnknownKey) {
    const ScratchDir dir;
    expectConfigError(dir, R"({"water": {"gird": 3}})", {"water.gird: unknown key"});
    expectConfigError(dir, R"({"watr": {}})", {"watr: unknown key"});
    expectSetError("water.gird", "3", {"unknown key 'water.gird'"});
    expectSetError("nothing", "3", {"unknown key 'nothing'"});
}

TEST(BadInput, WrongType) {
    const ScratchDir dir;
    expectConfigError(dir, R"({"water": {"grid": "many"}})",
                      {"water.grid: must be a whole number"});
    expectConfigError(dir, R"({"water": {"grid": 2.5}})", {"water.grid"});
    expectConfigError(dir, R"({"camera": {"position": "up"}})", {"camera.position"});
    expectConfigError(dir, R"({"camera": {"collision": 3}})", {"camera.collision"});
    expectConfigError(dir, R"({"water": 5})", {"water: must be an object"});
    expectSetError("water.grid", "many", {"water.grid: must be a whole number"});
    expectSetError("camera.position", "[1, 2]", {"camera.position"});
    expectSetError("camera.yaw", "true", {"camera.yaw"});
}

TEST(BadInput, NegativeOrZeroScales) {
    const ScratchDir dir;
    expectConfigError(dir, R"({"terrain": {"heightfield": {"horizontalScale": -1}}})",
                      {"horizontalScale", "is invalid"});
    expectConfigError(dir, R"({"terrain": {"heightfield": {"verticalScale": -2}}})",
                      {"verticalScale", "is invalid"});
    expectConfigError(dir, R"({"water": {"horizontalScale": 0}})",
                      {"water.horizontalScale must be > 0, got 0"});
    expectConfigError(dir, R"({"skybox": {"scaleRatio": [1, 0, 1]}})",
                      {"skybox.scaleRatio must be > 0 in every component, got (1, 0, 1)"});
    expectSetError("water.horizontalScale", "-5", {"water.horizontalScale must be > 0, got -5"});
    expectSetError("water.textureRepeat", "0", {"water.textureRepeat must be > 0"});
    expectSetError("terrain.heightfield.horizontalScale", "-0.5", {"horizontalScale"});
    expectErrorNaming(
        [] { Heightfield::fromSamples(2, 2, std::vector<float>(4), {.verticalScale = -1.0f}); },
        {"terrain.heightfield.verticalScale", "is invalid"});
    // A heightfield scale of 0 is documented as "the default" (0.05 and the source type's), so
    // it is accepted and resolves to the default instead of being an error.
    const Heightfield field =
        Heightfield::fromSamples(2, 2, std::vector<float>(4), {.horizontalScale = 0.0f});
    EXPECT_FLOAT_EQ(field.spacing().x, HeightfieldDesc::kDefaultHorizontalScale);
}

TEST(BadInput, GridZeroAndBillion) {
    const ScratchDir dir;
    expectConfigError(dir, R"({"water": {"grid": 0}})", {"water.grid", "got 0"});
    expectConfigError(dir, R"({"water": {"grid": 1000000000}})", {"water.grid", "got 1000000000"});
    expectSetError("water.grid", "0", {"water.grid", "got 0"});
    expectSetError("water.grid", "1000000000", {"water.grid", "got 1000000000"});
}

TEST(BadInput, WaveSteepnessOutOfRange) {
    const ScratchDir dir;
    expectConfigError(dir, R"({"water": {"waves": [{"steepness": 1.5}]}})",
                      {"steepness", "must be in [0, 1]"});
    expectConfigError(dir, R"({"water": {"waves": [{"steepness": -0.1}]}})",
                      {"steepness", "must be in [0, 1]"});
    expectSetError("water.waves", R"([{"steepness": 2}])", {"steepness", "must be in [0, 1]"});
}

} // namespace
} // namespace terrain::test
