#pragma once

#include <terrain/SceneDesc.hpp>

#include <cstddef>
#include <functional>

namespace terrain {

// What exportGltf writes besides the terrain mesh it is given, and how. The terrain's region is
// the TerrainMesh's own (build the mesh over a TerrainMeshDesc region); everything else is here.
// Zero means "off" for the simplification targets and "default" for the counts.
struct GltfExportDesc {
    // The scene the terrain and water come from: terrain.colourTexture and the procedural colour
    // bands pick the terrain material, water.* the water surface; all of it is written to the
    // scene's `extras` (default: the reference scene).
    SceneDesc scene{};
    // Keep every 2^lodLevel-th row and column of the mesh (the last one always), as the LOD
    // quadtree's level-L patches do; 0 = full resolution (default 0, at most 16).
    int lodLevel = 0;
    // Simplify each chunk with meshoptimizer until this geometric error, world units (default 0:
    // off). Chunk borders stay fixed, so neighbouring chunks still share their edges exactly.
    float maxError = 0.0f;
    // Simplify to at most about this many terrain triangles, shared among the chunks by their
    // size (default 0: off). Borders are kept, so very small targets stop above the request.
    std::size_t maxTriangles = 0;
    // KHR_mesh_quantization: int16 positions per chunk (the chunk's node carries the
    // dequantizing translation and scale), int8 normals, uint16 texture coordinates
    // (default false: float attributes).
    bool quantize = false;
    // How vertex and index bufferViews are stored. Meshopt: EXT_meshopt_compression
    // (meshoptimizer's vertex and triangle codecs, lossless, no filters), required by the file,
    // whose fallback buffer holds no data: only viewers that decode the extension open it. It
    // applies to whatever quantize chose; with quantize it makes the smallest files.
    enum class Compression { None, Meshopt };
    Compression compression = Compression::None;
    // Embed textures (the colour texture, or the baked procedural colouring, and the water
    // texture); false: materials carry a flat average colour only (default true).
    bool textures = true;
    // Export the water surface as the node `water` (default false).
    bool water = false;
    // Time in seconds at which the Gerstner waves and the water texture scroll are evaluated
    // (default 0).
    double time = 0.0;
    // Largest side of the baked procedural colour texture, pixels; the texture is the largest
    // power of two up to this and the mesh's sample count (default 0 -> 1024).
    int bakedTextureSize = 0;
    // Threads that build chunks (default 0 -> std::thread::hardware_concurrency()).
    int threads = 0;
    // fsync every file before it is renamed into place (default false). Without it, readers,
    // errors and kills still never see a partial file (temporary + rename); only a power loss
    // or an OS crash soon after the export may leave the new name empty or short, where the file
    // system does not order the data before the rename (docs/export.md: ext4 does for
    // replacements). True makes the export durable at the price of the disk's write speed.
    bool syncToDisk = false;
    // Called now and then with the share of the work done, 0..1, from the calling thread
    // (default none).
    std::function<void(double)> progress{};

    static constexpr int kMaxLodLevel = 16;
    static constexpr int kDefaultBakedTextureSize = 1024;

    // Throws Error naming the field (and SceneDesc's own errors) when a value is out of range.
    void validate() const;
};

} // namespace terrain
