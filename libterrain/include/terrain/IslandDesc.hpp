#pragma once

#include <cstdint>

namespace terrain {

// Parameters of the procedural default island (fBm + ridged value noise under a radial fall-off),
// so a program runs with no input files. The defaults give the reference's island: 12.8 world
// units wide at 257x257 samples (scale 0.05), heights -2.4..2.6 with the coast near the reference
// water level -1.0. The noise is defined in world units, so the same seed gives the same island at
// every resolution; more samples only add detail.
struct IslandDesc {
    // Seed of the noise; equal seeds give bit-identical fields (default 1).
    std::uint32_t seed = 1;
    // Samples per row (default 0 -> 257).
    int width = 0;
    // Rows (default 0 -> width).
    int height = 0;
    // World extent along x, in world units (default 0 -> 12.8); horizontal scale = worldSize /
    // (width - 1), the same along z.
    float worldSize = 0.0f;
    // Lowest world height, the sea floor at the field's border (default -2.4).
    float minHeight = -2.4f;
    // Highest world height, the top of the highest peak (default 2.6).
    float maxHeight = 2.6f;
    // Noise octaves (default 0 -> 8); fewer is faster and smoother.
    int octaves = 0;
    // Wavelength of the coarsest octave in world units (default 0 -> worldSize / 3).
    float featureSize = 0.0f;
    // Share of ridged noise in the blend with fBm, 0..1 (default 0.45): ridges make mountain
    // crests.
    float ridgeWeight = 0.45f;
    // Threads used to fill the field (default 0 -> std::thread::hardware_concurrency()).
    int threads = 0;

    static constexpr int kDefaultSize = 257;
    static constexpr float kDefaultWorldSize = 12.8f;
    static constexpr int kDefaultOctaves = 8;

    // Throws Error naming the field when a value is out of range.
    void validate() const;
};

} // namespace terrain
