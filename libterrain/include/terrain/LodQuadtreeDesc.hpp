#pragma once

namespace terrain {

// Shape of a LodQuadtree (see LodQuadtree.hpp).
struct LodQuadtreeDesc {
    // Quads per side of one drawn patch, a power of two in 4..256 (default 0 -> 32). A leaf node
    // covers patchSize x patchSize quads at full resolution; a level-L node covers patchSize * 2^L
    // quads drawn with the same patchSize x patchSize grid, one vertex every 2^L samples.
    int patchSize = 0;

    static constexpr int kDefaultPatchSize = 32;
    // More levels than this would need a field wider than 2^31 samples.
    static constexpr int kMaxLevels = 24;

    // Throws Error naming the field when patchSize is not 0 or a power of two in 4..256.
    void validate() const;
};

} // namespace terrain
