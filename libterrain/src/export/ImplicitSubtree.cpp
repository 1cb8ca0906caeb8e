#include "export/ImplicitSubtree.hpp"

#include "export/LittleEndian.hpp"

#include <terrain/Error.hpp>

#include <nlohmann/json.hpp>

#include <cstring>
#include <string>

namespace terrain::detail {
namespace {

using nlohmann::json;

// Spreads the 32 bits of v over the even bit positions of a 64-bit value.
std::uint64_t spreadBits(std::uint32_t v) {
    std::uint64_t x = v;
    x = (x | (x << 16)) & 0x0000FFFF0000FFFFULL;
    x = (x | (x << 8)) & 0x00FF00FF00FF00FFULL;
    x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0FULL;
    x = (x | (x << 2)) & 0x3333333333333333ULL;
    x = (x | (x << 1)) & 0x5555555555555555ULL;
    return x;
}

// The inverse of spreadBits: the even bits of v, packed.
std::uint32_t packBits(std::uint64_t v) {
    std::uint64_t x = v & 0x5555555555555555ULL;
    x = (x | (x >> 1)) & 0x3333333333333333ULL;
    x = (x | (x >> 2)) & 0x0F0F0F0F0F0F0F0FULL;
    x = (x | (x >> 4)) & 0x00FF00FF00FF00FFULL;
    x = (x | (x >> 8)) & 0x0000FFFF0000FFFFULL;
    x = (x | (x >> 16)) & 0x00000000FFFFFFFFULL;
    return std::uint32_t(x);
}

std::string name(const QuadtreeTile& t) {
    return std::to_string(t.level) + "/" + std::to_string(t.x) + "/" + std::to_string(t.y);
}

// Bits packed as the 3D Metadata booleans are: bit i is bit (i % 8) of byte i / 8.
class Bitstream {
public:
    explicit Bitstream(std::size_t bits)
        : m_bytes((bits + 7) / 8, 0)
        , m_bits(bits) {}
    void set(std::size_t i) {
        m_bytes[i >> 3] |= std::uint8_t(1u << (i & 7));
        ++m_count;
    }
    bool get(std::size_t i) const { return (m_bytes[i >> 3] >> (i & 7)) & 1u; }
    std::size_t bits() const { return m_bits; }
    std::size_t count() const { return m_count; }
    const std::vector<std::uint8_t>& bytes() const { return m_bytes; }

private:
    std::vector<std::uint8_t> m_bytes;
    std::size_t m_bits = 0;
    std::size_t m_count = 0;
};

// The availability objects and the binary chunk they point into.
class SubtreeBuilder {
public:
    json doc = json::object();
    std::vector<std::uint8_t> binary;

    json availability(const Bitstream& bits) {
        if (bits.count() == 0 || bits.count() == bits.bits()) {
            return {{"constant", bits.count() == 0 ? 0 : 1}};
        }
        const std::size_t offset = binary.size();
        binary.insert(binary.end(), bits.bytes().begin(), bits.bytes().end());
        binary.resize((binary.size() + 7) & ~std::size_t(7), 0); // the next view's alignment
        if (!doc.contains("bufferViews")) {
            doc["bufferViews"] = json::array();
        }
        doc["bufferViews"].push_back(
            {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bits.bytes().size()}});
        return {{"bitstream", doc["bufferViews"].size() - 1}, {"availableCount", bits.count()}};
    }
};

} // namespace

std::uint64_t mortonIndex(std::uint32_t x, std::uint32_t y) {
    return spreadBits(x) | (spreadBits(y) << 1);
}

MortonXY mortonXY(std::uint64_t index) {
    return {packBits(index), packBits(index >> 1)};
}

std::size_t subtreeTileCount(int subtreeLevels) {
    return ((std::size_t(1) << (2 * subtreeLevels)) - 1) / 3;
}

std::size_t subtreeChildCount(int subtreeLevels) {
    return std::size_t(1) << (2 * subtreeLevels);
}

std::size_t subtreeBitIndex(int localLevel, std::uint32_t localX, std::uint32_t localY) {
    return subtreeTileCount(localLevel) + std::size_t(mortonIndex(localX, localY));
}

std::vector<std::uint8_t> encodeSubtree(int subtreeLevels, const QuadtreeTile& root,
                                        const SubtreeAvailability& availability) {
    auto fail = [&](const std::string& what) {
        throw Error(ErrorCode::InvalidValue, "3D Tiles subtree " + name(root) + ": " + what);
    };
    if (subtreeLevels < 1 || subtreeLevels > kMaxSubtreeLevels) {
        fail("subtreeLevels " + std::to_string(subtreeLevels) + " must be in 1.." +
             std::to_string(kMaxSubtreeLevels));
    }
    // The child subtrees' coordinates must fit 32 bits, and the root must lie in its level.
    if (root.level < 0 || root.level + subtreeLevels > 31 ||
        (std::uint64_t(root.x) >> root.level) != 0 || (std::uint64_t(root.y) >> root.level) != 0) {
        fail("the root is not a tile of a quadtree of at most " +
             std::to_string(31 - subtreeLevels) + " levels");
    }
    if (!availability.tileAvailable || !availability.childSubtreeAvailable) {
        fail("tileAvailable and childSubtreeAvailable must be set");
    }
    for (const QuadtreePredicate& content : availability.contentAvailable) {
        if (!content) {
            fail("every contentAvailable must be set");
        }
    }

    const std::size_t tileBits = subtreeTileCount(subtreeLevels);
    Bitstream tiles(tileBits);
    std::vector<Bitstream> contents(availability.contentAvailable.size(), Bitstream(tileBits));
    Bitstream children(subtreeChildCount(subtreeLevels));
    for (int level = 0; level <= subtreeLevels; ++level) {
        const std::uint64_t count = std::uint64_t(1) << (2 * level);
        for (std::uint64_t m = 0; m < count; ++m) {
            const MortonXY local = mortonXY(m);
            const QuadtreeTile tile{root.level + level, (root.x << level) | local.x,
                                    (root.y << level) | local.y};
            // Within the subtree the parent's bit is already known: levels go top-down.
            const bool parentAvailable =
                level == 0 || tiles.get(subtreeBitIndex(level - 1, local.x >> 1, local.y >> 1));
            if (level == subtreeLevels) {
                if (availability.childSubtreeAvailable(tile)) {
                    if (!parentAvailable) {
                        fail("child subtree " + name(tile) + " lies below an unavailable tile");
                    }
                    children.set(std::size_t(m));
                }
                continue;
            }
            const std::size_t bit = subtreeBitIndex(level, local.x, local.y);
            const bool available = availability.tileAvailable(tile);
            if (available) {
                if (!parentAvailable) {
                    fail("tile " + name(tile) + " is available but its parent is not");
                }
                tiles.set(bit);
            } else if (level == 0) {
                fail("the root tile is not available (a subtree has at least one tile)");
            }
            for (std::size_t c = 0; c < contents.size(); ++c) {
                if (availability.contentAvailable[c](tile)) {
                    if (!available) {
                        fail("content " + std::to_string(c) + " of tile " + name(tile) +
                             " is available but the tile is not");
                    }
                    contents[c].set(bit);
                }
            }
        }
    }

    SubtreeBuilder b;
    b.doc["tileAvailability"] = b.availability(tiles);
    if (!contents.empty()) {
        json list = json::array();
        for (const Bitstream& content : contents) {
            list.push_back(b.availability(content));
        }
        b.doc["contentAvailability"] = list;
    }
    b.doc["childSubtreeAvailability"] = b.availability(children);
    if (!b.binary.empty()) {
        // No uri: the buffer is the file's binary chunk.
        b.doc["buffers"] = json::array({{{"byteLength", b.binary.size()}}});
    }

    std::string text = b.doc.dump();
    text.resize((text.size() + 7) & ~std::size_t(7), ' ');
    std::vector<std::uint8_t> out(24 + text.size() + b.binary.size());
    putU32(out.data(), 0x74627573U); // "subt"
    putU32(out.data() + 4, 1);
    putU64(out.data() + 8, text.size());
    putU64(out.data() + 16, b.binary.size());
    std::memcpy(out.data() + 24, text.data(), text.size());
    if (!b.binary.empty()) {
        std::memcpy(out.data() + 24 + text.size(), b.binary.data(), b.binary.size());
    }
    return out;
}

} // namespace terrain::detail
