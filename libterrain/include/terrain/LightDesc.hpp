#pragma once

#include <glm/vec3.hpp>

namespace terrain {

// The scene's light: a sun (directional, the default) or a point light.
struct LightDesc {
    // Reference light position (-10, 6, -10). The sun shines from there toward the origin; a
    // point light sits there; the light marker cube (M key) is drawn there.
    glm::vec3 position{-10.0f, 6.0f, -10.0f};
    bool directional = true;            // true: sun along normalize(-position); false: point light
    glm::vec3 colour{1.0f, 1.0f, 1.0f}; // linear RGB (default white)
    float intensity = 1.0f;             // multiplies colour (default 1)
    float markerSize = 0.5f;            // edge of the light marker cube, world units (default 0.5)

    // Unit vector from the scene toward the light (for a sun).
    glm::vec3 toLight() const;
    // Throws Error naming the field when a value is out of range.
    void validate() const;
};

} // namespace terrain
