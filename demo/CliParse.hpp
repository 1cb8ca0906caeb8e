#pragma once

#include <string>
#include <vector>

namespace demo {

// Command-line value parsing shared by terrain-demo and terrain-export. Each throws
// terrain::Error naming the flag and the text.

// A finite number, the whole text (no trailing characters).
double parseNumber(const std::string& flag, const std::string& text);
// A whole number in [low, high], the whole text.
long long parseWhole(const std::string& flag, const std::string& text, long long low,
                     long long high);
// The argument after the flag args[i], moving i onto it; "FLAG needs a value" when there is none.
const std::string& flagValue(const std::vector<std::string>& args, std::size_t& i);
// The text split at every separator (a trailing separator yields an empty last part).
std::vector<std::string> split(const std::string& text, char separator);

} // namespace demo
