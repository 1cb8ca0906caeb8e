// glTF export without GL: a region of the island and the water surface as one .glb.

#include "ExampleCheck.hpp"

#include <terrain/GltfExport.hpp>
#include <terrain/GltfExportDesc.hpp>
#include <terrain/GltfExportStats.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/SceneDesc.hpp>
#include <terrain/TerrainMesh.hpp>

#include <cstdio>
#include <filesystem>

int main() {
    // [export-gltf]
    terrain::SceneDesc scene; // the terrain material and the water come from here
    scene.terrain.island.width = 129;
    scene.water.waves = terrain::GerstnerWaves::referencePreset(0.2f);
    const terrain::Heightfield field = terrain::generateIsland(scene.terrain.island);
    const terrain::TerrainMesh mesh(field, {.rows = 65}); // the northern half

    const terrain::GltfExportStats stats = terrain::exportGltf(
        "island-half.glb", mesh,
        {.scene = scene, .quantize = true, .water = true, .time = 3.0, .threads = 1});
    std::printf("%zu vertices, %zu triangles, %zu chunks, %zu bytes in %.3f s\n", stats.vertices,
                stats.triangles, stats.chunks, stats.bytes, stats.seconds);
    // [export-gltf]
    example::check(stats.terrainVertices == mesh.vertexCount() &&
                       stats.terrainTriangles == mesh.triangleCount(),
                   "the terrain is exported at full resolution");
    example::check(stats.vertices > stats.terrainVertices, "the water adds vertices");
    example::check(stats.files.size() == 1 &&
                       std::filesystem::file_size(stats.files[0]) == stats.bytes,
                   "a .glb is one file of the reported size");

    // [export-simplified]
    // A lighter asset: LOD level 2 (every 4th sample), flat colours, written as .gltf + .bin.
    const terrain::GltfExportStats light = terrain::exportGltf(
        "island-light.gltf", mesh, {.scene = scene, .lodLevel = 2, .textures = false});
    // light.files: island-light.gltf and island-light.bin
    // [export-simplified]
    example::check(light.files.size() == 2, ".gltf without textures writes the .gltf and a .bin");
    example::check(light.terrainVertices == 17 * 33, "LOD 2 keeps every 4th row and column");
    return 0;
}
