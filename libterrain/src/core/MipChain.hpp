#pragma once

#include <terrain/Image.hpp>

#include <vector>

namespace terrain::detail {

// The next level of a mipmap chain as GL sizes it (each side halved, rounded down, at least 1),
// in the image's own pixel type and channel count. Each texel is the area-weighted mean of the
// texels it covers: a 2x2 box for even sides, a three-texel footprint along an odd side (so no
// row or column of the source is dropped). With `srgb`, the first three channels of an 8-bit
// image are averaged as linear light and stored back in sRGB, as GL's sRGB textures filter;
// alpha and every other format average as stored.
Image nextMipLevel(const Image& level, bool srgb);

// Levels 1..n below `level0`, down to 1x1: what glGenerateMipmap would make, built on the CPU.
// On a software renderer glGenerateMipmap compiles a blit shader for each texture format, which
// costs more at start-up than filtering the texels here.
std::vector<Image> mipChainBelow(const Image& level0, bool srgb);

} // namespace terrain::detail
