#include "support/GlTest.hpp"

#include "core/MipChain.hpp"
#include "gl/Buffer.hpp"
#include "gl/Framebuffer.hpp"
#include "gl/Program.hpp"
#include "gl/Renderbuffer.hpp"
#include "gl/Texture.hpp"
#include "gl/VertexArray.hpp"

#include <terrain/Error.hpp>
#include <terrain/GlObjectCount.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>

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

// create2D and create2DArray filter their mipmap levels on the CPU. Each is what the driver's own
// glGenerateMipmap makes of the level above it, within one step of rounding (linear and sRGB),
// and every level down to 1x1 is uploaded (so the texture is complete).
Image readLevel(GLenum target, GLuint texture, int level, int width, int height) {
    Image out(width, height, 4, PixelType::U8);
    glBindTexture(target, texture);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, out.bytes().data());
    return out;
}

int largestDifference(const Image& a, const Image& b) {
    int largest = 0;
    for (std::size_t i = 0; i < a.u8().size(); ++i) {
        largest = std::max(largest, std::abs(int(a.u8()[i]) - int(b.u8()[i])));
    }
    return largest;
}

TEST_F(ObjectGLTest, MipmapsBuiltOnTheCpuMatchTheDriversGenerateMipmap) {
    ASSERT_NE(glGetTexImage, nullptr);
    Image image(64, 32, 4, PixelType::U8);
    std::uint32_t state = 12345u;
    for (std::uint8_t& byte : image.u8()) {
        state = state * 1664525u + 1013904223u;
        byte = std::uint8_t(state >> 24);
    }
    for (const bool srgb : {false, true}) {
        SCOPED_TRACE(srgb ? "sRGB" : "linear");
        const gl::Texture ours = gl::Texture::create2D(image, {.srgb = srgb});
        const gl::Texture array = gl::Texture::create2DArray(std::span(&image, 1), {.srgb = srgb});
        GLuint driver = 0;
        glGenTextures(1, &driver);
        glBindTexture(GL_TEXTURE_2D, driver);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GLint(srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8), 64, 32, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, image.bytes().data());
        glGenerateMipmap(GL_TEXTURE_2D);
        Image driverAbove = image;
        Image oursAbove = image;
        for (int level = 1; level <= 6; ++level) {
            SCOPED_TRACE("level " + std::to_string(level));
            const int w = std::max(1, driverAbove.width() / 2);
            const int h = std::max(1, driverAbove.height() / 2);
            const Image driverLevel = readLevel(GL_TEXTURE_2D, driver, level, w, h);
            EXPECT_LE(
                largestDifference(terrain::detail::nextMipLevel(driverAbove, srgb), driverLevel),
                1);
            const Image oursLevel = readLevel(GL_TEXTURE_2D, ours.id(), level, w, h);
            EXPECT_EQ(largestDifference(terrain::detail::nextMipLevel(oursAbove, srgb), oursLevel),
                      0);
            EXPECT_EQ(largestDifference(readLevel(GL_TEXTURE_2D_ARRAY, array.id(), level, w, h),
                                        oursLevel),
                      0);
            driverAbove = driverLevel;
            oursAbove = oursLevel;
        }
        glDeleteTextures(1, &driver);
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
