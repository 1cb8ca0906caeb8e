#pragma once

#include <terrain/Image.hpp>

#include <cstdint>

namespace terrain::detail {

// Tileable textures made by the library itself, for scenes given no image files.

// Soft blue-green ripples (RGB8, sRGB), seamless when repeated.
Image rippleTexture(int size, std::uint32_t seed);

// Grey value noise around 0.5 (RGB8), seamless when repeated: a detail texture.
Image detailNoiseTexture(int size, std::uint32_t seed);

// Water ripples as a tangent-space normal map (RGBA8, linear): rgb the unit normal (z up) as
// 0.5 + 0.5 n, alpha the ripples' height in 0..1. A sum of cosines whose wave vectors are whole
// numbers of cycles per tile, so it is seamless; slopes are analytic, not differenced.
Image waterNormalTexture(int size, std::uint32_t seed);

// A rain streak: bright along the middle column, fading to the ends (RGBA8).
Image rainSprite(int size);

// A soft round fog puff with a gaussian falloff and some noise (RGBA8).
Image fogSprite(int size, std::uint32_t seed);

} // namespace terrain::detail
