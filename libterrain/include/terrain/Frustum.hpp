#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>

namespace terrain {

// The six planes of a view-projection matrix's view volume, for culling axis-aligned boxes.
// Planes are extracted from GL clip space (-w <= x, y, z <= w; glm's default), normalised, with
// normals pointing inside: a point p is inside plane k when dot(plane.xyz, p) + plane.w >= 0.
class Frustum {
public:
    // Result of classify(): the box is fully outside one plane, crosses the boundary, or is
    // inside all six.
    enum class Containment { Outside, Intersects, Inside };

    // A frustum that contains everything (all planes are 0x + 0y + 0z + 1 >= 0).
    Frustum();
    // Planes of viewProjection (projection * view), in order left, right, bottom, top, near, far.
    explicit Frustum(const glm::mat4& viewProjection);

    const std::array<glm::vec4, 6>& planes() const { return m_planes; }

    // Conservative box test: Outside only when the box is entirely behind one plane (a box near
    // a frustum corner may be reported Intersects although it misses the volume; never the
    // reverse).
    Containment classify(const glm::vec3& boxMin, const glm::vec3& boxMax) const;
    // True unless classify() is Outside.
    bool intersects(const glm::vec3& boxMin, const glm::vec3& boxMax) const {
        return classify(boxMin, boxMax) != Containment::Outside;
    }
    // True when the point is inside (or on) all six planes.
    bool contains(const glm::vec3& point) const;

private:
    std::array<glm::vec4, 6> m_planes;
};

} // namespace terrain
