#pragma once

#include <cstddef>

namespace terrain {

// Limits applied before any pixel is read, so a header that claims 100000x100000 is refused
// instead of allocated.
struct ImageLoadOptions {
    // Largest decoded size accepted, in bytes (default 4 GiB: an 32768^2 16-bit heightfield).
    std::size_t maxBytes = std::size_t(4) << 30;
};

} // namespace terrain
