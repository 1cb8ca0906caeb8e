#pragma once

#include <terrain/Error.hpp>

#include <glm/vec3.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

// Field checks shared by the description structs' validate(). Every check is written as "not
// (valid)" so NaN fails it, and every message reads "<desc>.<field> must be <rule>, got <value>".
namespace terrain::detail {

template <typename T>
std::string formatValue(const T& value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

inline std::string formatValue(const glm::vec3& v) {
    std::ostringstream out;
    out << '(' << v.x << ", " << v.y << ", " << v.z << ')';
    return out.str();
}

template <typename T>
[[noreturn]] void failField(std::string_view field, std::string_view rule, const T& value) {
    throw Error(ErrorCode::InvalidValue, std::string(field) + " must be " + std::string(rule) +
                                             ", got " + formatValue(value));
}

inline void checkFinite(std::string_view field, float value) {
    if (!std::isfinite(value)) {
        failField(field, "finite", value);
    }
}

inline void checkFinite(std::string_view field, const glm::vec3& value) {
    if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z)) {
        failField(field, "finite", value);
    }
}

inline void checkPositive(std::string_view field, float value) {
    if (!(value > 0.0f) || !std::isfinite(value)) {
        failField(field, "> 0", value);
    }
}

inline void checkNonNegative(std::string_view field, float value) {
    if (!(value >= 0.0f) || !std::isfinite(value)) {
        failField(field, ">= 0", value);
    }
}

inline void checkNonNegative(std::string_view field, const glm::vec3& value) {
    if (!(value.x >= 0.0f && value.y >= 0.0f && value.z >= 0.0f) ||
        !std::isfinite(value.x + value.y + value.z)) {
        failField(field, "finite and >= 0 in every component", value);
    }
}

// lo <= value <= hi (a NaN fails).
template <typename T>
void checkRange(std::string_view field, T value, T lo, T hi) {
    if (!(value >= lo && value <= hi)) {
        failField(field, "in " + formatValue(lo) + ".." + formatValue(hi), value);
    }
}

inline void checkPositive(std::string_view field, int value) {
    if (value <= 0) {
        failField(field, "> 0", value);
    }
}

} // namespace terrain::detail
