#pragma once

// Geometry of the glTF export: the terrain cut into chunks that fit uint16 indices (optionally
// simplified and quantized) and the water grid at a time t, each as ready-to-write bytes.

#include <terrain/GerstnerWaves.hpp>
#include <terrain/TerrainMesh.hpp>
#include <terrain/WaterDesc.hpp>

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace terrain::detail {

// Quads per chunk side: 255 x 255 vertices = 65025, below 65535, which uint16 indices must not
// use (it is the primitive-restart value).
inline constexpr int kGltfChunkQuads = 254;
// Quantized vertex: int16 position xyz + pad, int8 normal xyz + pad, uint16 uv.
inline constexpr std::size_t kQuantizedStride = 16;
// Float vertex: the TerrainVertex layout (position, normal, uv).
inline constexpr std::size_t kFloatStride = 32;

// The exported sample grid: which mesh rows and columns are kept (all, or every 2^L-th and the
// last at LOD level L).
struct GltfGrid {
    const TerrainMesh* mesh = nullptr;
    std::vector<int> rows;
    std::vector<int> columns;
    // One byte per grid cell ((rows - 1) x (columns - 1), row-major), 1 where the mesh samples
    // the cell spans include a hole: such a cell has no triangles. Empty when there are none.
    std::vector<std::uint8_t> cellHoles;
    bool cellIsHole(int r, int c) const {
        return !cellHoles.empty() &&
               cellHoles[std::size_t(r) * (columns.size() - 1) + std::size_t(c)] != 0;
    }
};
GltfGrid makeGltfGrid(const TerrainMesh& mesh, int lodLevel);

// How TEXCOORD_0 is made: the field's uv as the renderer uses it, or (baked) the centre of the
// baked texture's texel for the vertex's place in the mesh.
struct GltfUvMapping {
    bool baked = false;
    int textureWidth = 0;
    int textureHeight = 0;
};

struct GltfChunkOptions {
    GltfUvMapping uv{};
    bool quantize = false;
    bool compress = false;      // EXT_meshopt_compression streams (GltfChunk::meshopt*)
    float maxError = 0.0f;      // world units, 0: no error target
    double triangleRatio = 0.0; // keep this share of triangles, 0: no count target
};

// The bytes of one chunk, ready to write, and the scratch that made them. One of these serves
// chunk after chunk (a stream slot, or a worker's scratch when every chunk is built first), so
// its buffers are allocated and page-faulted once, not once per chunk: page faults were most of
// the cost of a first export in a process.
struct GltfChunkBytes {
    std::vector<std::uint8_t> vertices; // stride kFloatStride or kQuantizedStride; compressed:
                                        // the meshopt-encoded stream
    std::vector<std::uint8_t> indices;  // uint16; compressed: the meshopt-encoded stream
    std::vector<std::uint8_t> floats;   // quantizing: the float vertices before quantization
    // Compressing: the encoder's output before it is swapped into place, and its 32-bit indices.
    std::vector<std::uint8_t> encoded;
    std::vector<unsigned int> indices32;
};

// One chunk, one primitive.
struct GltfChunk {
    int firstRow = 0, lastRow = 0, firstColumn = 0, lastColumn = 0; // grid rows/columns, inclusive
    std::size_t vertexCount = 0;
    std::size_t indexCount = 0;
    // POSITION bounds as stored: world floats, or the int16 values when quantized.
    std::array<double, 3> min{}, max{};
    // Quantized: world = translation + scale * (q / 32767); the chunk node's transform.
    glm::vec3 translation{0.0f};
    float scale = 1.0f;
    float simplificationError = 0.0f; // world units
    // Set by measureGltfChunk: the counts, bounds and transform above are final, and
    // buildGltfChunk keeps them.
    bool measured = false;
    // Filled by buildGltfChunk when every chunk is built before writing (simplified or
    // compressed exports, whose sizes are known only then).
    GltfChunkBytes bytes;
};

// The chunk rectangles covering the grid, row-major.
std::vector<GltfChunk> planGltfChunks(const GltfGrid& grid);
// True when a chunk's sizes and bounds follow from the grid alone (no simplification, no
// compression): then measureGltfChunk gives them without building any bytes, and the bytes can
// be built later, while the file is written.
bool gltfChunksMeasurable(const GltfChunkOptions& options);
void measureGltfChunk(const GltfGrid& grid, const GltfChunkOptions& options, GltfChunk& chunk);
// Builds the chunk's bytes into `out` (resized; the capacity is reused). Sets the counts,
// bounds and transform of an unmeasured chunk; a measured one gets exactly the bytes its
// measurement describes.
void buildGltfChunk(const GltfGrid& grid, const GltfChunkOptions& options, GltfChunk& chunk,
                    GltfChunkBytes& out);

// The water surface as the renderer draws it at `time`: float vertices (kFloatStride), indices
// uint16 when the grid has at most 65535 vertices, else uint32.
struct GltfWaterMesh {
    std::vector<std::uint8_t> vertexBytes;
    std::vector<std::uint8_t> indexBytes;
    std::size_t vertexCount = 0;
    std::size_t indexCount = 0;
    bool wideIndices = false;
    std::array<double, 3> min{}, max{};
};
GltfWaterMesh buildGltfWater(const WaterDesc& water, double time);

// Best int8 encoding of a unit normal: of the 8 roundings toward the neighbouring lattice
// points, the one whose decoded length is closest to 1.
std::array<std::int8_t, 3> quantizeNormal(const glm::vec3& n);

} // namespace terrain::detail
