#pragma once

#include <glm/vec3.hpp>

namespace terrain {

// Distance fog as the surface shaders see it (WeatherSystem drives it; off by default). The
// defaults are the reference's: linear from 20 to 60 units, colour (0.8, 0.8, 0.85).
struct FogState {
    bool enabled = false;
    glm::vec3 colour{0.8f, 0.8f, 0.85f}; // linear RGB
    float start = 20.0f;                 // world units from the eye where fog begins
    float end = 60.0f;                   // where it is total
    float skyBlend = 0.6f; // how far the sky is washed toward the fog colour (reference 0.6)
    // Exponential height fog on top of the linear fog: density per world unit at height 0 and
    // its fall-off per unit of height (0 density = off, the default).
    float heightDensity = 0.0f;
    float heightFalloff = 0.5f;
};

} // namespace terrain
