#include "support/SceneFrameTest.hpp"

#include <terrain/Scene.hpp>

namespace terrain::test {

void SceneFrameTest::SetUp() {
    width = 160;
    height = 120;
    GlTest::SetUp();
}

Image SceneFrameTest::render(const SceneDesc& desc, const Camera& camera, double time, int frames) {
    Scene scene(*context, desc);
    for (int i = 1; i < frames; ++i) {
        scene.update(camera, 1.0f / 30.0f);
    }
    scene.setTime(time);
    scene.render(camera);
    return context->readPixels();
}

Camera SceneFrameTest::cameraAt(glm::vec3 position, float yaw, float pitch) {
    Camera camera;
    camera.setPose(position, yaw, pitch);
    return camera;
}

int SceneFrameTest::channel(const Image& image, int x, int y, int c) const {
    return image.u8()[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4 + std::size_t(c)];
}

double SceneFrameTest::luma(const Image& image, int x, int y) const {
    return 0.299 * channel(image, x, y, 0) + 0.587 * channel(image, x, y, 1) +
           0.114 * channel(image, x, y, 2);
}

double SceneFrameTest::rowsMean(const Image& image, int y0, int y1, int c) const {
    double sum = 0.0;
    for (int y = y0; y < y1; ++y) {
        for (int x = 0; x < width; ++x) {
            sum += channel(image, x, y, c);
        }
    }
    return sum / double((y1 - y0) * width);
}

} // namespace terrain::test
