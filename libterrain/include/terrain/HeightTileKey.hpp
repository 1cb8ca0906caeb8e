#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

namespace terrain {

// Names one tile of a HeightTileSource: level 0 is full resolution, each level up halves it;
// (x, z) counts tiles east and south from the north-west corner.
struct HeightTileKey {
    int level = 0;
    int x = 0;
    int z = 0;

    friend bool operator==(const HeightTileKey&, const HeightTileKey&) = default;
    // The tile one level up that covers this one.
    HeightTileKey parent() const { return {level + 1, x >> 1, z >> 1}; }
};

} // namespace terrain

template <>
struct std::hash<terrain::HeightTileKey> {
    std::size_t operator()(const terrain::HeightTileKey& k) const noexcept {
        // Levels stay below 32 and tile indices below 2^26, so the three fit one 64-bit word.
        const auto v = std::uint64_t(k.level) << 58 ^ std::uint64_t(std::uint32_t(k.x)) << 29 ^
                       std::uint64_t(std::uint32_t(k.z));
        return std::hash<std::uint64_t>{}(v);
    }
};
