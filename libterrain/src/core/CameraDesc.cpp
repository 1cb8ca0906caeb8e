#include <terrain/CameraDesc.hpp>

#include "core/DescCheck.hpp"

namespace terrain {

void CameraDesc::validate() const {
    using namespace detail;
    checkFinite("camera.position", position);
    checkFinite("camera.yaw", yaw);
    if (!(maxPitch > 0.0f && maxPitch < 90.0f)) {
        // At 90 degrees front is parallel to world up and right() is undefined.
        failField("camera.maxPitch", "in (0, 90)", maxPitch);
    }
    if (!(pitch >= -maxPitch && pitch <= maxPitch)) {
        failField("camera.pitch",
                  "in [-maxPitch, maxPitch] = [" + formatValue(-maxPitch) + ", " +
                      formatValue(maxPitch) + "]",
                  pitch);
    }
    checkPositive("camera.minFov", minFov);
    if (!(maxFov >= minFov && maxFov < 180.0f)) {
        failField("camera.maxFov", "in [minFov, 180) = [" + formatValue(minFov) + ", 180)", maxFov);
    }
    if (!(fov >= minFov && fov <= maxFov)) {
        failField("camera.fov",
                  "in [minFov, maxFov] = [" + formatValue(minFov) + ", " + formatValue(maxFov) +
                      "]",
                  fov);
    }
    checkNonNegative("camera.zoomStep", zoomStep);
    checkNonNegative("camera.mouseSensitivity", mouseSensitivity);
    checkPositive("camera.maxSpeed", maxSpeed);
    checkPositive("camera.acceleration", acceleration);
    checkPositive("camera.deceleration", deceleration);
    checkPositive("camera.nearPlane", nearPlane);
    if (!(farPlane > nearPlane) || !std::isfinite(farPlane)) {
        failField("camera.farPlane", "> nearPlane = " + formatValue(nearPlane), farPlane);
    }
    checkFinite("camera.waterLevel", waterLevel);
    checkNonNegative("camera.collisionMargin", collisionMargin);
}

} // namespace terrain
