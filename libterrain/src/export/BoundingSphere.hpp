#pragma once
// The bounding sphere of a set of points, as CesiumJS computes it, so the spheres that tiles
// announce agree with the ones the viewer would compute from the same vertices.

#include <glm/vec3.hpp>

#include <span>

namespace terrain::detail {

struct BoundingSphere {
    glm::dvec3 center{0.0};
    double radius = 0.0; // same unit as the points; 0 for no points or one
};

// Cesium's BoundingSphere.fromPoints: Ritter's sphere (grown in a second pass until it holds
// every point) and the naive sphere (box centre, farthest point), whichever is smaller. Neither
// is minimal; both contain every point up to rounding (a few ulps of the coordinates).
BoundingSphere boundingSphereFromPoints(std::span<const glm::dvec3> points);

} // namespace terrain::detail
