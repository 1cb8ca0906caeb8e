// glTF export: files read back with tinygltf (counts, bounds, the renderer's mapping, the water at
// t, quantization and simplification) and atomicity under failures.
#include <terrain/Error.hpp>
#include <terrain/GerstnerGrid.hpp>
#include <terrain/GerstnerGridOutput.hpp>
#include <terrain/GltfExport.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/TerrainMesh.hpp>

#include "export/GltfChunkStream.hpp"
#include "export/GltfFiles.hpp"
#include "export/GltfGeometry.hpp"
#include "support/GdalRaster.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

namespace terrain {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder per test.
fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(TERRAIN_TEST_OUTPUT_DIR) / "gltf" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<char> bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::set<std::string> listing(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
        names.insert(entry.path().filename().string());
    }
    return names;
}

tinygltf::Model load(const fs::path& path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err;
    std::string warn;
    const bool ok = path.extension() == ".glb"
                        ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                        : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
    EXPECT_TRUE(ok) << err;
    EXPECT_TRUE(err.empty()) << err;
    return model;
}

// Component k of element i of an accessor, decoded to float (normalized integers too).
float component(const tinygltf::Model& m, int accessorIndex, std::size_t i, int k) {
    const tinygltf::Accessor& a = m.accessors[std::size_t(accessorIndex)];
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(a.bufferView)];
    const int size = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
    const int count = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
    const std::size_t stride = view.byteStride > 0 ? view.byteStride : std::size_t(size * count);
    const unsigned char* p = m.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset +
                             a.byteOffset + i * stride + std::size_t(k * size);
    switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        std::int8_t v;
        std::memcpy(&v, p, 1);
        return a.normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return a.normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return float(v);
    }
    default:
        ADD_FAILURE() << "unexpected component type " << a.componentType;
        return 0.0f;
    }
}

glm::vec3 vec3At(const tinygltf::Model& m, int accessor, std::size_t i) {
    return {component(m, accessor, i, 0), component(m, accessor, i, 1),
            component(m, accessor, i, 2)};
}

std::uint32_t indexAt(const tinygltf::Model& m, int accessor, std::size_t i) {
    return std::uint32_t(component(m, accessor, i, 0));
}

const tinygltf::Node& nodeNamed(const tinygltf::Model& m, const std::string& name) {
    for (const auto& n : m.nodes) {
        if (n.name == name) {
            return n;
        }
    }
    ADD_FAILURE() << "no node " << name;
    return m.nodes.front();
}

// One decoded primitive in world space: the node's translation and uniform scale applied.
struct WorldPrimitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint32_t> indices;
    int indexComponentType = 0;
};

WorldPrimitive decode(const tinygltf::Model& m, const tinygltf::Primitive& p,
                      const glm::vec3& translation, float scale) {
    WorldPrimitive out;
    const int pos = p.attributes.at("POSITION");
    const int nor = p.attributes.at("NORMAL");
    const int uv = p.attributes.at("TEXCOORD_0");
    const std::size_t n = m.accessors[std::size_t(pos)].count;
    for (std::size_t i = 0; i < n; ++i) {
        out.positions.push_back(translation + scale * vec3At(m, pos, i));
        out.normals.push_back(vec3At(m, nor, i));
        out.uvs.push_back({component(m, uv, i, 0), component(m, uv, i, 1)});
    }
    const auto& ia = m.accessors[std::size_t(p.indices)];
    out.indexComponentType = ia.componentType;
    for (std::size_t i = 0; i < ia.count; ++i) {
        out.indices.push_back(indexAt(m, p.indices, i));
    }
    return out;
}

// Every terrain primitive in world space, plain (primitives of the terrain node's mesh) or
// quantized (one child node per chunk).
std::vector<WorldPrimitive> terrainPrimitives(const tinygltf::Model& m) {
    std::vector<WorldPrimitive> out;
    const tinygltf::Node& terrain = nodeNamed(m, "terrain");
    if (terrain.mesh >= 0) {
        for (const auto& p : m.meshes[std::size_t(terrain.mesh)].primitives) {
            out.push_back(decode(m, p, glm::vec3(0.0f), 1.0f));
        }
    }
    for (int child : terrain.children) {
        const tinygltf::Node& node = m.nodes[std::size_t(child)];
        EXPECT_EQ(node.scale.size(), 3u);
        EXPECT_EQ(node.scale[0], node.scale[1]);
        EXPECT_EQ(node.scale[0], node.scale[2]);
        const glm::vec3 t(float(node.translation[0]), float(node.translation[1]),
                          float(node.translation[2]));
        for (const auto& p : m.meshes[std::size_t(node.mesh)].primitives) {
            out.push_back(decode(m, p, t, float(node.scale[0])));
        }
    }
    return out;
}

// The mesh vertex nearest to a world (x, z) must be found among the exported ones: a lookup by
// grid position, since the export reorders nothing in plain chunks but quantizes positions.
const TerrainVertex& meshVertexAt(const TerrainMesh& mesh, const glm::vec3& p, float spacing) {
    const glm::vec3 origin = mesh.vertices()[0].position;
    const int c = int(std::lround((p.x - origin.x) / spacing));
    const int r = int(std::lround((p.z - origin.z) / spacing));
    EXPECT_TRUE(r >= 0 && r < mesh.rows() && c >= 0 && c < mesh.columns()) << r << "," << c;
    return mesh
        .vertices()[std::size_t(std::clamp(r, 0, mesh.rows() - 1)) * std::size_t(mesh.columns()) +
                    std::size_t(std::clamp(c, 0, mesh.columns() - 1))];
}

std::uint32_t u32At(const std::vector<char>& bytes, std::size_t offset) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + offset, 4);
    return v;
}

// Decodes an EXT_meshopt_compression file with meshoptimizer's decoder into the same asset
// without the extension, written beside it as NAME-decoded.gltf (buffers as NAME-decoded-I.bin),
// and returns that path: the usual tinygltf read-back then checks the decoded data.
fs::path decodeMeshopt(const fs::path& path) {
    using nlohmann::json;
    const std::vector<char> file = bytesOf(path);
    json doc;
    std::vector<char> bin;
    if (path.extension() == ".glb") {
        EXPECT_EQ(u32At(file, 0), 0x46546C67u);
        const std::size_t jsonLength = u32At(file, 12);
        doc = json::parse(file.begin() + 20, file.begin() + 20 + std::ptrdiff_t(jsonLength));
        const std::size_t binAt = 20 + jsonLength;
        if (binAt + 8 <= file.size()) {
            EXPECT_EQ(u32At(file, binAt + 4), 0x004E4942u);
            bin.assign(file.begin() + std::ptrdiff_t(binAt + 8),
                       file.begin() + std::ptrdiff_t(binAt + 8 + u32At(file, binAt)));
        }
    } else {
        doc = json::parse(file.begin(), file.end());
    }
    std::vector<std::vector<char>> buffers;
    for (json& buffer : doc["buffers"]) {
        if (buffer.contains("extensions")) {
            // The placeholder: no data of its own, the decoded views go here.
            EXPECT_FALSE(buffer.contains("uri"));
            EXPECT_TRUE(buffer["extensions"]["EXT_meshopt_compression"]["fallback"].get<bool>());
            buffers.emplace_back(buffer["byteLength"].get<std::size_t>(), '\0');
            buffer.erase("extensions");
        } else if (buffer.contains("uri")) {
            buffers.push_back(bytesOf(path.parent_path() / buffer["uri"].get<std::string>()));
        } else {
            buffers.push_back(bin);
        }
    }
    for (json& view : doc["bufferViews"]) {
        if (!view.contains("extensions")) {
            continue;
        }
        const json ext = view["extensions"]["EXT_meshopt_compression"];
        view.erase("extensions");
        const auto* source = reinterpret_cast<const unsigned char*>(
            buffers[ext["buffer"].get<std::size_t>()].data() + ext.value("byteOffset", 0));
        const std::size_t sourceLength = ext["byteLength"].get<std::size_t>();
        const std::size_t count = ext["count"].get<std::size_t>();
        const std::size_t stride = ext["byteStride"].get<std::size_t>();
        EXPECT_EQ(view["byteLength"].get<std::size_t>(), count * stride);
        EXPECT_FALSE(ext.contains("filter"));
        char* target = buffers[view["buffer"].get<std::size_t>()].data() +
                       view.value("byteOffset", std::size_t(0));
        const std::string mode = ext["mode"].get<std::string>();
        if (mode == "ATTRIBUTES") {
            EXPECT_EQ(source[0], 0xa0) << "vertex codec version 0";
            EXPECT_EQ(meshopt_decodeVertexBuffer(target, count, stride, source, sourceLength), 0);
        } else {
            EXPECT_EQ(mode, "TRIANGLES");
            EXPECT_EQ(source[0], 0xe1) << "index codec version 1";
            EXPECT_EQ(meshopt_decodeIndexBuffer(target, count, stride, source, sourceLength), 0);
        }
    }
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
        json kept = json::array();
        for (const json& e : doc[key]) {
            if (e != "EXT_meshopt_compression") {
                kept.push_back(e);
            }
        }
        doc[key] = kept;
    }
    const std::string stem = path.stem().string() + "-decoded";
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const std::string name = stem + "-" + std::to_string(i) + ".bin";
        std::ofstream(path.parent_path() / name, std::ios::binary)
            .write(buffers[i].data(), std::streamsize(buffers[i].size()));
        doc["buffers"][i]["uri"] = name;
    }
    const fs::path decoded = path.parent_path() / (stem + ".gltf");
    std::ofstream(decoded) << doc.dump();
    return decoded;
}

// Triangle t of b is triangle t of a, up to a rotation of its indices (the index codec may
// rotate; the winding stays).
void expectSameTriangles(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t t = 0; t < a.size(); t += 3) {
        bool same = false;
        for (std::size_t r = 0; r < 3; ++r) {
            same = same || (b[t] == a[t + r] && b[t + 1] == a[t + (r + 1) % 3] &&
                            b[t + 2] == a[t + (r + 2) % 3]);
        }
        ASSERT_TRUE(same) << "triangle " << t / 3;
    }
}

Heightfield island(int size) {
    return generateIsland({.width = size, .threads = 1});
}

TEST(GltfExportTest, PlainGlbReadsBackWithTheRenderersMappingAndExactBounds) {
    const fs::path dir = scratch("plain");
    const Heightfield field = island(65);
    const TerrainMesh mesh(field);
    const GltfExportStats stats = exportGltf(dir / "island.glb", mesh);
    EXPECT_EQ(stats.terrainVertices, 65u * 65u);
    EXPECT_EQ(stats.terrainTriangles, 64u * 64u * 2u);
    EXPECT_EQ(stats.chunks, 1u);
    EXPECT_EQ(stats.bytes, fs::file_size(dir / "island.glb"));
    EXPECT_EQ(listing(dir), std::set<std::string>{"island.glb"});

    const tinygltf::Model m = load(dir / "island.glb");
    ASSERT_EQ(m.scenes.size(), 1u);
    ASSERT_EQ(m.scenes[0].nodes.size(), 1u);
    EXPECT_EQ(m.nodes[std::size_t(m.scenes[0].nodes[0])].name, "terrain");
    const auto prims = terrainPrimitives(m);
    ASSERT_EQ(prims.size(), 1u);
    const WorldPrimitive& p = prims[0];
    ASSERT_EQ(p.positions.size(), mesh.vertexCount());
    ASSERT_EQ(p.indices.size(), mesh.indexCount());
    EXPECT_EQ(p.indexComponentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    for (std::size_t i = 0; i < p.positions.size(); ++i) {
        // Full resolution, one chunk: vertex i is mesh vertex i, bit for bit.
        const TerrainVertex& v = mesh.vertices()[i];
        ASSERT_EQ(p.positions[i], v.position) << i;
        ASSERT_EQ(p.normals[i], v.normal) << i;
        ASSERT_NEAR(glm::length(p.normals[i]), 1.0f, 1e-5f);
    }
    for (std::size_t i = 0; i < p.indices.size(); ++i) {
        ASSERT_EQ(p.indices[i], mesh.indices()[i]) << i;
    }
    EXPECT_EQ(p.positions[64 * 65 + 3], field.position(64, 3));
    // POSITION min/max are the exact extremes.
    const auto& pos = m.accessors[std::size_t(
        m.meshes[std::size_t(nodeNamed(m, "terrain").mesh)].primitives[0].attributes.at(
            "POSITION"))];
    ASSERT_EQ(pos.minValues.size(), 3u);
    EXPECT_EQ(float(pos.minValues[1]), field.minHeight());
    EXPECT_EQ(float(pos.maxValues[1]), field.maxHeight());
    EXPECT_EQ(float(pos.maxValues[0]), field.worldWidth());
    EXPECT_EQ(float(pos.minValues[0]), 0.0f);
    // Baked procedural colouring: one embedded PNG, texcoords inside it.
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].mimeType, "image/png");
    EXPECT_EQ(m.images[0].width, 64); // the power of two below 65 samples
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.materials[0].pbrMetallicRoughness.baseColorTexture.index, 0);
    EXPECT_EQ(m.materials[0].pbrMetallicRoughness.metallicFactor, 0.0);
    // The SceneDesc used travels in the scene's extras.
    ASSERT_TRUE(m.scenes[0].extras.Has("scene"));
    EXPECT_TRUE(m.scenes[0].extras.Get("scene").Has("water"));
}

// The scene recorded in the extras names its files without the folders they were in: an asset
// handed on must not reveal the exporter's local paths.
TEST(GltfExportTest, TheRecordedSceneNamesFilesWithoutTheirFolders) {
    const fs::path dir = fs::absolute(scratch("privacy"));
    GltfExportDesc desc;
    desc.textures = false;
    desc.scene.terrain.heightmap = dir / "private" / "dem.tif";
    desc.scene.terrain.detailTexture = dir / "private" / "detail.png";
    desc.scene.skybox.panorama = dir / "private" / "sky.hdr";
    for (std::size_t f = 0; f < 6; ++f) {
        if (f != 3) { // the bottom face may be left out
            desc.scene.skybox.faces[f] = dir / "private" / ("face" + std::to_string(f) + ".jpg");
        }
    }
    const TerrainMesh mesh(island(33));
    exportGltf(dir / "scene.gltf", mesh, desc);

    const nlohmann::json doc = nlohmann::json::parse(bytesOf(dir / "scene.gltf"));
    const std::string recorded = doc["scenes"][0]["extras"]["scene"].dump();
    EXPECT_EQ(recorded.find(dir.string()), std::string::npos) << recorded;
    EXPECT_EQ(recorded.find("private"), std::string::npos) << recorded;
    const nlohmann::json& scene = doc["scenes"][0]["extras"]["scene"];
    EXPECT_EQ(scene["terrain"]["heightmap"], "dem.tif");
    EXPECT_EQ(scene["terrain"]["detailTexture"], "detail.png");
    EXPECT_EQ(scene["skybox"]["panorama"], "sky.hdr");
    EXPECT_EQ(scene["skybox"]["faces"][2], "face2.jpg");
    EXPECT_EQ(scene["skybox"]["faces"][3], ""); // an empty path stays empty
    // The desc itself keeps its paths: only what is written loses the folders.
    EXPECT_EQ(SceneDesc::fromJson(desc.scene.toJson()).terrain.heightmap,
              desc.scene.terrain.heightmap);
}

TEST(GltfExportTest, LargeTerrainsSplitIntoUint16ChunksThatShareTheirBorders) {
    const fs::path dir = scratch("chunks");
    const Heightfield field = island(300);
    const TerrainMesh mesh(field);
    const GltfExportStats stats = exportGltf(dir / "big.glb", mesh, {.textures = false});
    EXPECT_EQ(stats.chunks, 4u); // 299 quads = 254 + 45 per side
    EXPECT_EQ(stats.terrainTriangles, mesh.triangleCount());
    EXPECT_EQ(stats.terrainVertices, (255u + 46u) * (255u + 46u));
    const tinygltf::Model m = load(dir / "big.glb");
    EXPECT_TRUE(m.images.empty());
    const auto prims = terrainPrimitives(m);
    ASSERT_EQ(prims.size(), 4u);
    std::size_t triangles = 0;
    const float s = field.spacing().x;
    for (const auto& p : prims) {
        EXPECT_LE(p.positions.size(), 65535u);
        EXPECT_EQ(p.indexComponentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        triangles += p.indices.size() / 3;
        for (std::size_t i = 0; i < p.positions.size(); i += 97) {
            const TerrainVertex& v = meshVertexAt(mesh, p.positions[i], s);
            EXPECT_EQ(p.positions[i], v.position);
            EXPECT_EQ(p.uvs[i], v.uv);
        }
    }
    EXPECT_EQ(triangles, mesh.triangleCount());
}

TEST(GltfExportTest, RegionsAndLodLevelsKeepTheFieldsPositions) {
    const fs::path dir = scratch("region");
    const Heightfield field = island(129);
    const TerrainMesh region(field, {.firstRow = 10, .firstColumn = 20, .rows = 50, .columns = 70});
    const GltfExportStats stats = exportGltf(dir / "r.gltf", region, {.lodLevel = 2});
    // Every 4th row/column and the last: 0, 4, ..., 48, 49 -> 14 rows; 0..68, 69 -> 19 columns.
    EXPECT_EQ(stats.terrainVertices, 14u * 19u);
    EXPECT_EQ(listing(dir), (std::set<std::string>{"r.bin", "r.gltf", "r-terrain.png"}));
    const tinygltf::Model m = load(dir / "r.gltf");
    const auto prims = terrainPrimitives(m);
    ASSERT_EQ(prims.size(), 1u);
    ASSERT_EQ(prims[0].positions.size(), 14u * 19u);
    EXPECT_EQ(prims[0].positions[0], field.position(10, 20));
    EXPECT_EQ(prims[0].positions[1], field.position(10, 24));
    EXPECT_EQ(prims[0].positions[18], field.position(10, 89));
    EXPECT_EQ(prims[0].positions[19], field.position(14, 20));
    EXPECT_EQ(prims[0].positions.back(), field.position(59, 89));
    EXPECT_EQ(prims[0].indices.size(), 13u * 18u * 6u);
}

TEST(GltfExportTest, QuantizedChunksDecodeToTheFieldWithinHalfAStep) {
    const fs::path dir = scratch("quantized");
    const Heightfield field = island(300);
    const TerrainMesh mesh(field);
    const GltfExportStats stats = exportGltf(dir / "q.glb", mesh, {.quantize = true});
    const tinygltf::Model m = load(dir / "q.glb");
    ASSERT_EQ(m.extensionsRequired, std::vector<std::string>{"KHR_mesh_quantization"});
    const tinygltf::Node& terrain = nodeNamed(m, "terrain");
    ASSERT_EQ(terrain.children.size(), 4u);
    const auto prims = terrainPrimitives(m);
    std::size_t vertices = 0;
    for (std::size_t k = 0; k < prims.size(); ++k) {
        const float scale = float(m.nodes[std::size_t(terrain.children[k])].scale[0]);
        const float tolerance = scale / 32767.0f;
        const auto& p = prims[k];
        vertices += p.positions.size();
        for (std::size_t i = 0; i < p.positions.size(); ++i) {
            const TerrainVertex& v = meshVertexAt(mesh, p.positions[i], field.spacing().x);
            ASSERT_NEAR(p.positions[i].x, v.position.x, tolerance);
            ASSERT_NEAR(p.positions[i].y, v.position.y, tolerance);
            ASSERT_NEAR(p.positions[i].z, v.position.z, tolerance);
            ASSERT_GT(glm::dot(glm::normalize(p.normals[i]), v.normal), 0.999f);
            // int8 cannot do better than about 1/256 in length; the validator accepts that.
            ASSERT_NEAR(glm::length(p.normals[i]), 1.0f, 0.005f);
        }
    }
    EXPECT_EQ(vertices, stats.terrainVertices);
    // int16 xyz + pad, int8 normal + pad, uint16 uv: 16 bytes a vertex, a third of the float size.
    const std::size_t plain = exportGltf(dir / "p.glb", mesh).bytes;
    EXPECT_LT(double(stats.bytes), 0.65 * double(plain));
}

TEST(GltfExportTest, MeshoptCompressedFilesDecodeToTheUncompressedExportsData) {
    const fs::path dir = scratch("meshopt");
    const Heightfield field = island(300);
    const TerrainMesh mesh(field);
    GltfExportDesc desc{.quantize = true, .water = true};
    desc.scene.water.grid = 300; // > 65535 vertices: uint32 indices, the codec's 4-byte mode
    const GltfExportStats quantized = exportGltf(dir / "q.glb", mesh, desc);
    desc.compression = GltfExportDesc::Compression::Meshopt;
    const GltfExportStats compressed = exportGltf(dir / "c.glb", mesh, desc);
    EXPECT_EQ(compressed.terrainVertices, quantized.terrainVertices);
    EXPECT_EQ(compressed.triangles, quantized.triangles);
    EXPECT_LT(double(compressed.bytes), 0.4 * double(quantized.bytes));

    const tinygltf::Model q = load(dir / "q.glb");
    const tinygltf::Model c = load(decodeMeshopt(dir / "c.glb"));
    EXPECT_EQ(c.extensionsRequired, std::vector<std::string>{"KHR_mesh_quantization"});
    ASSERT_EQ(c.nodes.size(), q.nodes.size());
    for (std::size_t i = 0; i < q.nodes.size(); ++i) {
        EXPECT_EQ(c.nodes[i].translation, q.nodes[i].translation) << i;
        EXPECT_EQ(c.nodes[i].scale, q.nodes[i].scale) << i;
    }
    ASSERT_EQ(c.accessors.size(), q.accessors.size());
    for (std::size_t i = 0; i < q.accessors.size(); ++i) {
        EXPECT_EQ(c.accessors[i].count, q.accessors[i].count) << i;
        EXPECT_EQ(c.accessors[i].componentType, q.accessors[i].componentType) << i;
        EXPECT_EQ(c.accessors[i].minValues, q.accessors[i].minValues) << i;
        EXPECT_EQ(c.accessors[i].maxValues, q.accessors[i].maxValues) << i;
    }
    const auto cp = terrainPrimitives(c);
    const auto qp = terrainPrimitives(q);
    ASSERT_EQ(cp.size(), 4u);
    ASSERT_EQ(cp.size(), qp.size());
    for (std::size_t k = 0; k < cp.size(); ++k) {
        // Lossless: the decoded attributes are the quantized export's, bit for bit.
        ASSERT_EQ(cp[k].positions, qp[k].positions) << k;
        ASSERT_EQ(cp[k].normals, qp[k].normals) << k;
        ASSERT_EQ(cp[k].uvs, qp[k].uvs) << k;
        expectSameTriangles(qp[k].indices, cp[k].indices);
        for (std::size_t i = 0; i < cp[k].positions.size(); i += 101) {
            const TerrainVertex& v = meshVertexAt(mesh, cp[k].positions[i], field.spacing().x);
            ASSERT_NEAR(cp[k].positions[i].y, v.position.y, 0.01f) << k << ":" << i;
        }
    }
    const auto& cw = c.meshes[std::size_t(nodeNamed(c, "water").mesh)].primitives[0];
    const auto& qw = q.meshes[std::size_t(nodeNamed(q, "water").mesh)].primitives[0];
    const WorldPrimitive cwp = decode(c, cw, glm::vec3(0.0f), 1.0f);
    const WorldPrimitive qwp = decode(q, qw, glm::vec3(0.0f), 1.0f);
    EXPECT_EQ(cwp.indexComponentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    ASSERT_EQ(cwp.positions, qwp.positions);
    ASSERT_EQ(cwp.normals, qwp.normals);
    expectSameTriangles(qwp.indices, cwp.indices);
    // The images are the same PNGs, uncompressed.
    ASSERT_EQ(c.images.size(), 2u);
    EXPECT_EQ(c.images[0].image, q.images[0].image);
}

TEST(GltfExportTest, MeshoptCompressionOfFloatGltfFilesIsLossless) {
    // Compression without quantization, .gltf with a .bin: positions stay the mesh's floats.
    const fs::path dir = scratch("meshopt-float");
    const Heightfield field = island(65);
    const TerrainMesh mesh(field);
    const GltfExportStats stats =
        exportGltf(dir / "f.gltf", mesh, {.compression = GltfExportDesc::Compression::Meshopt});
    EXPECT_LT(stats.bytes, exportGltf(dir / "p.gltf", mesh).bytes);
    const fs::path decoded = decodeMeshopt(dir / "f.gltf");
    const tinygltf::Model m = load(decoded);
    EXPECT_TRUE(m.extensionsRequired.empty());
    const auto prims = terrainPrimitives(m);
    ASSERT_EQ(prims.size(), 1u);
    ASSERT_EQ(prims[0].positions.size(), mesh.vertexCount());
    for (std::size_t i = 0; i < prims[0].positions.size(); ++i) {
        ASSERT_EQ(prims[0].positions[i], mesh.vertices()[i].position) << i;
        ASSERT_EQ(prims[0].normals[i], mesh.vertices()[i].normal) << i;
    }
    std::vector<std::uint32_t> meshIndices(mesh.indices().begin(), mesh.indices().end());
    expectSameTriangles(meshIndices, prims[0].indices);
}

TEST(GltfExportTest, MeshoptCompressedQuantizedTerrainTakesAtMost14BytesAVertex) {
    // Issue #7's size target, indices, JSON and the baked texture included.
    const fs::path dir = scratch("meshopt-size");
    const TerrainMesh mesh(island(513));
    const GltfExportStats stats =
        exportGltf(dir / "s.glb", mesh,
                   {.quantize = true, .compression = GltfExportDesc::Compression::Meshopt});
    EXPECT_LE(double(stats.bytes) / double(stats.terrainVertices), 14.0);
    EXPECT_EQ(stats.bytes, fs::file_size(dir / "s.glb"));
}

TEST(GltfExportTest, QuantizedNormalsPickTheRoundingClosestToUnitLength) {
    double worst = 0.0;
    double naiveWorst = 0.0;
    for (int i = 0; i < 20000; ++i) {
        const float a = float(i) * 0.618034f;
        const float b = float(i % 157) / 157.0f;
        const glm::vec3 n =
            glm::normalize(glm::vec3(std::cos(a) * (1.0f - b), b + 0.01f, std::sin(a) * (1 - b)));
        const auto q = detail::quantizeNormal(n);
        const glm::vec3 d{float(q[0]) / 127.0f, float(q[1]) / 127.0f, float(q[2]) / 127.0f};
        worst = std::max(worst, double(std::abs(glm::length(d) - 1.0f)));
        ASSERT_GT(glm::dot(glm::normalize(d), n), 0.999f);
        const glm::vec3 naive = glm::round(n * 127.0f) / 127.0f;
        naiveWorst = std::max(naiveWorst, double(std::abs(glm::length(naive) - 1.0f)));
    }
    EXPECT_LT(worst, 0.004);
    EXPECT_LT(worst, naiveWorst);
}

TEST(GltfExportTest, SimplificationMeetsTheTriangleTargetAndKeepsChunkBorders) {
    const fs::path dir = scratch("simplified");
    const Heightfield field = island(257);
    const TerrainMesh mesh(field);
    const GltfExportStats stats =
        exportGltf(dir / "s.glb", mesh, {.maxTriangles = 20000, .quantize = true});
    EXPECT_LT(stats.terrainTriangles, mesh.triangleCount() / 4);
    EXPECT_LE(stats.terrainTriangles, 22000u);
    EXPECT_GT(stats.simplificationError, 0.0f);
    const GltfExportStats byError = exportGltf(dir / "e.glb", mesh, {.maxError = 0.01f});
    EXPECT_LT(byError.terrainTriangles, mesh.triangleCount());
    EXPECT_LE(byError.simplificationError, 0.01f);
    const tinygltf::Model m = load(dir / "e.glb");
    for (const auto& p : terrainPrimitives(m)) {
        for (std::size_t i = 0; i < p.positions.size(); ++i) {
            // Simplification removes vertices but never moves one.
            const TerrainVertex& v = meshVertexAt(mesh, p.positions[i], field.spacing().x);
            ASSERT_EQ(p.positions[i], v.position);
        }
        for (std::uint32_t index : p.indices) {
            ASSERT_LT(index, p.positions.size());
        }
    }
}

TEST(GltfExportTest, WaterVerticesAreTheGerstnerSurfaceAtTimeT) {
    const fs::path dir = scratch("water");
    const TerrainMesh mesh(island(33));
    GltfExportDesc desc{.water = true, .time = 7.25};
    desc.scene.water.waves = GerstnerWaves::referencePreset(0.4f);
    desc.scene.water.grid = 40;
    const GltfExportStats stats = exportGltf(dir / "w.glb", mesh, desc);
    EXPECT_EQ(stats.vertices, stats.terrainVertices + 41u * 41u);
    const tinygltf::Model m = load(dir / "w.glb");
    ASSERT_EQ(m.scenes[0].nodes.size(), 2u);
    const tinygltf::Node& waterNode = nodeNamed(m, "water");
    const WorldPrimitive w =
        decode(m, m.meshes[std::size_t(waterNode.mesh)].primitives[0], glm::vec3(0.0f), 1.0f);
    const GerstnerGrid grid{.gridSize = 40, .extent = 400.0f, .level = -1.0f};
    std::vector<float> x(grid.vertexCount()), y(x.size()), z(x.size()), nx(x.size()), ny(x.size()),
        nz(x.size());
    desc.scene.water.waves.evaluateGrid(grid, 7.25, {x, y, z, nx, ny, nz});
    ASSERT_EQ(w.positions.size(), x.size());
    bool moved = false;
    for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_EQ(w.positions[i], glm::vec3(x[i], y[i], z[i])) << i;
        ASSERT_EQ(w.normals[i], glm::vec3(nx[i], ny[i], nz[i])) << i;
        moved = moved || std::abs(y[i] + 1.0f) > 0.1f;
    }
    EXPECT_TRUE(moved) << "the waves should displace the surface at t = 7.25";
    EXPECT_EQ(w.indexComponentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    EXPECT_EQ(w.indices.size(), 40u * 40u * 6u);
    EXPECT_EQ(m.images.size(), 2u);
    EXPECT_TRUE(m.materials[1].doubleSided);

    // More than 65535 vertices: uint32 indices.
    desc.scene.water.grid = 300;
    exportGltf(dir / "wide.glb", mesh, desc);
    const tinygltf::Model wide = load(dir / "wide.glb");
    const auto& p = wide.meshes[std::size_t(nodeNamed(wide, "water").mesh)].primitives[0];
    EXPECT_EQ(wide.accessors[std::size_t(p.indices)].componentType,
              TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
}

TEST(GltfExportTest, SeedHeightmapHeightsAndColourTextureSurviveTheRoundTrip) {
    const fs::path assets = TERRAIN_SEED_ASSETS_DIR;
    if (!fs::exists(assets / "heightmap.bmp")) {
        GTEST_SKIP() << "seed assets not present at " << assets;
    }
    const fs::path dir = scratch("seed");
    const Heightfield field = Heightfield::load(assets / "heightmap.bmp");
    const TerrainMesh mesh(field);
    GltfExportDesc desc;
    desc.scene.terrain.colourTexture = assets / "terrain.bmp";
    desc.scene.water.texture = assets / "water.bmp";
    desc.water = true;
    exportGltf(dir / "seed.gltf", mesh, desc);
    const tinygltf::Model m = load(dir / "seed.gltf");
    ASSERT_EQ(m.images.size(), 2u);
    EXPECT_EQ(m.images[0].width, 512); // terrain.bmp, re-encoded as PNG
    EXPECT_EQ(m.images[1].width, 128); // water.bmp
    const auto prims = terrainPrimitives(m);
    ASSERT_EQ(prims.size(), 2u * 2u); // 255 quads a side: 254 + 1
    for (const auto& p : prims) {
        for (std::size_t i = 0; i < p.positions.size(); i += 37) {
            const glm::vec3& q = p.positions[i];
            const int j = int(std::lround(q.x / field.spacing().x));
            const int r = int(std::lround(q.z / field.spacing().x));
            // The reference heights: 8-bit sample * 5/255 - 2.4, at (j * 0.05, h, i * 0.05).
            ASSERT_EQ(q, field.position(r, j));
            ASSERT_NEAR(p.uvs[i].x, field.uv(r, j).x, 1e-6f);
            ASSERT_NEAR(p.uvs[i].y, field.uv(r, j).y, 1e-6f);
        }
    }
}

// Exports `mesh` as .glb and as .gltf over an older, smaller export of the same name, with the
// write failing after each of `failAfter` bytes: every failure must leave the folder as it was
// (the old files byte-identical, no temporaries).
void expectFailedWritesLeaveTheFolderAsItWas(const fs::path& dir, const TerrainMesh& mesh,
                                             const GltfExportDesc& desc,
                                             std::initializer_list<std::size_t> failAfter) {
    for (const char* name : {"a.glb", "a.gltf"}) {
        exportGltf(dir / name, TerrainMesh(island(33)), desc);
        const std::set<std::string> before = listing(dir);
        std::map<std::string, std::vector<char>> old;
        for (const auto& f : before) {
            old[f] = bytesOf(dir / f);
        }
        for (const std::size_t bytes : failAfter) {
            detail::setGltfWriteFailureAfter(bytes);
            EXPECT_THROW(exportGltf(dir / name, mesh, desc), Error) << bytes;
            detail::setGltfWriteFailureAfter(0);
            EXPECT_EQ(listing(dir), before) << name << " after failing at " << bytes;
            for (const auto& [f, content] : old) {
                EXPECT_EQ(bytesOf(dir / f), content) << f << " changed";
            }
        }
    }
}

TEST(GltfExportTest, AFailedWriteKeepsTheOldFileAndLeavesNoTemporaries) {
    expectFailedWritesLeaveTheFolderAsItWas(scratch("atomic"), TerrainMesh(island(65)),
                                            {.water = true}, {1, 5000, 60000});
}

TEST(GltfExportTest, WithTheFlushTheFilesAreTheSameAndStillReplacedAtomically) {
    const fs::path dir = scratch("synced");
    const TerrainMesh mesh(island(65));
    exportGltf(dir / "s.gltf", mesh, {.water = true});
    exportGltf(dir / "u.gltf", TerrainMesh(island(33)), {.syncToDisk = true});
    exportGltf(dir / "u.gltf", mesh, {.water = true, .syncToDisk = true});
    EXPECT_EQ(bytesOf(dir / "u.bin"), bytesOf(dir / "s.bin"));
    EXPECT_EQ(bytesOf(dir / "u-water.png"), bytesOf(dir / "s-water.png"));
    EXPECT_EQ(listing(dir),
              (std::set<std::string>{"s.bin", "s.gltf", "s-terrain.png", "s-water.png", "u.bin",
                                     "u.gltf", "u-terrain.png", "u-water.png"}));
    const std::vector<char> old = bytesOf(dir / "u.bin");
    detail::setGltfWriteFailureAfter(5000);
    EXPECT_THROW(exportGltf(dir / "u.gltf", TerrainMesh(island(33)), {.syncToDisk = true}), Error);
    detail::setGltfWriteFailureAfter(0);
    EXPECT_EQ(bytesOf(dir / "u.bin"), old);
    EXPECT_EQ(listing(dir).size(), 8u);
}

// Plain and quantized exports build their chunks while the file is written, a few at a time;
// the bytes must be those of building every chunk first (as simplified and compressed exports
// do). 600^2 gives 3 x 3 chunks, more than the stream's buffers, so the buffers are reused.
TEST(GltfExportTest, StreamedChunksWriteTheSameBytesAsChunksBuiltFirst) {
    const fs::path dir = scratch("streamed");
    const TerrainMesh mesh(island(600));
    const TerrainMesh region(island(600),
                             {.firstRow = 17, .firstColumn = 3, .rows = 530, .columns = 301});
    struct Case {
        const char* name;
        const TerrainMesh* mesh;
        GltfExportDesc desc;
    };
    const std::vector<Case> cases = {
        {"plain.glb", &mesh, {}},
        {"quantized.glb", &mesh, {.quantize = true, .water = true}},
        {"quantized.gltf", &mesh, {.quantize = true, .textures = false}},
        {"lod.glb", &mesh, {.lodLevel = 1}},
        {"region.gltf", &region, {.quantize = true}},
        {"one-worker.glb", &mesh, {.threads = 1}},
    };
    for (const Case& c : cases) {
        const fs::path streamed = dir / (std::string("s-") + c.name);
        const fs::path built = dir / (std::string("b-") + c.name);
        exportGltf(streamed, *c.mesh, c.desc);
        detail::setGltfStreaming(false);
        exportGltf(built, *c.mesh, c.desc);
        detail::setGltfStreaming(true);
        if (streamed.extension() == ".glb") {
            // The file names differ only in the .gltf's URIs, so .glb files compare whole.
            EXPECT_EQ(bytesOf(streamed), bytesOf(built)) << c.name;
        } else {
            EXPECT_EQ(bytesOf(fs::path(streamed).replace_extension(".bin")),
                      bytesOf(fs::path(built).replace_extension(".bin")))
                << c.name;
        }
    }
}

TEST(GltfExportTest, AFailedWriteWhileChunksStreamStopsCleanlyAndKeepsTheOldFile) {
    // In the JSON, in the first chunk, and several chunks in (the workers wait on the writer
    // then): each failure must stop the workers and leave the folder as it was.
    expectFailedWritesLeaveTheFolderAsItWas(scratch("streamed-failure"), TerrainMesh(island(600)),
                                            {.quantize = true}, {100, 70000, 8 << 20});
}

TEST(GltfExportTest, AnUnwritableFolderFailsWithoutTouchingAnything) {
    const TerrainMesh mesh(island(33));
    EXPECT_THROW(exportGltf("/nonexistent-folder/x.glb", mesh), Error);
    if (::geteuid() == 0) {
        // Root ignores permission bits; /proc refuses new files whatever the user.
        EXPECT_THROW(exportGltf("/proc/terrain-export-test.glb", mesh), Error);
        EXPECT_FALSE(fs::exists("/proc/terrain-export-test.glb"));
        return;
    }
    const fs::path dir = scratch("readonly");
    exportGltf(dir / "x.glb", mesh);
    const std::vector<char> old = bytesOf(dir / "x.glb");
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(exportGltf(dir / "x.glb", TerrainMesh(island(65))), Error);
    fs::permissions(dir, fs::perms::owner_all);
    EXPECT_EQ(bytesOf(dir / "x.glb"), old);
    EXPECT_EQ(listing(dir), std::set<std::string>{"x.glb"});
}

TEST(GltfExportTest, InvalidRequestsAreErrorsNamingTheField) {
    const fs::path dir = scratch("invalid");
    const TerrainMesh mesh(island(33));
    auto message = [&](const fs::path& path, const GltfExportDesc& desc) {
        try {
            exportGltf(path, mesh, desc);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(dir / "x.obj", {}).find(".glb or .gltf"), std::string::npos);
    EXPECT_NE(message(dir / "x.glb", {.lodLevel = 17}).find("lodLevel"), std::string::npos);
    EXPECT_NE(message(dir / "x.glb", {.maxError = -1.0f}).find("maxError"), std::string::npos);
    GltfExportDesc badWater;
    badWater.scene.water.grid = 0;
    EXPECT_NE(message(dir / "x.glb", badWater).find("water.grid"), std::string::npos);
    EXPECT_TRUE(listing(dir).empty());
}

// A georeferenced DEM with a nodata rectangle exports in metres around the world origin, with no
// triangle touching a hole, and its extras say where it is: the round trip lands on the samples.
TEST(GltfExportTest, GeoreferencedDemExportsInMetresWithItsCrsAndWithoutItsHoles) {
    const fs::path dir = scratch("georeferenced");
    test::RasterSpec spec;
    spec.width = 300; // more than one chunk along x
    spec.height = 120;
    spec.samples = test::hillSamples(spec.width, spec.height, -5.0f, 420.0f);
    spec.nodata = -9999.0;
    for (int i = 40; i < 50; ++i) {
        for (int j = 250; j < 280; ++j) {
            spec.samples[std::size_t(i) * 300 + std::size_t(j)] = -9999.0f;
        }
    }
    spec.geotransform = {650000.0, 25.0, 0.0, 5100000.0, 0.0, -25.0};
    spec.crs = "EPSG:32633";
    test::writeRaster(dir / "dem.tif", spec);
    const Heightfield field = Heightfield::load(dir / "dem.tif");
    const TerrainMesh mesh(field);
    const GltfExportStats stats = exportGltf(dir / "dem.glb", mesh);
    EXPECT_EQ(stats.holeSamples, 300u);
    // Cells with a hole corner: an 11 x 31 block around the 10 x 30 hole.
    const std::size_t solid = std::size_t(299) * 119 - 31 * 11;
    EXPECT_EQ(stats.terrainTriangles, 2 * solid);
    EXPECT_EQ(mesh.triangleCount(), 2 * solid);

    const tinygltf::Model model = load(dir / "dem.glb");
    std::size_t triangles = 0;
    for (const WorldPrimitive& p : terrainPrimitives(model)) {
        for (std::size_t t = 0; t < p.indices.size(); ++t) {
            const glm::vec3 v = p.positions[p.indices[t]];
            const glm::vec2 at = field.sampleAt(v.x, v.z);
            const int j = int(std::lround(at.x));
            const int i = int(std::lround(at.y));
            ASSERT_FALSE(field.isHole(i, j)) << "a triangle touches the hole at " << i << ", " << j;
            // Metres around the origin: exactly the field's positions.
            ASSERT_EQ(v, field.position(i, j));
        }
        triangles += p.indices.size() / 3;
    }
    EXPECT_EQ(triangles, 2 * solid);

    // The extras as written: the GLB's JSON chunk (tinygltf's Value is awkward to walk).
    const std::vector<char> bytes = bytesOf(dir / "dem.glb");
    const std::uint32_t jsonLength = u32At(bytes, 12);
    const nlohmann::json doc = nlohmann::json::parse(std::string(bytes.data() + 20, jsonLength));
    nlohmann::json terrainNode;
    for (const auto& node : doc["nodes"]) {
        if (node["name"] == "terrain") {
            terrainNode = node;
        }
    }
    const nlohmann::json& geo = terrainNode["extras"]["georeference"];
    EXPECT_EQ(geo["sourceEpsg"], 32633);
    EXPECT_EQ(geo["gridEpsg"], 32633);
    EXPECT_DOUBLE_EQ(geo["originInSource"][0].get<double>(), 650000.0 + 300 * 25.0 / 2);
    EXPECT_DOUBLE_EQ(geo["originInSource"][1].get<double>(), 5100000.0 - 120 * 25.0 / 2);
    EXPECT_EQ(geo["sourceGeotransform"][1], 25.0);
    EXPECT_NE(geo["sourceCrsWkt"].get<std::string>().find("UTM zone 33N"), std::string::npos);
    EXPECT_EQ(terrainNode["extras"]["holeSamples"], 300);
    // Placing it back: a vertex at world (x, z) is at easting origin + x, northing origin - z.
    const glm::vec3 corner = field.position(0, 0);
    EXPECT_DOUBLE_EQ(geo["originInSource"][0].get<double>() + double(corner.x), 650000.0 + 12.5);
    EXPECT_DOUBLE_EQ(geo["originInSource"][1].get<double>() - double(corner.z), 5100000.0 - 12.5);
}

} // namespace
} // namespace terrain
