#pragma once

// Typed handles to a program's uniforms, resolved once when a program class is built (see
// Program::uniform): setting one is a single glUniform call, with no name lookup, no string and
// no chance of a misspelt name silently writing to location -1.

#include "gl/Gl.hpp"
#include "gl/TextureUnit.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <span>
#include <type_traits>

namespace terrain::gl {

// The GLSL type a C++ value type sets, for the check at link time.
template <class T>
constexpr GLenum glslTypeOf() {
    if constexpr (std::is_same_v<T, float>) {
        return GL_FLOAT;
    } else if constexpr (std::is_same_v<T, int>) {
        return GL_INT;
    } else if constexpr (std::is_same_v<T, bool>) {
        return GL_BOOL;
    } else if constexpr (std::is_same_v<T, glm::vec2>) {
        return GL_FLOAT_VEC2;
    } else if constexpr (std::is_same_v<T, glm::vec3>) {
        return GL_FLOAT_VEC3;
    } else if constexpr (std::is_same_v<T, glm::vec4>) {
        return GL_FLOAT_VEC4;
    } else if constexpr (std::is_same_v<T, glm::mat3>) {
        return GL_FLOAT_MAT3;
    } else {
        static_assert(std::is_same_v<T, glm::mat4>, "no GLSL type for this C++ type");
        return GL_FLOAT_MAT4;
    }
}

// One uniform of type T of the program current when set() is called.
template <class T>
class Uniform {
public:
    Uniform() = default;
    explicit Uniform(GLint location)
        : m_location(location) {}
    void set(const T& value) const;
    GLint location() const { return m_location; }

private:
    GLint m_location = -1;
};

template <>
inline void Uniform<float>::set(const float& value) const {
    glUniform1f(m_location, value);
}
template <>
inline void Uniform<int>::set(const int& value) const {
    glUniform1i(m_location, value);
}
[[noreturn]] void throwFixedBoolMismatch(const char* name, bool fixed);

// A bool: a uniform, or a constant its program variant was compiled with (Program's FixedBool),
// where setting it checks that the value asked for is the one compiled in.
template <>
class Uniform<bool> {
public:
    Uniform() = default;
    explicit Uniform(GLint location)
        : m_location(location) {}
    static Uniform fixed(const char* name, bool value) {
        Uniform u;
        u.m_fixedName = name;
        u.m_fixedValue = value;
        return u;
    }
    void set(const bool& value) const {
        if (m_fixedName != nullptr) {
            if (value != m_fixedValue) {
                throwFixedBoolMismatch(m_fixedName, m_fixedValue);
            }
            return;
        }
        glUniform1i(m_location, value ? 1 : 0); // GLSL bools are set through the int call
    }
    GLint location() const { return m_location; }

private:
    GLint m_location = -1;
    const char* m_fixedName = nullptr;
    bool m_fixedValue = false;
};
template <>
inline void Uniform<glm::vec2>::set(const glm::vec2& value) const {
    glUniform2fv(m_location, 1, glm::value_ptr(value));
}
template <>
inline void Uniform<glm::vec3>::set(const glm::vec3& value) const {
    glUniform3fv(m_location, 1, glm::value_ptr(value));
}
template <>
inline void Uniform<glm::vec4>::set(const glm::vec4& value) const {
    glUniform4fv(m_location, 1, glm::value_ptr(value));
}
template <>
inline void Uniform<glm::mat3>::set(const glm::mat3& value) const {
    glUniformMatrix3fv(m_location, 1, GL_FALSE, glm::value_ptr(value));
}
template <>
inline void Uniform<glm::mat4>::set(const glm::mat4& value) const {
    glUniformMatrix4fv(m_location, 1, GL_FALSE, glm::value_ptr(value));
}

// A uniform array of float or vec2 (the Gerstner waves); set() writes the first values.size()
// elements.
template <class T>
class UniformArray {
public:
    UniformArray() = default;
    explicit UniformArray(GLint location)
        : m_location(location) {}
    void set(std::span<const T> values) const;

private:
    GLint m_location = -1;
};

template <>
inline void UniformArray<float>::set(std::span<const float> values) const {
    glUniform1fv(m_location, GLsizei(values.size()), values.data());
}
template <>
inline void UniformArray<glm::vec2>::set(std::span<const glm::vec2> values) const {
    if (values.empty()) {
        return;
    }
    glUniform2fv(m_location, GLsizei(values.size()), glm::value_ptr(values.front()));
}

// A sampler uniform: which texture unit it reads.
class Sampler {
public:
    Sampler() = default;
    explicit Sampler(GLint location)
        : m_location(location) {}
    void set(TextureUnit unit) const { glUniform1i(m_location, GLint(unit.index)); }

private:
    GLint m_location = -1;
};

} // namespace terrain::gl
