#pragma once

#include <terrain/LightDesc.hpp>
#include <terrain/RenderView.hpp>
#include <terrain/Skybox.hpp>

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
};

} // namespace terrain
