#pragma once

// What the examples' main functions use to prove that each example does what docs/api.md says:
// a failed check prints the claim and exits with status 1, so its ctest fails.

#include <terrain/Backend.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace example {

inline void check(bool condition, const char* claim) {
    if (!condition) {
        std::fprintf(stderr, "example check failed: %s\n", claim);
        std::exit(1);
    }
}

// ctest's SKIP_RETURN_CODE for the GL examples.
inline constexpr int kSkipped = 77;

// Whether the GL examples can run here: the back-end TERRAIN_GL_BACKEND names (ctest runs each
// GL example once per headless back-end) must be compiled in. A missing one is a skip, as in the
// GL tests, unless TERRAIN_REQUIRE_BACKENDS=1 (CI) makes it a failure.
inline bool headlessBackendAvailable() {
    const char* name = std::getenv("TERRAIN_GL_BACKEND");
    if (name == nullptr || *name == '\0') {
        return true; // createHeadlessContext picks whichever works
    }
    const auto compiled = terrain::compiledBackends();
    const bool present =
        std::find(compiled.begin(), compiled.end(), terrain::parseBackend(name)) != compiled.end();
    const char* require = std::getenv("TERRAIN_REQUIRE_BACKENDS");
    if (!present && require != nullptr && std::string_view(require) == "1") {
        std::fprintf(stderr, "back-end %s is not compiled in (TERRAIN_REQUIRE_BACKENDS=1)\n", name);
        std::exit(1);
    }
    if (!present) {
        std::fprintf(stderr, "skipped: back-end %s is not compiled in\n", name);
    }
    return present;
}

} // namespace example
