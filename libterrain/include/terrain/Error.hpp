#pragma once

#include <stdexcept>
#include <string>

namespace terrain {

// The one exception type of libterrain. Its message names the file, field or GL object at fault
// and what would fix it. Per-frame calls never throw; loading, validation and creation do.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message)
        : std::runtime_error(message) {}
};

} // namespace terrain
