#pragma once

#include <glm/vec3.hpp>

namespace terrain {

// The wave surface at one rest-plane point: where the point moved and the surface normal there.
struct GerstnerSample {
    glm::vec3 position{0.0f}; // displaced position relative to the rest plane y = 0, world units
    glm::vec3 normal{0.0f, 1.0f, 0.0f}; // unit normal of the displaced surface; default +y
};

} // namespace terrain
