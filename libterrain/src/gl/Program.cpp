#include "gl/Program.hpp"

#include "gl/ShaderSource.hpp"

#include <terrain/Error.hpp>

#include <algorithm>
#include <cstdio>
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
    throw Error(ErrorCode::Gl,
                "shader '" + name + "': name must end in .vert, .frag or .geom to give its stage");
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

// Rewrites each line `uniform bool NAME;` (a comment may follow) of a fixed bool into a constant
// of the same line, so line numbers stay; marks in `found` which fixed bools the text declares.
void fixBools(std::string& text, const std::vector<FixedBool>& fixed, std::vector<bool>& found) {
    if (fixed.empty()) {
        return;
    }
    std::string out;
    out.reserve(text.size());
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        std::smatch m;
        static const std::regex kBool(R"(^\s*uniform\s+bool\s+(\w+)\s*;(.*)$)");
        if (line.find("bool") != std::string::npos && std::regex_match(line, m, kBool)) {
            // Copied out: `m` points into `line`, which the rewrite replaces.
            const std::string declared = m[1].str();
            const std::string rest = m[2].str();
            for (std::size_t i = 0; i < fixed.size(); ++i) {
                if (declared == fixed[i].name) {
                    line = std::string("const bool ") + fixed[i].name + " = " +
                           (fixed[i].value ? "true" : "false") + ";" + rest;
                    found[i] = true;
                    break;
                }
            }
        }
        out += line;
        out += '\n';
    }
    text = std::move(out);
}

Shader compile(const ShaderStage& stage, const std::vector<FixedBool>& fixed,
               std::vector<bool>& found) {
    const std::string mainText = stage.text.empty() ? loadShaderFile(stage.name) : stage.text;
    ShaderSource source = preprocessShaderText(stage.name, mainText);
    fixBools(source.text, fixed, found);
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
        throw Error(ErrorCode::Gl, "shader '" + stage.name + "' failed to compile:\n" + log +
                                       quoteFailingLines(log, source, mainText));
    }
    return shader;
}

} // namespace

bool operator==(const FixedBool& a, const FixedBool& b) {
    return a.value == b.value && std::strcmp(a.name, b.name) == 0;
}

void throwFixedBoolMismatch(const char* name, bool fixed) {
    throw Error(ErrorCode::Gl, std::string("uniform '") + name + "' was compiled as " +
                                   (fixed ? "true" : "false") +
                                   " in this program variant; set to the other value, it needs "
                                   "another variant");
}

Program Program::create(std::initializer_list<ShaderStage> stages,
                        const std::vector<std::string>& feedbackVaryings,
                        const std::vector<FixedBool>& fixed) {
    std::string name;
    std::vector<Shader> shaders;
    std::vector<bool> found(fixed.size(), false);
    for (const ShaderStage& stage : stages) {
        name += (name.empty() ? "" : "+") + stage.name;
        shaders.push_back(compile(stage, fixed, found));
    }
    for (std::size_t i = 0; i < fixed.size(); ++i) {
        if (!found[i]) {
            throw Error(ErrorCode::Gl, "program '" + name + "': fixed bool '" + fixed[i].name +
                                           "' is not declared as `uniform bool " + fixed[i].name +
                                           ";` in its shaders");
        }
    }
    Program program(glCreateProgram(), name);
    program.m_fixed = fixed;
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
        throw Error(ErrorCode::Gl, "program '" + name + "' failed to link:\n" + log);
    }
    program.readActiveUniforms();
    return program;
}

Program Program::fromFiles(const std::string& vertex, const std::string& fragment) {
    return create({{vertex, {}}, {fragment, {}}});
}

void Program::readActiveUniforms() {
    GLint count = 0;
    glGetProgramiv(id(), GL_ACTIVE_UNIFORMS, &count);
    GLint longest = 0;
    glGetProgramiv(id(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
    std::string buffer(std::size_t(std::max(longest, 1)), '\0');
    for (GLuint i = 0; i < GLuint(count); ++i) {
        GLint block = -1;
        glGetActiveUniformsiv(id(), 1, &i, GL_UNIFORM_BLOCK_INDEX, &block);
        if (block >= 0) {
            continue; // a block's members are checked by bindUniformBlock
        }
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(id(), i, GLsizei(buffer.size()), &length, &size, &type, buffer.data());
        std::string name(buffer.data(), std::size_t(length));
        if (name.ends_with("[0]")) {
            name.resize(name.size() - 3);
        }
        m_uniforms.push_back({name, type, size, glGetUniformLocation(id(), name.c_str())});
    }
}

namespace {

std::string hexOf(GLenum value) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", value);
    return hex;
}

bool isSampler(GLenum type) {
    switch (type) {
    case GL_SAMPLER_2D:
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_2D_SHADOW:
    case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_INT_SAMPLER_2D:
    case GL_SAMPLER_2D_ARRAY:
    case GL_SAMPLER_3D:
        return true;
    default:
        return false;
    }
}

} // namespace

GLint Program::resolve(const char* name, GLenum type, int length) const {
    for (ActiveUniform& u : m_uniforms) {
        if (u.name != name) {
            continue;
        }
        const bool typeMatches = type == 0 ? isSampler(u.type) : u.type == type;
        if (!typeMatches) {
            throw Error(ErrorCode::Gl, "program '" + m_name + "': uniform '" + name +
                                           "' has GLSL type " + hexOf(u.type) +
                                           ", not the type its handle sets");
        }
        if (u.length < length) {
            throw Error(ErrorCode::Gl, "program '" + m_name + "': uniform array '" + name +
                                           "' has " + std::to_string(u.length) +
                                           " elements, fewer than the " + std::to_string(length) +
                                           " its handle sets");
        }
        u.resolved = true;
        return u.location;
    }
    if (!m_fixed.empty()) {
        return -1; // a variant: its constants may have left this uniform unused
    }
    throw Error(ErrorCode::Gl,
                "program '" + m_name + "' has no active uniform '" + name +
                    "' (misspelt, or unused by the shaders and so removed by the compiler)");
}

const FixedBool* Program::fixedBool(const char* name) const {
    for (const FixedBool& f : m_fixed) {
        if (std::strcmp(f.name, name) == 0) {
            return &f;
        }
    }
    return nullptr;
}

Sampler Program::sampler(const char* name) const {
    return Sampler(resolve(name, 0, 1));
}

void Program::requireEveryUniformResolved() const {
    std::string missing;
    for (const ActiveUniform& u : m_uniforms) {
        if (!u.resolved) {
            missing += (missing.empty() ? "" : ", ") + u.name;
        }
    }
    if (!missing.empty()) {
        throw Error(ErrorCode::Gl,
                    "program '" + m_name + "': no handle sets the active uniform(s) " + missing);
    }
}

void Program::bindUniformBlock(const char* name, GLuint binding, std::size_t size,
                               std::span<const BlockMember> members) const {
    const std::string where = "program '" + m_name + "': uniform block '" + name + "'";
    const GLuint index = glGetUniformBlockIndex(id(), name);
    if (index == GL_INVALID_INDEX) {
        throw Error(ErrorCode::Gl, where + " is not active");
    }
    GLint dataSize = 0;
    glGetActiveUniformBlockiv(id(), index, GL_UNIFORM_BLOCK_DATA_SIZE, &dataSize);
    if (std::size_t(dataSize) != size) {
        throw Error(ErrorCode::Gl, where + " is " + std::to_string(dataSize) +
                                       " bytes; its C++ mirror is " + std::to_string(size));
    }
    for (const BlockMember& member : members) {
        GLuint memberIndex = GL_INVALID_INDEX;
        glGetUniformIndices(id(), 1, &member.name, &memberIndex);
        if (memberIndex == GL_INVALID_INDEX) {
            throw Error(ErrorCode::Gl, where + " has no member '" + member.name + "'");
        }
        GLint offset = -1;
        glGetActiveUniformsiv(id(), 1, &memberIndex, GL_UNIFORM_OFFSET, &offset);
        if (std::size_t(offset) != member.offset) {
            throw Error(ErrorCode::Gl, where + ": member '" + member.name + "' is at byte " +
                                           std::to_string(offset) + "; its C++ mirror puts it at " +
                                           std::to_string(member.offset));
        }
    }
    glUniformBlockBinding(id(), index, binding);
}

} // namespace terrain::gl
