#pragma once

#include <cmath>

namespace terrain::detail {

// Bilinear between four heights (NaN at holes), v00 at (0, 0), v10 at (1, 0), v01 at (0, 1),
// by weights tx along x and ty along y: over the valid ones, renormalised; a hole when the
// nearest of the four is one. So at a sample (tx = ty = 0) it is that sample exactly, and a hole
// grows by no more than half a cell.
inline float bilinearOverValid(float v00, float v10, float v01, float v11, float tx, float ty) {
    const float nearest = tx <= 0.5f ? (ty <= 0.5f ? v00 : v01) : (ty <= 0.5f ? v10 : v11);
    if (std::isnan(nearest)) {
        return nearest;
    }
    const float w[4] = {(1.0f - tx) * (1.0f - ty), tx * (1.0f - ty), (1.0f - tx) * ty, tx * ty};
    const float v[4] = {v00, v10, v01, v11};
    float sum = 0.0f;
    float weight = 0.0f;
    for (int k = 0; k < 4; ++k) {
        if (w[k] > 0.0f && !std::isnan(v[k])) {
            sum += w[k] * v[k];
            weight += w[k];
        }
    }
    return sum / weight;
}

} // namespace terrain::detail
