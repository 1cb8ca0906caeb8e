#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

namespace terrain {

// What exportGltf wrote.
struct GltfExportStats {
    // Vertices in the asset, terrain and water together.
    std::size_t vertices = 0;
    // Triangles in the asset, terrain and water together.
    std::size_t triangles = 0;
    // Terrain vertices and triangles alone (what bytes-per-vertex figures divide by).
    std::size_t terrainVertices = 0;
    std::size_t terrainTriangles = 0;
    // Hole (nodata) samples of the exported region: no triangle touches them.
    std::size_t holeSamples = 0;
    // Terrain chunks (one primitive each; each fits uint16 indices).
    std::size_t chunks = 0;
    // Largest geometric error of the simplification, world units (0 without simplification).
    float simplificationError = 0.0f;
    // Bytes of all files written.
    std::size_t bytes = 0;
    // Wall-clock seconds of the whole export, file flushes included.
    double seconds = 0.0;
    // Every file written: the .glb, or the .gltf with its .bin and images.
    std::vector<std::filesystem::path> files;
};

} // namespace terrain
