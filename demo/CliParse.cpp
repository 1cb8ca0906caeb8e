#include "CliParse.hpp"

#include <terrain/Error.hpp>

#include <charconv>
#include <cmath>
#include <sstream>

namespace demo {

using terrain::Error;

double parseNumber(const std::string& flag, const std::string& text) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
        throw Error(flag + ": '" + text + "' is not a number");
    }
    return value;
}

long long parseWhole(const std::string& flag, const std::string& text, long long low,
                     long long high) {
    long long value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end) {
        throw Error(flag + ": '" + text + "' is not a whole number");
    }
    if (value < low || value > high) {
        throw Error(flag + ": " + text + " is out of range " + std::to_string(low) + ".." +
                    std::to_string(high));
    }
    return value;
}

std::vector<double> parseNumbers(const std::string& flag, const std::string& text,
                                 std::size_t count, const std::string& shape) {
    const std::vector<std::string> parts = split(text, ',');
    if (parts.size() != count) {
        throw Error(flag + ": '" + text + "' is not " + shape);
    }
    std::vector<double> numbers;
    for (const std::string& part : parts) {
        numbers.push_back(parseNumber(flag, part));
    }
    return numbers;
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(text);
    while (std::getline(in, part, separator)) {
        parts.push_back(part);
    }
    if (!text.empty() && text.back() == separator) {
        parts.emplace_back();
    }
    return parts;
}

} // namespace demo
