#include "export/HorizonOcclusion.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace terrain::detail {
namespace {

// The distance along the unit `direction` (scaled space) at which `scaledPosition` comes over
// the horizon: 1 / cos(alpha + beta), alpha the angle between the two, beta the angle from the
// position's zenith to its horizon. Negative or infinite when alpha + beta >= 90 degrees.
double candidateMagnitude(const glm::dvec3& scaledPosition, const glm::dvec3& direction) {
    double magnitudeSquared = glm::dot(scaledPosition, scaledPosition);
    double magnitude = std::sqrt(magnitudeSquared);
    const glm::dvec3 toPosition = scaledPosition / magnitude;
    magnitudeSquared = std::max(1.0, magnitudeSquared);
    magnitude = std::max(1.0, magnitude);
    const double cosAlpha = glm::dot(toPosition, direction);
    const double sinAlpha = glm::length(glm::cross(toPosition, direction));
    const double cosBeta = 1.0 / magnitude;
    const double sinBeta = std::sqrt(magnitudeSquared - 1.0) * cosBeta;
    return 1.0 / (cosAlpha * cosBeta - sinAlpha * sinBeta);
}

} // namespace

std::optional<glm::dvec3> horizonCullingPoint(const glm::dvec3& radii,
                                              const glm::dvec3& directionToPoint,
                                              std::span<const glm::dvec3> positions) {
    if (directionToPoint == glm::dvec3(0.0)) {
        return std::nullopt;
    }
    const glm::dvec3 direction = glm::normalize(directionToPoint / radii);
    double resultMagnitude = 0.0;
    for (const glm::dvec3& position : positions) {
        const double candidate = candidateMagnitude(position / radii, direction);
        // Cesium: a negative candidate, and NaN through Math.max, leave the point undefined.
        if (candidate < 0.0 || std::isnan(candidate)) {
            return std::nullopt;
        }
        resultMagnitude = std::max(resultMagnitude, candidate);
    }
    if (!(resultMagnitude > 0.0) || std::isinf(resultMagnitude)) {
        return std::nullopt;
    }
    return direction * resultMagnitude;
}

glm::dvec3 possiblyShrunkRadii(const glm::dvec3& radii, double minimumHeight) {
    const double minimumRadius = std::min({radii.x, radii.y, radii.z});
    if (minimumHeight < 0.0 && minimumRadius > -minimumHeight) {
        return radii + minimumHeight;
    }
    return radii;
}

} // namespace terrain::detail
