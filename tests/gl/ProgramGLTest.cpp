// Typed uniforms: every handle is resolved and checked when a program class is built, so a
// program and its shaders cannot drift apart unnoticed; the shared per-view block's layout is
// checked against its C++ mirror.
#include "support/GlTest.hpp"

#include "gl/Program.hpp"
#include "render/FrameBlock.hpp"
#include "render/Programs.hpp"

#include <terrain/Error.hpp>

#include <string>

namespace terrain::test {
namespace {

using ProgramGLTest = GlTest;

const char* const kVertex = "#version 330 core\n"
                            "uniform mat4 uMatrix;\n"
                            "uniform bool uFlag;\n"
                            "void main() { gl_Position = uFlag ? uMatrix[0] : vec4(0.0); }\n";
const char* const kFragment =
    "#version 330 core\n"
    "uniform vec3 uColour;\n"
    "uniform sampler2D uImage;\n"
    "out vec4 c;\n"
    "void main() { c = vec4(uColour, 1.0) * texture(uImage, vec2(0.5)); }\n";

gl::Program probe() {
    return gl::Program::create({{"probe.vert", kVertex}, {"probe.frag", kFragment}});
}

template <class Fn>
std::string errorOf(Fn&& fn) {
    try {
        fn();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST_F(ProgramGLTest, EveryLibraryProgramResolvesAllItsUniforms) {
    // Each constructor throws if a handle has no uniform, a uniform no handle, or the frame
    // block's layout differs from FrameBlockData.
    EXPECT_NO_THROW(detail::TerrainProgram());
    EXPECT_NO_THROW(detail::TerrainDepthProgram());
    EXPECT_NO_THROW(detail::WaterProgram());
    EXPECT_NO_THROW(detail::ParticleProgram());
    EXPECT_NO_THROW(detail::SkyDrawProgram());
    EXPECT_NO_THROW(detail::SkyProceduralBakeProgram());
    EXPECT_NO_THROW(detail::SkyPanoramaBakeProgram());
    EXPECT_NO_THROW(detail::MeshProgram());
}

TEST_F(ProgramGLTest, AShaderThatDoesNotCompileIsAGlError) {
    try {
        (void)gl::Program::create({{"broken.vert", "#version 330 core\nvoid main() { oops; }\n"},
                                   {"probe.frag", kFragment}});
        ADD_FAILURE() << "no Error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::Gl);
        EXPECT_NE(std::string(e.what()).find("broken.vert"), std::string::npos);
    }
}

TEST_F(ProgramGLTest, AMisspeltUniformIsAnErrorNamingIt) {
    const gl::Program program = probe();
    const std::string message = errorOf([&] { (void)program.uniform<glm::vec3>("uColor"); });
    EXPECT_NE(message.find("probe.vert+probe.frag"), std::string::npos) << message;
    EXPECT_NE(message.find("no active uniform 'uColor'"), std::string::npos) << message;
    try {
        (void)program.uniform<glm::vec3>("uColor");
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::Gl);
    }
}

TEST_F(ProgramGLTest, AUniformOfAnotherTypeIsAnError) {
    const gl::Program program = probe();
    // A float handle for a vec3, an int handle for a bool, a sampler for a matrix.
    EXPECT_NE(errorOf([&] { (void)program.uniform<float>("uColour"); }).find("'uColour' has GLSL"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { (void)program.uniform<int>("uFlag"); }).find("'uFlag' has GLSL"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { (void)program.sampler("uMatrix"); }).find("'uMatrix' has GLSL"),
              std::string::npos);
}

TEST_F(ProgramGLTest, AUniformNoHandleSetsIsAnError) {
    const gl::Program program = probe();
    const gl::Uniform<glm::mat4> matrix = program["uMatrix"];
    const gl::Uniform<bool> flag = program["uFlag"];
    const gl::Sampler image = program["uImage"];
    const std::string message = errorOf([&] { program.requireEveryUniformResolved(); });
    EXPECT_NE(message.find("no handle sets the active uniform(s) uColour"), std::string::npos)
        << message;
    const gl::Uniform<glm::vec3> colour = program["uColour"];
    EXPECT_NO_THROW(program.requireEveryUniformResolved());
    // The handles set what they name.
    program.use();
    colour.set(glm::vec3(0.25f, 0.5f, 1.0f));
    flag.set(true);
    image.set(gl::TextureUnit{3});
    GLfloat value[3] = {};
    glGetUniformfv(program.id(), colour.location(), value);
    EXPECT_EQ(value[1], 0.5f);
    (void)matrix;
}

TEST_F(ProgramGLTest, AFrameBlockThatDiffersFromItsMirrorIsAnError) {
    // The members in another order: uEye moved ahead of uClipPlane.
    const char* vertex = "#version 330 core\n"
                         "layout(std140) uniform FrameBlock {\n"
                         "  mat4 uViewProjection; vec3 uEye; float uFogStart; vec4 uClipPlane;\n"
                         "  vec3 uToLight; float uFogEnd; vec4 uLightPosition; vec3 uLightColour;\n"
                         "  float uFogHeightDensity; vec3 uFogColour; float uFogHeightFalloff;\n"
                         "  bool uLit; bool uFogEnabled; vec2 uViewport; vec3 uSkyStretch;\n"
                         "  float uHazeDensity; vec4 uAmbientAbove; vec4 uAmbientBelow;\n"
                         "};\n"
                         "void main() { gl_Position = uViewProjection * uClipPlane; }\n";
    const gl::Program program = gl::Program::create({{"block.vert", vertex},
                                                     {"probe.frag", "#version 330 core\nout vec4 "
                                                                    "c;\nvoid main() { c = "
                                                                    "vec4(1.0); }\n"}});
    const std::string message = errorOf([&] { detail::FrameBlock::attach(program); });
    EXPECT_NE(message.find("uniform block 'FrameBlock': member 'uClipPlane' is at byte 80"),
              std::string::npos)
        << message;
}

} // namespace
} // namespace terrain::test
