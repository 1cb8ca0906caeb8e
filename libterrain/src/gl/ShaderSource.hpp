#pragma once

#include <string>
#include <vector>

namespace terrain::gl {

// A shader's text after `#include "file.glsl"` lines were expanded, with `#line` directives so
// the driver's line numbers map back to files: source-string number k is files[k].
struct ShaderSource {
    std::string text;
    std::vector<std::string> files;
};

// The named shader file: embedded in the library, or read from the directory named by the
// environment variable TERRAIN_SHADER_DIR when it is set (for live editing). Throws Error when
// the file (or a file it includes) does not exist.
std::string loadShaderFile(const std::string& name);

// Loads `name` and expands its includes (each file at most once).
ShaderSource preprocessShader(const std::string& name);
// Same, for source text given directly (tests, user shaders); includes come from the library.
ShaderSource preprocessShaderText(const std::string& name, const std::string& text);

} // namespace terrain::gl
