#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace terrain::detail {

// Gives every NaN of `heights` (width * height, row-major) a finite value: the mean of its
// already valued 4-neighbours, growing inward from the valid samples one ring at a time, so a
// hole gets a smooth continuation of its border. Normals, LOD bounds and texture filtering next
// to a hole then see plausible heights instead of a NaN or a spike. Sets holes[k] = 1 for every
// sample that was NaN. Needs at least one finite sample.
void fillHoles(std::span<float> heights, int width, int height, std::span<std::uint8_t> holes);

} // namespace terrain::detail
