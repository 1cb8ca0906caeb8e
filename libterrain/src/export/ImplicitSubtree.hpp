#pragma once

// The binary .subtree files of 3D Tiles implicit tiling, for quadtrees: which tiles, contents
// and child subtrees exist below a subtree's root, as bits in Morton (Z-order) per level.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace terrain::detail {

// A tile of the implicit quadtree: level 0 is the implicit root; x grows along the root box's
// +x axis, y along its +y axis (east and north for an east-north-up box).
struct QuadtreeTile {
    int level = 0;
    std::uint32_t x = 0;
    std::uint32_t y = 0;
    friend bool operator==(const QuadtreeTile&, const QuadtreeTile&) = default;
};

// Morton index of (x, y) within a level: x's bits at the even positions, y's at the odd ones
// (interleaveBits(0b11, 0b00) = 0b0101, as the implicit tiling specification puts it).
std::uint64_t mortonIndex(std::uint32_t x, std::uint32_t y);
struct MortonXY {
    std::uint32_t x = 0;
    std::uint32_t y = 0;
};
MortonXY mortonXY(std::uint64_t index);

// Bits of a subtree's tile and content availability: (4^levels - 1) / 3.
std::size_t subtreeTileCount(int subtreeLevels);
// Bits of its child subtree availability: 4^levels.
std::size_t subtreeChildCount(int subtreeLevels);
// Bit of the tile at `localLevel` (0 = the subtree's root) and local (x, y) in the tile and
// content availability bitstreams: the tiles of the levels above, then the Morton index.
std::size_t subtreeBitIndex(int localLevel, std::uint32_t localX, std::uint32_t localY);

// Answers for global tile coordinates (those of the template URIs).
using QuadtreePredicate = std::function<bool(const QuadtreeTile&)>;

struct SubtreeAvailability {
    QuadtreePredicate tileAvailable;
    // One per content of the implicit root tile (content, or contents in their order); none
    // when the tiles have no content. A content is only available where its tile is.
    std::vector<QuadtreePredicate> contentAvailable;
    // Asked for the tiles one level below the subtree's deepest level: the roots of the child
    // subtrees. Only available below an available tile.
    QuadtreePredicate childSubtreeAvailable;
};

// Most levels a subtree may have: 4^12 child bits are 2 MiB; larger subtrees serve no viewer.
inline constexpr int kMaxSubtreeLevels = 12;

// The .subtree file of the subtree with `subtreeLevels` levels rooted at `root`: the 24-byte
// header ("subt", version 1, JSON and binary lengths), the JSON padded with spaces to 8 bytes
// and the bitstreams, each at an 8-byte offset, padded with zeros to 8 bytes. An availability
// whose bits are all equal is written as a constant. Throws Error(InvalidValue) for levels
// outside 1..kMaxSubtreeLevels, coordinates that do not fit, an unavailable root, or
// availability that breaks the rules above (a tile without its parent, a content without its
// tile, a child subtree below an unavailable tile).
std::vector<std::uint8_t> encodeSubtree(int subtreeLevels, const QuadtreeTile& root,
                                        const SubtreeAvailability& availability);

} // namespace terrain::detail
