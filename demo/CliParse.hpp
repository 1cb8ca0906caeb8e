#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace demo {

// The tools' option values, for the converters their CLI11 options run (CliApp.hpp). Each throws
// terrain::Error naming the flag and the text.

// A finite number, the whole text (no trailing characters).
double parseNumber(const std::string& flag, const std::string& text);
// A whole number in [low, high], the whole text.
long long parseWhole(const std::string& flag, const std::string& text, long long low,
                     long long high);
// A comma-separated list of `count` numbers; "FLAG: 'TEXT' is not SHAPE" when the count differs,
// e.g. parseNumbers("--camera", text, 5, "X,Y,Z,YAW,PITCH").
std::vector<double> parseNumbers(const std::string& flag, const std::string& text,
                                 std::size_t count, const std::string& shape);
// The text split at every separator (a trailing separator yields an empty last part).
std::vector<std::string> split(const std::string& text, char separator);

} // namespace demo
