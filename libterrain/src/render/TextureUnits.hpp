#pragma once

#include "gl/Uniform.hpp"

namespace terrain::detail {

// Every texture unit the passes use, each with one meaning across all programs, so a sampler and
// the texture bound for it name the same unit and no pass overwrites another's binding.
namespace units {
inline constexpr gl::TextureUnit kColour{0};     // terrain colour, water, sprite, marker, panorama
inline constexpr gl::TextureUnit kDetail{1};     // terrain detail
inline constexpr gl::TextureUnit kSky{2};        // the sky cube map
inline constexpr gl::TextureUnit kReflection{3}; // the planar reflection's colour
inline constexpr gl::TextureUnit kHeights{4};    // the terrain's R32F heights
inline constexpr gl::TextureUnit kLodHeights{5}; // the LOD quadtree's grid
inline constexpr gl::TextureUnit kCellHoles{6};  // the terrain's R8UI hole cells
inline constexpr gl::TextureUnit kShadowMap{7};  // the shadow pass's depth map
inline constexpr gl::TextureUnit kFrame{8};      // the post passes' input frame
inline constexpr gl::TextureUnit kRipples{9};    // the water's detail normal map
inline constexpr gl::TextureUnit kSceneColour{10};   // the frame behind the water (a copy)
inline constexpr gl::TextureUnit kSceneDepth{11};    // the frame's depth (a copy, or detached)
inline constexpr gl::TextureUnit kSplat{12};         // the terrain's splat map
inline constexpr gl::TextureUnit kLayerMaps{13};     // the terrain's per-layer detail maps (array)
inline constexpr gl::TextureUnit kHeightTiles{14};   // a streamed terrain's GPU tile cache (array)
inline constexpr gl::TextureUnit kParticleLayer{15}; // low-resolution fog puffs, for the post pass
// Past the 16 units one stage may sample in GL 3.3, which is allowed: that limit counts the
// samplers a stage uses (the terrain's vertex stage uses four), and binding points go up to
// GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (at least 48).
inline constexpr gl::TextureUnit kHeightTileHoles{16};   // a streamed terrain's hole masks (array)
inline constexpr gl::TextureUnit kHeightDifferences{17}; // the terrain's RG16 height differences
} // namespace units

} // namespace terrain::detail
