#pragma once

#include <terrain/LightDesc.hpp>
#include <terrain/RenderView.hpp>
#include <terrain/Skybox.hpp>

#include <cstdint>

namespace terrain {

class ReflectionPass;
class ShadowPass;
class Terrain;

// What every surface needs to draw itself in one pass of one frame. Scene fills it; programs
// that drive the components themselves fill it too.
struct FrameInputs {
    RenderView view;
    LightDesc light{};
    bool lighting = true; // false: base colour only (the viewer's L key)
    FogState fog{};
    double time = 0.0;                          // seconds, for waves and texture scroll
    const Skybox* sky = nullptr;                // sky reflections in water
    const ReflectionPass* reflection = nullptr; // planar reflection in water (null: none)
    const ShadowPass* shadow = nullptr;         // shadow map (null: no shadows)
    const Terrain* terrain = nullptr;           // water depth effects (null: none)
    // Aerial perspective: surfaces fade toward `sky`'s colour at the horizon behind them by
    // 1 - exp(-distance * hazeDensity) (0 or no sky: none). Scene sets 1 / skybox.hazeDistance.
    float hazeDensity = 0.0f;
    // Native GL texture names of the frame drawn before this pass, which it may sample (0: none;
    // Scene sets them in an HDR frame). sceneColour: the colour under the water, for refraction.
    // sceneDepth: the depth, in view.projection's terms; when it is set for the particles the
    // bound framebuffer has no depth of its own, so they test against it themselves.
    std::uint32_t sceneColour = 0;
    std::uint32_t sceneDepth = 0;
    // For the particles, with sceneDepth: the frame's framebuffer with sceneDepth attached as
    // its depth (0: none). Rain drops are drawn there, tested by its depth buffer rather than
    // sampling the texture (cheaper; a drop a pixel or two wide shows no soft edge anyway), and
    // fade out as they land; the framebuffer bound at the call is bound again after.
    std::uint32_t sceneFramebuffer = 0;
};

} // namespace terrain
