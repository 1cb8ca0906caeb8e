#pragma once

#include <terrain/Heightfield.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>

namespace terrain::detail {

// Each sample's central differences one sample apart, (left - right, down - up) with the
// neighbours clamped at the field's edges, as two signed 16-bit normalised channels and the scale
// that gives them back in world units (texel / 32767 * scale).
//
// Why: the terrain's fragment normals are central differences of the bilinear heights one sample
// apart, which took four height taps a fragment. Bilinear weights do not change under a shift of
// one sample (nor does the clamp at the edge), so those differences are the bilinear
// interpolation of these per-sample ones: one tap gives the same normal. 16-bit normalised, not
// half floats: the driver copies them as they are (it converted floats to halves texel by texel,
// 0.5 s for a 4097^2 field), and the error is uniform, scale / 65534, a few thousandths of the
// largest slope's rise over a sample.
struct HeightDifferences {
    // Two per sample, row-major, row 0 first; not zeroed before they are written, since at
    // 4097^2 a first pass over 67 MB costs the start-up as much as the differences themselves.
    std::unique_ptr<std::int16_t[]> texels;
    std::size_t count = 0; // of texels
    float scale = 1.0f;    // the largest |difference| (1 for a flat field)
};

HeightDifferences heightDifferences(const Heightfield& field);

} // namespace terrain::detail
