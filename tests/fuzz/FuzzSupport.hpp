#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

// Helpers shared by the libFuzzer targets (docs/fuzzing.md).
namespace terrain::fuzz {

// The input as command-line arguments: split at every NUL and newline, so a corpus file is one
// argument per line and the fuzzer can still put any byte (newlines excepted) into an argument.
// A trailing separator does not add an empty argument; two separators in a row do.
std::vector<std::string> splitArguments(const std::uint8_t* data, std::size_t size);

// Reports a broken invariant (as opposed to an expected terrain::Error) and aborts, which
// libFuzzer records as a crash together with the input.
[[noreturn]] void finding(std::string_view what, std::string_view detail = {});

} // namespace terrain::fuzz
