#pragma once

#include <terrain/GltfExportDesc.hpp>
#include <terrain/GltfExportStats.hpp>

#include <filesystem>

namespace terrain {

class TerrainMesh;

// Writes a glTF 2.0 asset of `terrain` (and, with desc.water, of the water surface at
// desc.time) to `path`: a .glb, or a .gltf with a .bin and PNG images beside it, by extension.
//
// The scene has a node `terrain` and, with water, a node `water`; metres, +Y up, positions in the
// renderer's world mapping (Heightfield.hpp; the water as GerstnerWaves::evaluateGrid places it).
// The terrain is split into chunks of at most 255 x 255 vertices sharing their borders, one
// primitive each with uint16 indices. The water is one primitive (uint16 indices when it has at
// most 65535 vertices, else uint32). Materials are PBR metallic-roughness. desc.quantize and
// desc.compression choose KHR_mesh_quantization and EXT_meshopt_compression (docs/export.md).
//
// Every file goes to a temporary name in the destination folder and is renamed only after all
// of them were written (and, with desc.syncToDisk, flushed), so an error or a kill never leaves
// a partial file and never destroys an existing one. Throws Error naming the path or field at
// fault.
GltfExportStats exportGltf(const std::filesystem::path& path, const TerrainMesh& terrain,
                           const GltfExportDesc& desc = {});

} // namespace terrain
