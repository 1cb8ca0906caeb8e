#pragma once

#include <terrain/FogDesc.hpp>
#include <terrain/FogState.hpp>
#include <terrain/RainDesc.hpp>

#include <filesystem>

namespace terrain {

// Rain, fog particles and distance fog, switched together (the viewer's N key).
struct WeatherDesc {
    bool enabled = false; // the reference starts with weather off
    RainDesc rain{};
    FogDesc fog{};
    // Distance fog on terrain, water and sky while the weather is on (reference: 20..60).
    FogState distanceFog{.enabled = true};
    // Billboard images (RGBA, any format Image reads); empty: procedural sprites.
    std::filesystem::path rainTexture{};
    std::filesystem::path fogTexture{};
    // Rain billboards are this much narrower than tall (a streak).
    float rainAspect = 0.12f;

    // Throws Error naming the field.
    void validate() const;
};

} // namespace terrain
