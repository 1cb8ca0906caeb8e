#pragma once

#include <terrain/Extent.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace terrain {

// One point of view of a pass: the main camera, the camera mirrored in the water, the light.
struct RenderView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f}; // world position of the viewer
    // World-space plane (a, b, c, d): only points with a x + b y + c z + d >= 0 are drawn
    // (gl_ClipDistance). The default keeps everything.
    glm::vec4 clipPlane{0.0f, 0.0f, 0.0f, 1.0f};
    bool clipEnabled = false;
    Extent viewport{}; // size of the target being drawn, pixels

    glm::mat4 viewProjection() const { return projection * view; }
};

} // namespace terrain
