#pragma once
// A tile's mesh: the drawn cells of its grid as triangles, simplified with meshoptimizer under an
// error budget with the border locked (the tile's sides and the rims of holes), so neighbours
// keep sharing every edge vertex, and its real error measured against the source samples.

#include "export/TileGrid.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace terrain::detail {

struct TileMesh {
    std::vector<glm::dvec2> scheme;     // per vertex: its grid point's scheme coordinates
    std::vector<glm::dvec2> world;      // world (x, z)
    std::vector<double> height;         // world height (0 for ground outside the data)
    std::vector<glm::dvec3> output;     // TileScheme::outputPosition
    std::vector<glm::vec3> normals;     // unit, world frame (x east, y up, z south)
    std::vector<std::uint32_t> indices; // counter-clockwise seen from above
    // Largest |mesh height - sample| over the source samples inside triangles made of data
    // points only, metres.
    double measuredError = 0.0;
    bool empty() const { return indices.empty(); }
};

struct TileMeshOptions {
    // Largest error the simplification may introduce, metres (0: no simplification).
    double errorBudget = 0.0;
    // quantized-mesh covers its whole tile: points off the data are ground at height 0 and
    // drawn (cesium-terrain-builder does the same). 3D Tiles draws data cells only.
    bool outsideIsGround = false;
};

// Meshes `grid` (sampled from `samples` through `scheme`) into `out`.
void meshTile(const TileGrid& grid, const TileScheme& scheme, const TileSamples& samples,
              const TileMeshOptions& options, TileMesh& out);
void meshTile(const TileGrid& grid, const TileScheme& scheme, const Heightfield& field,
              const TileMeshOptions& options, TileMesh& out);

// The error measure on its own: the largest vertical distance between the triangles (world x, z
// and height per vertex, indices) and the source samples inside them (those samples holds: at
// its step). Triangles with a vertex flagged in `skip` (may be empty) are left out.
double measureMeshError(const std::vector<glm::dvec2>& world, const std::vector<double>& height,
                        const std::vector<std::uint32_t>& indices, const std::vector<bool>& skip,
                        const TileSamples& samples);
double measureMeshError(const std::vector<glm::dvec2>& world, const std::vector<double>& height,
                        const std::vector<std::uint32_t>& indices, const std::vector<bool>& skip,
                        const Heightfield& field);

} // namespace terrain::detail
