#pragma once

#include <terrain/Fitted.hpp>

#include <glm/vec3.hpp>

namespace terrain {

// The scene's light: a sun (directional, the default) or a point light.
struct LightDesc {
    // Reference light position (-10, 6, -10), scaled with the terrain's extent (Fitted.hpp), so
    // the sun's direction never changes with the terrain. The sun shines from there toward the
    // origin; a point light sits there; the light marker cube (M key) is drawn there.
    Fitted<glm::vec3> position = Fitted<glm::vec3>::follow({-10.0f, 6.0f, -10.0f});
    bool directional = true;            // true: sun along normalize(-position); false: point light
    glm::vec3 colour{1.0f, 1.0f, 1.0f}; // linear RGB (default white)
    float intensity = 1.0f;             // multiplies colour (default 1)
    // Edge of the light marker cube, world units (island 0.5).
    Fitted<float> markerSize = Fitted<float>::follow(0.5f);

    // Unit vector from the scene toward the light (for a sun).
    glm::vec3 toLight() const;
    // Throws Error naming the field when a value is out of range.
    void validate() const;
};

} // namespace terrain
