#include "support/GlTest.hpp"

#include "gl/Buffer.hpp"
#include "gl/Framebuffer.hpp"
#include "gl/Program.hpp"
#include "gl/Renderbuffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"

#include <terrain/Error.hpp>
#include <terrain/GlObjectCount.hpp>

namespace terrain::test {
namespace {

using ObjectGLTest = GlTest;

TEST_F(ObjectGLTest, EachObjectIsDeletedExactlyOnce) {
    const std::int64_t before = liveGlObjectCount();
    GLuint bufferName = 0;
    {
        gl::Buffer buffer = gl::Buffer::create();
        bufferName = buffer.id();
        glBindBuffer(GL_ARRAY_BUFFER, bufferName); // a name is an object once bound
        EXPECT_EQ(glIsBuffer(bufferName), GL_TRUE);
        EXPECT_EQ(liveGlObjectCount(), before + 1);

        gl::Buffer moved = std::move(buffer);
        EXPECT_EQ(buffer.id(), 0u); // NOLINT(bugprone-use-after-move): moved-from holds nothing
        EXPECT_EQ(moved.id(), bufferName);
        EXPECT_EQ(liveGlObjectCount(), before + 1);

        gl::Buffer assigned;
        assigned = std::move(moved);
        EXPECT_EQ(assigned.id(), bufferName);
        EXPECT_EQ(glIsBuffer(bufferName), GL_TRUE) << "moving must not delete";
    }
    EXPECT_EQ(glIsBuffer(bufferName), GL_FALSE);
    EXPECT_EQ(liveGlObjectCount(), before);
}

// Labels name objects in the driver's messages and in GL debuggers; a program is labelled with
// its shader files by itself.
TEST_F(ObjectGLTest, ObjectsCarryTheirLabels) {
    if (!gl::isLoaded(gl::functionsOf(*context), "glGetObjectLabel")) {
        GTEST_SKIP() << "no KHR_debug on " << tag();
    }
    auto labelOf = [](GLenum type, GLuint id) {
        char text[128] = {};
        GLsizei length = 0;
        glGetObjectLabel(type, id, GLsizei(sizeof text), &length, text);
        return std::string(text, std::size_t(length));
    };
    gl::Buffer buffer = gl::Buffer::create();
    buffer.setLabel("test buffer");
    EXPECT_EQ(labelOf(GL_BUFFER, buffer.id()), "test buffer");
    const gl::Program program = gl::Program::fromFiles("skybox.vert", "skybox.frag");
    EXPECT_EQ(labelOf(GL_PROGRAM, program.id()), "skybox.vert+skybox.frag");
}

TEST_F(ObjectGLTest, MoveAssignmentDeletesTheOldObject) {
    const std::int64_t before = liveGlObjectCount();
    gl::Texture a = gl::Texture::createStorage2D(4, 4, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    gl::Texture b = gl::Texture::createStorage2D(4, 4, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    const GLuint oldName = a.id();
    a = std::move(b);
    EXPECT_EQ(glIsTexture(oldName), GL_FALSE);
    EXPECT_EQ(liveGlObjectCount(), before + 1);
    const GLuint released = a.release();
    EXPECT_EQ(a.id(), 0u);
    EXPECT_EQ(glIsTexture(released), GL_TRUE) << "release() hands the name over undeleted";
    glDeleteTextures(1, &released);
    EXPECT_EQ(liveGlObjectCount(), before);
}

TEST_F(ObjectGLTest, EveryKindIsCounted) {
    const std::int64_t before = liveGlObjectCount();
    {
        const gl::VertexArray vao = gl::VertexArray::create();
        const gl::Renderbuffer rb = gl::Renderbuffer::create(GL_RGBA8, 4, 4);
        const gl::Framebuffer fb = gl::Framebuffer::create();
        const gl::Texture depth = gl::Texture::createDepth(8, 8, true);
        const Image face(2, 2, 3, PixelType::U8);
        const gl::Texture cube =
            gl::Texture::createCube({&face, &face, &face, &face, &face, &face}, false);
        const gl::Program program = gl::Program::fromFiles("mesh.vert", "mesh.frag");
        EXPECT_EQ(liveGlObjectCount(), before + 6);
        EXPECT_EQ(cube.target(), GLenum(GL_TEXTURE_CUBE_MAP));
    }
    EXPECT_EQ(liveGlObjectCount(), before);
}

TEST_F(ObjectGLTest, TexturesKeepThePixelType) {
    for (PixelType type : {PixelType::U8, PixelType::U16, PixelType::F32}) {
        Image image(3, 2, 1, type);
        const gl::Texture texture = gl::Texture::create2D(image, {.mipmaps = false});
        GLint internal = 0;
        glBindTexture(GL_TEXTURE_2D, texture.id());
        // glGetTexLevelParameteriv is not in the table; the format choice is checked directly.
        (void)internal;
        const gl::TextureFormat f = gl::textureFormatFor(image, false);
        EXPECT_EQ(f.internalFormat, type == PixelType::U8    ? GLenum(GL_R8)
                                    : type == PixelType::U16 ? GLenum(GL_R16)
                                                             : GLenum(GL_R32F));
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    }
}

TEST_F(ObjectGLTest, CubeFacesOfDifferentSizesAreAnError) {
    const Image a(4, 4, 3, PixelType::U8);
    const Image b(8, 8, 3, PixelType::U8);
    try {
        gl::Texture::createCube({&a, &a, &b, &a, &a, &a}, false);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("face 2"), std::string::npos) << e.what();
    }
}

TEST_F(ObjectGLTest, IncompleteFramebufferNamesItsStatus) {
    const gl::Framebuffer fb = gl::Framebuffer::create();
    try {
        fb.checkComplete("empty target");
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("empty target"), std::string::npos) << message;
        EXPECT_NE(message.find("missing attachment"), std::string::npos) << message;
    }
    const gl::Texture colour =
        gl::Texture::createStorage2D(8, 8, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    fb.attach(GL_COLOR_ATTACHMENT0, colour);
    EXPECT_NO_THROW(fb.checkComplete("colour target"));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    EXPECT_EQ(gl::framebufferStatusName(GL_FRAMEBUFFER_UNSUPPORTED),
              "unsupported combination of attachment formats");
}

TEST_F(ObjectGLTest, BrokenShaderReportsNameLogAndLine) {
    const std::string vertex = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    const std::string fragment = "#version 330 core\nout vec4 c;\nvoid main() {\n"
                                 "    c = vec4(undefinedThing, 1.0);\n}\n";
    try {
        gl::Program::create({{"probe.vert", vertex}, {"probe.frag", fragment}});
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("probe.frag"), std::string::npos) << message;
        EXPECT_NE(message.find("undefinedThing"), std::string::npos) << message;
        EXPECT_NE(message.find("probe.frag:4"), std::string::npos) << message;
        EXPECT_NE(message.find("c = vec4(undefinedThing"), std::string::npos) << message;
    }
}

TEST_F(ObjectGLTest, ErrorsInIncludedFilesNameTheIncludedFile) {
    // lighting.glsl is included by mesh.frag; call its function wrongly from a test shader.
    const std::string fragment = "#version 330 core\n#include \"lighting.glsl\"\nout vec4 c;\n"
                                 "void main() { c = vec4(phong(1.0), 1.0); }\n";
    try {
        gl::Program::create({{"mesh.vert", {}}, {"caller.frag", fragment}});
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("caller.frag"), std::string::npos) << message;
        EXPECT_NE(message.find("caller.frag:4"), std::string::npos) << message;
    }
}

TEST_F(ObjectGLTest, LinkErrorNamesTheProgram) {
    // A function declared but defined in no stage compiles, and fails only at link time.
    const std::string vertex = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    const std::string fragment =
        "#version 330 core\nvec4 notDefined();\nout vec4 c;\nvoid main() { c = notDefined(); }\n";
    try {
        gl::Program::create({{"a.vert", vertex}, {"b.frag", fragment}});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("a.vert+b.frag"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("failed to link"), std::string::npos) << e.what();
    }
}

TEST_F(ObjectGLTest, UnknownShaderFileIsAnError) {
    EXPECT_THROW(gl::Program::fromFiles("nope.vert", "mesh.frag"), Error);
    EXPECT_THROW(gl::Program::create({{"mesh.txt", "void main(){}"}}), Error);
}

} // namespace
} // namespace terrain::test
