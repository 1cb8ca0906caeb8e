#pragma once
// Horizon culling points for tiles on an ellipsoid: CesiumJS's EllipsoidalOccluder
// (https://cesium.com/blog/2013/04/25/Horizon-culling/). A viewer that finds the point below
// its horizon skips the whole tile, so the point must be computed exactly as the viewer tests it.

#include <glm/vec3.hpp>

#include <optional>
#include <span>

namespace terrain::detail {

// Cesium's computeHorizonCullingPoint, in the space where the ellipsoid of `radii` is the unit
// sphere: the point along `directionToPoint` (ECEF, need not be unit; Cesium uses the bounding
// sphere's centre) nearest the ellipsoid from which every ECEF position would be seen. Positions
// below the ellipsoid count as on it. Empty where Cesium returns undefined: no positions, a
// zero direction, or positions spread so wide (about a hemisphere) that no such point exists.
std::optional<glm::dvec3> horizonCullingPoint(const glm::dvec3& radii,
                                              const glm::dvec3& directionToPoint,
                                              std::span<const glm::dvec3> positions);

// Cesium's getPossiblyShrunkEllipsoid: `radii` less |minimumHeight| on every axis when the
// lowest point is below the ellipsoid (and above its centre), else `radii`. CesiumJS tests a
// tile's point against this ellipsoid, shrunk by the tile's minimum height
// (isScaledSpacePointVisiblePossiblyUnderEllipsoid), so the point is computed in its space.
glm::dvec3 possiblyShrunkRadii(const glm::dvec3& radii, double minimumHeight);

} // namespace terrain::detail
