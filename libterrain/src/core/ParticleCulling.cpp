#include "core/ParticleCulling.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace terrain::detail {

void cullParticles(std::span<const ParticleInstance> particles, const glm::mat4& viewProjection,
                   Extent viewport, float marginPixels, std::vector<ParticleInstance>& visible,
                   const LandingFade& fade) {
    visible.clear();
    // Normalised device coordinates span 2 across the viewport: a margin of m pixels widens the
    // accepted |x / w| by 2m / width. One pixel more covers rounding at the edge.
    const float margin = std::max(marginPixels, 0.0f) + 1.0f;
    const float reachX = 1.0f + 2.0f * margin / float(std::max(viewport.width, 1));
    const float reachY = 1.0f + 2.0f * margin / float(std::max(viewport.height, 1));
    // Rows of the matrix that give clip x, y, z and w.
    const glm::mat4 m = viewProjection;
    const bool fading = fade.seconds > 0.0f && fade.remainingLife.size() == particles.size();
    const float perSecond = fading ? 1.0f / fade.seconds : 0.0f;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        ParticleInstance p = particles[i];
        if (fading) {
            p.alpha *= std::min(fade.remainingLife[i] * perSecond, 1.0f);
        }
        if (!(p.alpha > 0.0f)) {
            continue;
        }
        const float x = m[0][0] * p.x + m[1][0] * p.y + m[2][0] * p.z + m[3][0];
        const float y = m[0][1] * p.x + m[1][1] * p.y + m[2][1] * p.z + m[3][1];
        const float z = m[0][2] * p.x + m[1][2] * p.y + m[2][2] * p.z + m[3][2];
        const float w = m[0][3] * p.x + m[1][3] * p.y + m[2][3] * p.z + m[3][3];
        if (w > 0.0f && std::abs(z) <= w && std::abs(x) <= w * reachX &&
            std::abs(y) <= w * reachY) {
            visible.push_back(p);
        }
    }
}

} // namespace terrain::detail
