#pragma once

#include <terrain/Fitted.hpp>

#include <glm/vec3.hpp>

namespace terrain {

// The scene's light: a sun (directional, the default) or a point light.
struct LightDesc {
    // The reference's light position (-10, 6, -10): behind the start pose's camera, so its
    // shadows fall where the camera cannot see them (SceneDesc::withReferenceLook uses it).
    static constexpr glm::vec3 kReferenceLightPosition{-10.0f, 6.0f, -10.0f};
    // Light position, scaled with the terrain's extent (Fitted.hpp), so the sun's direction never
    // changes with the terrain. The default sun stands low (about 19 degrees) square on the
    // start pose's right, so the first view shows lit and shaded slopes and the shadows they cast.
    // The sun shines from there toward the origin; a point light sits there; the light marker cube
    // (M key) is drawn there.
    Fitted<glm::vec3> position = Fitted<glm::vec3>::follow({-9.0f, 4.5f, 9.0f});
    bool directional = true;            // true: sun along normalize(-position); false: point light
    glm::vec3 colour{1.0f, 1.0f, 1.0f}; // linear RGB (default white)
    float intensity = 1.0f;             // multiplies colour (default 1)
    // Ambient light from the Preetham sky (Skybox::skyLightFromAbove): its colour and strength
    // from the sun's height, bluish from above and the ground's warmer bounce from below, blended
    // by the surface's normal; materials' ambient 0.2 takes it as it is. False, or another sky:
    // the light's colour evenly (the reference).
    bool skyLight = true;
    // Edge of the light marker cube, world units (island 0.5).
    Fitted<float> markerSize = Fitted<float>::follow(0.5f);

    // Unit vector from the scene toward the light (for a sun).
    glm::vec3 toLight() const;
    // Throws Error naming the field when a value is out of range.
    void validate() const;
};

} // namespace terrain
