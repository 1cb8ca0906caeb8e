#include <terrain/Frustum.hpp>

#include <glm/geometric.hpp>

namespace terrain {

Frustum::Frustum() {
    m_planes.fill(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

Frustum::Frustum(const glm::mat4& m) {
    // Gribb-Hartmann: clip = M * p, inside when -w <= x, y, z <= w; row r of M is (m[0][r],
    // m[1][r], m[2][r], m[3][r]) because glm is column-major.
    auto row = [&](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::vec4 r0 = row(0);
    const glm::vec4 r1 = row(1);
    const glm::vec4 r2 = row(2);
    const glm::vec4 r3 = row(3);
    m_planes = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
    for (glm::vec4& p : m_planes) {
        const float len = glm::length(glm::vec3(p));
        // A degenerate matrix leaves a zero plane; keep it (it accepts everything) rather than
        // dividing by zero.
        if (len > 0.0f) {
            p /= len;
        }
    }
}

Frustum::Containment Frustum::classify(const glm::vec3& lo, const glm::vec3& hi) const {
    Containment result = Containment::Inside;
    for (const glm::vec4& p : m_planes) {
        // The box corner furthest along the plane normal (p-vertex) and the nearest (n-vertex).
        const glm::vec3 far(p.x >= 0.0f ? hi.x : lo.x, p.y >= 0.0f ? hi.y : lo.y,
                            p.z >= 0.0f ? hi.z : lo.z);
        if (glm::dot(glm::vec3(p), far) + p.w < 0.0f) {
            return Containment::Outside;
        }
        const glm::vec3 near(p.x >= 0.0f ? lo.x : hi.x, p.y >= 0.0f ? lo.y : hi.y,
                             p.z >= 0.0f ? lo.z : hi.z);
        if (glm::dot(glm::vec3(p), near) + p.w < 0.0f) {
            result = Containment::Intersects;
        }
    }
    return result;
}

bool Frustum::contains(const glm::vec3& point) const {
    for (const glm::vec4& p : m_planes) {
        if (glm::dot(glm::vec3(p), point) + p.w < 0.0f) {
            return false;
        }
    }
    return true;
}

} // namespace terrain
