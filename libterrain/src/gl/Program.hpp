#pragma once

#include "gl/GlHandle.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <initializer_list>
#include <string>
#include <unordered_map>
#include <vector>

namespace terrain::gl {

struct ProgramDeleter {
    static constexpr GLenum kLabelType = GL_PROGRAM;
    static void destroy(GLuint id) { glDeleteProgram(id); }
};

// One stage of a program: a shader file name from shaders/ (the stage comes from its extension:
// .vert, .frag, .geom) or, for tests and user code, source text given directly.
struct ShaderStage {
    std::string name;
    std::string text; // empty: load `name` from the shader library
};

// A linked GLSL program. Creation throws Error carrying the shader's name, the driver's log and
// the failing source line when a stage does not compile or the program does not link.
class Program : public GlHandle<ProgramDeleter> {
public:
    Program() = default;
    static Program create(std::initializer_list<ShaderStage> stages,
                          const std::vector<std::string>& feedbackVaryings = {});
    // Convenience: create({{vertex}, {fragment}}).
    static Program fromFiles(const std::string& vertex, const std::string& fragment);

    void use() const { glUseProgram(id()); }
    // Uniform location (cached); -1 when the program has no active uniform of that name.
    GLint location(const char* name) const;

    void set(const char* name, int value) const;
    void set(const char* name, float value) const;
    void set(const char* name, const glm::vec2& value) const;
    void set(const char* name, const glm::vec3& value) const;
    void set(const char* name, const glm::vec4& value) const;
    void set(const char* name, const glm::mat3& value) const;
    void set(const char* name, const glm::mat4& value) const;

    const std::string& name() const { return m_name; }

private:
    Program(GLuint id, std::string name)
        : GlHandle(id)
        , m_name(std::move(name)) {}
    std::string m_name;
    mutable std::unordered_map<std::string, GLint> m_locations;
};

} // namespace terrain::gl
