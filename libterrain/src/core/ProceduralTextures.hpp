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

// The layered terrain material's four layers, in the order of its weights (a splat map's RGBA).
enum class TerrainLayer { Sand, Grass, Rock, Snow };
inline constexpr int kTerrainLayerCount = 4;
// The layer's file name stem as terrain-make-assets writes it and TerrainDesc::layerMapFolder
// reads it: "sand", "grass", "rock", "snow".
const char* terrainLayerName(TerrainLayer layer);

// One layer's detail map (RGBA8, linear), seamless when repeated: red and green the tangent-space
// normal's x and y (0.5 + 0.5 n; z is implied, positive), blue the albedo's variation (0.5 = the
// layer's colour as it is, 0 darkest, 1 brightest), alpha the surface's height in 0..1 (what
// height-based blending compares). Sand has wind ripples and grain, grass clumps, rock ridged,
// weathered stone with faint cracks, snow soft drifts; slopes are differenced from the height with
// wrap-around.
Image terrainLayerTexture(TerrainLayer layer, int size);

// A rain streak: bright along the middle column, fading to the ends (RGBA8).
Image rainSprite(int size);

// A soft round fog puff with a gaussian falloff and some noise (RGBA8).
Image fogSprite(int size, std::uint32_t seed);

} // namespace terrain::detail
