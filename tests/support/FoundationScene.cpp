#include "support/FoundationScene.hpp"

#include "gl/Buffer.hpp"
#include "gl/Framebuffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"
#include "render/Programs.hpp"
#include "render/TextureUnits.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <array>

namespace terrain::test {
namespace {

struct Vertex {
    float position[3];
    float normal[3];
    float uv[2];
};

// A unit quad in the xy plane facing +z.
constexpr std::array<Vertex, 6> kQuad = {{
    {{-1, -1, 0}, {0, 0, 1}, {0, 0}},
    {{1, -1, 0}, {0, 0, 1}, {1, 0}},
    {{1, 1, 0}, {0, 0, 1}, {1, 1}},
    {{-1, -1, 0}, {0, 0, 1}, {0, 0}},
    {{1, 1, 0}, {0, 0, 1}, {1, 1}},
    {{-1, 1, 0}, {0, 0, 1}, {0, 1}},
}};

Image checker() {
    Image image(8, 8, 3, PixelType::U8);
    auto p = image.u8();
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const bool light = ((x + y) & 1) == 0;
            std::uint8_t* px = &p[std::size_t(y * 8 + x) * 3];
            px[0] = light ? 240 : 40;
            px[1] = light ? 200 : 90;
            px[2] = light ? 80 : 160;
        }
    }
    return image;
}

} // namespace

Image renderFoundationScene(GlContext& context) {
    context.makeCurrent();
    const Extent size = context.framebufferSize();
    const detail::MeshProgram mesh;
    const gl::Buffer vertices =
        gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const Vertex>(kQuad.data(), kQuad.size()));
    const gl::VertexArray vao = gl::VertexArray::create();
    vao.floatAttribute(0, 3, sizeof(Vertex), offsetof(Vertex, position));
    vao.floatAttribute(1, 3, sizeof(Vertex), offsetof(Vertex, normal));
    vao.floatAttribute(2, 2, sizeof(Vertex), offsetof(Vertex, uv));
    const gl::Texture checkerTexture = gl::Texture::create2D(
        checker(), {.mipmaps = false, .minFilter = GL_NEAREST, .magFilter = GL_NEAREST});

    // Pass 1: the checker, unlit and tinted, into a 64x64 render target.
    const gl::Texture target =
        gl::Texture::createStorage2D(64, 64, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    const gl::Framebuffer framebuffer = gl::Framebuffer::create();
    framebuffer.attach(GL_COLOR_ATTACHMENT0, target);
    framebuffer.checkComplete("foundation pass 1");
    glViewport(0, 0, 64, 64);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    mesh.program.use();
    mesh.model.set(glm::mat4(1.0f));
    mesh.viewProjection.set(glm::mat4(1.0f));
    mesh.tint.set(glm::vec4(1.0f, 0.9f, 0.9f, 1.0f));
    mesh.lit.set(false);
    mesh.texture.set(detail::units::kColour);
    checkerTexture.bind(detail::units::kColour);
    vao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 6);

    // Pass 2: two lit quads crossing in depth, textured with pass 1, into the default target.
    glBindFramebuffer(GL_FRAMEBUFFER, context.defaultFramebuffer());
    glViewport(0, 0, size.width, size.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearColor(0.35f, 0.55f, 0.85f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const float aspect = float(size.width) / float(size.height);
    const glm::mat4 viewProjection =
        glm::perspective(glm::radians(45.0f), aspect, 0.1f, 100.0f) *
        glm::lookAt(glm::vec3(0.0f, 1.0f, 4.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    mesh.viewProjection.set(viewProjection);
    mesh.lit.set(true);
    mesh.toLight.set(glm::normalize(glm::vec3(-0.4f, 0.6f, 1.0f)));
    mesh.lightColour.set(glm::vec3(1.0f));
    mesh.eye.set(glm::vec3(0.0f, 1.0f, 4.0f));
    mesh.material.set(0.2f, 0.8f, 0.3f, 16.0f);
    target.bind(detail::units::kColour);
    const glm::mat4 models[2] = {
        glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), glm::vec3(0, 1, 0)),
        glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -0.2f, 0.0f)),
                    glm::radians(-40.0f), glm::vec3(0, 1, 0)),
    };
    const glm::vec4 tints[2] = {glm::vec4(1.0f), glm::vec4(0.6f, 1.0f, 0.7f, 1.0f)};
    for (int i = 0; i < 2; ++i) {
        mesh.model.set(models[i]);
        mesh.tint.set(tints[i]);
        glDrawArrays(GL_TRIANGLES, 0, 6);
    }
    glFinish();
    return context.readPixels();
}

} // namespace terrain::test
