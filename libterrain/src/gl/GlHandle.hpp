#pragma once

#include "gl/Gl.hpp"

#include <string_view>
#include <utility>

namespace terrain::gl {

namespace detail {
void countCreated();
void countDeleted();
} // namespace detail

// Owner of one GL object name: move-only, deletes its name once, in the destructor. A moved-from
// handle holds 0 and deletes nothing. `Deleter` is a type with `static void destroy(GLuint)` and
// `kLabelType`, the object's glObjectLabel identifier.
// Objects must be destroyed while their context (or one sharing with it) is current.
template <class Deleter>
class GlHandle {
public:
    GlHandle() = default;
    explicit GlHandle(GLuint id)
        : m_id(id) {
        if (m_id != 0) {
            detail::countCreated();
        }
    }
    ~GlHandle() { reset(); }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;
    GlHandle(GlHandle&& other) noexcept
        : m_id(std::exchange(other.m_id, 0)) {}
    GlHandle& operator=(GlHandle&& other) noexcept {
        if (this != &other) {
            reset();
            m_id = std::exchange(other.m_id, 0);
        }
        return *this;
    }

    GLuint id() const { return m_id; }
    // Names the object in the driver's debug messages and in GL debuggers (glObjectLabel, where
    // the driver has KHR_debug; nothing otherwise). Returns *this, for chaining at creation.
    GlHandle& setLabel(std::string_view label) {
        if (m_id != 0 && detail::t_current != nullptr && detail::t_current->hasObjectLabel) {
            glObjectLabel(Deleter::kLabelType, m_id, GLsizei(label.size()), label.data());
        }
        return *this;
    }
    explicit operator bool() const { return m_id != 0; }
    // Gives up ownership without deleting; the caller deletes the name.
    GLuint release() {
        if (m_id != 0) {
            detail::countDeleted();
        }
        return std::exchange(m_id, 0);
    }
    void reset() {
        if (m_id != 0) {
            Deleter::destroy(m_id);
            detail::countDeleted();
            m_id = 0;
        }
    }

private:
    GLuint m_id = 0;
};

} // namespace terrain::gl
