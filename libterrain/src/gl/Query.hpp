#pragma once

#include "gl/GlHandle.hpp"

#include <cstdint>
#include <optional>

namespace terrain::gl {

struct QueryDeleter {
    static constexpr GLenum kLabelType = GL_QUERY;
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

// A GL_TIME_ELAPSED query: the GPU time between begin() and end(). GL names a query object only
// once it has been begun, so this one says whether it has (a result is asked of it only then).
class TimerQuery : public GlHandle<QueryDeleter> {
public:
    TimerQuery() = default;
    // Whether the current context has timer queries (GL 3.3, ARB_timer_query).
    static bool available();
    static TimerQuery create();

    void begin();
    static void end();
    bool issued() const { return m_issued; }
    // The elapsed nanoseconds once the GPU has them; nothing while pending (never waits unless
    // `wait`). Only for an issued query.
    std::optional<std::uint64_t> result(bool wait) const;

private:
    using GlHandle::GlHandle;
    bool m_issued = false;
};

} // namespace terrain::gl
