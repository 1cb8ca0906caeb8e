#include "FuzzSupport.hpp"

#include <cstdio>
#include <cstdlib>

namespace terrain::fuzz {

std::vector<std::string> splitArguments(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args;
    std::string current;
    bool pending = false; // characters (or a separator) seen since the last argument was pushed
    for (std::size_t i = 0; i < size; ++i) {
        const char c = char(data[i]);
        if (c == '\0' || c == '\n') {
            args.push_back(current);
            current.clear();
            pending = false;
        } else {
            current.push_back(c);
            pending = true;
        }
    }
    if (pending) {
        args.push_back(current);
    }
    return args;
}

void finding(std::string_view what, std::string_view detail) {
    std::fprintf(stderr, "FUZZ FINDING: %.*s\n%.*s\n", int(what.size()), what.data(),
                 int(detail.size()), detail.data());
    std::abort();
}

} // namespace terrain::fuzz
