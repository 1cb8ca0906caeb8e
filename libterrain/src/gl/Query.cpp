#include "gl/Query.hpp"

namespace terrain::gl {

bool TimerQuery::available() {
    return detail::t_current != nullptr && detail::t_current->hasTimerQueries;
}

TimerQuery TimerQuery::create() {
    GLuint id = 0;
    glGenQueries(1, &id);
    return TimerQuery(id);
}

void TimerQuery::begin() {
    glBeginQuery(GL_TIME_ELAPSED, id());
    m_issued = true;
}

void TimerQuery::end() {
    glEndQuery(GL_TIME_ELAPSED);
}

std::optional<std::uint64_t> TimerQuery::result(bool wait) const {
    if (!wait) {
        GLint ready = 0;
        glGetQueryObjectiv(id(), GL_QUERY_RESULT_AVAILABLE, &ready);
        if (ready == 0) {
            return std::nullopt;
        }
    }
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(id(), GL_QUERY_RESULT, &nanoseconds);
    return std::uint64_t(nanoseconds);
}

} // namespace terrain::gl
