#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace terrain {

// Limits applied before any pixel is read, so a header that claims 100000x100000 is refused
// instead of allocated.
struct ImageLoadOptions {
    // Largest decoded size accepted, in bytes (default 4 GiB: an 32768^2 16-bit heightfield).
    std::size_t maxBytes = std::size_t(4) << 30;
    // Largest width * height accepted (0: no limit beyond maxBytes). A heightfield's storage is
    // per pixel, not per decoded byte: an 8-bit grey file needs 4 bytes a pixel as heights.
    std::uint64_t maxPixels = 0;
    // The setting a caller raises these limits with, named in the error when one is exceeded
    // (default empty: ImageLoadOptions::maxPixels or ::maxBytes). Heightfield::load names
    // terrain.heightfield.maxBytes, from which it derives both limits.
    std::string_view limitSetting{};
};

} // namespace terrain
