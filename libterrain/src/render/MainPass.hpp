#pragma once

// The steps of a Scene's main pass, shared by its frame, its warm-up (PassWarmUp) and the tests
// of the warm-up, so the warm-up draws with exactly the targets and state the frame will: a
// driver that compiles for the state of a draw compiles the frame's variants only if the two do
// not drift apart.
#include <terrain/Camera.hpp>
#include <terrain/Extent.hpp>
#include <terrain/FrameInputs.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/RenderView.hpp>
#include <terrain/Water.hpp>
#include <terrain/WeatherSystem.hpp>

#include "render/PostProcess.hpp"

namespace terrain::detail {

// The camera's view of a target `size` pixels.
RenderView mainViewOf(const Camera& camera, Extent size);

// Binds the frame's target, sized `size`: the HDR target, or the output (the context's default
// framebuffer) when the post pass is off. Shading is in linear light; the output stores sRGB.
// Depth-tested, depth-written; nothing cleared.
void beginMainPass(GlContext& context, PostProcess& post, Extent size);

// The water over what the frame holds so far; with refraction (the water's own desc decides) in
// an HDR frame, it samples a copy of it, since it cannot sample the target it draws in.
void drawWater(const Water& water, PostProcess& post, FrameInputs frame);

// The weather's particles over the frame; in an HDR frame with soft particles their fog puffs
// go into a low-resolution layer, returned (0: none this frame) for the post pass to blend.
GLuint drawWeather(const WeatherSystem& weather, PostProcess& post, FrameInputs frame);

} // namespace terrain::detail
