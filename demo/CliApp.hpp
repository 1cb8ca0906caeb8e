#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace demo {

// The CLI11 conventions every tool here shares. -h and --help are an ordinary flag stored in
// `help`, not CLI11's help exception, so a bad argument next to --help is still an error and each
// tool decides which checks --help skips; an option given twice keeps its last value, as before
// CLI11; the help's descriptions start in column 26.
void useToolConventions(CLI::App& app, bool& help);

// Parses args (argv without the program name) with app; --opt=value and --opt value both work.
// Throws terrain::Error, never exits: "unknown option '--x' (see --help)", "--out needs a value
// (see --help)", "--out is required (see --help)" (not with --help), or the message of the
// option's own check, which names the option and the text.
void parseArguments(CLI::App& app, const std::vector<std::string>& args);

} // namespace demo
