#include "export/TileGlb.hpp"

#include <terrain/Error.hpp>

#include "export/GltfFiles.hpp"
#include "export/GltfGeometry.hpp"
#include "export/GltfMeshopt.hpp"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace terrain::detail {
namespace {

using nlohmann::json;

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kByte = 5120;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;

// Vertex streams, one bufferView each: uint16 xyz + pad, int8 xyz + pad (vertex attributes
// start on 4-byte boundaries). Separate streams compress better than interleaved ones.
constexpr std::size_t kPositionStride = 8;
constexpr std::size_t kNormalStride = 4;
// uint16 indices can address this many vertices without using 65535, the restart value.
constexpr std::size_t kMaxShortIndexedVertices = 65535;

[[noreturn]] void fail(const TileGlbMesh& mesh, const std::string& what) {
    throw Error(ErrorCode::InvalidValue, "3D Tiles tile '" + mesh.name + "': " + what);
}

void validate(const TileGlbMesh& mesh) {
    if (mesh.indices.empty()) {
        fail(mesh, "the mesh has no triangles (leave the tile's content out instead)");
    }
    if (mesh.indices.size() % 3 != 0) {
        fail(mesh, std::to_string(mesh.indices.size()) + " indices are not a triangle list");
    }
    if (mesh.normals.size() != mesh.positions.size()) {
        fail(mesh, std::to_string(mesh.normals.size()) + " normals for " +
                       std::to_string(mesh.positions.size()) + " positions");
    }
    if (mesh.positions.size() > std::numeric_limits<std::uint32_t>::max()) {
        fail(mesh, "more vertices than uint32 indices can address");
    }
    for (const std::uint32_t i : mesh.indices) {
        if (i >= mesh.positions.size()) {
            fail(mesh, "index " + std::to_string(i) + " is past the " +
                           std::to_string(mesh.positions.size()) + " vertices");
        }
    }
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3& p = mesh.positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            fail(mesh, "position " + std::to_string(i) + " is not finite");
        }
        // The validator wants unit normals; a zero or NaN one has no int8 encoding that is.
        const float length = glm::length(mesh.normals[i]);
        if (!(std::abs(length - 1.0f) < 1e-3f)) {
            fail(mesh, "normal " + std::to_string(i) + " has length " + std::to_string(length));
        }
    }
    if (!mesh.extras.is_null() && !mesh.extras.is_object()) {
        fail(mesh, "extras must be a JSON object (glTF readers expect key/value pairs)");
    }
    for (const float c : mesh.baseColour) {
        if (!(c >= 0.0f && c <= 1.0f)) {
            fail(mesh, "base colour component " + std::to_string(c) + " is outside 0..1");
        }
    }
}

// The document and its buffer, bufferViews in the order they are added.
class TileDocument {
public:
    explicit TileDocument(bool compress)
        : m_compress(compress) {}

    json doc = {{"bufferViews", json::array()}};
    GltfBinary binary;
    // Bytes the decoded compressed views take in the fallback buffer.
    std::size_t fallbackSize = 0;

    // A view of `count` elements of `stride` bytes; compressed, a meshoptBufferView (as the
    // single-file export's) whose encoded bytes go into buffer 0.
    int view(std::vector<std::uint8_t>&& bytes, std::size_t count, std::size_t stride, bool indices,
             std::size_t vertexCount) {
        json v;
        if (m_compress) {
            std::vector<std::uint8_t> encoded =
                indices ? encodeMeshoptTriangles(bytes, count, stride, vertexCount)
                        : encodeMeshoptVertices(bytes, count, stride);
            const std::size_t length = encoded.size();
            const std::size_t offset = binary.append(std::move(encoded));
            v = meshoptBufferView(offset, length, fallbackSize, count, stride, indices);
            fallbackSize += meshoptFallbackBytes(count, stride);
        } else {
            const std::size_t length = bytes.size();
            v = {{"buffer", 0},
                 {"byteOffset", binary.append(std::move(bytes))},
                 {"byteLength", length},
                 {"target", indices ? kElementArrayBuffer : kArrayBuffer}};
            if (!indices) {
                v["byteStride"] = stride; // index views must not have one
            }
        }
        doc["bufferViews"].push_back(std::move(v));
        return int(doc["bufferViews"].size()) - 1;
    }

private:
    bool m_compress = false;
};

} // namespace

std::vector<std::uint8_t> encodeTileGlb(const TileGlbMesh& mesh, bool compress) {
    validate(mesh);
    const std::size_t vertexCount = mesh.positions.size();

    // One scale for all three axes: under a non-uniform node scale the renderer's
    // inverse-transpose would bend the normals.
    glm::dvec3 low(std::numeric_limits<double>::max());
    glm::dvec3 high(std::numeric_limits<double>::lowest());
    for (const glm::dvec3& p : mesh.positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    const glm::dvec3 extent = high - low;
    double scale = std::max({extent.x, extent.y, extent.z});
    if (!(scale > 0.0)) {
        scale = 1.0; // a single point: every offset is 0 whatever the scale
    }

    std::vector<std::uint8_t> positions(vertexCount * kPositionStride, 0);
    std::vector<std::uint8_t> normals(vertexCount * kNormalStride, 0);
    std::array<std::uint16_t, 3> qMin{65535, 65535, 65535};
    std::array<std::uint16_t, 3> qMax{0, 0, 0};
    for (std::size_t i = 0; i < vertexCount; ++i) {
        std::uint16_t q[3];
        for (int k = 0; k < 3; ++k) {
            const double t = (mesh.positions[i][k] - low[k]) / scale * 65535.0;
            q[k] = std::uint16_t(std::clamp(std::lround(t), 0L, 65535L));
            qMin[std::size_t(k)] = std::min(qMin[std::size_t(k)], q[k]);
            qMax[std::size_t(k)] = std::max(qMax[std::size_t(k)], q[k]);
        }
        std::memcpy(positions.data() + i * kPositionStride, q, sizeof q);
        const std::array<std::int8_t, 3> n = quantizeNormal(mesh.normals[i]);
        std::memcpy(normals.data() + i * kNormalStride, n.data(), 3);
    }

    const bool wide = vertexCount > kMaxShortIndexedVertices;
    const std::size_t indexSize = wide ? 4 : 2;
    std::vector<std::uint8_t> indices(mesh.indices.size() * indexSize);
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        if (wide) {
            std::memcpy(indices.data() + 4 * i, &mesh.indices[i], 4);
        } else {
            const std::uint16_t v = std::uint16_t(mesh.indices[i]);
            std::memcpy(indices.data() + 2 * i, &v, 2);
        }
    }

    if (compress) {
        // Index codec version 1, the one EXT_meshopt_compression specifies (header 0xe1). It is
        // meshoptimizer's global state: set once, thread-safely, for tiles encoded in parallel.
        static const bool versionSet = (setMeshoptIndexVersion(), true);
        (void)versionSet;
    }
    TileDocument d(compress);
    const int positionView =
        d.view(std::move(positions), vertexCount, kPositionStride, false, vertexCount);
    const int normalView =
        d.view(std::move(normals), vertexCount, kNormalStride, false, vertexCount);
    const int indexView =
        d.view(std::move(indices), mesh.indices.size(), indexSize, true, vertexCount);

    json& doc = d.doc;
    doc["asset"] = {{"version", "2.0"}, {"generator", "libterrain 3D Tiles export"}};
    json extensions = json::array({"KHR_mesh_quantization"});
    if (compress) {
        extensions.push_back("EXT_meshopt_compression");
    }
    // Both required: a reader without them cannot make sense of the attributes or the data.
    doc["extensionsUsed"] = extensions;
    doc["extensionsRequired"] = extensions;
    doc["accessors"] = json::array(
        {{{"bufferView", positionView},
          {"componentType", kUnsignedShort},
          {"normalized", true},
          {"count", vertexCount},
          {"type", "VEC3"},
          // The stored integers, as the validator compares them for normalized accessors.
          {"min", {qMin[0], qMin[1], qMin[2]}},
          {"max", {qMax[0], qMax[1], qMax[2]}}},
         {{"bufferView", normalView},
          {"componentType", kByte},
          {"normalized", true},
          {"count", vertexCount},
          {"type", "VEC3"}},
         {{"bufferView", indexView},
          {"componentType", wide ? kUnsignedInt : kUnsignedShort},
          {"count", mesh.indices.size()},
          {"type", "SCALAR"}}});
    doc["materials"] = json::array(
        {{{"name", mesh.name},
          {"pbrMetallicRoughness",
           {{"baseColorFactor",
             {mesh.baseColour[0], mesh.baseColour[1], mesh.baseColour[2], mesh.baseColour[3]}},
            {"metallicFactor", 0.0},
            {"roughnessFactor", 1.0}}}}});
    doc["meshes"] = json::array({{{"name", mesh.name},
                                  {"primitives",
                                   {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}},
                                     {"indices", 2},
                                     {"material", 0},
                                     {"mode", 4}}}}}});
    // Translation and scale stay doubles in the JSON: the box minimum may be kilometres from
    // the tileset's origin.
    doc["nodes"] = json::array({{{"name", mesh.name},
                                 {"mesh", 0},
                                 {"translation", {low.x, low.y, low.z}},
                                 {"scale", {scale, scale, scale}}}});
    doc["scenes"] = json::array({{{"nodes", {0}}}});
    if (mesh.extras.is_object()) {
        doc["scenes"][0]["extras"] = mesh.extras;
    }
    doc["scene"] = 0;
    doc["buffers"] = json::array({{{"byteLength", d.binary.size()}}});
    if (compress) {
        // No uri and not the GLB chunk: a placeholder, as EXT_meshopt_compression allows for
        // files that require the extension.
        doc["buffers"].push_back(
            {{"byteLength", d.fallbackSize},
             {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    }
    return glbBytes(doc, d.binary);
}

} // namespace terrain::detail
