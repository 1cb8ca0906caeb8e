#pragma once

#include <terrain/Extent.hpp>
#include <terrain/ParticleInstance.hpp>

#include <glm/mat4x4.hpp>

#include <span>
#include <vector>

namespace terrain::detail {

// Particles that fade out as they land: each one's alpha is scaled by its remaining life
// (parallel to the particles; RainSimulation::remainingLife) over `seconds`, at most 1. Seconds 0:
// no fade.
struct LandingFade {
    std::span<const float> remainingLife;
    float seconds = 0.0f;
};

// The particles a billboard at most `marginPixels` from its centre could show: those whose centre
// lies between the near and far planes and within that many pixels of the viewport, and that are
// not fully transparent. The rest would be clipped away whole by the GPU, after paying for their
// vertices and primitive setup anyway (on llvmpipe most of what 10^4 rain drops cost).
//
// The test is the GPU's own clipping in clip space, so what it keeps draws exactly the same
// pixels: a billboard's corners share their centre's depth and w, and lie within the margin of
// it on screen. `visible` is cleared, then filled in order, with `fade`'s alpha; a particle it
// leaves fully transparent is dropped too.
void cullParticles(std::span<const ParticleInstance> particles, const glm::mat4& viewProjection,
                   Extent viewport, float marginPixels, std::vector<ParticleInstance>& visible,
                   const LandingFade& fade = {});

} // namespace terrain::detail
