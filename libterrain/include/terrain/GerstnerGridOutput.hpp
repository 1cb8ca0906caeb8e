#pragma once

#include <span>

namespace terrain {

// Caller-owned structure-of-arrays destination for GerstnerWaves::evaluateGrid: one float per
// vertex in each array (GerstnerGrid::vertexCount() of them), so a renderer can upload or
// interleave them as it likes and the evaluation loops stay vectorisable.
struct GerstnerGridOutput {
    std::span<float> x;  // displaced x, world units
    std::span<float> y;  // displaced y including GerstnerGrid::level, world units
    std::span<float> z;  // displaced z, world units
    std::span<float> nx; // unit normal, x component
    std::span<float> ny; // unit normal, y component
    std::span<float> nz; // unit normal, z component
};

} // namespace terrain
