// The bad-input catalogue (docs/bad-input.md), the entries that need a GL context: skybox faces
// of different sizes, and bad image files given to a Scene (heightmap, textures, sky), which
// must fail with terrain::Error naming the file before anything is drawn.
#include "support/GlTest.hpp"

#include <terrain/Error.hpp>
#include <terrain/Image.hpp>
#include <terrain/Scene.hpp>
#include <terrain/Skybox.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>

namespace terrain::test {
namespace {

namespace fs = std::filesystem;

class BadInputGLTest : public GlTest {
protected:
    void SetUp() override {
        width = 32;
        height = 32;
        GlTest::SetUp();
        dir = scratchDir("bad-input-gl");
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override {
        fs::remove_all(dir);
        GlTest::TearDown();
    }

    fs::path writeFace(const std::string& name, int w, int h) const {
        Image image(w, h, 3, PixelType::U8);
        for (std::uint8_t& v : image.u8()) {
            v = 128;
        }
        image.save(dir / name);
        return dir / name;
    }

    SkyboxDesc sixFaces(int size) const {
        SkyboxDesc desc;
        for (std::size_t i = 0; i < 6; ++i) {
            desc.faces[i] = writeFace("face" + std::to_string(i) + ".png", size, size);
        }
        return desc;
    }

    fs::path dir;
};

void expectErrorNaming(const std::function<void()>& call,
                       std::initializer_list<std::string> parts) {
    std::string message = "(no error)";
    try {
        call();
    } catch (const Error& e) {
        message = e.what();
    }
    for (const std::string& part : parts) {
        EXPECT_NE(message.find(part), std::string::npos)
            << "message lacks '" << part << "': " << message;
    }
}

TEST_F(BadInputGLTest, SkyboxFacesOfDifferentSizes) {
    SkyboxDesc desc = sixFaces(8);
    EXPECT_NO_THROW(Skybox(*context, desc, {0, 1, 0}));
    desc.faces[2] = writeFace("big.png", 16, 16);
    expectErrorNaming(
        [&] {
            Skybox(*context, desc, {0, 1, 0});
        },
        {"big.png", "16x16 does not match", "face0.png", "same size"});
    // A face that is not square is refused the same way, even when it matches face 0's width.
    desc.faces[2] = writeFace("wide.png", 8, 4);
    expectErrorNaming([&] { Skybox(*context, desc, {0, 1, 0}); }, {"wide.png", "8x4", "square"});
    // Through a Scene, as terrain-demo's --set skybox.faces gives them.
    SceneDesc scene;
    scene.skybox = sixFaces(8);
    scene.skybox.faces[5] = writeFace("big.png", 16, 16);
    expectErrorNaming([&] { Scene(*context, scene); }, {"big.png", "does not match"});
}

TEST_F(BadInputGLTest, BadImageFilesGivenToASceneNameTheFile) {
    std::ofstream(dir / "text.png") << "not an image\n";
    std::ofstream(dir / "empty.png").close();
    SceneDesc heightmap;
    heightmap.terrain.heightmap = dir / "text.png";
    expectErrorNaming([&] { Scene(*context, heightmap); }, {"text.png", "cannot be read"});
    SceneDesc colour;
    colour.terrain.colourTexture = dir / "empty.png";
    expectErrorNaming([&] { Scene(*context, colour); }, {"empty.png", "empty (0 bytes)"});
    SceneDesc water;
    water.water.texture = dir / "none.png";
    expectErrorNaming([&] { Scene(*context, water); }, {"none.png", "does not exist"});
    SceneDesc panorama;
    panorama.skybox.panorama = dir / "text.png";
    expectErrorNaming([&] { Scene(*context, panorama); }, {"text.png", "cannot be read"});
}

} // namespace
} // namespace terrain::test
