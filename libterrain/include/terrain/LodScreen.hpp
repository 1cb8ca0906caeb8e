#pragma once

#include <terrain/Extent.hpp>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <algorithm>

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
    // target it draws into: both give pixelsPerUnit = projection[1][1] * height / 2, per unit of
    // the view's own y. For an orthographic view that looks down on the terrain at a slant (a low
    // sun's shadow map) that is more than a step across the ground spans (the ground is
    // foreshortened along y): use fromOrthographicView there.
    static LodScreen fromProjection(const glm::mat4& projection, int viewportHeight) {
        return {.pixelsPerUnit = projection[1][1] * float(viewportHeight) * 0.5f,
                .orthographic = projection[3][3] != 0.0f};
    }

    // An orthographic view's pixels per unit of a step across the ground (world x or z; the one
    // that spans more pixels, so neither direction is coarser than asked), whatever its slant.
    static LodScreen fromOrthographicView(const glm::mat4& viewProjection, Extent viewport) {
        auto pixels = [&](const glm::vec4& step) {
            const glm::vec4 clip = viewProjection * step; // w stays 0: a direction
            return glm::length(
                glm::vec2(clip.x * float(viewport.width), clip.y * float(viewport.height)) * 0.5f);
        };
        return {.pixelsPerUnit =
                    std::max(pixels({1.0f, 0.0f, 0.0f, 0.0f}), pixels({0.0f, 0.0f, 1.0f, 0.0f})),
                .orthographic = true};
    }
};

} // namespace terrain
