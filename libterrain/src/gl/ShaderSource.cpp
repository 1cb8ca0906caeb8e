#include "gl/ShaderSource.hpp"

#include "gl/EmbeddedShaders.hpp"

#include <terrain/Error.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace terrain::gl {

std::string loadShaderFile(const std::string& name) {
    if (const char* dir = std::getenv("TERRAIN_SHADER_DIR"); dir != nullptr && *dir != '\0') {
        const std::filesystem::path path = std::filesystem::path(dir) / name;
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            throw Error(ErrorCode::Gl, "shader '" + name + "': cannot read '" + path.string() +
                                           "' (TERRAIN_SHADER_DIR is set to '" + dir + "')");
        }
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    for (const EmbeddedShader& shader : embeddedShaders()) {
        if (shader.name == name) {
            return std::string(shader.source);
        }
    }
    throw Error(ErrorCode::Gl, "shader '" + name + "': no such file was embedded from shaders/");
}

namespace {

void expand(const std::string& name, const std::string& text, ShaderSource& out, int depth) {
    if (depth > 16) {
        throw Error(ErrorCode::Gl, "shader '" + name + "': #include nested more than 16 deep");
    }
    const int fileIndex = int(out.files.size());
    out.files.push_back(name);
    if (depth > 0) {
        out.text += "#line 1 " + std::to_string(fileIndex) + "\n";
    }
    std::istringstream lines(text);
    std::string line;
    int lineNumber = 0;
    while (std::getline(lines, line)) {
        ++lineNumber;
        const auto first = line.find_first_not_of(" \t");
        const std::string_view trimmed =
            first == std::string::npos ? std::string_view() : std::string_view(line).substr(first);
        if (trimmed.starts_with("#version")) {
            out.text += line + "\n";
            out.text +=
                "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileIndex) + "\n";
            continue;
        }
        if (trimmed.starts_with("#include")) {
            const auto open = trimmed.find('"');
            const auto close = trimmed.rfind('"');
            if (open == std::string_view::npos || close == open) {
                throw Error(ErrorCode::Gl,
                            "shader '" + name + "' line " + std::to_string(lineNumber) +
                                ": malformed #include (write #include \"file.glsl\")");
            }
            const std::string included(trimmed.substr(open + 1, close - open - 1));
            if (std::find(out.files.begin(), out.files.end(), included) == out.files.end()) {
                expand(included, loadShaderFile(included), out, depth + 1);
            }
            out.text +=
                "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileIndex) + "\n";
            continue;
        }
        out.text += line + "\n";
    }
}

} // namespace

ShaderSource preprocessShaderText(const std::string& name, const std::string& text) {
    ShaderSource out;
    expand(name, text, out, 0);
    return out;
}

ShaderSource preprocessShader(const std::string& name) {
    return preprocessShaderText(name, loadShaderFile(name));
}

} // namespace terrain::gl
