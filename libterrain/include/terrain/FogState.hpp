#pragma once

#include <terrain/Fitted.hpp>

#include <glm/vec3.hpp>

namespace terrain {

// Distance fog as the surface shaders see it (WeatherSystem drives it; off by default). The
// defaults are the reference's: linear from 20 to 60 units, colour (0.8, 0.8, 0.85).
struct FogState {
    bool enabled = false;
    glm::vec3 colour{0.8f, 0.8f, 0.85f}; // linear RGB
    // World units from the eye where fog begins (island 20; fitted, Fitted.hpp).
    Fitted<float> start = Fitted<float>::follow(20.0f);
    // Where it is total (island 60; fitted).
    Fitted<float> end = Fitted<float>::follow(60.0f);
    float skyBlend = 0.6f; // how far the sky is washed toward the fog colour (reference 0.6)
    // Exponential height fog on top of the linear fog: density per world unit at height 0 and
    // its fall-off per unit of height (0 density = off, the default).
    float heightDensity = 0.0f;
    Fitted<float> heightFalloff = Fitted<float>::follow(0.5f); // island 0.5; fitted
};

} // namespace terrain
