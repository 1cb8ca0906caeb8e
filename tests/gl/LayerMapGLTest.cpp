// TerrainDesc::layerMaps: each layer's detail map bends the light and varies the colour of the
// layered material; a user's folder of maps replaces the procedural ones.
#include "support/GoldenImage.hpp"
#include "support/SceneFrameTest.hpp"

#include "core/TerrainLayerMaps.hpp"

#include <terrain/Error.hpp>
#include <terrain/ErrorCode.hpp>
#include <terrain/GlObjectCount.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/Scene.hpp>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace terrain::test {
namespace {

namespace fs = std::filesystem;

class LayerMapGLTest : public SceneFrameTest {
protected:
    void SetUp() override {
        SceneFrameTest::SetUp();
        folder = scratchDir("layer-map");
        fs::create_directories(folder);
    }
    void TearDown() override {
        fs::remove_all(folder);
        SceneFrameTest::TearDown();
    }

    // The four maps saved under the names terrain.layerMapFolder reads.
    void saveMaps(const std::vector<Image>& maps) const {
        for (std::size_t i = 0; i < maps.size(); ++i) {
            maps[i].save(folder / detail::terrainLayerFileName(int(i)));
        }
    }

    // Mean absolute luma difference between horizontal neighbours over the lower two thirds (the
    // island's slopes in the pose): how much fine detail the frame shows.
    double fineDetail(const Image& image) const {
        double sum = 0.0;
        int count = 0;
        for (int y = height / 3; y < height; ++y) {
            for (int x = 1; x < width; ++x) {
                sum += std::abs(luma(image, x, y) - luma(image, x - 1, y));
                ++count;
            }
        }
        return sum / count;
    }

    fs::path folder;
};

// A metre-scale look at the island's flank, from just above it: the layer maps' texels are
// resolved there (from afar they average out through their mipmaps, as they should).
Camera flank() {
    const Heightfield island = generateIsland({});
    const glm::vec3 target(4.0f, island.heightAt(4.0f, 6.0f), 6.0f); // grass beside rock
    const glm::vec3 eye = target + glm::vec3(-0.5f, 0.5f, 0.6f);
    const glm::vec3 d = glm::normalize(target - eye);
    return SceneFrameTest::cameraAt(eye, glm::degrees(std::atan2(d.z, d.x)),
                                    glm::degrees(std::asin(d.y)));
}

TEST_F(LayerMapGLTest, MapsAddFineDetailToTheLayers) {
    SceneDesc desc;
    const Image with = render(desc, flank());
    desc.terrain.layerMaps = false;
    const Image without = render(desc, flank());
    // The layers' colours and noise stay; the maps add texel-scale relief and shade on top.
    EXPECT_GT(fineDetail(with), fineDetail(without) * 1.5)
        << fineDetail(with) << " vs " << fineDetail(without);
    EXPECT_GT(compareImages(with, without, 12).outlierFraction, 0.1);
    EXPECT_LT(
        std::abs(rowsMean(with, height / 3, height, 1) - rowsMean(without, height / 3, height, 1)),
        25.0)
        << "the maps vary the layers' colours around them, not away from them";
}

TEST_F(LayerMapGLTest, FolderOfMapsReplacesTheProceduralOnes) {
    SceneDesc desc;
    const Image procedural = render(desc, flank());
    // The library's own maps as files (what terrain-make-assets writes) give the same frame.
    saveMaps(detail::proceduralTerrainLayerMaps(256));
    desc.terrain.layerMapFolder = folder;
    const ImageDifference same = compareImages(render(desc, flank()), procedural, 2);
    EXPECT_EQ(same.outlierFraction, 0.0) << "max difference " << same.maxDifference;
    // Flat maps (no bend, no shade, one height) take the detail away again.
    std::vector<Image> flat;
    for (int i = 0; i < 4; ++i) {
        Image image(8, 8, 4, PixelType::U8);
        for (std::uint8_t& v : image.u8()) {
            v = 128;
        }
        flat.push_back(std::move(image));
    }
    saveMaps(flat);
    const Image plain = render(desc, flank());
    EXPECT_LT(fineDetail(plain) * 1.5, fineDetail(procedural));
}

TEST_F(LayerMapGLTest, BadFoldersNameTheKeyAndTheFile) {
    SceneDesc desc;
    desc.terrain.layerMapFolder = folder;
    std::vector<Image> maps = detail::proceduralTerrainLayerMaps(32);
    maps.pop_back(); // no layer-snow.png
    saveMaps(maps);
    const std::int64_t objectsBefore = liveGlObjectCount();
    auto expectError = [&](ErrorCode code, const std::string& file) {
        try {
            Scene scene(*context, desc);
            ADD_FAILURE() << "expected an error naming " << file;
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), code) << e.what();
            EXPECT_NE(std::string(e.what()).find("terrain.layerMapFolder"), std::string::npos)
                << e.what();
            EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
        }
    };
    expectError(ErrorCode::Io, "layer-snow.png");
    detail::proceduralTerrainLayerMaps(16)[3].save(folder / "layer-snow.png");
    expectError(ErrorCode::BadData, "layer-snow.png"); // 16^2 beside 32^2
    Image grey(32, 32, 1, PixelType::U8);
    grey.save(folder / "layer-rock.png");
    expectError(ErrorCode::BadData, "layer-rock.png"); // one channel
    // The scenes that failed part-way through their terrain left no GL object behind.
    EXPECT_EQ(liveGlObjectCount(), objectsBefore);
}

} // namespace
} // namespace terrain::test
