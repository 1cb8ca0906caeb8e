#include "export/BoundingSphere.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace terrain::detail {
namespace {

double distanceSquared(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = a - b;
    return glm::dot(d, d);
}

} // namespace

BoundingSphere boundingSphereFromPoints(std::span<const glm::dvec3> points) {
    if (points.empty()) {
        return {};
    }
    // The points holding the smallest and largest x, y and z.
    glm::dvec3 minPoint[3] = {points[0], points[0], points[0]};
    glm::dvec3 maxPoint[3] = {points[0], points[0], points[0]};
    for (const glm::dvec3& p : points.subspan(1)) {
        for (int axis = 0; axis < 3; ++axis) {
            if (p[axis] < minPoint[axis][axis]) {
                minPoint[axis] = p;
            }
            if (p[axis] > maxPoint[axis][axis]) {
                maxPoint[axis] = p;
            }
        }
    }

    // Ritter starts from the pair farthest apart along one axis (x on ties, as Cesium).
    int widest = 0;
    double widestSpan = distanceSquared(maxPoint[0], minPoint[0]);
    for (int axis = 1; axis < 3; ++axis) {
        const double span = distanceSquared(maxPoint[axis], minPoint[axis]);
        if (span > widestSpan) {
            widestSpan = span;
            widest = axis;
        }
    }
    glm::dvec3 ritterCenter = (minPoint[widest] + maxPoint[widest]) * 0.5;
    double radiusSquared = distanceSquared(maxPoint[widest], ritterCenter);
    double ritterRadius = std::sqrt(radiusSquared);

    const glm::dvec3 boxMin{minPoint[0].x, minPoint[1].y, minPoint[2].z};
    const glm::dvec3 boxMax{maxPoint[0].x, maxPoint[1].y, maxPoint[2].z};
    const glm::dvec3 naiveCenter = (boxMin + boxMax) * 0.5;
    double naiveRadius = 0.0;

    for (const glm::dvec3& p : points) {
        naiveRadius = std::fmax(naiveRadius, std::sqrt(distanceSquared(p, naiveCenter)));
        const double toPointSquared = distanceSquared(p, ritterCenter);
        if (toPointSquared > radiusSquared) {
            // Grow the sphere just enough to reach p, keeping the far side where it was.
            const double toPoint = std::sqrt(toPointSquared);
            ritterRadius = (ritterRadius + toPoint) * 0.5;
            radiusSquared = ritterRadius * ritterRadius;
            const double oldToNew = toPoint - ritterRadius;
            ritterCenter = (ritterRadius * ritterCenter + oldToNew * p) / toPoint;
        }
    }
    if (ritterRadius < naiveRadius) {
        return {ritterCenter, ritterRadius};
    }
    return {naiveCenter, naiveRadius};
}

} // namespace terrain::detail
