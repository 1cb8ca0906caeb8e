#pragma once

#include <terrain/ErrorCode.hpp>

#include <stdexcept>
#include <string>

namespace terrain {

// The one exception type of libterrain. Its message names the file, field or GL object at fault
// and what would fix it; its code says which kind of failure it is, for programs (and tests)
// that branch on it rather than on the text. Per-frame calls never throw; loading, validation
// and creation do.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message, ErrorCode code = ErrorCode::Unspecified)
        : std::runtime_error(message)
        , m_code(code) {}
    Error(ErrorCode code, const std::string& message)
        : Error(message, code) {}
    ErrorCode code() const noexcept { return m_code; }

private:
    ErrorCode m_code;
};

} // namespace terrain
