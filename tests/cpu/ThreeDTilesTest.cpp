// The 3D Tiles pieces: tile .glb files read back with tinygltf (dequantized positions, normals,
// both index widths, meshopt decoding to the same data), .subtree files parsed byte by byte
// against a hand-worked example, the tileset.json fields and the east-north-up transform.
#include <terrain/Error.hpp>

#include "export/Ellipsoid.hpp"
#include "export/GltfFiles.hpp"
#include "export/ImplicitSubtree.hpp"
#include "export/TileGlb.hpp"
#include "export/TilesetJson.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace terrain {
namespace {

using detail::QuadtreeTile;
using detail::TileGlbMesh;
using nlohmann::json;

// --- tiles --------------------------------------------------------------------------------

// A grid of n x n vertices over `size` metres, far from the origin (so that the double
// translation matters), with relief and its normals; counter-clockwise seen from +y.
TileGlbMesh hillMesh(int n, double size) {
    TileGlbMesh m;
    const glm::dvec3 origin(123456.789, -321.5, -654321.25);
    for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) {
            const double x = size * c / (n - 1);
            const double z = size * r / (n - 1);
            const double h = 20.0 * std::sin(x / 37.0) * std::cos(z / 23.0);
            m.positions.push_back(origin + glm::dvec3(x, h, z));
            const glm::dvec3 dx(1.0, 20.0 / 37.0 * std::cos(x / 37.0) * std::cos(z / 23.0), 0.0);
            const glm::dvec3 dz(0.0, -20.0 / 23.0 * std::sin(x / 37.0) * std::sin(z / 23.0), 1.0);
            m.normals.push_back(glm::vec3(glm::normalize(glm::cross(dz, dx))));
        }
    }
    for (int r = 0; r + 1 < n; ++r) {
        for (int c = 0; c + 1 < n; ++c) {
            const auto a = std::uint32_t(r * n + c);
            const auto b = a + std::uint32_t(n);
            m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    m.baseColour = {0.25f, 0.5f, 0.125f, 1.0f};
    m.name = "terrain 3/5/2";
    return m;
}

// A strip of `count` vertices (two rows), for the index width at the 65535 boundary.
TileGlbMesh stripMesh(std::size_t count) {
    TileGlbMesh m;
    const std::size_t columns = count / 2;
    for (std::size_t i = 0; i < count; ++i) {
        m.positions.push_back({double(i % columns), 0.0, double(i / columns)});
        m.normals.push_back({0.0f, 1.0f, 0.0f});
    }
    for (std::size_t c = 0; c + 1 < columns; ++c) {
        const auto a = std::uint32_t(c);
        const auto b = std::uint32_t(c + columns);
        m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
    m.name = "strip";
    return m;
}

std::uint32_t u32At(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + offset, 4);
    return v;
}

// The JSON and BIN chunks of a glb.
struct GlbParts {
    json doc;
    std::vector<std::uint8_t> bin;
};
GlbParts splitGlb(const std::vector<std::uint8_t>& glb) {
    EXPECT_EQ(u32At(glb, 0), 0x46546C67u);
    EXPECT_EQ(u32At(glb, 4), 2u);
    EXPECT_EQ(u32At(glb, 8), glb.size());
    const std::size_t jsonLength = u32At(glb, 12);
    EXPECT_EQ(jsonLength % 4, 0u);
    EXPECT_EQ(u32At(glb, 16), 0x4E4F534Au);
    GlbParts parts;
    parts.doc = json::parse(glb.begin() + 20, glb.begin() + 20 + std::ptrdiff_t(jsonLength));
    const std::size_t binAt = 20 + jsonLength;
    if (binAt < glb.size()) {
        EXPECT_EQ(u32At(glb, binAt + 4), 0x004E4942u);
        parts.bin.assign(glb.begin() + std::ptrdiff_t(binAt + 8),
                         glb.begin() + std::ptrdiff_t(binAt + 8 + u32At(glb, binAt)));
    }
    return parts;
}

// An EXT_meshopt_compression glb decoded with meshoptimizer into the same asset without the
// extension: every view, all compressed, in the fallback buffer, which becomes the BIN chunk.
std::vector<std::uint8_t> decodeMeshopt(const std::vector<std::uint8_t>& glb) {
    GlbParts parts = splitGlb(glb);
    json& doc = parts.doc;
    EXPECT_EQ(doc["buffers"].size(), 2u);
    EXPECT_TRUE(doc["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"]);
    EXPECT_FALSE(doc["buffers"][1].contains("uri"));
    std::vector<std::uint8_t> decoded(doc["buffers"][1]["byteLength"].get<std::size_t>(), 0);
    for (json& view : doc["bufferViews"]) {
        const json ext = view["extensions"]["EXT_meshopt_compression"];
        EXPECT_EQ(view["buffer"], 1);
        EXPECT_EQ(ext["buffer"], 0);
        const std::size_t count = ext["count"];
        const std::size_t stride = ext["byteStride"];
        EXPECT_EQ(view["byteLength"].get<std::size_t>(), count * stride);
        const unsigned char* source = parts.bin.data() + ext["byteOffset"].get<std::size_t>();
        const std::size_t sourceLength = ext["byteLength"];
        unsigned char* target = decoded.data() + view["byteOffset"].get<std::size_t>();
        if (ext["mode"] == "ATTRIBUTES") {
            EXPECT_EQ(view["byteStride"].get<std::size_t>(), stride);
            EXPECT_EQ(meshopt_decodeVertexBuffer(target, count, stride, source, sourceLength), 0);
        } else {
            EXPECT_EQ(ext["mode"], "TRIANGLES");
            EXPECT_FALSE(view.contains("byteStride"));
            EXPECT_EQ(source[0], 0xe1) << "index codec version 1";
            EXPECT_EQ(meshopt_decodeIndexBuffer(target, count, stride, source, sourceLength), 0);
        }
        view.erase("extensions");
        view["buffer"] = 0;
    }
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
        EXPECT_EQ(doc[key], json::array({"KHR_mesh_quantization", "EXT_meshopt_compression"}));
        doc[key] = json::array({"KHR_mesh_quantization"});
    }
    doc["buffers"] = json::array({{{"byteLength", decoded.size()}}});
    detail::GltfBinary binary;
    binary.append(std::move(decoded));
    return detail::glbBytes(doc, binary);
}

tinygltf::Model load(const std::vector<std::uint8_t>& glb) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err;
    std::string warn;
    EXPECT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), unsigned(glb.size())))
        << err;
    EXPECT_TRUE(err.empty()) << err;
    return model;
}

// Pointer to element i of an accessor.
const unsigned char* element(const tinygltf::Model& m, int accessorIndex, std::size_t i) {
    const tinygltf::Accessor& a = m.accessors[std::size_t(accessorIndex)];
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(a.bufferView)];
    const std::size_t stride = std::size_t(a.ByteStride(view));
    return m.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + a.byteOffset +
           i * stride;
}

struct DecodedTile {
    std::vector<glm::dvec3> positions; // dequantized by the node's translation and scale
    std::vector<glm::dvec3> normals;   // int8 / 127
    std::vector<std::uint32_t> indices;
    int indexComponentType = 0;
    double step = 0.0; // one quantization step, metres
};

DecodedTile decode(const tinygltf::Model& m) {
    DecodedTile t;
    EXPECT_EQ(m.nodes.size(), 1u);
    EXPECT_EQ(m.meshes.size(), 1u);
    EXPECT_EQ(m.meshes[0].primitives.size(), 1u);
    const tinygltf::Node& node = m.nodes[0];
    EXPECT_EQ(node.translation.size(), 3u);
    EXPECT_EQ(node.scale.size(), 3u);
    EXPECT_TRUE(node.rotation.empty());
    EXPECT_TRUE(node.matrix.empty());
    // Uniform: a non-uniform scale would bend the normals.
    EXPECT_EQ(node.scale[0], node.scale[1]);
    EXPECT_EQ(node.scale[0], node.scale[2]);
    t.step = node.scale[0] / 65535.0;
    const tinygltf::Primitive& p = m.meshes[0].primitives[0];
    EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
    const int position = p.attributes.at("POSITION");
    const int normal = p.attributes.at("NORMAL");
    const tinygltf::Accessor& pa = m.accessors[std::size_t(position)];
    const tinygltf::Accessor& na = m.accessors[std::size_t(normal)];
    EXPECT_EQ(pa.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    EXPECT_TRUE(pa.normalized);
    EXPECT_EQ(na.componentType, TINYGLTF_COMPONENT_TYPE_BYTE);
    EXPECT_TRUE(na.normalized);
    std::array<double, 3> qMin{65535, 65535, 65535};
    std::array<double, 3> qMax{0, 0, 0};
    for (std::size_t i = 0; i < pa.count; ++i) {
        std::uint16_t q[3];
        std::memcpy(q, element(m, position, i), sizeof q);
        glm::dvec3 v;
        for (int k = 0; k < 3; ++k) {
            v[k] = node.translation[std::size_t(k)] +
                   node.scale[std::size_t(k)] * (double(q[k]) / 65535.0);
            qMin[std::size_t(k)] = std::min(qMin[std::size_t(k)], double(q[k]));
            qMax[std::size_t(k)] = std::max(qMax[std::size_t(k)], double(q[k]));
        }
        t.positions.push_back(v);
        std::int8_t n[3];
        std::memcpy(n, element(m, normal, i), sizeof n);
        t.normals.push_back(glm::dvec3(n[0], n[1], n[2]) / 127.0);
    }
    // The bounds the validator checks: exactly the stored integers.
    EXPECT_EQ(pa.minValues, std::vector<double>(qMin.begin(), qMin.end()));
    EXPECT_EQ(pa.maxValues, std::vector<double>(qMax.begin(), qMax.end()));
    const tinygltf::Accessor& ia = m.accessors[std::size_t(p.indices)];
    t.indexComponentType = ia.componentType;
    for (std::size_t i = 0; i < ia.count; ++i) {
        if (ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t v;
            std::memcpy(&v, element(m, p.indices, i), 2);
            t.indices.push_back(v);
        } else {
            std::uint32_t v;
            std::memcpy(&v, element(m, p.indices, i), 4);
            t.indices.push_back(v);
        }
    }
    return t;
}

// Triangle t of b is triangle t of a up to a rotation of its indices (the meshopt index codec
// may rotate them; the winding stays).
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

TEST(ThreeDTilesTest, TilePositionsDequantizeWithinHalfAStepOfTheDoubles) {
    const TileGlbMesh mesh = hillMesh(33, 250.0);
    const tinygltf::Model m = load(detail::encodeTileGlb(mesh, false));
    EXPECT_EQ(m.extensionsRequired, std::vector<std::string>{"KHR_mesh_quantization"});
    EXPECT_EQ(m.extensionsUsed, std::vector<std::string>{"KHR_mesh_quantization"});
    const DecodedTile t = decode(m);
    // The largest extent (250 m along x and z) spans the whole uint16 range.
    EXPECT_NEAR(t.step, 250.0 / 65535.0, 1e-12);
    ASSERT_EQ(t.positions.size(), mesh.positions.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < t.positions.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            worst = std::max(worst, std::abs(t.positions[i][k] - mesh.positions[i][k]));
        }
    }
    EXPECT_LE(worst, 0.5 * t.step * (1.0 + 1e-6));
    EXPECT_GT(worst, 0.0); // the heights are not on the lattice: this checks the rounding
    // The box minimum, as the node's translation, keeps the far origin to the micrometre.
    EXPECT_NEAR(m.nodes[0].translation[0], 123456.789, 1e-9);
    EXPECT_NEAR(m.nodes[0].translation[2], -654321.25, 1e-9);
    EXPECT_EQ(m.nodes[0].name, "terrain 3/5/2");
    EXPECT_EQ(m.meshes[0].name, "terrain 3/5/2");
}

TEST(ThreeDTilesTest, TileNormalsAreTheInt8EncodingOfTheInput) {
    const TileGlbMesh mesh = hillMesh(17, 120.0);
    const DecodedTile t = decode(load(detail::encodeTileGlb(mesh, false)));
    ASSERT_EQ(t.normals.size(), mesh.normals.size());
    for (std::size_t i = 0; i < t.normals.size(); ++i) {
        EXPECT_NEAR(glm::length(t.normals[i]), 1.0, 4e-3) << i;
        // Within the int8 lattice's reach: its neighbours are 1/127 apart on each axis.
        EXPECT_GT(glm::dot(glm::normalize(t.normals[i]), glm::dvec3(mesh.normals[i])),
                  std::cos(std::sqrt(3.0) / 127.0))
            << i;
        EXPECT_GT(t.normals[i].y, 0.0) << i;
    }
}

TEST(ThreeDTilesTest, TileMaterialIndicesAndExtrasAreAsGiven) {
    TileGlbMesh mesh = hillMesh(9, 50.0);
    mesh.extras = {{"tile", "3/5/2"}, {"measuredError", 0.25}};
    const tinygltf::Model m = load(detail::encodeTileGlb(mesh, false));
    ASSERT_EQ(m.scenes.size(), 1u);
    EXPECT_EQ(m.scenes[0].extras.Get("tile").Get<std::string>(), "3/5/2");
    EXPECT_EQ(m.scenes[0].extras.Get("measuredError").GetNumberAsDouble(), 0.25);
    EXPECT_EQ(m.defaultScene, 0);
    const DecodedTile t = decode(m);
    EXPECT_EQ(t.indexComponentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    EXPECT_EQ(t.indices, mesh.indices);
    ASSERT_EQ(m.materials.size(), 1u);
    const tinygltf::Material& material = m.materials[0];
    EXPECT_EQ(material.pbrMetallicRoughness.baseColorFactor,
              (std::vector<double>{0.25, 0.5, 0.125, 1.0}));
    EXPECT_EQ(material.pbrMetallicRoughness.metallicFactor, 0.0);
    EXPECT_EQ(material.pbrMetallicRoughness.roughnessFactor, 1.0);
    EXPECT_FALSE(material.doubleSided);
    EXPECT_EQ(m.meshes[0].primitives[0].material, 0);
    // Counter-clockwise seen from +y stays so: the first triangle's normal points up.
    const glm::dvec3 a = t.positions[t.indices[0]];
    const glm::dvec3 b = t.positions[t.indices[1]];
    const glm::dvec3 c = t.positions[t.indices[2]];
    EXPECT_GT(glm::cross(b - a, c - a).y, 0.0);
}

TEST(ThreeDTilesTest, IndicesAreUint16UpTo65535VerticesAndUint32Above) {
    // 65535 vertices: the largest index is 65534, so uint16 never holds the restart value.
    const TileGlbMesh narrow = stripMesh(65534);
    const DecodedTile n = decode(load(detail::encodeTileGlb(narrow, false)));
    EXPECT_EQ(n.indexComponentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    EXPECT_EQ(n.indices, narrow.indices);
    TileGlbMesh atLimit = stripMesh(65534);
    atLimit.positions.push_back({0.0, 1.0, 0.5});
    atLimit.normals.push_back({0.0f, 1.0f, 0.0f});
    atLimit.indices.insert(atLimit.indices.end(), {0, 65534, 1});
    ASSERT_EQ(atLimit.positions.size(), 65535u);
    const DecodedTile l = decode(load(detail::encodeTileGlb(atLimit, false)));
    EXPECT_EQ(l.indexComponentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    EXPECT_EQ(l.indices, atLimit.indices);
    const TileGlbMesh wide = stripMesh(65536);
    const DecodedTile w = decode(load(detail::encodeTileGlb(wide, false)));
    EXPECT_EQ(w.indexComponentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    EXPECT_EQ(w.indices, wide.indices);
    EXPECT_EQ(*std::max_element(w.indices.begin(), w.indices.end()), 65535u);
}

TEST(ThreeDTilesTest, CompressedTilesDecodeToTheUncompressedData) {
    for (const TileGlbMesh& mesh : {hillMesh(65, 400.0), stripMesh(70000)}) {
        const std::vector<std::uint8_t> plainGlb = detail::encodeTileGlb(mesh, false);
        const std::vector<std::uint8_t> compressed = detail::encodeTileGlb(mesh, true);
        EXPECT_LT(compressed.size(), plainGlb.size() / 2) << mesh.name;
        const DecodedTile plain = decode(load(plainGlb));
        const DecodedTile decoded = decode(load(decodeMeshopt(compressed)));
        EXPECT_EQ(decoded.indexComponentType, plain.indexComponentType);
        EXPECT_EQ(decoded.positions, plain.positions); // lossless: the same quantized values
        EXPECT_EQ(decoded.normals, plain.normals);
        expectSameTriangles(plain.indices, decoded.indices);
    }
}

TEST(ThreeDTilesTest, TilesWithoutTrianglesOrWithBadArraysAreRefused) {
    auto code = [](const TileGlbMesh& mesh) {
        try {
            detail::encodeTileGlb(mesh, false);
        } catch (const Error& e) {
            return e.code();
        }
        return ErrorCode::Unspecified;
    };
    TileGlbMesh empty = hillMesh(3, 1.0);
    empty.indices.clear();
    EXPECT_EQ(code(empty), ErrorCode::InvalidValue);
    TileGlbMesh noVertices;
    EXPECT_EQ(code(noVertices), ErrorCode::InvalidValue);
    TileGlbMesh outOfRange = hillMesh(3, 1.0);
    outOfRange.indices[4] = 9;
    EXPECT_EQ(code(outOfRange), ErrorCode::InvalidValue);
    TileGlbMesh partial = hillMesh(3, 1.0);
    partial.indices.pop_back();
    EXPECT_EQ(code(partial), ErrorCode::InvalidValue);
    TileGlbMesh fewNormals = hillMesh(3, 1.0);
    fewNormals.normals.pop_back();
    EXPECT_EQ(code(fewNormals), ErrorCode::InvalidValue);
    TileGlbMesh zeroNormal = hillMesh(3, 1.0);
    zeroNormal.normals[2] = glm::vec3(0.0f);
    EXPECT_EQ(code(zeroNormal), ErrorCode::InvalidValue);
    TileGlbMesh brightColour = hillMesh(3, 1.0);
    brightColour.baseColour[0] = 1.5f;
    EXPECT_EQ(code(brightColour), ErrorCode::InvalidValue);
    TileGlbMesh numberExtras = hillMesh(3, 1.0);
    numberExtras.extras = 5;
    EXPECT_EQ(code(numberExtras), ErrorCode::InvalidValue);
    EXPECT_EQ(code(hillMesh(3, 1.0)), ErrorCode::Unspecified); // the valid one passes
}

TEST(ThreeDTilesTest, GlbBytesAreWhatWriteGltfFilesWrites) {
    // One glb container writer: the in-memory bytes and the file are the same, padding and all.
    GlbParts parts = splitGlb(detail::encodeTileGlb(hillMesh(5, 10.0), false));
    parts.doc["asset"]["copyright"] = "x"; // a JSON length that needs padding to 4
    detail::GltfBinary binary;
    binary.append(std::vector<std::uint8_t>(parts.bin.begin(), parts.bin.end() - 2));
    const std::vector<std::uint8_t> bytes = detail::glbBytes(parts.doc, binary);
    const std::filesystem::path dir = std::filesystem::path(TERRAIN_TEST_OUTPUT_DIR) / "3dtiles";
    std::filesystem::create_directories(dir);
    detail::writeGltfFiles(dir / "same.glb", true, parts.doc, binary, nullptr, "", {}, false,
                           nullptr, 0.0);
    std::ifstream in(dir / "same.glb", std::ios::binary);
    const std::vector<std::uint8_t> file{std::istreambuf_iterator<char>(in),
                                         std::istreambuf_iterator<char>()};
    EXPECT_EQ(file, bytes);
    EXPECT_EQ(bytes.size() % 4, 0u);
    EXPECT_EQ(splitGlb(bytes).bin.size(), binary.size());

    // No binary chunk for an empty buffer; deferred pieces cannot be held in memory.
    EXPECT_EQ(detail::glbBytes(json{{"asset", {{"version", "2.0"}}}}, {}).size() % 4, 0u);
    EXPECT_EQ(u32At(detail::glbBytes(json{{"asset", {{"version", "2.0"}}}}, {}), 8),
              20u + u32At(detail::glbBytes(json{{"asset", {{"version", "2.0"}}}}, {}), 12));
    detail::GltfBinary deferred;
    deferred.appendDeferred(16, 0);
    EXPECT_THROW(detail::glbBytes(json::object(), deferred), Error);
}

// --- subtrees -----------------------------------------------------------------------------

TEST(ThreeDTilesTest, MortonIndicesInterleaveXOnEvenAndYOnOddBits) {
    // The examples of the implicit tiling specification (AVAILABILITY.adoc).
    EXPECT_EQ(detail::mortonIndex(0b11, 0b00), 0b0101u);
    EXPECT_EQ(detail::mortonIndex(0b1010, 0b0011), 0b01001110u);
    EXPECT_EQ(detail::mortonIndex(0b0110, 0b0101), 0b00110110u);
    EXPECT_EQ(detail::mortonIndex(0xFFFFFFFFu, 0), 0x5555555555555555ULL);
    EXPECT_EQ(detail::mortonIndex(0, 0xFFFFFFFFu), 0xAAAAAAAAAAAAAAAAULL);
    for (std::uint64_t i = 0; i < 4096; ++i) {
        const detail::MortonXY xy = detail::mortonXY(i);
        ASSERT_EQ(detail::mortonIndex(xy.x, xy.y), i);
        ASSERT_LT(xy.x, 64u);
        ASSERT_LT(xy.y, 64u);
    }
    const detail::MortonXY far = detail::mortonXY(detail::mortonIndex(0x89ABCDEFu, 0x01234567u));
    EXPECT_EQ(far.x, 0x89ABCDEFu);
    EXPECT_EQ(far.y, 0x01234567u);
    EXPECT_EQ(detail::subtreeTileCount(1), 1u);
    EXPECT_EQ(detail::subtreeTileCount(2), 5u);
    EXPECT_EQ(detail::subtreeTileCount(3), 21u);
    EXPECT_EQ(detail::subtreeChildCount(2), 16u);
    EXPECT_EQ(detail::subtreeBitIndex(0, 0, 0), 0u);
    EXPECT_EQ(detail::subtreeBitIndex(1, 1, 0), 2u);
    EXPECT_EQ(detail::subtreeBitIndex(2, 3, 3), 5u + 15u);
}

struct Subtree {
    json doc;
    std::vector<std::uint8_t> binary;
    std::size_t jsonLength = 0;
};

Subtree parseSubtree(const std::vector<std::uint8_t>& bytes) {
    Subtree s;
    EXPECT_GE(bytes.size(), 24u);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "subt");
    EXPECT_EQ(u32At(bytes, 4), 1u);
    std::uint64_t jsonLength = 0;
    std::uint64_t binaryLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 8, 8);
    std::memcpy(&binaryLength, bytes.data() + 16, 8);
    EXPECT_EQ(jsonLength % 8, 0u);
    EXPECT_EQ(binaryLength % 8, 0u);
    EXPECT_EQ(bytes.size(), 24 + jsonLength + binaryLength);
    const std::string text(bytes.begin() + 24, bytes.begin() + 24 + std::ptrdiff_t(jsonLength));
    // Padded with spaces, and only at the end.
    const std::size_t end = text.find_last_not_of(' ');
    EXPECT_LT(text.size() - end - 1, 8u);
    EXPECT_EQ(text[end], '}');
    s.doc = json::parse(text);
    s.jsonLength = jsonLength;
    s.binary.assign(bytes.begin() + 24 + std::ptrdiff_t(jsonLength), bytes.end());
    return s;
}

// The bytes of a bitstream availability.
std::vector<std::uint8_t> bitstream(const Subtree& s, const json& availability) {
    const json& view = s.doc["bufferViews"][availability["bitstream"].get<std::size_t>()];
    EXPECT_EQ(view["buffer"], 0);
    const std::size_t offset = view["byteOffset"];
    EXPECT_EQ(offset % 8, 0u);
    const std::size_t length = view["byteLength"];
    return {s.binary.begin() + std::ptrdiff_t(offset),
            s.binary.begin() + std::ptrdiff_t(offset + length)};
}

bool among(const std::set<std::tuple<int, std::uint32_t, std::uint32_t>>& set,
           const QuadtreeTile& t) {
    return set.count({t.level, t.x, t.y}) > 0;
}

TEST(ThreeDTilesTest, SubtreeBitsFollowMortonOrderPerLevel) {
    // Two levels from the root. Tiles: the root (bit 0), (1,1,0) (Morton 0b01 = 1: bit 1 + 1)
    // and (1,1,1) (Morton 0b11 = 3: bit 4): 0b00010101; (1,0,1) would be bit 3. Content only in
    // (1,1,0): bit 2. Child subtrees (level 2) at (2,3,0), Morton 0b0101 = 5, below (1,1,0),
    // and (2,2,3), Morton 0b1110 = 14, below (1,1,1): bit 5 of byte 0 and bit 6 of byte 1.
    const std::set<std::tuple<int, std::uint32_t, std::uint32_t>> tiles{
        {0, 0, 0}, {1, 1, 0}, {1, 1, 1}};
    const std::set<std::tuple<int, std::uint32_t, std::uint32_t>> children{{2, 3, 0}, {2, 2, 3}};
    detail::SubtreeAvailability a;
    a.tileAvailable = [&](const QuadtreeTile& t) { return among(tiles, t); };
    a.contentAvailable = {[](const QuadtreeTile& t) { return t == QuadtreeTile{1, 1, 0}; }};
    a.childSubtreeAvailable = [&](const QuadtreeTile& t) { return among(children, t); };
    const Subtree s = parseSubtree(detail::encodeSubtree(2, {0, 0, 0}, a));

    const json& tileAvailability = s.doc["tileAvailability"];
    EXPECT_EQ(tileAvailability["availableCount"], 3);
    EXPECT_EQ(bitstream(s, tileAvailability), std::vector<std::uint8_t>{0b00010101});
    ASSERT_EQ(s.doc["contentAvailability"].size(), 1u);
    const json& content = s.doc["contentAvailability"][0];
    EXPECT_EQ(content["availableCount"], 1);
    EXPECT_EQ(bitstream(s, content), std::vector<std::uint8_t>{0b00000100});
    const json& child = s.doc["childSubtreeAvailability"];
    EXPECT_EQ(child["availableCount"], 2);
    EXPECT_EQ(bitstream(s, child), (std::vector<std::uint8_t>{0b00100000, 0b01000000}));

    // Each view at an 8-byte offset; the one buffer is the whole binary chunk, zero-padded.
    EXPECT_EQ(s.doc["bufferViews"], json::parse(R"([{"buffer":0,"byteOffset":0,"byteLength":1},
                              {"buffer":0,"byteOffset":8,"byteLength":1},
                              {"buffer":0,"byteOffset":16,"byteLength":2}])"));
    EXPECT_EQ(s.doc["buffers"], json::parse(R"([{"byteLength":24}])"));
    EXPECT_EQ(s.binary.size(), 24u);
    EXPECT_EQ(s.binary[1], 0);
    EXPECT_EQ(s.binary[18], 0);
    EXPECT_EQ(s.binary[23], 0);
}

TEST(ThreeDTilesTest, SubtreeAvailabilityAllEqualIsAConstant) {
    // Full two-level pyramid: every tile and terrain content, water in one tile, no children.
    detail::SubtreeAvailability a;
    a.tileAvailable = [](const QuadtreeTile&) { return true; };
    a.contentAvailable = {[](const QuadtreeTile&) { return true; },
                          [](const QuadtreeTile& t) {
                              return t == QuadtreeTile{1, 0, 1};
                          }};
    a.childSubtreeAvailable = [](const QuadtreeTile&) { return false; };
    const Subtree s = parseSubtree(detail::encodeSubtree(2, {0, 0, 0}, a));
    EXPECT_EQ(s.doc["tileAvailability"], json::parse(R"({"constant":1})"));
    EXPECT_EQ(s.doc["contentAvailability"][0], json::parse(R"({"constant":1})"));
    EXPECT_EQ(s.doc["childSubtreeAvailability"], json::parse(R"({"constant":0})"));
    // (1,0,1): Morton 0b10 = 2, bit 1 + 2 = 3.
    EXPECT_EQ(s.doc["contentAvailability"][1]["availableCount"], 1);
    EXPECT_EQ(bitstream(s, s.doc["contentAvailability"][1]), std::vector<std::uint8_t>{0b1000});
    EXPECT_EQ(s.binary.size(), 8u);

    // Nothing but constants: no buffer, no binary chunk.
    a.contentAvailable.pop_back();
    const Subtree c = parseSubtree(detail::encodeSubtree(2, {0, 0, 0}, a));
    EXPECT_FALSE(c.doc.contains("buffers"));
    EXPECT_FALSE(c.doc.contains("bufferViews"));
    EXPECT_TRUE(c.binary.empty());
    // Without contents, no contentAvailability at all.
    a.contentAvailable.clear();
    EXPECT_FALSE(
        parseSubtree(detail::encodeSubtree(2, {0, 0, 0}, a)).doc.contains("contentAvailability"));
}

TEST(ThreeDTilesTest, SubtreeCallbacksGetGlobalCoordinates) {
    // A subtree rooted at (2, 1, 3) with 2 levels covers (2,1,3), level 3 x 2..3, y 6..7 and
    // asks for child subtrees at level 4, x 4..7, y 12..15.
    std::set<std::tuple<int, std::uint32_t, std::uint32_t>> asked;
    std::set<std::tuple<int, std::uint32_t, std::uint32_t>> askedChildren;
    detail::SubtreeAvailability a;
    a.tileAvailable = [&](const QuadtreeTile& t) {
        asked.insert({t.level, t.x, t.y});
        return true;
    };
    a.childSubtreeAvailable = [&](const QuadtreeTile& t) {
        askedChildren.insert({t.level, t.x, t.y});
        return t == QuadtreeTile{4, 7, 12};
    };
    const Subtree s = parseSubtree(detail::encodeSubtree(2, {2, 1, 3}, a));
    EXPECT_EQ(asked, (std::set<std::tuple<int, std::uint32_t, std::uint32_t>>{
                         {2, 1, 3}, {3, 2, 6}, {3, 3, 6}, {3, 2, 7}, {3, 3, 7}}));
    ASSERT_EQ(askedChildren.size(), 16u);
    EXPECT_EQ(*askedChildren.begin(), std::make_tuple(4, 4u, 12u));
    EXPECT_EQ(*askedChildren.rbegin(), std::make_tuple(4, 7u, 15u));
    // (4, 7, 12) is local (3, 0): Morton 0b0101 = 5.
    EXPECT_EQ(bitstream(s, s.doc["childSubtreeAvailability"]),
              (std::vector<std::uint8_t>{0b00100000, 0}));
}

TEST(ThreeDTilesTest, SubtreesBreakingTheAvailabilityRulesAreRefused) {
    auto code = [](int levels, QuadtreeTile root, const detail::SubtreeAvailability& a) {
        try {
            detail::encodeSubtree(levels, root, a);
        } catch (const Error& e) {
            return e.code();
        }
        return ErrorCode::Unspecified;
    };
    detail::SubtreeAvailability a;
    a.tileAvailable = [](const QuadtreeTile& t) { return t.level == 0; };
    a.contentAvailable = {[](const QuadtreeTile& t) { return t.level == 0; }};
    a.childSubtreeAvailable = [](const QuadtreeTile&) { return false; };
    EXPECT_EQ(code(2, {0, 0, 0}, a), ErrorCode::Unspecified); // valid as it is
    EXPECT_EQ(code(0, {0, 0, 0}, a), ErrorCode::InvalidValue);
    EXPECT_EQ(code(detail::kMaxSubtreeLevels + 1, {0, 0, 0}, a), ErrorCode::InvalidValue);
    EXPECT_EQ(code(2, {1, 2, 0}, a), ErrorCode::InvalidValue);  // x = 2 is not in level 1
    EXPECT_EQ(code(2, {30, 0, 0}, a), ErrorCode::InvalidValue); // children past 32 bits

    detail::SubtreeAvailability noRoot = a;
    noRoot.tileAvailable = [](const QuadtreeTile&) { return false; };
    noRoot.contentAvailable.clear();
    EXPECT_EQ(code(2, {0, 0, 0}, noRoot), ErrorCode::InvalidValue);
    detail::SubtreeAvailability orphan = a;
    orphan.tileAvailable = [](const QuadtreeTile& t) { return t.level != 1 || t.x == 1; };
    orphan.contentAvailable.clear();
    EXPECT_EQ(code(3, {0, 0, 0}, orphan), ErrorCode::InvalidValue); // (2,0,0) without (1,0,0)
    detail::SubtreeAvailability contentOnly = a;
    contentOnly.contentAvailable = {[](const QuadtreeTile& t) { return t.level <= 1; }};
    EXPECT_EQ(code(2, {0, 0, 0}, contentOnly), ErrorCode::InvalidValue);
    detail::SubtreeAvailability childOnly = a;
    childOnly.childSubtreeAvailable = [](const QuadtreeTile& t) { return t.x == 0 && t.y == 0; };
    EXPECT_EQ(code(2, {0, 0, 0}, childOnly), ErrorCode::InvalidValue); // (1,0,0) unavailable
}

// --- tileset.json -------------------------------------------------------------------------

TEST(ThreeDTilesTest, TilesetJsonHasTheImplicitQuadtreeFields) {
    detail::TilesetJsonDesc desc;
    desc.generator = "libterrain test";
    desc.geometricError = 400.0;
    desc.rootGeometricError = 200.0;
    desc.box = detail::boxFromGltfBounds({-100.0, 5.0, -300.0}, {100.0, 25.0, 100.0});
    desc.subtreeLevels = 3;
    desc.availableLevels = 6;
    const json t = detail::makeTilesetJson(desc);
    EXPECT_EQ(t["asset"], json::parse(R"({"version":"1.1","generator":"libterrain test"})"));
    EXPECT_EQ(t["geometricError"], 400.0);
    const json& root = t["root"];
    // glTF z from -300 to 100 is north from -100 to 300; heights 5..25 are z-up.
    EXPECT_EQ(root["boundingVolume"]["box"],
              json::parse("[0, 100, 15, 100, 0, 0, 0, 200, 0, 0, 0, 10]"));
    EXPECT_EQ(root["geometricError"], 200.0);
    EXPECT_EQ(root["refine"], "REPLACE");
    EXPECT_FALSE(root.contains("transform"));
    EXPECT_FALSE(root.contains("contents"));
    EXPECT_FALSE(root.contains("children"));
    EXPECT_EQ(root["content"], json::parse(R"({"uri":"tiles/{level}/{x}/{y}.glb"})"));
    EXPECT_EQ(root["implicitTiling"], json::parse(R"({"subdivisionScheme":"QUADTREE",
        "subtreeLevels":3,"availableLevels":6,
        "subtrees":{"uri":"subtrees/{level}/{x}/{y}.subtree"}})"));

    desc.contentUris.push_back("water/{level}/{x}/{y}.glb");
    desc.transform = detail::eastNorthUpToEcefTransform(10.0, 50.0, 0.0);
    const json two = detail::makeTilesetJson(desc);
    EXPECT_FALSE(two["root"].contains("content"));
    EXPECT_EQ(two["root"]["contents"], json::parse(R"([{"uri":"tiles/{level}/{x}/{y}.glb"},
                                                       {"uri":"water/{level}/{x}/{y}.glb"}])"));
    ASSERT_EQ(two["root"]["transform"].size(), 16u);
    EXPECT_EQ(two["root"]["transform"][15], 1.0);

    desc.contentUris.clear();
    const json none = detail::makeTilesetJson(desc);
    EXPECT_FALSE(none["root"].contains("content"));
    EXPECT_FALSE(none["root"].contains("contents"));
}

TEST(ThreeDTilesTest, FlatBoundsKeepAVolumeAndBadDescsAreRefused) {
    const std::array<double, 12> flat = detail::boxFromGltfBounds({0, 3, 0}, {10, 3, 10});
    EXPECT_EQ(flat[2], 3.0);
    EXPECT_GT(flat[11], 0.0);
    EXPECT_LT(flat[11], 0.1);

    auto code = [](const detail::TilesetJsonDesc& d) {
        try {
            detail::makeTilesetJson(d);
        } catch (const Error& e) {
            return e.code();
        }
        return ErrorCode::Unspecified;
    };
    const detail::TilesetJsonDesc good;
    EXPECT_EQ(code(good), ErrorCode::Unspecified);
    detail::TilesetJsonDesc d = good;
    d.contentUris = {"tiles/{level}/{x}.glb"};
    EXPECT_EQ(code(d), ErrorCode::InvalidValue);
    d = good;
    d.subtreeUri = "subtrees/{x}/{y}.subtree";
    EXPECT_EQ(code(d), ErrorCode::InvalidValue);
    d = good;
    d.subtreeLevels = 0;
    EXPECT_EQ(code(d), ErrorCode::InvalidValue);
    d = good;
    d.availableLevels = 0;
    EXPECT_EQ(code(d), ErrorCode::InvalidValue);
    d = good;
    d.geometricError = -1.0;
    EXPECT_EQ(code(d), ErrorCode::InvalidValue);
    d = good;
    d.box[4] = std::nan("");
    EXPECT_EQ(code(d), ErrorCode::InvalidValue);
    d = good;
    d.transform = std::array<double, 16>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2};
    EXPECT_EQ(code(d), ErrorCode::InvalidValue);
}

TEST(ThreeDTilesTest, EastNorthUpTransformPutsTheOriginAndUpOnTheEllipsoid) {
    for (const auto& [lon, lat, h] : {std::tuple{7.25, 46.5, 500.0}, std::tuple{-122.4, 37.8, 0.0},
                                      std::tuple{151.2, -33.9, -20.0}, std::tuple{0.0, 0.0, 0.0}}) {
        const std::array<double, 16> m = detail::eastNorthUpToEcefTransform(lon, lat, h);
        auto apply = [&](const glm::dvec4& v) {
            glm::dvec3 out(0.0);
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 4; ++c) {
                    out[r] += m[std::size_t(4 * c + r)] * v[c]; // column-major
                }
            }
            return out;
        };
        EXPECT_EQ((std::array<double, 4>{m[3], m[7], m[11], m[15]}),
                  (std::array<double, 4>{0, 0, 0, 1}));
        const glm::dvec3 origin = apply({0, 0, 0, 1});
        const glm::dvec3 expected = detail::geodeticToEcef(lon, lat, h);
        EXPECT_LT(glm::length(origin - expected), 1e-6) << lon << " " << lat;
        // The up axis is the ellipsoid's normal: 1 km up is 1 km higher above the ellipsoid.
        const glm::dvec3 up = apply({0, 0, 1, 0});
        EXPECT_LT(glm::length(up - detail::geodeticSurfaceNormal(lon, lat)), 1e-12);
        EXPECT_LT(glm::length(apply({0, 0, 1000, 1}) - detail::geodeticToEcef(lon, lat, h + 1000)),
                  1e-6);
        // East and north: unit, orthogonal, right-handed with up; north points to the pole.
        const glm::dvec3 east = apply({1, 0, 0, 0});
        const glm::dvec3 north = apply({0, 1, 0, 0});
        EXPECT_NEAR(glm::length(east), 1.0, 1e-12);
        EXPECT_NEAR(glm::length(north), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(east, north), 0.0, 1e-12);
        EXPECT_LT(glm::length(glm::cross(east, north) - up), 1e-12);
        EXPECT_NEAR(east.z, 0.0, 1e-12);
        EXPECT_GT(north.z, 0.0);
        // A step north raises the latitude: it moves toward geodeticToEcef at a higher latitude.
        const glm::dvec3 further = detail::geodeticToEcef(lon, lat + 0.001, h);
        EXPECT_GT(glm::dot(further - origin, north), 100.0);
    }
}

} // namespace
} // namespace terrain
