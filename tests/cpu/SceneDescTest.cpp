#include <terrain/Error.hpp>
#include <terrain/SceneDesc.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace terrain {
namespace {

namespace fs = std::filesystem;

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(SceneDescTest, DefaultsAreTheReferenceEngines) {
    const SceneDesc d;
    EXPECT_FLOAT_EQ(d.water.level, -1.0f);
    EXPECT_FLOAT_EQ(d.water.horizontalScale, 200.0f);
    EXPECT_EQ(d.water.grid, 100);
    EXPECT_FLOAT_EQ(d.water.speed, 0.1f);
    ASSERT_EQ(d.water.waves.waves.size(), 2u);
    for (const GerstnerWave& w : d.water.waves.waves) {
        EXPECT_FLOAT_EQ(w.amplitude, 0.0f);
        EXPECT_NEAR(w.waveNumber(), 2.0f * std::numbers::pi_v<float> / 20.0f, 1e-6f);
        EXPECT_FLOAT_EQ(w.omega(), 1.0f);
    }
    EXPECT_FLOAT_EQ(d.water.terrainReflectionStrength, 0.9f);
    EXPECT_FLOAT_EQ(d.water.skyboxReflectionStrength, 0.3f);
    EXPECT_FLOAT_EQ(d.water.ambient, 0.2f);
    EXPECT_FLOAT_EQ(d.water.diffuse, 0.9f);
    EXPECT_FLOAT_EQ(d.water.specular, 0.5f);
    EXPECT_FLOAT_EQ(d.water.shininess, 64.0f);
    EXPECT_EQ(d.skybox.scaleRatio, glm::vec3(1.0f, 1.0f, 1.4f));
    EXPECT_EQ(d.withReferenceLook().light.position, glm::vec3(-10.0f, 6.0f, -10.0f));
    EXPECT_EQ(d.light.colour, glm::vec3(1.0f));
    EXPECT_EQ(d.camera.position, glm::vec3(-3.0f, 3.0f, -3.0f));
    EXPECT_FLOAT_EQ(d.camera.yaw, 45.0f);
    EXPECT_FLOAT_EQ(d.camera.pitch, -10.0f);
    EXPECT_FLOAT_EQ(d.camera.fov, 45.0f);
    EXPECT_FLOAT_EQ(d.camera.mouseSensitivity, 0.1f);
    EXPECT_FLOAT_EQ(d.camera.maxSpeed, 10.0f);
    EXPECT_FLOAT_EQ(d.camera.acceleration, 3.0f);
    EXPECT_FLOAT_EQ(d.camera.deceleration, 5.0f);
    EXPECT_FLOAT_EQ(d.camera.nearPlane, 0.1f);
    EXPECT_FLOAT_EQ(d.camera.farPlane, 100.0f);
}

TEST(SceneDescTest, JsonRoundTripIsIdentical) {
    SceneDesc d;
    d.water.grid = 37;
    d.water.waves.waves[1].amplitude = 0.4f;
    d.camera.yaw = 12.5f;
    d.skybox.panorama = "/abs/sky.exr";
    const std::string json = d.toJson();
    const SceneDesc back = SceneDesc::fromJson(json);
    EXPECT_EQ(back.toJson(), json);
    EXPECT_EQ(back.water.grid, 37);
    EXPECT_EQ(back, d);
}

TEST(SceneDescTest, PartialConfigKeepsDefaults) {
    const SceneDesc d = SceneDesc::fromJson(R"({"water": {"grid": 64}})");
    EXPECT_EQ(d.water.grid, 64);
    EXPECT_FLOAT_EQ(d.water.level, -1.0f);
    EXPECT_FLOAT_EQ(d.camera.maxSpeed, 10.0f);
}

TEST(SceneDescTest, ErrorsNameTheJsonPath) {
    EXPECT_NE(errorOf([] {
                  SceneDesc::fromJson(R"({"water": {"gird": 3}})", "x.json");
              }).find("x.json: water.gird: unknown key"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  SceneDesc::fromJson(R"({"water": {"grid": "many"}})");
              }).find("water.grid: must be a whole number"),
              std::string::npos);
    EXPECT_NE(
        errorOf([] { SceneDesc::fromJson(R"({"water": {"grid": 2.5}})"); }).find("water.grid"),
        std::string::npos);
    EXPECT_NE(errorOf([] { SceneDesc::fromJson(R"({"water": {"grid": 0}})"); }).find("water.grid"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  SceneDesc::fromJson(R"({"water": {"grid": 1000000000}})");
              }).find("water.grid"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  SceneDesc::fromJson(R"({"camera": {"maxSpeed": -1}})");
              }).find("camera.maxSpeed"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  SceneDesc::fromJson(R"({"camera": {"position": [1, 2]}})");
              }).find("camera.position"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  SceneDesc::fromJson(R"({"water": {"waves": [{"steepness": 3}]}})");
              }).find("steepness"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  SceneDesc::fromJson(R"({"water": {"waves": [{"speed": 3}]}})");
              }).find("water.waves[0].speed: unknown key"),
              std::string::npos);
    EXPECT_NE(
        errorOf([] { SceneDesc::fromJson(R"({"water": 5})"); }).find("water: must be an object"),
        std::string::npos);
    EXPECT_NE(errorOf([] {
                  SceneDesc::fromJson(R"({"water": {)", "broken.json");
              }).find("broken.json: invalid JSON"),
              std::string::npos);
    EXPECT_NE(errorOf([] { SceneDesc::fromJson("[1, 2]"); }).find("must be an object"),
              std::string::npos);
}

TEST(SceneDescTest, RelativePathsResolveAgainstTheConfigFolder) {
    const fs::path dir = fs::temp_directory_path() / "terrain-scenedesc-test";
    fs::create_directories(dir / "sub");
    std::ofstream(dir / "sub" / "scene.json")
        << R"({"water": {"texture": "textures/w.png"}, "skybox": {"panorama": "/abs/sky.exr"}})";
    const SceneDesc d = SceneDesc::load(dir / "sub" / "scene.json");
    EXPECT_EQ(d.water.texture, fs::absolute(dir / "sub") / "textures/w.png");
    EXPECT_EQ(d.skybox.panorama, fs::path("/abs/sky.exr"));
    EXPECT_NE(errorOf([&] { SceneDesc::load(dir / "missing.json"); }).find("missing.json"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { SceneDesc::load(dir); }).find("is a directory"), std::string::npos);
    fs::remove_all(dir);
}

TEST(SceneDescTest, SaveAndLoadAgree) {
    const fs::path dir = fs::temp_directory_path() / "terrain-scenedesc-save";
    fs::create_directories(dir);
    SceneDesc d;
    d.light.intensity = 2.0f;
    d.save(dir / "out.json");
    EXPECT_EQ(SceneDesc::load(dir / "out.json"), d);
    EXPECT_THROW(d.save(dir / "no-such-folder" / "x.json"), Error);
    EXPECT_THROW(d.save(dir), Error);
    fs::remove_all(dir);
}

TEST(SceneDescTest, SetOverridesOneKey) {
    SceneDesc d;
    d.set("water.grid", "200");
    EXPECT_EQ(d.water.grid, 200);
    d.set("camera.position", "[1, 2, 3]");
    EXPECT_EQ(d.camera.position, glm::vec3(1, 2, 3));
    d.set("water.texture", "my water.png");
    EXPECT_EQ(d.water.texture, fs::path("my water.png"));
    EXPECT_NE(errorOf([&] { d.set("water.gird", "3"); }).find("unknown key 'water.gird'"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { d.set("water.grid", "-4"); }).find("water.grid"), std::string::npos);
    EXPECT_EQ(d.water.grid, 200) << "a failed --set changes nothing";
}

TEST(SceneDescTest, LookKeysReadWriteAndCheck) {
    SceneDesc d;
    d.set("post.toneMapping", "none");
    EXPECT_EQ(d.post.toneMapping, ToneMapping::None);
    d.set("skybox.model", "gradient");
    EXPECT_EQ(d.skybox.model, SkyModel::Gradient);
    EXPECT_EQ(SceneDesc::fromJson(d.toJson()), d);
    EXPECT_NE(d.toJson().find("\"toneMapping\": \"none\""), std::string::npos);
    EXPECT_NE(errorOf([&] {
                  d.set("post.toneMapping", "filmic");
              }).find("post.toneMapping: must be \"none\" or \"aces\", got \"filmic\""),
              std::string::npos);
    EXPECT_NE(errorOf([&] { d.set("skybox.model", "3"); }).find("skybox.model"), std::string::npos);
    EXPECT_NE(errorOf([&] { d.set("post.exposure", "0"); }).find("post.exposure must be in (0"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { d.set("skybox.turbidity", "1"); }).find("skybox.turbidity"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { d.set("skybox.cloudCover", "1.5"); }).find("skybox.cloudCover"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { d.set("skybox.hazeDistance", "-3"); }).find("skybox.hazeDistance"),
              std::string::npos);
    // An enum holding a value outside its names (cast from a number) is named too.
    SceneDesc cast;
    cast.skybox.model = static_cast<SkyModel>(7);
    EXPECT_NE(errorOf([&] {
                  cast.validate();
              }).find("skybox.model must be \"gradient\" or \"preetham\", got 7"),
              std::string::npos);
}

TEST(SceneDescTest, ReferenceLookTurnsTheModernLookOff) {
    const SceneDesc modern;
    EXPECT_TRUE(modern.post.hdr);
    EXPECT_TRUE(modern.post.fxaa);
    EXPECT_EQ(modern.post.toneMapping, ToneMapping::Aces);
    EXPECT_EQ(modern.skybox.model, SkyModel::Preetham);
    const SceneDesc reference = modern.withReferenceLook();
    EXPECT_FALSE(reference.post.hdr);
    EXPECT_FALSE(reference.post.fxaa);
    EXPECT_EQ(reference.post.toneMapping, ToneMapping::None);
    EXPECT_EQ(reference.skybox.model, SkyModel::Gradient);
    EXPECT_FALSE(reference.skybox.clouds);
    EXPECT_FALSE(reference.skybox.aerialPerspective);
    EXPECT_EQ(reference.light.position.value(), LightDesc::kReferenceLightPosition);
    EXPECT_TRUE(modern.water.detailNormals && modern.water.refraction && modern.water.foam &&
                modern.water.microfacet && modern.reflection.hdr);
    EXPECT_FALSE(reference.water.detailNormals || reference.water.refraction ||
                 reference.water.foam || reference.water.microfacet || reference.reflection.hdr);
    EXPECT_TRUE(modern.weather.softParticles && modern.weather.rainStreaks);
    EXPECT_FALSE(reference.weather.softParticles || reference.weather.rainStreaks);
    EXPECT_EQ(reference.water.grid, modern.water.grid) << "data and other keys are kept";
    EXPECT_FALSE(SceneDesc::referenceAssets("/seed").post.hdr) << "the reference's data, its look";
    // referenceData is the same data in the modern look; the reference look of it is
    // referenceAssets exactly.
    const SceneDesc data = SceneDesc::referenceData("/seed");
    EXPECT_TRUE(data.post.hdr);
    EXPECT_EQ(data.terrain.heightmap, SceneDesc::referenceAssets("/seed").terrain.heightmap);
    EXPECT_EQ(data.withReferenceLook().pinned().toJson(),
              SceneDesc::referenceAssets("/seed").toJson());
}

TEST(SceneDescTest, ConfigurationReferenceIsUpToDate) {
    // docs/configuration.md embeds the generated table between markers; TERRAIN_BLESS=1 rewrites
    // it.
    const fs::path doc = fs::path(TERRAIN_DOCS_DIR) / "configuration.md";
    const std::string table = SceneDesc::configurationReference();
    const std::string begin = "<!-- generated: SceneDesc::configurationReference() -->\n";
    const std::string end = "<!-- end generated -->\n";
    std::ifstream in(doc);
    std::stringstream text;
    text << in.rdbuf();
    std::string content = text.str();
    const auto a = content.find(begin);
    const auto b = content.find(end);
    const char* bless = std::getenv("TERRAIN_BLESS");
    if (bless != nullptr && std::string(bless) == "1") {
        ASSERT_NE(a, std::string::npos) << doc << " lacks the generated markers";
        content = content.substr(0, a + begin.size()) + table + content.substr(b);
        std::ofstream(doc) << content;
        return;
    }
    ASSERT_NE(a, std::string::npos) << doc << " lacks the generated markers";
    ASSERT_NE(b, std::string::npos);
    EXPECT_EQ(content.substr(a + begin.size(), b - a - begin.size()), table)
        << "docs/configuration.md is stale: run the cpu tests with TERRAIN_BLESS=1";
    // Every key in the reference is a key the loader accepts: spot-check by loading the defaults.
    EXPECT_NO_THROW(SceneDesc::fromJson(SceneDesc().toJson()));
}

} // namespace
} // namespace terrain
