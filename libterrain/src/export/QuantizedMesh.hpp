#pragma once
// One quantized-mesh-1.0 terrain tile (Cesium's format, docs: github.com/CesiumGS/quantized-mesh):
// the header, the zig-zag delta coded vertices, high-water-mark coded triangles, the four edge
// lists and the optional extensions, as the bytes of a .terrain file (not gzipped: compressing
// is the writer's choice).

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace terrain::detail {

// One tile's geometry, as the tiler made it. Positions are geodetic: the tile's rectangle is
// [west, east] x [south, north] degrees (EPSG:4326); heights in metres above the ellipsoid.
struct QuantizedMeshInput {
    double west = 0, south = 0, east = 0, north = 0; // degrees, west < east, south < north
    // (longitude deg, latitude deg, height m), inside the rectangle; at least one.
    std::vector<glm::dvec3> positions;
    // Empty, or one unit normal per vertex in the local east-north-up frame of that vertex.
    std::vector<glm::vec3> normals;
    // Triangle list, counter-clockwise seen from above (from +up).
    std::vector<std::uint32_t> indices;
    // Empty (no extension), 1 byte (uniform: 0 land, 255 water) or 256*256 bytes (row 0 = north,
    // each row west to east, as the spec says).
    std::vector<std::uint8_t> waterMask;
    // A JSON object, or empty: no metadata extension. Written byte for byte.
    std::string metadataJson;
};

// The names layer.json lists in "extensions" (and clients request) for the extensions a tile
// carries; ids 1, 2 and 4 in the tile.
inline constexpr std::string_view kQuantizedMeshNormalsExtension = "octvertexnormals";
inline constexpr std::string_view kQuantizedMeshWaterMaskExtension = "watermask";
inline constexpr std::string_view kQuantizedMeshMetadataExtension = "metadata";

// The largest quantized u, v and height: the east and north edges, the maximum height.
inline constexpr int kQuantizedMeshMax = 32767;

// The extension names `tile` will carry, in the order they are written (that of the ids).
std::vector<std::string_view> quantizedMeshExtensions(const QuantizedMeshInput& tile);

// The .terrain bytes of `tile`. Vertices are renumbered in order of first use by the triangles
// (unused ones last), as the index coding needs; edges and normals follow them. Throws Error
// (InvalidValue) naming the vertex, index or field at fault for an empty or inverted rectangle,
// a vertex outside it or not finite, an index out of range, an index count not a multiple of 3,
// a normal count other than the vertex count or a zero normal, a water mask of another size than
// 0, 1 or 65536 bytes, or metadata that is not a JSON object.
std::vector<std::uint8_t> encodeQuantizedMesh(const QuantizedMeshInput& tile);

} // namespace terrain::detail
