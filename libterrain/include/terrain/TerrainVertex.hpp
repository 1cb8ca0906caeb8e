#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>

namespace terrain {

// One interleaved vertex of a TerrainMesh, 32 bytes: one buffer, one stride, and a mesh build that
// writes a single sequential stream. GL layout: location 0 position (3 floats, offset 0),
// location 1 normal (3 floats, offset 12), location 2 uv (2 floats, offset 24), stride 32.
// Members have no default values on purpose: the struct stays trivial, so a mesh of millions of
// vertices is allocated without first being zero-filled.
struct TerrainVertex {
    // World position (x, height, z) in world units.
    glm::vec3 position;
    // Unit normal, smooth (central differences of the heights).
    glm::vec3 normal;
    // Texture coordinate (j / (width - 1), i / (height - 1)) over the whole field, 0..1.
    glm::vec2 uv;
};

static_assert(sizeof(TerrainVertex) == 32, "TerrainVertex must stay tightly packed");
static_assert(offsetof(TerrainVertex, normal) == 12 && offsetof(TerrainVertex, uv) == 24,
              "attribute offsets are part of the GL contract");

} // namespace terrain
