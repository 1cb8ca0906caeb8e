#include "support/GerstnerTestWaves.hpp"
#include "support/GlTest.hpp"

#include "gl/Buffer.hpp"
#include "gl/Program.hpp"
#include "gl/VertexArray.hpp"
#include "render/GerstnerUniforms.hpp"

#include <terrain/GerstnerWaves.hpp>

#include <span>
#include <string>
#include <vector>

namespace terrain::test {
namespace {

using GerstnerGLTest = GlTest;

// Runs shaders/gerstner.glsl on the GPU for each rest point and reads position and normal back
// through transform feedback (no rasterisation).
constexpr const char* kFeedbackShader = R"(#version 330 core
#include "gerstner.glsl"
layout(location = 0) in vec2 aRest;
out vec3 vPosition;
out vec3 vNormal;
void main() {
    gerstnerEvaluate(aRest, vPosition, vNormal);
    gl_Position = vec4(vPosition, 1.0);
}
)";

struct Feedback {
    gl::Program program;
    GerstnerUniforms waves;
    gl::VertexArray vao;
    gl::Buffer rest;
    gl::Buffer captured;
    GLsizei points = 0;
};

Feedback makeFeedback(const std::vector<float>& restXz) {
    Feedback f;
    f.program = gl::Program::create({{"gerstner_feedback.vert", kFeedbackShader}},
                                    {"vPosition", "vNormal"});
    f.waves = GerstnerUniforms(f.program);
    f.program.requireEveryUniformResolved();
    f.points = GLsizei(restXz.size() / 2);
    f.vao = gl::VertexArray::create();
    f.vao.bind();
    f.rest = gl::Buffer::create(GL_ARRAY_BUFFER, std::span<const float>(restXz));
    f.vao.floatAttribute(0, 2, 2 * sizeof(float), 0);
    const std::vector<float> zeros(std::size_t(f.points) * 6, 0.0f);
    f.captured = gl::Buffer::create(GL_TRANSFORM_FEEDBACK_BUFFER, std::span<const float>(zeros),
                                    GL_STREAM_READ);
    return f;
}

// Interleaved (position, normal) per point, as the GPU computed them at `time`.
std::vector<float> runFeedback(const Feedback& f, const GerstnerWaves& waves, double time) {
    f.program.use();
    f.waves.set(waves, time);
    f.vao.bind();
    glEnable(GL_RASTERIZER_DISCARD);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, f.captured.id());
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, f.points);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    glDisable(GL_RASTERIZER_DISCARD);
    GLuint written = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &written);
    glDeleteQueries(1, &query);
    EXPECT_EQ(written, GLuint(f.points));
    std::vector<float> result(std::size_t(f.points) * 6);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, f.captured.id());
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(result.size() * sizeof(float)),
                       result.data());
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return result;
}

// A 17 x 17 grid of rest points around (5, -3), 48 units across, plus the far reference corner.
std::vector<float> restPoints() {
    std::vector<float> xz;
    for (int j = 0; j <= 16; ++j) {
        for (int i = 0; i <= 16; ++i) {
            xz.push_back(5.0f - 24.0f + 3.0f * float(i));
            xz.push_back(-3.0f - 24.0f + 3.0f * float(j) + 0.37f * float(i % 3));
        }
    }
    xz.push_back(200.0f);
    xz.push_back(-200.0f);
    return xz;
}

TEST_F(GerstnerGLTest, ShaderMatchesTheCpuWaves) {
    const std::vector<float> rest = restPoints();
    const Feedback feedback = makeFeedback(rest);
    const GerstnerWaves sets[] = {GerstnerWaves::referencePreset(1.0f), makeTestWaves(1),
                                  makeTestWaves(5), makeTestWaves(kMaxGerstnerWaves),
                                  GerstnerWaves{}};
    int compared = 0;
    for (const GerstnerWaves& waves : sets) {
        for (double t : {0.0, 3.7, 250.5, 86400.25}) {
            const std::vector<float> gpu = runFeedback(feedback, waves, t);
            for (GLsizei p = 0; p < feedback.points; ++p) {
                const float x = rest[2 * std::size_t(p)];
                const float z = rest[2 * std::size_t(p) + 1];
                const GerstnerSample cpu = waves.evaluate(x, z, t);
                const float* g = &gpu[6 * std::size_t(p)];
                const std::string where = std::to_string(waves.waves.size()) + " waves, t " +
                                          std::to_string(t) + ", point (" + std::to_string(x) +
                                          ", " + std::to_string(z) + ")";
                ASSERT_NEAR(g[0], cpu.position.x, 1e-4f) << where;
                ASSERT_NEAR(g[1], cpu.position.y, 1e-4f) << where;
                ASSERT_NEAR(g[2], cpu.position.z, 1e-4f) << where;
                ASSERT_NEAR(g[3], cpu.normal.x, 1e-4f) << where;
                ASSERT_NEAR(g[4], cpu.normal.y, 1e-4f) << where;
                ASSERT_NEAR(g[5], cpu.normal.z, 1e-4f) << where;
                ++compared;
            }
        }
    }
    EXPECT_EQ(compared, 5 * 4 * feedback.points);
}

TEST_F(GerstnerGLTest, ShaderMatchesTheBulkGrid) {
    // The renderer's usual pairing: the CPU grid (e.g. for export) and the GPU surface agree.
    const GerstnerGrid grid{
        .gridSize = 30, .extent = 60.0f, .centre = {-10.0f, 4.0f}, .level = 0.0f};
    std::vector<float> rest;
    const double step = double(grid.extent) / grid.gridSize;
    for (int j = 0; j <= grid.gridSize; ++j) {
        for (int i = 0; i <= grid.gridSize; ++i) {
            rest.push_back(float(double(grid.centre.x) - 0.5 * grid.extent + i * step));
            rest.push_back(float(double(grid.centre.y) - 0.5 * grid.extent + j * step));
        }
    }
    const Feedback feedback = makeFeedback(rest);
    const std::size_t n = grid.vertexCount();
    std::vector<float> x(n), y(n), z(n), nx(n), ny(n), nz(n);
    for (int count : {3, 8}) {
        const GerstnerWaves waves = makeTestWaves(count);
        for (double t : {1.0, 42.0}) {
            waves.evaluateGrid(grid, t, {x, y, z, nx, ny, nz});
            const std::vector<float> gpu = runFeedback(feedback, waves, t);
            for (std::size_t v = 0; v < n; ++v) {
                const float* g = &gpu[6 * v];
                ASSERT_NEAR(g[0], x[v], 1e-4f) << v;
                ASSERT_NEAR(g[1], y[v], 1e-4f) << v;
                ASSERT_NEAR(g[2], z[v], 1e-4f) << v;
                ASSERT_NEAR(g[3], nx[v], 1e-4f) << v;
                ASSERT_NEAR(g[4], ny[v], 1e-4f) << v;
                ASSERT_NEAR(g[5], nz[v], 1e-4f) << v;
            }
        }
    }
}

TEST_F(GerstnerGLTest, UniformArraysHoldTheSharedMaximum) {
    const gl::Program program = gl::Program::create({{"gerstner_feedback.vert", kFeedbackShader}},
                                                    {"vPosition", "vNormal"});
    GLint active = 0;
    glGetProgramiv(program.id(), GL_ACTIVE_UNIFORMS, &active);
    int arrays = 0;
    for (GLint i = 0; i < active; ++i) {
        char name[128] = {};
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program.id(), GLuint(i), sizeof(name), nullptr, &size, &type, name);
        if (std::string(name).starts_with("uGerstner") && std::string(name) != "uGerstnerCount") {
            EXPECT_EQ(size, kMaxGerstnerWaves) << name;
            ++arrays;
        }
    }
    EXPECT_EQ(arrays, 5) << "direction, wave number, amplitude, steepness, phase";
}

} // namespace
} // namespace terrain::test
