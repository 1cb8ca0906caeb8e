// Particles whose billboards cannot reach the view are left out before upload, by the GPU's own
// clipping rule, with a margin for how far a billboard reaches from its centre.
#include "core/ParticleCulling.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace terrain::test {
namespace {

constexpr Extent kViewport{800, 600};

// At the origin looking down -z, 90 degrees vertically, near 0.1, far 100: at distance d the
// view spans d above and below the axis and d * 4 / 3 to either side, 300 pixels per d.
glm::mat4 viewProjection() {
    return glm::perspective(glm::radians(90.0f), 800.0f / 600.0f, 0.1f, 100.0f) *
           glm::lookAt(glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

std::vector<ParticleInstance> culled(const std::vector<ParticleInstance>& in, float margin) {
    std::vector<ParticleInstance> out{{9.0f, 9.0f, 9.0f, 1.0f}}; // cleared first
    detail::cullParticles(in, viewProjection(), kViewport, margin, out);
    return out;
}

TEST(ParticleCulling, KeepsWhatIsInViewInOrderAndDropsWhatIsBehindOrBeyondTheFarPlane) {
    const std::vector<ParticleInstance> in{
        {0.0f, 0.0f, -10.0f, 1.0f},   // ahead
        {0.0f, 0.0f, 10.0f, 1.0f},    // behind the eye
        {1.0f, 2.0f, -5.0f, 0.5f},    // ahead, off-centre
        {0.0f, 0.0f, -0.05f, 1.0f},   // nearer than the near plane
        {0.0f, 0.0f, -150.0f, 1.0f},  // beyond the far plane
        {0.0f, 0.0f, -20.0f, 0.0f},   // ahead but fully transparent (a puff not faded in)
        {-3.0f, -1.0f, -30.0f, 1.0f}, // ahead
    };
    const std::vector<ParticleInstance> out = culled(in, 0.0f);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0].z, -10.0f);
    EXPECT_EQ(out[1].x, 1.0f);
    EXPECT_EQ(out[1].alpha, 0.5f);
    EXPECT_EQ(out[2].x, -3.0f);
}

// At distance 10 the right edge is x = 13.33 and each pixel 1/30 of a unit: a centre 20 pixels
// (0.667 units) beyond the edge draws with a reach of 24 pixels, not with one of 16.
TEST(ParticleCulling, AMarginKeepsBillboardsWhoseCentreIsJustOffScreen) {
    const std::vector<ParticleInstance> right{{40.0f / 3.0f + 20.0f / 30.0f, 0.0f, -10.0f, 1.0f}};
    EXPECT_EQ(culled(right, 24.0f).size(), 1u);
    EXPECT_EQ(culled(right, 16.0f).size(), 0u);
    const std::vector<ParticleInstance> above{{0.0f, 10.0f + 20.0f / 30.0f, -10.0f, 1.0f}};
    EXPECT_EQ(culled(above, 24.0f).size(), 1u);
    EXPECT_EQ(culled(above, 16.0f).size(), 0u);
    // Behind the eye no margin brings it back: all four corners share the centre's w.
    EXPECT_EQ(culled({{0.0f, 0.0f, 1.0f, 1.0f}}, 1e6f).size(), 0u);
}

TEST(ParticleCulling, RainAroundTheEyeMostlyLiesOutsideTheView) {
    // A disc of drops around the eye, as RainSimulation spawns them: a 90-degree view sees about
    // a quarter of it (plus what the margin adds at the sides).
    std::vector<ParticleInstance> in;
    for (int i = 0; i < 3600; ++i) {
        const float angle = glm::radians(float(i) * 0.1f);
        const float r = 2.0f + float(i % 10);
        in.push_back({r * std::sin(angle), 0.0f, -r * std::cos(angle), 1.0f});
    }
    const std::size_t kept = culled(in, 8.0f).size();
    EXPECT_GT(kept, in.size() * 25 / 100);
    EXPECT_LT(kept, in.size() * 35 / 100);
}

// Rain drawn depth-tested fades out as it lands: alpha times remaining life over the fade's
// seconds, at most 1; a drop with no life left is not drawn at all.
TEST(ParticleCulling, ALandingFadeScalesAlphaByRemainingLifeAndDropsTheLanded) {
    const std::vector<ParticleInstance> in{
        {0.0f, 0.0f, -10.0f, 1.0f}, {1.0f, 0.0f, -10.0f, 0.5f}, {2.0f, 0.0f, -10.0f, 1.0f},
        {3.0f, 0.0f, -10.0f, 1.0f}, {0.0f, 0.0f, 10.0f, 1.0f}, // the last behind the eye
    };
    const std::vector<float> life{5.0f, 0.05f, 0.0f, 0.025f, 0.01f};
    std::vector<ParticleInstance> out;
    detail::cullParticles(in, viewProjection(), kViewport, 0.0f, out, {life, 0.1f});
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[0].alpha, 1.0f); // far from landing
    EXPECT_NEAR(out[1].alpha, 0.25f, 1e-6f);
    EXPECT_EQ(out[2].x, 3.0f);
    EXPECT_NEAR(out[2].alpha, 0.25f, 1e-6f);
    // Without a fade (seconds 0) alpha is the particles' own.
    detail::cullParticles(in, viewProjection(), kViewport, 0.0f, out, {life, 0.0f});
    ASSERT_EQ(out.size(), 4u);
    EXPECT_EQ(out[2].alpha, 1.0f);
}

} // namespace
} // namespace terrain::test
