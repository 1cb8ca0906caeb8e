#pragma once

#include "gl/Gl.hpp"

#include <utility>

namespace terrain::gl {

namespace detail {
void countCreated();
void countDeleted();
} // namespace detail

// Owner of one GL object name: move-only, deletes its name once, in the destructor. A moved-from
// handle holds 0 and deletes nothing. `Deleter` is a type with `static void destroy(GLuint)`.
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
