#pragma once

#include <cstdint>
#include <string>

namespace terrain::detail {

// What an image file's headers say before a third-party reader allocates anything for them:
// the walks of core/ExrStructure, core/BmpStructure and core/TiffStructure return it, and
// Image holds bufferBytes against ImageLoadOptions::maxBytes before a reader opens the file.
struct HeaderClaims {
    // What is wrong with the headers, "" when they are whole or the bytes are not of the format.
    std::string problem;
    // The largest buffer a reader sizes from the headers alone (0: nothing claimed).
    std::uint64_t bufferBytes = 0;
};

} // namespace terrain::detail
