// A streamed terrain through the renderer: it converges to the frame of the same field in
// memory, draws everywhere under a GPU budget too small to converge, converges again after a
// jump, and keeps drawing (logging once) when its file is truncated under it.
#include "support/CapturedWarnings.hpp"
#include "support/GdalRaster.hpp"
#include "support/GlTest.hpp"
#include "support/GoldenImage.hpp"

#include "gl/Gl.hpp"

#include <terrain/Camera.hpp>
#include <terrain/Error.hpp>
#include <terrain/HeightTile.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/Terrain.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace terrain::test {
namespace {

namespace fs = std::filesystem;

class StreamingGLTest : public GlTest {
protected:
    void SetUp() override {
        width = 160;
        height = 120;
        GlTest::SetUp();
        field = std::make_shared<Heightfield>(generateIsland({.seed = 1, .width = 513}));
        fitted = SceneDesc{}.fittedTo(*field);
        // Vertex normals on both sides: a streamed terrain has no full-resolution texture for
        // per-fragment ones.
        fitted.terrain.fragmentNormals = false;
        fitted.terrain.streaming.tileSize = 64;
    }

    // The terrain alone, lit, over black.
    Image frameOf(Terrain& terrain, const Camera& camera) {
        glBindFramebuffer(GL_FRAMEBUFFER, context->defaultFramebuffer());
        glViewport(0, 0, width, height);
        glEnable(GL_DEPTH_TEST);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        FrameInputs frame;
        frame.view.view = camera.viewMatrix();
        frame.view.projection = camera.projectionMatrix(float(width) / float(height));
        frame.view.eye = camera.position();
        frame.view.viewport = {width, height};
        frame.light = fitted.light;
        terrain.beginFrame();
        terrain.draw(frame);
        return context->readPixels();
    }

    // Frames until no patch draws a coarser tile than its own (at most `limit`); the last one.
    Image converged(Terrain& terrain, const Camera& camera, int limit = 40) {
        Image image;
        for (int k = 0; k < limit; ++k) {
            image = frameOf(terrain, camera);
            const TerrainStreamingStats s = terrain.streamingStats();
            if (s.coarserPatches == 0 && s.fadingPatches == 0) {
                return image;
            }
            terrain.waitForStreamedTiles();
        }
        ADD_FAILURE() << "not converged after " << limit << " frames";
        return image;
    }

    static std::size_t terrainPixels(const Image& image) {
        std::size_t n = 0;
        for (std::size_t i = 0; i < image.u8().size(); i += 4) {
            n += image.u8()[i] != 0 || image.u8()[i + 1] != 0 || image.u8()[i + 2] != 0 ? 1 : 0;
        }
        return n;
    }

    Camera nearCamera() const {
        // Low over the island's western shore, looking east across it.
        CameraDesc c = fitted.cameraDesc();
        c.position = {2.0f, 1.2f, 6.4f};
        c.yaw = 0.0f;
        c.pitch = -15.0f;
        return Camera(c);
    }

    std::shared_ptr<Heightfield> field;
    SceneDesc fitted;
};

TEST_F(StreamingGLTest, AStreamedFieldConvergesToTheFrameOfTheFieldInMemory) {
    const Camera camera = nearCamera();
    Terrain whole(*context, Heightfield(*field), fitted.terrain);
    const Image expected = frameOf(whole, camera);
    Terrain streamed(*context, HeightTileSource::fromHeightfield(field, 64), fitted.terrain);
    ASSERT_TRUE(streamed.streamed());
    EXPECT_EQ(streamed.heightfield().worldMin().x, field->worldMin().x);
    EXPECT_NEAR(streamed.heightfield().worldMax().z, field->worldMax().z, 1e-4f);
    const Image first = frameOf(streamed, camera);
    EXPECT_GT(streamed.streamingStats().coarserPatches, 0u); // only the resident levels so far
    const Image actual = converged(streamed, camera);
    writeTestOutput(actual, "streamed_converged." + tag() + ".png");
    // Down to fine levels near the eye. (Not quite the same patches as the field in memory:
    // the streamed tree's LOD heights come from the coarse copy, not from every sample.)
    auto finest = [](const Terrain& t) {
        int level = 99;
        for (const LodPatch& p : t.lastSelection().patches) {
            level = std::min(level, p.level);
        }
        return level;
    };
    // Finer than the resident levels (2 and 3): streamed tiles.
    EXPECT_LE(finest(whole), 1);
    EXPECT_EQ(finest(streamed), finest(whole));
    // The same surface: its heights are the field's at every vertex, so it covers the same
    // pixels; the shading differs a little, as a level's normals come from its own grid
    // points rather than from neighbouring samples.
    EXPECT_NEAR(double(terrainPixels(actual)), double(terrainPixels(expected)),
                0.002 * double(width * height));
    const ImageDifference d = compareImages(expected, actual, 32);
    EXPECT_LT(d.meanDifference, 2.0) << writeTestOutput(d.diff, "streamed_diff." + tag() + ".png");
    EXPECT_LT(d.outlierFraction, 0.02);
    const TerrainStreamingStats s = streamed.streamingStats();
    EXPECT_TRUE(s.enabled);
    EXPECT_GT(s.uploaded, 5u); // more than the resident levels
    EXPECT_GT(s.cpu.loaded, 0u);
    EXPECT_EQ(s.cpu.failed, 0u);
    EXPECT_GT(s.coarserFrames, 0u);
    EXPECT_EQ(s.coarserPatches, 0u);
    // Ground queries meet the ground that is drawn: in front of the eye, where fine tiles are
    // now in memory, Terrain::heightAt is at most half as far from the field's own heights as the
    // coarse copy is.
    double tileError = 0.0;
    double coarseError = 0.0;
    for (int k = 0; k < 24; ++k) {
        const float x = 2.0f + 0.25f * float(k);
        const float z = 6.4f + 0.05f * float(k % 5);
        const float truth = field->heightAt(x, z);
        EXPECT_EQ(whole.heightAt(x, z), truth);
        tileError += std::abs(double(streamed.heightAt(x, z) - truth));
        coarseError += std::abs(double(streamed.heightfield().heightAt(x, z) - truth));
    }
    EXPECT_GT(coarseError, 0.0);
    EXPECT_LT(tileError, 0.5 * coarseError) << tileError / 24 << " against " << coarseError / 24;
}

// An arriving tile morphs in from its parent level over fadeFrames instead of popping: the largest
// change from one frame to the next is smaller than without the fade, and the view still
// converges to the same frame.
TEST_F(StreamingGLTest, ArrivingTilesFadeInInsteadOfPopping) {
    const Camera camera = nearCamera();
    struct Run {
        double largestStep = 0.0;
        int fadingFrames = 0;
        Image last;
    };
    auto fly = [&](int fadeFrames) {
        TerrainDesc desc = fitted.terrain;
        desc.streaming.fadeFrames = fadeFrames;
        Terrain streamed(*context, HeightTileSource::fromHeightfield(field, 64), desc);
        Run run;
        Image before = frameOf(streamed, camera);
        for (int k = 0; k < 40; ++k) {
            streamed.waitForStreamedTiles();
            Image now = frameOf(streamed, camera);
            run.largestStep =
                std::max(run.largestStep, compareImages(before, now, 255).meanDifference);
            const TerrainStreamingStats s = streamed.streamingStats();
            run.fadingFrames += s.fadingPatches > 0 ? 1 : 0;
            before = std::move(now);
            if (s.coarserPatches == 0 && s.fadingPatches == 0) {
                break;
            }
        }
        EXPECT_EQ(streamed.streamingStats().fadingPatches, 0u) << "fadeFrames " << fadeFrames;
        EXPECT_EQ(streamed.streamingStats().coarserPatches, 0u) << "fadeFrames " << fadeFrames;
        run.last = std::move(before);
        return run;
    };
    const Run popping = fly(0);
    const Run fading = fly(8);
    EXPECT_EQ(popping.fadingFrames, 0);
    EXPECT_GE(fading.fadingFrames, 8);
    EXPECT_GT(popping.largestStep, 0.4); // the pop is there to soften (0.72 on llvmpipe)
    EXPECT_LT(fading.largestStep, 0.5 * popping.largestStep) // 0.21
        << fading.largestStep << " against " << popping.largestStep;
    const ImageDifference d = compareImages(popping.last, fading.last, 2);
    EXPECT_LE(d.maxDifference, 2) << writeTestOutput(d.diff, "streamed_fade." + tag() + ".png");
}

// Budgets that hold little more than the view's own tiles converge to the frame the default
// budgets do: the golden image (tests/golden/streamed_near.png).
TEST_F(StreamingGLTest, BudgetsJustAboveTheViewsTilesStillRenderTheGoldenImage) {
    const Camera camera = nearCamera();
    Terrain roomy(*context, HeightTileSource::fromHeightfield(field, 64), fitted.terrain);
    EXPECT_TRUE(matchesGolden(converged(roomy, camera), "streamed_near", tag()));
    const TerrainStreamingStats needed = roomy.streamingStats();
    const std::size_t tile = sizeof(HeightTile) + 67 * 67 * sizeof(float);
    TerrainDesc tight = fitted.terrain;
    tight.streaming.cpuBytes = needed.cpu.residentBytes + tile;
    tight.streaming.gpuBytes = (needed.gpuTiles + 1) * 67 * 67 * 5;
    ASSERT_LT(tight.streaming.gpuBytes, fitted.terrain.streaming.gpuBytes / 100);
    Terrain small(*context, HeightTileSource::fromHeightfield(field, 64), tight);
    EXPECT_TRUE(matchesGolden(converged(small, camera), "streamed_near", tag()));
    EXPECT_LE(small.streamingStats().gpuTiles, needed.gpuTiles + 1);
    EXPECT_LE(small.streamingStats().cpu.residentBytes, tight.streaming.cpuBytes);
}

TEST_F(StreamingGLTest, ATinyGpuBudgetStillDrawsTheWholeTerrain) {
    const Camera camera = nearCamera();
    Terrain whole(*context, Heightfield(*field), fitted.terrain);
    const std::size_t expected = terrainPixels(frameOf(whole, camera));
    TerrainDesc tiny = fitted.terrain;
    // The 5 resident tiles and 3 more, of 67^2 floats and as many bytes of hole mask.
    tiny.streaming.gpuBytes = 8 * 67 * 67 * 5;
    Terrain streamed(*context, HeightTileSource::fromHeightfield(field, 64), tiny);
    Image last;
    for (int k = 0; k < 10; ++k) {
        last = frameOf(streamed, camera);
        streamed.waitForStreamedTiles();
        EXPECT_NEAR(double(terrainPixels(last)), double(expected), 0.01 * double(width * height))
            << "frame " << k << ": " << writeTestOutput(last, "streamed_tiny." + tag() + ".png");
    }
    const TerrainStreamingStats s = streamed.streamingStats();
    EXPECT_LE(s.gpuTiles, 8u);
    EXPECT_GT(s.gpuEvicted + s.coarserFrames, 0u);
}

// Holes are cut, not filled: a block of NaN in front of the eye shows the background through a
// streamed terrain as it does through the field in memory (which drops whole cells; the
// streamed one drops the triangles touching a hole sample, so the outlines differ by a little).
TEST_F(StreamingGLTest, AStreamedFieldCutsItsHolesAsTheFieldInMemoryDoes) {
    std::vector<float> samples(field->heights().begin(), field->heights().end());
    const int w = field->width();
    for (int i = 230; i < 290; ++i) {
        for (int j = 150; j < 230; ++j) {
            samples[std::size_t(i) * std::size_t(w) + std::size_t(j)] = std::nanf("");
        }
    }
    const auto holed = std::make_shared<Heightfield>(
        Heightfield::fromWorldGrid(w, field->height(), std::move(samples), field->spacing(),
                                   field->origin(), std::nullopt, "island with a hole"));
    ASSERT_EQ(holed->holeCount(), 60u * 80u);
    const Camera camera = nearCamera();
    Terrain whole(*context, Heightfield(*field), fitted.terrain);
    const std::size_t solid = terrainPixels(frameOf(whole, camera));
    Terrain cut(*context, Heightfield(*holed), fitted.terrain);
    const Image expected = frameOf(cut, camera);
    writeTestOutput(expected, "streamed_hole_expected." + tag() + ".png");
    const std::size_t inMemory = terrainPixels(expected);
    ASSERT_LT(inMemory + 500, solid) << "the hole is in view";
    Terrain streamed(*context, HeightTileSource::fromHeightfield(holed, 64), fitted.terrain);
    const Image actual = converged(streamed, camera);
    writeTestOutput(actual, "streamed_hole." + tag() + ".png");
    // Filled, the hole would show terrain (about `solid` pixels); cut, about as many pixels as
    // in memory are missing.
    const double missing = double(solid) - double(terrainPixels(actual));
    EXPECT_NEAR(missing, double(solid - inMemory), 0.15 * double(solid - inMemory));
    const ImageDifference d = compareImages(expected, actual, 32);
    EXPECT_LT(d.outlierFraction, 0.03)
        << writeTestOutput(d.diff, "streamed_hole_diff." + tag() + ".png");
}

TEST_F(StreamingGLTest, AfterAJumpTheFrameConvergesToAStaticRenderOfThePose) {
    const Camera start(fitted.cameraDesc());
    const Camera there = nearCamera();
    Terrain flown(*context, HeightTileSource::fromHeightfield(field, 64), fitted.terrain);
    (void)converged(flown, start);
    const Image afterJump = converged(flown, there);
    Terrain fresh(*context, HeightTileSource::fromHeightfield(field, 64), fitted.terrain);
    const Image still = converged(fresh, there);
    const ImageDifference d = compareImages(afterJump, still, 2);
    EXPECT_LE(d.maxDifference, 2) << writeTestOutput(d.diff, "streamed_jump." + tag() + ".png");
}

TEST_F(StreamingGLTest, AFileTruncatedWhileItStreamsKeepsTheAncestorsAndLogsOnce) {
    const fs::path dir = scratchDir("streaming");
    fs::create_directories(dir);
    RasterSpec spec;
    spec.width = 513;
    spec.height = 513;
    spec.samples = hillSamples(513, 513, 0.0f, 400.0f);
    spec.geotransform = {500000.0, 30.0, 0.0, 4200000.0, 0.0, -30.0};
    spec.creationOptions = {"TILED=YES", "BLOCKXSIZE=64", "BLOCKYSIZE=64", "COMPRESS=DEFLATE"};
    spec.overviews = {2, 4, 8, 16};
    writeRaster(dir / "dem.tif", spec);
    std::vector<std::string> warnings;
    {
        const CapturedWarnings captured;
        TerrainDesc desc = fitted.terrain;
        desc.heightmap = dir / "dem.tif";
        desc.streaming.enabled = true;
        Terrain streamed(*context, desc);
        const SceneDesc dem = SceneDesc{.terrain = desc}.fittedTo(streamed.heightfield());
        // The full-resolution tiles come first in the file: cut it to a tenth, after the open.
        fs::resize_file(dir / "dem.tif", fs::file_size(dir / "dem.tif") / 10);
        // Low over the western edge, looking east: full resolution wanted near the eye.
        CameraDesc low = dem.cameraDesc();
        low.position = glm::vec3(-7000.0f, 700.0f, 0.0f);
        low.yaw = 0.0f;
        low.pitch = -12.0f;
        const Camera camera(low);
        Image last;
        for (int k = 0; k < 8; ++k) {
            last = frameOf(streamed, camera);
            streamed.waitForStreamedTiles();
        }
        EXPECT_GT(terrainPixels(last), std::size_t(width * height / 4))
            << writeTestOutput(last, "streamed_truncated." + tag() + ".png");
        EXPECT_GT(streamed.streamingStats().cpu.failed, 0u);
        warnings = captured.messages();
    }
    fs::remove_all(dir);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("dem.tif"), std::string::npos) << warnings[0];
}

// The tiles of a field whose resident levels (2 and up) average the samples around each point,
// as a file's overviews made by averaging do (so they stand off the samples where the ground
// curves), and whose finer tiles on the black squares of a checkerboard cannot be read: those
// places keep drawing their ancestor, beside neighbours that draw their own.
class AveragedCheckerboardSource final : public HeightTileSource {
public:
    explicit AveragedCheckerboardSource(std::shared_ptr<const Heightfield> field, int tileSize)
        : m_field(std::move(field)) {
        m_info = HeightTileSource::fromHeightfield(m_field, tileSize)->info();
        m_info.name = "averaged checkerboard";
    }

protected:
    void readPoints(int column0, int row0, int step, int count,
                    std::span<float> out) const override {
        const int level = std::countr_zero(unsigned(step));
        const int tile = m_info.tileSize;
        const int x = (column0 / step + 1) / tile;
        const int z = (row0 / step + 1) / tile;
        if (level < 2 && (x + z) % 2 == 0) {
            throw Error(ErrorCode::BadData,
                        "tile " + std::to_string(x) + ", " + std::to_string(z) + " is unreadable");
        }
        const int half = level < 2 ? 0 : step / 2;
        for (int b = 0; b < count; ++b) {
            for (int a = 0; a < count; ++a) {
                const int column = column0 + a * step;
                const int row = row0 + b * step;
                double sum = 0.0;
                int n = 0;
                for (int i = row - half; i <= row + half; ++i) {
                    for (int j = column - half; j <= column + half; ++j) {
                        sum += m_field->sample(std::clamp(i, 0, m_field->height() - 1),
                                               std::clamp(j, 0, m_field->width() - 1));
                        ++n;
                    }
                }
                out[std::size_t(b) * std::size_t(count) + std::size_t(a)] = float(sum / n);
            }
        }
    }

private:
    std::shared_ptr<const Heightfield> m_field;
};

// No cracks while tiles are missing: where a patch draws its ancestor's tile beside a neighbour
// that draws its own, the two meet along an edge whose points the two levels place at different
// heights; the patches' skirts close the gap, so nothing of the background shows through.
TEST_F(StreamingGLTest, PatchesDrawingAnAncestorBesideTheirOwnTilesLeaveNoCracks) {
    CameraDesc down = fitted.cameraDesc();
    down.position = {2.5f, 2.0f, 6.4f};
    down.yaw = 0.0f;
    down.pitch = -55.0f; // the terrain fills the frame; through a crack shows the black below it
    const Camera camera(down);
    Terrain whole(*context, Heightfield(*field), fitted.terrain);
    ASSERT_EQ(terrainPixels(frameOf(whole, camera)), std::size_t(width * height));
    const CapturedWarnings quiet; // the unreadable tiles are logged once
    Terrain streamed(*context, std::make_unique<AveragedCheckerboardSource>(field, 64),
                     fitted.terrain);
    Image last;
    for (int k = 0; k < 8; ++k) {
        last = frameOf(streamed, camera);
        streamed.waitForStreamedTiles();
    }
    last = frameOf(streamed, camera);
    const TerrainStreamingStats s = streamed.streamingStats();
    EXPECT_GE(s.cpu.failed, 2u);
    EXPECT_GT(s.coarserPatches, 4u); // ancestors drawn, beside patches with their own tiles
    EXPECT_GE(s.cpu.loaded, 2u);
    EXPECT_EQ(terrainPixels(last), std::size_t(width * height))
        << writeTestOutput(last, "streamed_seams." + tag() + ".png");
}

TEST_F(StreamingGLTest, AGpuBudgetBelowTheResidentLevelsIsAnErrorNamingIt) {
    TerrainDesc desc = fitted.terrain;
    desc.streaming.gpuBytes = 2 * 67 * 67 * 4;
    try {
        Terrain streamed(*context, HeightTileSource::fromHeightfield(field, 64), desc);
        ADD_FAILURE() << "accepted a GPU budget below the resident levels";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
        EXPECT_NE(std::string(e.what()).find("terrain.streaming.gpuBytes"), std::string::npos);
    }
}

// A GPU budget the driver cannot hold is an error naming it, not frames drawn from a texture
// without storage, and the context draws on. llvmpipe refuses ("image too large") the 2048
// layers of 515^2 floats (2.2 GB, and their 0.5 GB of hole masks) that a 4 GiB budget asks for,
// without allocating them (it held
// a 1.5 GB texture here, so its limit is about 2 GiB); a GPU that holds them has nothing for this
// test to check.
TEST_F(StreamingGLTest, AGpuBudgetTheDriverCannotHoldIsAnErrorAndTheContextDrawsOn) {
    const auto big = std::make_shared<Heightfield>(generateIsland({.seed = 1, .width = 1025}));
    TerrainDesc desc = SceneDesc{}.fittedTo(*big).terrain;
    desc.fragmentNormals = false;
    desc.streaming.tileSize = 512;
    desc.streaming.gpuBytes = std::size_t(4) << 30;
    const bool llvmpipe = context->rendererName().find("llvmpipe") != std::string::npos;
    try {
        Terrain streamed(*context, HeightTileSource::fromHeightfield(big, 512), desc);
        if (llvmpipe) {
            ADD_FAILURE() << "llvmpipe held a 2.2 GB texture array";
        } else {
            GTEST_SKIP() << "this driver holds a 2.2 GB texture array";
        }
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
        const std::string message = e.what();
        EXPECT_NE(message.find("out of memory for the streamed height tiles (2048 layers of "
                               "515^2 R32F and R8) (2591 MiB)"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("terrain.streaming.gpuBytes"), std::string::npos) << message;
    }
    // The driver reported it as a GL error too: provoked here, and checked.
    EXPECT_GE(context->glErrorCount(), 1u);
    expectedGlErrors = context->glErrorCount();
    // The same context draws a terrain within budget.
    Terrain streamed(*context, HeightTileSource::fromHeightfield(field, 64), fitted.terrain);
    EXPECT_GT(terrainPixels(converged(streamed, nearCamera())), std::size_t(width * height / 4));
}

} // namespace
} // namespace terrain::test
