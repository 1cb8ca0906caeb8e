// Errors and logging: what a failed call throws, and where the library's messages go.

#include "ExampleCheck.hpp"

#include <terrain/Error.hpp>
#include <terrain/Log.hpp>
#include <terrain/SceneDesc.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace {

std::string errorMessage() {
    std::string message;
    // [error]
    try {
        terrain::SceneDesc desc;
        desc.set("water.grid", "0"); // out of range
    } catch (const terrain::Error& error) {
        // One line naming the key and the allowed range; per-frame calls never throw.
        message = error.what();
    }
    // [error]
    return message;
}

std::vector<std::string> capturedWarnings() {
    // [log]
    std::vector<std::string> warnings;
    terrain::setLogHandler([&](terrain::LogLevel level, std::string_view text) {
        if (level >= terrain::LogLevel::Warning) {
            warnings.emplace_back(text);
        }
    });
    terrain::log(terrain::LogLevel::Info, "not kept");
    terrain::log(terrain::LogLevel::Warning, "kept");
    terrain::setLogHandler({}); // back to the default: warnings and errors on stderr
    // [log]
    return warnings;
}

} // namespace

int main() {
    const std::string message = errorMessage();
    std::printf("terrain::Error: %s\n", message.c_str());
    example::check(message.find("water.grid") != std::string::npos, "the error names the key");

    const std::vector<std::string> warnings = capturedWarnings();
    example::check(warnings.size() == 1 && warnings[0] == "kept",
                   "the handler receives the warning and filters out the info message");
    return 0;
}
