#pragma once

// One tile of a 3D Tiles pyramid as a .glb in memory: a single quantized triangle mesh
// (KHR_mesh_quantization), optionally compressed with EXT_meshopt_compression.

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace terrain::detail {

struct TileGlbMesh {
    // The glTF frame of the tile content: metres, +y up (3D Tiles turns glTF's y-up into its
    // z-up at run time). Double precision: a tile far from the tileset's origin keeps its
    // centimetres, since only the offsets from the mesh's bounding box are quantized.
    std::vector<glm::dvec3> positions;
    std::vector<glm::vec3> normals;     // unit, same frame, one per position
    std::vector<std::uint32_t> indices; // triangle list, counter-clockwise seen from outside
    std::array<float, 4> baseColour{1.0f, 1.0f, 1.0f, 1.0f}; // linear RGBA, each in 0..1
    std::string name;                                        // node and mesh name
    // The scene's extras (the tile's coordinates, its measured error): a JSON object, or null
    // for none.
    nlohmann::json extras;
};

// POSITION as normalized uint16 over the bounding cube of the mesh (the node's translation and
// uniform scale dequantize it), NORMAL as normalized int8, indices uint16 up to 65535 vertices
// (so never the restart value 65535) else uint32, one PBR material (metallic 0, roughness 1).
// `compress` stores the vertex and index streams with meshoptimizer's codecs. Throws
// Error(InvalidValue) for a mesh without triangles, with inconsistent arrays, or extras that
// are not an object.
std::vector<std::uint8_t> encodeTileGlb(const TileGlbMesh& mesh, bool compress);

} // namespace terrain::detail
