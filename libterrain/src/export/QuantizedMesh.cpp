#include "export/QuantizedMesh.hpp"

#include "export/BoundingSphere.hpp"
#include "export/Ellipsoid.hpp"
#include "export/HorizonOcclusion.hpp"

#include <terrain/Error.hpp>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

namespace terrain::detail {
namespace {

constexpr std::uint8_t kNormalsId = 1;
constexpr std::uint8_t kWaterMaskId = 2;
constexpr std::uint8_t kMetadataId = 4;
constexpr std::size_t kWaterMaskBytes = 256 * 256;
// Above this many vertices indices are 32-bit (Cesium's decoder: vertexCount > 64 * 1024).
constexpr std::size_t kMaxVerticesFor16BitIndices = 65536;
// How far outside its rectangle a vertex may lie, as a share of the rectangle's span: the
// rounding of a tiler's west + i * step. It is a thirtieth of a quantization step, so such a
// vertex quantizes onto the edge exactly like one on it.
constexpr double kOutsideTolerance = 1e-6;
// Heights beyond +-1000 km are a unit or nodata mistake, not terrain; the bound also keeps the
// header's float heights within a decimetre.
constexpr double kMaxAbsHeight = 1.0e6;
// Where no finite horizon point exists (a tile of about a hemisphere, such as level 0), the
// point goes this far out (scaled space: ellipsoid radii) along the same direction. A point at
// infinity would be culled only from cameras in the ellipsoid's shadow cylinder on the far side,
// the fewest any point can be culled from; this one's shadow is wider by 1e-9 per radius.
constexpr double kFarHorizonDistance = 1.0e9;

[[noreturn]] void invalid(const std::string& what) {
    throw Error(ErrorCode::InvalidValue, "quantized-mesh tile: " + what);
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}

void validateRectangle(const QuantizedMeshInput& tile) {
    const auto finite = [](double v) { return std::isfinite(v); };
    if (!finite(tile.west) || !finite(tile.east) || !finite(tile.south) || !finite(tile.north) ||
        !(tile.west < tile.east) || !(tile.south < tile.north) || tile.west < -180.0 ||
        tile.east > 180.0 || tile.south < -90.0 || tile.north > 90.0) {
        invalid("rectangle [" + number(tile.west) + ", " + number(tile.east) + "] x [" +
                number(tile.south) + ", " + number(tile.north) +
                "] (west, east x south, north) must be non-empty and within [-180, 180] x "
                "[-90, 90] degrees");
    }
}

void validatePositions(const QuantizedMeshInput& tile) {
    if (tile.positions.empty()) {
        invalid("has no vertices");
    }
    if (tile.positions.size() > std::numeric_limits<std::uint32_t>::max()) {
        invalid("more than 2^32 - 1 vertices");
    }
    const double lonSlack = (tile.east - tile.west) * kOutsideTolerance;
    const double latSlack = (tile.north - tile.south) * kOutsideTolerance;
    for (std::size_t i = 0; i < tile.positions.size(); ++i) {
        const glm::dvec3& p = tile.positions[i];
        const std::string name = "vertex " + std::to_string(i) + " (" + number(p.x) + ", " +
                                 number(p.y) + ", " + number(p.z) + ")";
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            invalid(name + " is not finite");
        }
        if (p.x < tile.west - lonSlack || p.x > tile.east + lonSlack ||
            p.y < tile.south - latSlack || p.y > tile.north + latSlack) {
            invalid(name + " is outside the rectangle [" + number(tile.west) + ", " +
                    number(tile.east) + "] x [" + number(tile.south) + ", " + number(tile.north) +
                    "]");
        }
        if (std::abs(p.z) > kMaxAbsHeight) {
            invalid(name + ": height beyond +-" + number(kMaxAbsHeight) + " m");
        }
    }
}

void validateIndices(const QuantizedMeshInput& tile) {
    if (tile.indices.size() % 3 != 0) {
        invalid(std::to_string(tile.indices.size()) + " indices, not a multiple of 3");
    }
    if (tile.indices.size() / 3 > std::numeric_limits<std::uint32_t>::max()) {
        invalid("more than 2^32 - 1 triangles");
    }
    for (std::size_t i = 0; i < tile.indices.size(); ++i) {
        if (tile.indices[i] >= tile.positions.size()) {
            invalid("index " + std::to_string(i) + " is " + std::to_string(tile.indices[i]) +
                    ", beyond the last vertex " + std::to_string(tile.positions.size() - 1));
        }
    }
}

void validateExtensions(const QuantizedMeshInput& tile) {
    if (!tile.normals.empty() && tile.normals.size() != tile.positions.size()) {
        invalid(std::to_string(tile.normals.size()) + " normals for " +
                std::to_string(tile.positions.size()) + " vertices");
    }
    for (std::size_t i = 0; i < tile.normals.size(); ++i) {
        const glm::vec3& n = tile.normals[i];
        const float length = glm::length(n);
        if (!std::isfinite(length) || !(length > 0.0f)) {
            invalid("normal " + std::to_string(i) + " is zero or not finite");
        }
    }
    const std::size_t mask = tile.waterMask.size();
    if (mask != 0 && mask != 1 && mask != kWaterMaskBytes) {
        invalid("water mask of " + std::to_string(mask) + " bytes; it takes 1 or 65536");
    }
    if (!tile.metadataJson.empty()) {
        const nlohmann::json doc = nlohmann::json::parse(tile.metadataJson, nullptr, false);
        if (doc.is_discarded() || !doc.is_object()) {
            invalid("metadata is not a JSON object");
        }
        if (tile.metadataJson.size() > std::numeric_limits<std::uint32_t>::max() - 4) {
            invalid("metadata longer than 4 GiB");
        }
    }
}

// Little-endian output, whatever the host.
class ByteWriter {
public:
    void u8(std::uint8_t v) { m_bytes.push_back(v); }
    void u16(std::uint16_t v) { little(v, 2); }
    void u32(std::uint32_t v) { little(v, 4); }
    void f32(float v) { little(std::bit_cast<std::uint32_t>(v), 4); }
    void f64(double v) { little(std::bit_cast<std::uint64_t>(v), 8); }
    void vec(const glm::dvec3& v) {
        f64(v.x);
        f64(v.y);
        f64(v.z);
    }
    void index(std::uint32_t v, bool wide) { wide ? u32(v) : u16(static_cast<std::uint16_t>(v)); }
    void bytes(std::span<const std::uint8_t> data) {
        m_bytes.insert(m_bytes.end(), data.begin(), data.end());
    }
    void alignTo(std::size_t alignment) {
        while (m_bytes.size() % alignment != 0) {
            m_bytes.push_back(0);
        }
    }
    std::vector<std::uint8_t> take() { return std::move(m_bytes); }

private:
    void little(std::uint64_t v, int count) {
        for (int i = 0; i < count; ++i) {
            m_bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
        }
    }
    std::vector<std::uint8_t> m_bytes;
};

// The header stores float heights, and the decoder interpolates between those: round the range
// outwards so that it still holds every height.
float floatAtOrBelow(double v) {
    float f = static_cast<float>(v);
    return double(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float floatAtOrAbove(double v) {
    float f = static_cast<float>(v);
    return double(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

std::uint16_t quantize(double value, double low, double high) {
    if (!(high > low)) {
        return 0;
    }
    const double t = std::clamp((value - low) / (high - low), 0.0, 1.0);
    return static_cast<std::uint16_t>(std::lround(t * kQuantizedMeshMax));
}

double dequantize(std::uint16_t q, double low, double high) {
    return low + (high - low) * (double(q) / kQuantizedMeshMax);
}

// The old index of each new vertex: first use by the triangles, then the unused ones. The
// high-water-mark code needs every index to be at most one above the highest before it.
std::vector<std::uint32_t> firstUseOrder(std::size_t vertexCount,
                                         const std::vector<std::uint32_t>& indices) {
    constexpr std::uint32_t kUnseen = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> newIndex(vertexCount, kUnseen);
    std::vector<std::uint32_t> order;
    order.reserve(vertexCount);
    const auto visit = [&](std::uint32_t old) {
        if (newIndex[old] == kUnseen) {
            newIndex[old] = static_cast<std::uint32_t>(order.size());
            order.push_back(old);
        }
    };
    for (std::uint32_t old : indices) {
        visit(old);
    }
    for (std::size_t old = 0; old < vertexCount; ++old) {
        visit(static_cast<std::uint32_t>(old));
    }
    return order;
}

std::uint16_t zigZag(int delta) {
    const auto d = static_cast<std::uint32_t>(delta);
    return static_cast<std::uint16_t>((d << 1) ^ static_cast<std::uint32_t>(delta >> 31));
}

void writeZigZagDeltas(ByteWriter& out, const std::vector<std::uint16_t>& values) {
    int previous = 0;
    for (std::uint16_t v : values) {
        out.u16(zigZag(int(v) - previous));
        previous = v;
    }
}

// Cesium's AttributeCompression.octEncode (8 bits a component): the unit vector projected onto
// the octahedron |x| + |y| + |z| = 1, the lower half folded over the upper, x and y to 0..255.
std::array<std::uint8_t, 2> octEncode(const glm::dvec3& n) {
    const auto signNotZero = [](double v) { return v < 0.0 ? -1.0 : 1.0; };
    const auto snorm = [](double v) {
        return static_cast<std::uint8_t>(
            std::round((std::clamp(v, -1.0, 1.0) * 0.5 + 0.5) * 255.0));
    };
    const double sum = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
    double x = n.x / sum;
    double y = n.y / sum;
    if (n.z < 0.0) {
        const double foldedX = (1.0 - std::abs(y)) * signNotZero(x);
        y = (1.0 - std::abs(x)) * signNotZero(y);
        x = foldedX;
    }
    return {snorm(x), snorm(y)};
}

struct QuantizedVertices {
    std::vector<std::uint16_t> u, v, height;
};

// Each edge's vertices (new indices) in order along it: west and east from south to north,
// south and north from west to east.
std::array<std::vector<std::uint32_t>, 4> edgeLists(const QuantizedVertices& q) {
    std::array<std::vector<std::uint32_t>, 4> edges; // west, south, east, north
    for (std::uint32_t i = 0; i < q.u.size(); ++i) {
        if (q.u[i] == 0) {
            edges[0].push_back(i);
        }
        if (q.v[i] == 0) {
            edges[1].push_back(i);
        }
        if (q.u[i] == kQuantizedMeshMax) {
            edges[2].push_back(i);
        }
        if (q.v[i] == kQuantizedMeshMax) {
            edges[3].push_back(i);
        }
    }
    const auto along = [](const std::vector<std::uint16_t>& key) {
        return [&key](std::uint32_t a, std::uint32_t b) {
            return key[a] != key[b] ? key[a] < key[b] : a < b;
        };
    };
    std::sort(edges[0].begin(), edges[0].end(), along(q.v));
    std::sort(edges[1].begin(), edges[1].end(), along(q.u));
    std::sort(edges[2].begin(), edges[2].end(), along(q.v));
    std::sort(edges[3].begin(), edges[3].end(), along(q.u));
    return edges;
}

// The horizon occlusion point over the vertices as the decoder will place them. CesiumJS tests
// it against the ellipsoid shrunk by the tile's minimum height where that is negative
// (GlobeSurfaceTileProvider: isScaledSpacePointVisiblePossiblyUnderEllipsoid), so it is made in
// that ellipsoid's scaled space, as Cesium makes its own (upsampled) tiles' points; for tiles at
// or above the ellipsoid this is computeHorizonCullingPoint on WGS84 itself.
glm::dvec3 horizonOcclusionPoint(const std::vector<glm::dvec3>& ecef, const BoundingSphere& sphere,
                                 float minimumHeight, const glm::dvec3& rectangleCentre) {
    const glm::dvec3 radii = possiblyShrunkRadii(Wgs84::radii(), minimumHeight);
    if (const auto point = horizonCullingPoint(radii, sphere.center, ecef)) {
        return *point;
    }
    // A sphere centred near the ellipsoid's centre (a tile wider than a hemisphere) gives no
    // direction; the rectangle's centre does.
    const bool centred = glm::length(sphere.center) < 0.1 * Wgs84::kSemiMinorAxis;
    const glm::dvec3 toward = centred ? rectangleCentre : sphere.center;
    return glm::normalize(toward / radii) * kFarHorizonDistance;
}

void writeExtension(ByteWriter& out, std::uint8_t id, std::span<const std::uint8_t> data) {
    out.u8(id);
    out.u32(static_cast<std::uint32_t>(data.size()));
    out.bytes(data);
}

} // namespace

std::vector<std::string_view> quantizedMeshExtensions(const QuantizedMeshInput& tile) {
    std::vector<std::string_view> names;
    if (!tile.normals.empty()) {
        names.push_back(kQuantizedMeshNormalsExtension);
    }
    if (!tile.waterMask.empty()) {
        names.push_back(kQuantizedMeshWaterMaskExtension);
    }
    if (!tile.metadataJson.empty()) {
        names.push_back(kQuantizedMeshMetadataExtension);
    }
    return names;
}

std::vector<std::uint8_t> encodeQuantizedMesh(const QuantizedMeshInput& tile) {
    validateRectangle(tile);
    validatePositions(tile);
    validateIndices(tile);
    validateExtensions(tile);

    const std::size_t vertexCount = tile.positions.size();
    const std::vector<std::uint32_t> order = firstUseOrder(vertexCount, tile.indices);
    std::vector<std::uint32_t> newIndex(vertexCount);
    for (std::uint32_t i = 0; i < vertexCount; ++i) {
        newIndex[order[i]] = i;
    }

    double lowest = tile.positions[0].z;
    double highest = lowest;
    for (const glm::dvec3& p : tile.positions) {
        lowest = std::min(lowest, p.z);
        highest = std::max(highest, p.z);
    }
    const float minimumHeight = floatAtOrBelow(lowest);
    const float maximumHeight = floatAtOrAbove(highest);

    QuantizedVertices q;
    std::vector<glm::dvec3> ecef;
    q.u.reserve(vertexCount);
    q.v.reserve(vertexCount);
    q.height.reserve(vertexCount);
    ecef.reserve(vertexCount);
    for (std::uint32_t old : order) {
        const glm::dvec3& p = tile.positions[old];
        q.u.push_back(quantize(p.x, tile.west, tile.east));
        q.v.push_back(quantize(p.y, tile.south, tile.north));
        q.height.push_back(quantize(p.z, minimumHeight, maximumHeight));
        // The culling volumes hold the vertices where the decoder puts them: up to half a
        // quantization step (300 m at level 0) from the input.
        ecef.push_back(geodeticToEcef(dequantize(q.u.back(), tile.west, tile.east),
                                      dequantize(q.v.back(), tile.south, tile.north),
                                      dequantize(q.height.back(), minimumHeight, maximumHeight)));
    }

    // The centre, the origin viewers place the tile's vertices relative to: the rectangle's
    // centre at the middle of the height range (any point near the tile would do).
    const glm::dvec3 centre =
        geodeticToEcef((tile.west + tile.east) * 0.5, (tile.south + tile.north) * 0.5,
                       (double(minimumHeight) + double(maximumHeight)) * 0.5);
    const BoundingSphere sphere = boundingSphereFromPoints(ecef);

    ByteWriter out;
    out.vec(centre);
    out.f32(minimumHeight);
    out.f32(maximumHeight);
    out.vec(sphere.center);
    out.f64(sphere.radius);
    out.vec(horizonOcclusionPoint(ecef, sphere, minimumHeight, centre));

    out.u32(static_cast<std::uint32_t>(vertexCount));
    writeZigZagDeltas(out, q.u);
    writeZigZagDeltas(out, q.v);
    writeZigZagDeltas(out, q.height);

    const bool wide = vertexCount > kMaxVerticesFor16BitIndices;
    out.alignTo(wide ? 4 : 2);
    out.u32(static_cast<std::uint32_t>(tile.indices.size() / 3));
    // High-water-mark codes. Decoders keep the running highest index in the index width (CesiumJS
    // and the HERE decoder decode in place in a Uint16Array, cesium-native in the encoded type),
    // so for 16-bit indices it is kept modulo 2^16 here too. That changes a code only at exactly
    // 65536 vertices, where highest reaches 65536: a later reference to vertex 0 is then code 0.
    const std::uint32_t mask = wide ? 0xffffffffu : 0xffffu;
    std::uint32_t highestSoFar = 0;
    for (std::uint32_t old : tile.indices) {
        const std::uint32_t code = (highestSoFar - newIndex[old]) & mask;
        out.index(code, wide);
        if (code == 0) {
            highestSoFar = (highestSoFar + 1) & mask;
        }
    }
    for (const std::vector<std::uint32_t>& edge : edgeLists(q)) {
        out.u32(static_cast<std::uint32_t>(edge.size()));
        for (std::uint32_t index : edge) {
            out.index(index, wide);
        }
    }

    if (!tile.normals.empty()) {
        std::vector<std::uint8_t> oct;
        oct.reserve(vertexCount * 2);
        for (std::uint32_t old : order) {
            const glm::dvec3& p = tile.positions[old];
            const glm::dvec3 normal =
                eastNorthUpToEcef(p.x, p.y) * glm::normalize(glm::dvec3(tile.normals[old]));
            const std::array<std::uint8_t, 2> xy = octEncode(normal);
            oct.insert(oct.end(), xy.begin(), xy.end());
        }
        writeExtension(out, kNormalsId, oct);
    }
    if (!tile.waterMask.empty()) {
        writeExtension(out, kWaterMaskId, tile.waterMask);
    }
    if (!tile.metadataJson.empty()) {
        const std::uint32_t length = static_cast<std::uint32_t>(tile.metadataJson.size());
        out.u8(kMetadataId);
        out.u32(4 + length);
        out.u32(length);
        out.bytes({reinterpret_cast<const std::uint8_t*>(tile.metadataJson.data()), length});
    }
    return out.take();
}

} // namespace terrain::detail
