#include "core/HoleFill.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace terrain::detail {

void fillHoles(std::span<float> heights, int width, int height, std::span<std::uint8_t> holes) {
    const std::size_t w = std::size_t(width);
    const std::size_t count = w * std::size_t(height);
    // The ring being filled: holes with a valued neighbour. Queued once each (holes[k] = 1 marks
    // a hole, 2 one already queued).
    std::vector<std::size_t> ring;
    for (std::size_t k = 0; k < count; ++k) {
        if (std::isnan(heights[k])) {
            holes[k] = 1;
        }
    }
    auto forNeighbours = [&](std::size_t k, auto&& visit) {
        const std::size_t i = k / w;
        const std::size_t j = k % w;
        if (j > 0) {
            visit(k - 1);
        }
        if (j + 1 < w) {
            visit(k + 1);
        }
        if (i > 0) {
            visit(k - w);
        }
        if (i + 1 < std::size_t(height)) {
            visit(k + w);
        }
    };
    for (std::size_t k = 0; k < count; ++k) {
        if (holes[k] == 0) {
            continue;
        }
        bool border = false;
        forNeighbours(k, [&](std::size_t n) { border = border || !std::isnan(heights[n]); });
        if (border) {
            holes[k] = 2;
            ring.push_back(k);
        }
    }
    std::vector<float> values;
    std::vector<std::size_t> next;
    while (!ring.empty()) {
        // Every value of a ring is computed before any is stored, so the result does not depend
        // on the order of the ring.
        values.resize(ring.size());
        for (std::size_t r = 0; r < ring.size(); ++r) {
            // The mean in double, kept between its neighbours' lowest and highest: in float
            // the sum of large heights overflows and (3a)/3 can round past a, which would put a
            // filled sample outside the field's range of valid ones.
            double sum = 0.0;
            int valued = 0;
            float lo = INFINITY;
            float hi = -INFINITY;
            forNeighbours(ring[r], [&](std::size_t n) {
                const float h = heights[n];
                if (!std::isnan(h)) {
                    sum += h;
                    ++valued;
                    lo = std::min(lo, h);
                    hi = std::max(hi, h);
                }
            });
            values[r] = std::clamp(float(sum / valued), lo, hi);
        }
        next.clear();
        for (std::size_t r = 0; r < ring.size(); ++r) {
            heights[ring[r]] = values[r];
        }
        for (const std::size_t k : ring) {
            forNeighbours(k, [&](std::size_t n) {
                if (holes[n] == 1) {
                    holes[n] = 2;
                    next.push_back(n);
                }
            });
        }
        ring.swap(next);
    }
    for (std::size_t k = 0; k < count; ++k) {
        holes[k] = holes[k] != 0 ? 1 : 0;
    }
}

} // namespace terrain::detail
