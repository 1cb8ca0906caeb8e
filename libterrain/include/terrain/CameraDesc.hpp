#pragma once

#include <terrain/Fitted.hpp>

#include <glm/vec3.hpp>

namespace terrain {

// Everything a fly Camera starts from; the defaults are the reference engine's camera. Angles are
// in degrees. Yaw 0 looks along +X and yaw 90 along +Z (front = (cos yaw cos pitch, sin pitch,
// sin yaw cos pitch)), so the default yaw 45 from (-3, 3, -3) faces the origin.
//
// Fitted fields follow the terrain (Fitted.hpp; the island's values below): the pose frames a
// user's heightfield from a three-quarter view (the reference's pose, scaled, on the island),
// speeds and distances scale with the terrain's extent.
struct CameraDesc {
    // Eye position, world units (island (-3, 3, -3)).
    Fitted<glm::vec3> position = Fitted<glm::vec3>::follow({-3.0f, 3.0f, -3.0f});
    // Degrees about +Y, 0 = +X, 90 = +Z (island 45).
    Fitted<float> yaw = Fitted<float>::follow(45.0f);
    // Degrees above the horizon (island -10).
    Fitted<float> pitch = Fitted<float>::follow(-10.0f);
    float maxPitch = 89.0f;        // |pitch| limit in degrees, < 90 (default 89)
    float fov = 45.0f;             // vertical field of view, degrees (default 45)
    float minFov = 1.0f;           // scroll-zoom lower fov limit, degrees (default 1)
    float maxFov = 45.0f;          // scroll-zoom upper fov limit, degrees (default 45)
    float zoomStep = 1.0f;         // fov change per scroll unit, degrees (default 1)
    float mouseSensitivity = 0.1f; // look rotation, degrees per pixel (default 0.1)
    // Top fly speed, units/s (island 10).
    Fitted<float> maxSpeed = Fitted<float>::follow(10.0f);
    // Speed gain while input is held, units/s^2 (island 3).
    Fitted<float> acceleration = Fitted<float>::follow(3.0f);
    // Speed loss without input, units/s^2 (island 5).
    Fitted<float> deceleration = Fitted<float>::follow(5.0f);
    // Projection near distance, units (island 0.1).
    Fitted<float> nearPlane = Fitted<float>::follow(0.1f);
    // Projection far distance, units (island 100).
    Fitted<float> farPlane = Fitted<float>::follow(100.0f);
    // When true the eye is kept collisionMargin above the water level and above the ground query
    // (if one is set). The reference has no collision (default false).
    bool collision = false;
    float waterLevel = -1.0f; // water plane height for collision, units (default -1)
    // Least eye height above water/ground, units (island 0.2).
    Fitted<float> collisionMargin = Fitted<float>::follow(0.2f);

    // Throws Error naming the field, e.g. "camera.maxSpeed must be > 0, got -1".
    void validate() const;
};

} // namespace terrain
