#include "support/GlTest.hpp"

#include "gl/Buffer.hpp"
#include "gl/Framebuffer.hpp"
#include "gl/Program.hpp"
#include "gl/VertexArray.hpp"

#include <terrain/Camera.hpp>
#include <terrain/Error.hpp>
#include <terrain/ReflectionPass.hpp>

namespace terrain::test {
namespace {

// Draws flat-coloured quads in world space, honouring the pass's clip plane.
class QuadPainter {
public:
    QuadPainter() {
        program = gl::Program::create(
            {{"quad.vert",
              "#version 330 core\nlayout(location = 0) in vec3 aPosition;\n"
              "uniform mat4 uViewProjection;\nuniform vec4 uClipPlane;\n"
              "void main() {\n  gl_ClipDistance[0] = dot(vec4(aPosition, 1.0), uClipPlane);\n"
              "  gl_Position = uViewProjection * vec4(aPosition, 1.0);\n}\n"},
             {"quad.frag", "#version 330 core\nuniform vec4 uColour;\nout vec4 c;\nvoid main() { c "
                           "= uColour; }\n"}});
        vao = gl::VertexArray::create();
        vertices = gl::Buffer::create();
    }
    // An upright quad facing -z at depth z, spanning x in [x0, x1] and y in [y0, y1].
    void draw(const RenderView& view, float x0, float x1, float y0, float y1, float z,
              glm::vec4 colour) {
        const float v[18] = {x0, y0, z, x1, y0, z, x1, y1, z, x0, y0, z, x1, y1, z, x0, y1, z};
        vao.bind();
        vertices.upload(GL_ARRAY_BUFFER, std::as_bytes(std::span<const float>(v)));
        vao.floatAttribute(0, 3, 3 * sizeof(float), 0);
        program.use();
        program.uniform<glm::mat4>("uViewProjection").set(view.viewProjection());
        program.uniform<glm::vec4>("uClipPlane")
            .set(view.clipEnabled ? view.clipPlane : glm::vec4(0, 0, 0, 1));
        program.uniform<glm::vec4>("uColour").set(colour);
        glDisable(GL_CULL_FACE);
        glDrawArrays(GL_TRIANGLES, 0, 6);
    }
    gl::Program program;
    gl::VertexArray vao;
    gl::Buffer vertices;
};

using ReflectionPassGLTest = GlTest;

Camera cameraAt(glm::vec3 position, float yaw, float pitch) {
    Camera camera;
    camera.setPose(position, yaw, pitch);
    return camera;
}

TEST_F(ReflectionPassGLTest, ObjectAboveWaterIsMirroredAndBelowIsClipped) {
    ReflectionPass pass(*context, {.width = 128, .height = 96});
    const Camera camera = cameraAt({0.0f, 2.0f, 0.0f}, 90.0f, -15.0f); // looking along +z
    const Extent window{128, 96};
    QuadPainter painter;
    pass.render(camera, 0.0f, window, [&](const RenderView& view) {
        painter.draw(view, -1.0f, 1.0f, 0.5f, 2.0f, 10.0f, {1, 0, 0, 1});  // above the water
        painter.draw(view, 2.0f, 4.0f, -2.0f, -0.5f, 10.0f, {0, 1, 0, 1}); // below the water
    });
    const Image image = pass.readColour();
    ASSERT_EQ(image.width(), 128);

    // Where the water at the mirror image of the red quad's centre is on the main screen is
    // where the reflection target must be red (looked up with v flipped).
    const glm::mat4 viewProjection = camera.projectionMatrix(128.0f / 96.0f) * camera.viewMatrix();
    auto pixelOf = [&](glm::vec3 world) {
        const glm::vec4 clip = viewProjection * glm::vec4(world, 1.0f);
        const float u = clip.x / clip.w * 0.5f + 0.5f;
        const float v = clip.y / clip.w * 0.5f + 0.5f;
        const int x = int(u * 128.0f);
        const int rowFromTop = int(v * 96.0f); // lookup t = 1 - v; image rows run top down
        return (std::size_t(rowFromTop) * 128 + std::size_t(x)) * 4;
    };
    const std::size_t red = pixelOf({0.0f, -1.25f, 10.0f});
    EXPECT_EQ(image.u8()[red], 255);
    EXPECT_EQ(image.u8()[red + 3], 255) << "alpha marks reflected geometry";
    // The green quad is below the water: nothing of it may be in the target.
    int green = 0;
    for (std::size_t i = 0; i < image.u8().size(); i += 4) {
        green += image.u8()[i + 1] > 0 ? 1 : 0;
    }
    EXPECT_EQ(green, 0);
    // Where nothing was reflected the target stays transparent.
    EXPECT_EQ(image.u8()[3], 0);
}

TEST_F(ReflectionPassGLTest, TargetSizeIsItsOwnSetting) {
    ReflectionPass fixed(*context, {.width = 64, .height = 32});
    ReflectionPass scaled(*context, {.resolutionScale = 0.5f});
    const Camera camera;
    for (Extent window : {Extent{800, 600}, Extent{1920, 1080}, Extent{320, 200}}) {
        fixed.render(camera, -1.0f, window, [](const RenderView&) {});
        scaled.render(camera, -1.0f, window, [](const RenderView&) {});
        EXPECT_EQ(fixed.size(), (Extent{64, 32}));
        EXPECT_EQ(scaled.size(), (Extent{window.width / 2, window.height / 2}));
    }
}

TEST_F(ReflectionPassGLTest, RestoresTheCallersFramebufferAndViewport) {
    ReflectionPass pass(*context, {});
    const gl::Framebuffer mine = gl::Framebuffer::create();
    const gl::Texture colour =
        gl::Texture::createStorage2D(50, 40, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    mine.attach(GL_COLOR_ATTACHMENT0, colour);
    mine.bind();
    glViewport(3, 4, 40, 30);
    pass.render(Camera(), -1.0f, {800, 600}, [](const RenderView&) {});
    GLint bound = 0;
    GLint viewport[4] = {};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(GLuint(bound), mine.id());
    EXPECT_EQ(viewport[0], 3);
    EXPECT_EQ(viewport[1], 4);
    EXPECT_EQ(viewport[2], 40);
    EXPECT_EQ(viewport[3], 30);
}

TEST(ReflectionDescTest, InvalidValuesNameTheField) {
    EXPECT_THROW((ReflectionDesc{.resolutionScale = 0.0f}).validate(), Error);
    try {
        ReflectionDesc{.width = 10, .height = 0}.validate();
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("reflection.width"), std::string::npos);
    }
}

} // namespace
} // namespace terrain::test
