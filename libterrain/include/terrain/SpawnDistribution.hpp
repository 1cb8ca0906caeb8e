#pragma once

namespace terrain {

// How weather particles are scattered over the disc of radius R around the camera. The angle is
// always uniform in [0, 2*pi); u is uniform in [0, 1).
enum class SpawnDistribution {
    // r = R * sqrt(u): uniform density per unit area, mean radius 2R/3. This is the reference
    // engine's formula (its comment calls it "biased toward the centre", but it is uniform).
    UniformDisc,
    // r = R * u: uniform in radius, so density per unit area falls as 1/r; mean radius R/2.
    CentreBiased,
};

} // namespace terrain
