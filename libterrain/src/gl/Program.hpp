#pragma once

#include "gl/GlHandle.hpp"
#include "gl/Uniform.hpp"

#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <type_traits>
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

// A bool uniform compiled as a constant: its declaration `uniform bool NAME;` becomes
// `const bool NAME = value;`, so the compiler removes the branches it guards. Software
// rasterisers run both sides of a branch on a uniform (llvmpipe masks lanes instead of jumping),
// so a feature that is off still costs its full price there unless it is compiled out; a
// program made with fixed bools is a variant for one combination of features.
struct FixedBool {
    const char* name; // a string literal, "uName"
    bool value;
    friend bool operator==(const FixedBool& a, const FixedBool& b);
};

// A member of a std140 uniform block as the C++ mirror lays it out (offsetof), for the check
// that the driver's layout agrees.
struct BlockMember {
    const char* name;
    std::size_t offset;
};

// A linked GLSL program. Creation throws Error carrying the shader's name, the driver's log and
// the failing source line when a stage does not compile or the program does not link.
//
// Uniforms are reached through typed handles that a program class resolves once, right after
// linking (render/*Program.hpp): uniform<T>("uName") throws Error naming the program and the
// uniform when it is not active or has another GLSL type, and requireEveryUniformResolved()
// throws naming any active uniform no handle was made for, so a program class and its shaders
// cannot drift apart unnoticed.
//
// A program with fixed bools (a variant) is looser: a fixed bool's handle checks each value set
// against the constant it was compiled as (Error on a mismatch), and a uniform the constants left
// unused resolves to a handle that sets nothing. The same class built with nothing fixed keeps
// the strict checks (ProgramGLTest builds every library program that way).
class Program : public GlHandle<ProgramDeleter> {
public:
    Program() = default;
    static Program create(std::initializer_list<ShaderStage> stages,
                          const std::vector<std::string>& feedbackVaryings = {},
                          const std::vector<FixedBool>& fixed = {});
    // Convenience: create({{vertex}, {fragment}}).
    static Program fromFiles(const std::string& vertex, const std::string& fragment);

    void use() const { glUseProgram(id()); }

    template <class T>
    Uniform<T> uniform(const char* name) const {
        if constexpr (std::is_same_v<T, bool>) {
            if (const FixedBool* f = fixedBool(name)) {
                return Uniform<bool>::fixed(f->name, f->value);
            }
        }
        return Uniform<T>(resolve(name, glslTypeOf<T>(), 1));
    }
    // An array uniform of at least `length` elements ("uName", not "uName[0]").
    template <class T>
    UniformArray<T> uniformArray(const char* name, int length) const {
        return UniformArray<T>(resolve(name, glslTypeOf<T>(), length));
    }
    // A sampler of any sampler type (2D, cube, shadow, unsigned integer).
    Sampler sampler(const char* name) const;
    // program["uName"] becomes whichever handle it initialises (Uniform<T> or Sampler), so a
    // program class states each uniform's type once, in its member's declaration.
    class UniformRef {
    public:
        template <class T>
        operator Uniform<T>() const { // NOLINT(google-explicit-constructor): the point
            return program.uniform<T>(name);
        }
        operator Sampler() const { return program.sampler(name); } // NOLINT
        const Program& program;
        const char* name;
    };
    UniformRef operator[](const char* name) const { return {*this, name}; }
    // Throws Error listing the active uniforms (outside blocks) that no handle was resolved for.
    void requireEveryUniformResolved() const;
    // Binds the std140 block `name` to uniform buffer binding point `binding`, after checking
    // that its size is `size` and each member sits at the given offset. Throws Error naming the
    // program, the block and the first disagreement.
    void bindUniformBlock(const char* name, GLuint binding, std::size_t size,
                          std::span<const BlockMember> members) const;

    const std::string& name() const { return m_name; }
    const std::vector<FixedBool>& fixedBools() const { return m_fixed; }

private:
    struct ActiveUniform {
        std::string name; // without "[0]" for arrays
        GLenum type;
        int length;
        GLint location;
        bool resolved = false; // a handle was made for it
    };
    Program(GLuint id, std::string name)
        : GlHandle(id)
        , m_name(std::move(name)) {}
    void readActiveUniforms();
    GLint resolve(const char* name, GLenum type, int length) const;
    const FixedBool* fixedBool(const char* name) const;
    std::string m_name;
    std::vector<FixedBool> m_fixed;
    mutable std::vector<ActiveUniform> m_uniforms; // outside blocks, read once after linking
};

} // namespace terrain::gl
