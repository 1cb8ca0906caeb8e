// Typed uniforms: every handle is resolved and checked when a program class is built, so a
// program and its shaders cannot drift apart unnoticed; the shared per-view block's layout is
// checked against its C++ mirror.
#include "support/GlTest.hpp"

#include "gl/Program.hpp"
#include "gl/VertexArray.hpp"
#include "render/FrameBlock.hpp"
#include "render/ProgramVariants.hpp"
#include "render/Programs.hpp"

#include <terrain/Error.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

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

// A fragment shader whose colour a bool uniform picks, the other colour's uniform read only on
// the false side.
const char* const kPicking = "#version 330 core\n"
                             "uniform bool uRed; // a comment stays\n"
                             "uniform vec4 uOther;\n"
                             "out vec4 c;\n"
                             "void main() { c = uRed ? vec4(1.0, 0.0, 0.0, 1.0) : uOther; }\n";

gl::Program picking(const std::vector<gl::FixedBool>& fixed) {
    return gl::Program::create({{"fullscreen.vert", {}}, {"picking.frag", kPicking}}, {}, fixed);
}

// The colour of the frame's centre after drawing `program` over it (`set` sets its uniforms).
template <class SetUniforms>
std::array<std::uint8_t, 4> drawnCentre(GlContext& context, const gl::Program& program,
                                        SetUniforms&& set) {
    const gl::VertexArray empty = gl::VertexArray::create();
    glBindFramebuffer(GL_FRAMEBUFFER, context.defaultFramebuffer());
    glDisable(GL_DEPTH_TEST);
    program.use();
    set();
    empty.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    const Image frame = context.readPixels();
    const std::size_t centre = (std::size_t(frame.height() / 2) * std::size_t(frame.width()) +
                                std::size_t(frame.width() / 2)) *
                               4;
    const std::uint8_t* p = frame.u8().data() + centre;
    return {p[0], p[1], p[2], p[3]};
}

TEST_F(ProgramGLTest, AFixedBoolIsCompiledAsItsValue) {
    using Rgba = std::array<std::uint8_t, 4>;
    // Nothing fixed: the uniform picks at run time.
    const gl::Program dynamic = picking({});
    const gl::Uniform<bool> red = dynamic["uRed"];
    const gl::Uniform<glm::vec4> other = dynamic["uOther"];
    EXPECT_NO_THROW(dynamic.requireEveryUniformResolved());
    EXPECT_EQ(drawnCentre(*context, dynamic,
                          [&] {
                              red.set(false);
                              other.set(glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
                          }),
              (Rgba{0, 0, 255, 255}));

    // Fixed true: no uniform is left (uOther was read only on the false side), and setting the
    // bool to what it was compiled as does nothing, to the other value is an error naming it.
    const gl::Program fixedRed = picking({{"uRed", true}});
    EXPECT_EQ(fixedRed.fixedBools().size(), 1u);
    GLint active = -1;
    glGetProgramiv(fixedRed.id(), GL_ACTIVE_UNIFORMS, &active);
    EXPECT_EQ(active, 0);
    const gl::Uniform<bool> redFixed = fixedRed["uRed"];
    const gl::Uniform<glm::vec4> otherUnused = fixedRed["uOther"]; // unused: sets nothing
    EXPECT_EQ(otherUnused.location(), -1);
    EXPECT_NO_THROW(fixedRed.requireEveryUniformResolved());
    EXPECT_EQ(drawnCentre(*context, fixedRed,
                          [&] {
                              redFixed.set(true);
                              otherUnused.set(glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
                          }),
              (Rgba{255, 0, 0, 255}));
    const std::string message = errorOf([&] { redFixed.set(false); });
    EXPECT_NE(message.find("uniform 'uRed' was compiled as true"), std::string::npos) << message;

    // Fixed false: the other side, from its uniform.
    const gl::Program fixedOther = picking({{"uRed", false}});
    const gl::Uniform<glm::vec4> otherUsed = fixedOther["uOther"];
    EXPECT_GE(otherUsed.location(), 0);
    EXPECT_EQ(drawnCentre(*context, fixedOther,
                          [&] { otherUsed.set(glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)); }),
              (Rgba{0, 255, 0, 255}));
}

TEST_F(ProgramGLTest, AFixedBoolTheShadersDoNotDeclareIsAnError) {
    // Misspelt, or a uniform of another type: a variant must not silently fix nothing.
    std::string message = errorOf([&] { (void)picking({{"uRedd", true}}); });
    EXPECT_NE(message.find("fullscreen.vert+picking.frag': fixed bool 'uRedd' is not declared"),
              std::string::npos)
        << message;
    message = errorOf([&] { (void)picking({{"uOther", true}}); });
    EXPECT_NE(message.find("fixed bool 'uOther' is not declared"), std::string::npos) << message;
}

TEST_F(ProgramGLTest, AVariantStillRefusesAnActiveUniformNoHandleSets) {
    const gl::Program fixedOther = picking({{"uRed", false}});
    const std::string message = errorOf([&] { fixedOther.requireEveryUniformResolved(); });
    EXPECT_NE(message.find("no handle sets the active uniform(s) uOther"), std::string::npos)
        << message;
}

// A program class's variants: one per combination asked for, kept and handed out again; with the
// context's variants off, the program with nothing fixed whatever is asked.
TEST_F(ProgramGLTest, VariantsAreMadeOncePerCombinationAndNotWithVariantsOff) {
    detail::ProgramVariants<detail::PostProgram> variants;
    const detail::PostProgram& fxaa = variants.get({{"uFxaa", true}});
    const detail::PostProgram& plain = variants.get({{"uFxaa", false}});
    EXPECT_NE(&fxaa, &plain);
    EXPECT_EQ(&variants.get({{"uFxaa", true}}), &fxaa);
    EXPECT_EQ(variants.size(), 2u);
    EXPECT_EQ(fxaa.program.fixedBools().size(), 1u);

    context->setShaderVariants(false);
    const detail::PostProgram& branching = variants.get({{"uFxaa", true}});
    EXPECT_TRUE(branching.program.fixedBools().empty());
    EXPECT_EQ(&variants.get({{"uFxaa", false}}), &branching);
    EXPECT_EQ(variants.size(), 3u);
    context->setShaderVariants(true);
    EXPECT_EQ(&variants.get({{"uFxaa", true}}), &fxaa);
}

} // namespace
} // namespace terrain::test
