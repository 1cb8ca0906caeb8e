#include "CliApp.hpp"

#include <terrain/Error.hpp>

namespace demo {
namespace {

using terrain::Error;

// Throws for the first argument CLI11 matched to no option or positional, if any.
void refuseLeftOver(const CLI::App& app) {
    const std::vector<std::string> left = app.remaining();
    if (left.empty()) {
        return;
    }
    const std::string& first = left.front();
    if (!first.empty() && first[0] == '-') {
        throw Error("unknown option '" + first + "' (see --help)");
    }
    throw Error("unexpected argument '" + first + "' (see --help)");
}

} // namespace

void useToolConventions(CLI::App& app, bool& help) {
    app.set_help_flag();
    app.add_flag("-h,--help", help, "this text");
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app.get_formatter()->column_width(26);
}

void parseArguments(CLI::App& app, const std::vector<std::string>& args) {
    // CLI11 takes the arguments last first.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::ExtrasError&) {
        refuseLeftOver(app);
        throw Error("unexpected arguments (see --help)"); // not reached: CLI11 left some over
    } catch (const CLI::RequiredError& error) {
        // CLI11 checks for required options before it looks at what is left over, but a
        // misspelt option (--ouy) explains a missing one (--out) better. --help needs none.
        refuseLeftOver(app);
        const CLI::Option* help = app.get_option_no_throw("--help");
        if (help == nullptr || help->count() == 0) {
            throw Error(std::string(error.what()) + " (see --help)");
        }
    } catch (const CLI::ArgumentMismatch&) {
        // CLI11 takes the next argument as an option's value whatever it looks like, so a value
        // is missing only after the last argument (--out, or --out= with nothing after it).
        const std::string last = args.empty() ? std::string("an option") : args.back();
        throw Error(last.substr(0, last.find('=')) + " needs a value (see --help)");
    } catch (const CLI::Error& error) {
        // Anything else CLI11 refuses names the option and the text itself, e.g. "Could not
        // convert: --stats = maybe" for a flag given a value that is not a truth value.
        throw Error(error.what());
    }
}

} // namespace demo
