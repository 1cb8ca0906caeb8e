#include "gl/Program.hpp"

#include "gl/ShaderSource.hpp"

#include <terrain/Error.hpp>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstring>
#include <regex>
#include <sstream>

namespace terrain::gl {
namespace {

struct ShaderDeleter {
    static void destroy(GLuint id) { glDeleteShader(id); }
};
using Shader = GlHandle<ShaderDeleter>;

GLenum stageOf(const std::string& name) {
    if (name.ends_with(".vert")) {
        return GL_VERTEX_SHADER;
    }
    if (name.ends_with(".frag")) {
        return GL_FRAGMENT_SHADER;
    }
    if (name.ends_with(".geom")) {
        return GL_GEOMETRY_SHADER;
    }
    throw Error("shader '" + name + "': name must end in .vert, .frag or .geom to give its stage");
}

std::string nthLine(const std::string& text, int number) {
    std::istringstream in(text);
    std::string line;
    for (int i = 1; std::getline(in, line); ++i) {
        if (i == number) {
            return line;
        }
    }
    return {};
}

// Quotes the source lines the log points at: "<source>:<line>" (Mesa: "0:12(5): error") or
// "<source>(<line>)" (NVIDIA: "0(12) : error"), where source k is files[k]. Each distinct place
// is quoted once, at most three, since drivers do not always name the right source string.
std::string quoteFailingLines(const std::string& log, const ShaderSource& source,
                              const std::string& mainText) {
    static const std::regex kLocation(R"((?:^|\n)(\d+)[:(](\d+))");
    std::string quoted;
    std::vector<std::pair<std::size_t, int>> seen;
    for (auto it = std::sregex_iterator(log.begin(), log.end(), kLocation);
         it != std::sregex_iterator() && seen.size() < 3; ++it) {
        const std::size_t file = std::stoul((*it)[1].str());
        const int line = std::stoi((*it)[2].str());
        if (file >= source.files.size() ||
            std::find(seen.begin(), seen.end(), std::make_pair(file, line)) != seen.end()) {
            continue;
        }
        seen.emplace_back(file, line);
        std::string text = mainText;
        if (file != 0) {
            try {
                text = loadShaderFile(source.files[file]);
            } catch (const Error&) {
                text.clear();
            }
        }
        quoted += "\n  at " + source.files[file] + ":" + std::to_string(line) + ": " +
                  nthLine(text, line);
    }
    return quoted;
}

Shader compile(const ShaderStage& stage) {
    const std::string mainText = stage.text.empty() ? loadShaderFile(stage.name) : stage.text;
    const ShaderSource source = preprocessShaderText(stage.name, mainText);
    Shader shader(glCreateShader(stageOf(stage.name)));
    const char* text = source.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader.id(), GLsizei(log.size()), nullptr, log.data());
        log.resize(std::strlen(log.c_str()));
        throw Error("shader '" + stage.name + "' failed to compile:\n" + log +
                    quoteFailingLines(log, source, mainText));
    }
    return shader;
}

} // namespace

Program Program::create(std::initializer_list<ShaderStage> stages,
                        const std::vector<std::string>& feedbackVaryings) {
    std::string name;
    std::vector<Shader> shaders;
    for (const ShaderStage& stage : stages) {
        name += (name.empty() ? "" : "+") + stage.name;
        shaders.push_back(compile(stage));
    }
    Program program(glCreateProgram(), name);
    program.setLabel(name);
    for (const Shader& shader : shaders) {
        glAttachShader(program.id(), shader.id());
    }
    if (!feedbackVaryings.empty()) {
        std::vector<const char*> names;
        for (const std::string& varying : feedbackVaryings) {
            names.push_back(varying.c_str());
        }
        glTransformFeedbackVaryings(program.id(), GLsizei(names.size()), names.data(),
                                    GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(program.id());
    for (const Shader& shader : shaders) {
        glDetachShader(program.id(), shader.id());
    }
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program.id(), GLsizei(log.size()), nullptr, log.data());
        log.resize(std::strlen(log.c_str()));
        throw Error("program '" + name + "' failed to link:\n" + log);
    }
    return program;
}

Program Program::fromFiles(const std::string& vertex, const std::string& fragment) {
    return create({{vertex, {}}, {fragment, {}}});
}

GLint Program::location(const char* uniform) const {
    auto it = m_locations.find(uniform);
    if (it == m_locations.end()) {
        it = m_locations.emplace(uniform, glGetUniformLocation(id(), uniform)).first;
    }
    return it->second;
}

void Program::set(const char* uniform, int value) const {
    glUniform1i(location(uniform), value);
}
void Program::set(const char* uniform, float value) const {
    glUniform1f(location(uniform), value);
}
void Program::set(const char* uniform, const glm::vec2& value) const {
    glUniform2fv(location(uniform), 1, glm::value_ptr(value));
}
void Program::set(const char* uniform, const glm::vec3& value) const {
    glUniform3fv(location(uniform), 1, glm::value_ptr(value));
}
void Program::set(const char* uniform, const glm::vec4& value) const {
    glUniform4fv(location(uniform), 1, glm::value_ptr(value));
}
void Program::set(const char* uniform, const glm::mat3& value) const {
    glUniformMatrix3fv(location(uniform), 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set(const char* uniform, const glm::mat4& value) const {
    glUniformMatrix4fv(location(uniform), 1, GL_FALSE, glm::value_ptr(value));
}

} // namespace terrain::gl
