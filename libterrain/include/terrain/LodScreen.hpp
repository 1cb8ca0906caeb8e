#pragma once

#include <glm/mat4x4.hpp>

namespace terrain {

// How a view turns world lengths into pixels, for screen-space level of detail
// (LodSettings::vertexSpacingPixels). A perspective view shows a length l at distance d as
// l * pixelsPerUnit / d pixels; an orthographic one (a shadow map) as l * pixelsPerUnit at any
// distance.
struct LodScreen {
    // Perspective: pixels per world unit at distance 1 (the focal length in pixels).
    // Orthographic: pixels per world unit. 0 means unknown: select() then uses the world-distance
    // default of LodSettings::finestRange.
    float pixelsPerUnit = 0.0f;
    bool orthographic = false;

    // From a GL projection matrix (glm::perspective or glm::ortho) and the height in pixels of the
    // target it draws into: both give pixelsPerUnit = projection[1][1] * height / 2.
    static LodScreen fromProjection(const glm::mat4& projection, int viewportHeight) {
        return {.pixelsPerUnit = projection[1][1] * float(viewportHeight) * 0.5f,
                .orthographic = projection[3][3] != 0.0f};
    }
};

} // namespace terrain
