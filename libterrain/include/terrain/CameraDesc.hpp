#pragma once

#include <glm/vec3.hpp>

namespace terrain {

// Everything a fly Camera starts from; the defaults are the reference engine's camera. Angles are
// in degrees. Yaw 0 looks along +X and yaw 90 along +Z (front = (cos yaw cos pitch, sin pitch,
// sin yaw cos pitch)), so the default yaw 45 from (-3, 3, -3) faces the origin.
struct CameraDesc {
    glm::vec3 position{-3.0f, 3.0f, -3.0f}; // eye position, world units (default (-3, 3, -3))
    float yaw = 45.0f;                      // degrees about +Y, 0 = +X, 90 = +Z (default 45)
    float pitch = -10.0f;                   // degrees above the horizon (default -10)
    float maxPitch = 89.0f;                 // |pitch| limit in degrees, < 90 (default 89)
    float fov = 45.0f;                      // vertical field of view, degrees (default 45)
    float minFov = 1.0f;                    // scroll-zoom lower fov limit, degrees (default 1)
    float maxFov = 45.0f;                   // scroll-zoom upper fov limit, degrees (default 45)
    float zoomStep = 1.0f;                  // fov change per scroll unit, degrees (default 1)
    float mouseSensitivity = 0.1f;          // look rotation, degrees per pixel (default 0.1)
    float maxSpeed = 10.0f;                 // top fly speed, units/s (default 10)
    float acceleration = 3.0f;              // speed gain while input is held, units/s^2 (3)
    float deceleration = 5.0f;              // speed loss without input, units/s^2 (default 5)
    float nearPlane = 0.1f;                 // projection near distance, units (default 0.1)
    float farPlane = 100.0f;                // projection far distance, units (default 100)
    // When true the eye is kept collisionMargin above the water level and above the ground query
    // (if one is set). The reference has no collision (default false).
    bool collision = false;
    float waterLevel = -1.0f;     // water plane height for collision, units (default -1)
    float collisionMargin = 0.2f; // least eye height above water/ground, units (default 0.2)

    // Throws Error naming the field, e.g. "camera.maxSpeed must be > 0, got -1".
    void validate() const;
};

} // namespace terrain
