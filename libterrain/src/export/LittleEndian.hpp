#pragma once

// Little-endian stores into byte buffers, for the binary formats the exporters write (glb
// headers, 3D Tiles subtrees). A plain copy: every machine this library targets is
// little-endian.

#include <cstdint>
#include <cstring>

namespace terrain::detail {

inline void putU32(std::uint8_t* out, std::uint32_t v) {
    std::memcpy(out, &v, 4);
}

inline void putU64(std::uint8_t* out, std::uint64_t v) {
    std::memcpy(out, &v, 8);
}

} // namespace terrain::detail
