#pragma once

#include "support/GlTest.hpp"

#include <terrain/Camera.hpp>
#include <terrain/Image.hpp>
#include <terrain/SceneDesc.hpp>

#include <glm/vec3.hpp>

namespace terrain::test {

// A GL fixture that renders whole scenes at 160x120 and reads their pixels: the looks' tests
// (LookGLTest, WaterLookGLTest, ParticleLookGLTest) compare frames of the same pose.
class SceneFrameTest : public GlTest {
protected:
    void SetUp() override;

    // One frame of a new Scene of `desc` at `time` seconds; `frames` > 1 steps the scene by
    // 1/30 s between frames first (particles need a few).
    Image render(const SceneDesc& desc, const Camera& camera, double time = 0.0, int frames = 1);

public: // pose and pixel helpers, for the tests' own free functions too
    static Camera cameraAt(glm::vec3 position, float yaw, float pitch);
    int channel(const Image& image, int x, int y, int c) const;
    double luma(const Image& image, int x, int y) const;
    // Mean of channel c over rows [y0, y1).
    double rowsMean(const Image& image, int y0, int y1, int c) const;
};

} // namespace terrain::test
