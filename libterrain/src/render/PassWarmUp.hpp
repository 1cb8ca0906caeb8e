#pragma once

#include <terrain/GlContext.hpp>
#include <terrain/ReflectionPass.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/ShadowPass.hpp>
#include <terrain/Skybox.hpp>
#include <terrain/Water.hpp>

#include "render/PostProcess.hpp"

namespace terrain::detail {

// Draws the scene's passes that do not need its terrain (the water, the sky, the post pass) once,
// into their own targets at the frame's size and with the frame's state, but scissored to one
// pixel: a driver that compiles a program for the state of its first draw (llvmpipe: each
// variant at draw time, 0.2-0.3 s for the water's) then does it here, on the GL thread, while a
// worker loads the heightfield, rather than in the first frame. The reflection's and the scene
// copy's targets are made here too. What the frame draws next clears and overwrites all of it.
//
// The water's depth effects read a terrain's height texture: a 3x3 stand-in terrain gives one
// of the field's format and sampling (a driver may key a variant on a texture's size being a
// power of two; a 3x3 one is not, as the 2^n + 1 and DEM sizes of most fields are not).
//
// The post pass is drawn as the first frame will draw it: over a stand-in of the fog puffs'
// low-resolution layer when the weather starts with puffs alive (fog.prewarm), else without one.
void warmUpPassesWithoutTheTerrain(GlContext& context, const SceneDesc& desc, const Skybox& skybox,
                                   ReflectionPass& reflection, const ShadowPass& shadow,
                                   const Water& water, PostProcess& post);

} // namespace terrain::detail
