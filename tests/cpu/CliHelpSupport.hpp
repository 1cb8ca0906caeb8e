#pragma once

// Helpers of the command-line tests (DemoOptionsTest, ExportOptionsTest): the options a tool's
// generated --help lists, and the documentation page that must describe them.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace terrain::test {

// The option names of a CLI11 help text: "-h,--help" and "--size WxH" lines start in column 2;
// descriptions (also those that start with an option, "--quantize plus ...") are indented more,
// and the demo's key table ("  - +  wave height") names no option.
inline std::set<std::string> optionsInHelp(const std::string& help) {
    static const std::regex kOptionLine(
        "^  ((-[a-z]|--[a-z][a-z-]*)(,(-[a-z]|--[a-z][a-z-]*))*)( |$)");
    std::set<std::string> names;
    std::istringstream lines(help);
    std::string line;
    while (std::getline(lines, line)) {
        std::smatch match;
        if (!std::regex_search(line, match, kOptionLine)) {
            continue;
        }
        std::istringstream parts(match[1].str());
        std::string name;
        while (std::getline(parts, name, ',')) {
            names.insert(name);
        }
    }
    return names;
}

inline std::string docsPage(const std::string& name) {
    std::ifstream in(std::filesystem::path(TERRAIN_DOCS_DIR) / name);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Whether a Markdown page shows the option as code: `--water` or `--size WxH`.
inline bool documents(const std::string& page, const std::string& option) {
    return page.find("`" + option + "`") != std::string::npos ||
           page.find("`" + option + " ") != std::string::npos;
}

} // namespace terrain::test
