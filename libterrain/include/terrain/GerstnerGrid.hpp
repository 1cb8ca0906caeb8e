#pragma once

#include <glm/vec2.hpp>

#include <cstddef>

namespace terrain {

// A regular water grid in the rest plane: (gridSize + 1)^2 vertices, row-major with x varying
// fastest: vertex (i, j) sits at x = centre.x - extent/2 + i extent/gridSize (z likewise with j)
// and has index j * (gridSize + 1) + i. The defaults are the reference engine's water: GRID = 100
// quads over [-1, 1]^2 scaled by waterHorizontalScale = 200, at waterLevel = -1.
struct GerstnerGrid {
    int gridSize = 100;     // quads per side, >= 1; default 100
    float extent = 400.0f;  // side length in world units, > 0; default 400 (2 * 200)
    glm::vec2 centre{0.0f}; // grid centre (x, z) in world units; default (0, 0)
    float level = -1.0f;    // rest height y of the water plane, world units; default -1

    // Vertices per side, gridSize + 1.
    int verticesPerSide() const { return gridSize + 1; }
    // Total vertex count, (gridSize + 1)^2: the length each output array must have.
    std::size_t vertexCount() const;
    // Throws Error naming the field: gridSize outside [1, 65536], extent <= 0, a value not finite.
    void validate() const;
};

} // namespace terrain
