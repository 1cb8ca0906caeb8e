// quantized-mesh-1.0 tiles: read back by a decoder of the test's own, written from the spec
// (github.com/CesiumGS/quantized-mesh) and CesiumJS's reader, then compared with the input:
// positions, triangles, edges, extensions, the header's culling volumes, and the bad inputs.
#include <terrain/Error.hpp>

#include "export/Ellipsoid.hpp"
#include "export/QuantizedMesh.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace terrain {
namespace {

using detail::QuantizedMeshInput;

constexpr int kMax = 32767;
constexpr double kPi = 3.14159265358979323846;

// ---- A decoder of the test's own --------------------------------------------------------------

static_assert(std::endian::native == std::endian::little, "the reader below assumes it");

class Reader {
public:
    explicit Reader(std::span<const std::uint8_t> bytes)
        : m_bytes(bytes) {}
    template <typename T>
    T read() {
        T value;
        need(sizeof(T));
        std::memcpy(&value, m_bytes.data() + m_pos, sizeof(T));
        m_pos += sizeof(T);
        return value;
    }
    std::vector<std::uint8_t> bytes(std::size_t count) {
        need(count);
        std::vector<std::uint8_t> out(m_bytes.begin() + long(m_pos),
                                      m_bytes.begin() + long(m_pos + count));
        m_pos += count;
        return out;
    }
    std::size_t pos() const { return m_pos; }
    void skip(std::size_t count) {
        need(count);
        m_pos += count;
    }
    bool atEnd() const { return m_pos == m_bytes.size(); }

private:
    void need(std::size_t count) const {
        if (m_pos + count > m_bytes.size()) {
            throw std::runtime_error("tile truncated at byte " + std::to_string(m_pos));
        }
    }
    std::span<const std::uint8_t> m_bytes;
    std::size_t m_pos = 0;
};

struct Decoded {
    glm::dvec3 center{};
    float minimumHeight = 0, maximumHeight = 0;
    glm::dvec3 sphereCenter{};
    double sphereRadius = 0;
    glm::dvec3 horizon{};
    std::vector<std::uint16_t> u, v, height;
    bool wide = false;
    std::size_t triangleCountAt = 0; // byte offset of the triangle count
    std::size_t padding = 0;         // bytes skipped before it
    std::vector<std::uint32_t> indices;
    std::vector<std::uint32_t> codes;                // the high-water-mark codes as stored
    std::array<std::vector<std::uint32_t>, 4> edges; // west, south, east, north
    std::vector<std::pair<std::uint8_t, std::vector<std::uint8_t>>> extensions;

    std::size_t vertexCount() const { return u.size(); }
    // (longitude, latitude, height) as CesiumJS places the vertex: linear in u, v and height.
    glm::dvec3 position(const QuantizedMeshInput& tile, std::size_t i) const {
        return {tile.west + (tile.east - tile.west) * (u[i] / double(kMax)),
                tile.south + (tile.north - tile.south) * (v[i] / double(kMax)),
                minimumHeight +
                    (double(maximumHeight) - minimumHeight) * (height[i] / double(kMax))};
    }
    const std::vector<std::uint8_t>* extension(std::uint8_t id) const {
        for (const auto& [extensionId, data] : extensions) {
            if (extensionId == id) {
                return &data;
            }
        }
        return nullptr;
    }
};

std::vector<std::uint16_t> zigZagDecode(Reader& in, std::size_t count) {
    std::vector<std::uint16_t> out(count);
    int value = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const int code = in.read<std::uint16_t>();
        value += (code >> 1) ^ (-(code & 1));
        if (value < 0 || value > kMax) {
            throw std::runtime_error("zig-zag value out of 0..32767 at vertex " +
                                     std::to_string(i));
        }
        out[i] = std::uint16_t(value);
    }
    return out;
}

std::uint32_t readIndex(Reader& in, bool wide) {
    return wide ? in.read<std::uint32_t>() : in.read<std::uint16_t>();
}

Decoded decode(const std::vector<std::uint8_t>& bytes) {
    Reader in(bytes);
    Decoded t;
    const auto vec = [&] {
        const double x = in.read<double>();
        const double y = in.read<double>();
        return glm::dvec3(x, y, in.read<double>());
    };
    t.center = vec();
    t.minimumHeight = in.read<float>();
    t.maximumHeight = in.read<float>();
    t.sphereCenter = vec();
    t.sphereRadius = in.read<double>();
    t.horizon = vec();
    const std::uint32_t vertexCount = in.read<std::uint32_t>();
    t.u = zigZagDecode(in, vertexCount);
    t.v = zigZagDecode(in, vertexCount);
    t.height = zigZagDecode(in, vertexCount);

    t.wide = vertexCount > 65536;
    const std::size_t align = t.wide ? 4 : 2;
    t.padding = (align - in.pos() % align) % align;
    in.skip(t.padding);
    t.triangleCountAt = in.pos();
    const std::uint32_t triangleCount = in.read<std::uint32_t>();
    // As CesiumJS: decoded in place in an array of the index width, so modulo 2^16 or 2^32.
    const std::uint64_t mask = t.wide ? 0xffffffffu : 0xffffu;
    std::uint64_t highest = 0;
    for (std::size_t i = 0; i < std::size_t(triangleCount) * 3; ++i) {
        const std::uint32_t code = readIndex(in, t.wide);
        const auto index = std::uint32_t((highest - code) & mask);
        if (index >= vertexCount) {
            throw std::runtime_error("index " + std::to_string(i) + " decodes out of range");
        }
        t.codes.push_back(code);
        t.indices.push_back(index);
        if (code == 0) {
            ++highest;
        }
    }
    for (std::vector<std::uint32_t>& edge : t.edges) {
        const std::uint32_t count = in.read<std::uint32_t>();
        for (std::uint32_t i = 0; i < count; ++i) {
            edge.push_back(readIndex(in, t.wide));
            if (edge.back() >= vertexCount) {
                throw std::runtime_error("edge index out of range");
            }
        }
    }
    while (!in.atEnd()) {
        const auto id = in.read<std::uint8_t>();
        const auto length = in.read<std::uint32_t>();
        t.extensions.emplace_back(id, in.bytes(length));
    }
    return t;
}

// CesiumJS's AttributeCompression.octDecode (range 255).
glm::dvec3 octDecode(std::uint8_t xByte, std::uint8_t yByte) {
    const auto signNotZero = [](double v) { return v < 0.0 ? -1.0 : 1.0; };
    glm::dvec3 n{xByte / 255.0 * 2.0 - 1.0, yByte / 255.0 * 2.0 - 1.0, 0.0};
    n.z = 1.0 - (std::abs(n.x) + std::abs(n.y));
    if (n.z < 0.0) {
        const double oldX = n.x;
        n.x = (1.0 - std::abs(n.y)) * signNotZero(oldX);
        n.y = (1.0 - std::abs(oldX)) * signNotZero(n.y);
    }
    return glm::normalize(n);
}

// ---- Inputs ------------------------------------------------------------------------------------

// A columns x rows grid over the rectangle, two counter-clockwise triangles a cell, heights from
// a smooth hill, the vertices stored in a shuffled order so that the encoder must renumber.
QuantizedMeshInput grid(double west, double south, double east, double north, int columns, int rows,
                        double baseHeight = 100.0, double relief = 800.0) {
    QuantizedMeshInput tile;
    tile.west = west;
    tile.south = south;
    tile.east = east;
    tile.north = north;
    const std::size_t count = std::size_t(columns) * std::size_t(rows);
    std::vector<std::uint32_t> slot(count);
    for (std::uint32_t i = 0; i < count; ++i) {
        slot[i] = i;
    }
    std::shuffle(slot.begin(), slot.end(), std::mt19937(7));
    tile.positions.resize(count);
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < columns; ++c) {
            // The last column and row are exactly on the east and north edges.
            const double s = c == columns - 1 ? 1.0 : double(c) / (columns - 1);
            const double t = r == rows - 1 ? 1.0 : double(r) / (rows - 1);
            const double h = baseHeight + relief * std::sin(3.0 * s) * std::cos(2.0 * t);
            tile.positions[slot[std::size_t(r) * columns + c]] = {
                c == columns - 1 ? east : west + (east - west) * s,
                r == rows - 1 ? north : south + (north - south) * t, h};
        }
    }
    const auto at = [&](int c, int r) { return slot[std::size_t(r) * columns + c]; };
    for (int r = 0; r + 1 < rows; ++r) {
        for (int c = 0; c + 1 < columns; ++c) {
            tile.indices.insert(tile.indices.end(), {at(c, r), at(c + 1, r), at(c + 1, r + 1)});
            tile.indices.insert(tile.indices.end(), {at(c, r), at(c + 1, r + 1), at(c, r + 1)});
        }
    }
    return tile;
}

// The tile's u, v of an input vertex, quantized by the test.
std::pair<int, int> quantizedUv(const QuantizedMeshInput& tile, const glm::dvec3& p) {
    return {int(std::lround((p.x - tile.west) / (tile.east - tile.west) * kMax)),
            int(std::lround((p.y - tile.south) / (tile.north - tile.south) * kMax))};
}

// For each decoded vertex, the input vertex at the same (u, v); the grids above have distinct ones.
std::vector<std::uint32_t> matchInput(const QuantizedMeshInput& tile, const Decoded& d) {
    std::map<std::pair<int, int>, std::uint32_t> byUv;
    for (std::uint32_t i = 0; i < tile.positions.size(); ++i) {
        const bool fresh = byUv.emplace(quantizedUv(tile, tile.positions[i]), i).second;
        EXPECT_TRUE(fresh) << "test grid has two vertices at one (u, v)";
    }
    std::vector<std::uint32_t> input(d.vertexCount());
    for (std::size_t i = 0; i < d.vertexCount(); ++i) {
        const auto found = byUv.find({d.u[i], d.v[i]});
        if (found == byUv.end()) {
            ADD_FAILURE() << "decoded vertex " << i << " matches no input vertex";
            continue;
        }
        input[i] = found->second;
    }
    return input;
}

// A triangle as a rotation starting with its smallest index, which keeps its winding.
std::array<std::uint32_t, 3> canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (b < a && b < c) {
        return {b, c, a};
    }
    if (c < a && c < b) {
        return {c, a, b};
    }
    return {a, b, c};
}

std::multiset<std::array<std::uint32_t, 3>> triangles(const std::vector<std::uint32_t>& indices,
                                                      const std::vector<std::uint32_t>* map) {
    std::multiset<std::array<std::uint32_t, 3>> out;
    const auto m = [&](std::uint32_t i) { return map ? (*map)[i] : i; };
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        out.insert(canonical(m(indices[i]), m(indices[i + 1]), m(indices[i + 2])));
    }
    return out;
}

void expectRoundTrip(const QuantizedMeshInput& tile, const Decoded& d) {
    ASSERT_EQ(d.vertexCount(), tile.positions.size());
    const std::vector<std::uint32_t> input = matchInput(tile, d);
    const double lonStep = (tile.east - tile.west) / kMax;
    const double latStep = (tile.north - tile.south) / kMax;
    const double heightStep = (double(d.maximumHeight) - d.minimumHeight) / kMax;
    for (std::size_t i = 0; i < d.vertexCount(); ++i) {
        const glm::dvec3 got = d.position(tile, i);
        const glm::dvec3 want = tile.positions[input[i]];
        ASSERT_LE(std::abs(got.x - want.x), 0.5 * lonStep * (1 + 1e-9)) << "vertex " << i;
        ASSERT_LE(std::abs(got.y - want.y), 0.5 * latStep * (1 + 1e-9)) << "vertex " << i;
        ASSERT_LE(std::abs(got.z - want.z), 0.5 * heightStep * (1 + 1e-6) + 1e-9) << "vertex " << i;
    }
    EXPECT_EQ(triangles(d.indices, &input), triangles(tile.indices, nullptr));
}

// ---- Round trips -------------------------------------------------------------------------------

TEST(QuantizedMeshTest, PositionsAndTrianglesRoundTrip) {
    const QuantizedMeshInput tile = grid(10.0, 45.0, 10.703125, 45.703125, 37, 29);
    const std::vector<std::uint8_t> bytes = detail::encodeQuantizedMesh(tile);
    const Decoded d = decode(bytes);
    expectRoundTrip(tile, d);
    EXPECT_FALSE(d.wide);
    EXPECT_TRUE(d.extensions.empty());
    // The header's height range is the vertices' own, within float rounding.
    double lowest = 1e9, highest = -1e9;
    for (const glm::dvec3& p : tile.positions) {
        lowest = std::min(lowest, p.z);
        highest = std::max(highest, p.z);
        EXPECT_LE(d.minimumHeight, p.z);
        EXPECT_GE(d.maximumHeight, p.z);
    }
    EXPECT_NEAR(d.minimumHeight, lowest, 1e-4);
    EXPECT_NEAR(d.maximumHeight, highest, 1e-4);
    // The centre: the rectangle's, at the middle of the height range.
    const glm::dvec3 centre = detail::geodeticToEcef(
        10.3515625, 45.3515625, (double(d.minimumHeight) + d.maximumHeight) / 2);
    EXPECT_LT(glm::length(d.center - centre), 1e-6);
}

TEST(QuantizedMeshTest, VerticesAreNumberedByFirstUse) {
    QuantizedMeshInput tile = grid(-3.0, -2.0, -2.0, -1.0, 9, 7);
    tile.positions.push_back({-2.5, -2.0, 50.0}); // used by no triangle, on the south edge
    const Decoded d = decode(detail::encodeQuantizedMesh(tile));
    std::uint32_t next = 0;
    for (std::uint32_t index : d.indices) {
        ASSERT_LE(index, next) << "an index skips ahead of the high-water mark";
        if (index == next) {
            ++next;
        }
    }
    EXPECT_EQ(next, tile.positions.size() - 1); // all but the unused vertex, which comes last
    EXPECT_EQ(d.u.back(), kMax / 2 + 1);
    EXPECT_EQ(d.v.back(), 0);
    const auto& south = d.edges[1];
    EXPECT_NE(std::find(south.begin(), south.end(), d.vertexCount() - 1), south.end());
    // Codes are small: a grid's triangles reach back at most about a row.
    EXPECT_LE(*std::max_element(d.codes.begin(), d.codes.end()), 40u);
}

TEST(QuantizedMeshTest, EdgesListExactlyTheBorderVertices) {
    QuantizedMeshInput tile = grid(100.0, 20.0, 101.0, 21.0, 17, 13);
    // A vertex a hair inside the west edge quantizes onto it, so it is a west edge vertex too; one
    // just outside the north edge (within the tolerance for rounding) likewise. Neither is used.
    tile.positions.push_back({100.0 + 1e-7, 20.52, 10.0});
    tile.positions.push_back({100.53, 21.0 + 1e-8, 10.0});
    const Decoded d = decode(detail::encodeQuantizedMesh(tile));
    const std::array<std::pair<bool, int>, 4> sides{
        {{true, 0}, {false, 0}, {true, kMax}, {false, kMax}}};
    for (std::size_t e = 0; e < 4; ++e) {
        std::set<std::uint32_t> want;
        for (std::uint32_t i = 0; i < d.vertexCount(); ++i) {
            if ((sides[e].first ? d.u[i] : d.v[i]) == sides[e].second) {
                want.insert(i);
            }
        }
        const std::vector<std::uint32_t>& got = d.edges[e];
        EXPECT_EQ(std::set<std::uint32_t>(got.begin(), got.end()), want) << "edge " << e;
        EXPECT_EQ(got.size(), want.size()) << "edge " << e << " lists a vertex twice";
        // In order along the edge: by v on west and east, by u on south and north.
        for (std::size_t k = 1; k < got.size(); ++k) {
            const auto& along = sides[e].first ? d.v : d.u;
            EXPECT_LT(along[got[k - 1]], along[got[k]]) << "edge " << e;
        }
    }
    // The grid's own border counts, with the corners on two edges each.
    EXPECT_EQ(d.edges[0].size(), 13u + 1);
    EXPECT_EQ(d.edges[1].size(), 17u);
    EXPECT_EQ(d.edges[2].size(), 13u);
    EXPECT_EQ(d.edges[3].size(), 17u + 1);
}

TEST(QuantizedMeshTest, MoreThan65536VerticesUse32BitIndicesAfterPadding) {
    // 257 x 257 = 66049 vertices: an odd count, so the vertex data ends 2 bytes off a multiple of
    // 4 and the spec's padding is needed.
    const QuantizedMeshInput tile = grid(-180.0, -90.0, 0.0, 90.0, 257, 257, 0.0, 5000.0);
    const std::vector<std::uint8_t> bytes = detail::encodeQuantizedMesh(tile);
    const Decoded d = decode(bytes);
    EXPECT_TRUE(d.wide);
    EXPECT_EQ(d.padding, 2u);
    EXPECT_EQ(d.triangleCountAt % 4, 0u);
    expectRoundTrip(tile, d);
    const std::size_t edgeBytes = 16 + 4 * (4 * 257);
    EXPECT_EQ(bytes.size(), 88 + 4 + 6 * 66049 + 2 + 4 + 4 * tile.indices.size() + edgeBytes);
}

TEST(QuantizedMeshTest, Exactly65536VerticesKeep16BitIndices) {
    QuantizedMeshInput tile = grid(0.0, 0.0, 1.0, 1.0, 256, 256);
    // After all 65536 vertices are in use, the highest index is 65536: a reference to vertex 0
    // then only fits 16 bits modulo 2^16, the way CesiumJS decodes it.
    tile.indices.insert(tile.indices.end(), tile.indices.begin(), tile.indices.begin() + 3);
    const std::vector<std::uint8_t> bytes = detail::encodeQuantizedMesh(tile);
    const Decoded d = decode(bytes);
    EXPECT_FALSE(d.wide);
    EXPECT_EQ(d.indices[d.indices.size() - 3], 0u);
    expectRoundTrip(tile, d);
}

// ---- Extensions --------------------------------------------------------------------------------

TEST(QuantizedMeshTest, OctNormalsDecodeWithinADegree) {
    QuantizedMeshInput tile = grid(-71.5, 42.0, -71.0, 42.5, 21, 21);
    std::mt19937 random(3);
    std::normal_distribution<float> gauss;
    for (std::size_t i = 0; i < tile.positions.size(); ++i) {
        glm::vec3 n{gauss(random), gauss(random), gauss(random)};
        if (i % 5 == 0) {
            n = {0, 0, 1}; // straight up: the ellipsoid's normal in ECEF
        }
        tile.normals.push_back(glm::normalize(n));
    }
    const Decoded d = decode(detail::encodeQuantizedMesh(tile));
    ASSERT_EQ(d.extensions.size(), 1u);
    ASSERT_EQ(d.extensions[0].first, 1);
    const std::vector<std::uint8_t>& oct = d.extensions[0].second;
    ASSERT_EQ(oct.size(), 2 * tile.positions.size());
    const std::vector<std::uint32_t> input = matchInput(tile, d);
    double worst = 0.0;
    for (std::size_t i = 0; i < d.vertexCount(); ++i) {
        const glm::dvec3& p = tile.positions[input[i]];
        const glm::dvec3 ecef = octDecode(oct[2 * i], oct[2 * i + 1]);
        const glm::dvec3 enu = glm::transpose(detail::eastNorthUpToEcef(p.x, p.y)) * ecef;
        const double cosine =
            std::clamp(glm::dot(enu, glm::dvec3(tile.normals[input[i]])), -1.0, 1.0);
        worst = std::max(worst, std::acos(cosine) * 180.0 / kPi);
        if (input[i] % 5 == 0) {
            const glm::dvec3 up = detail::geodeticSurfaceNormal(p.x, p.y);
            EXPECT_GT(glm::dot(ecef, up), std::cos(1.0 * kPi / 180.0));
        }
    }
    EXPECT_LT(worst, 1.0);  // Cesium's 8-bit coding errs by up to 0.95 degrees
    EXPECT_GT(worst, 0.01); // 8-bit oct coding loses something: the normals were encoded
}

TEST(QuantizedMeshTest, WaterMaskBothForms) {
    QuantizedMeshInput tile = grid(5.0, 50.0, 5.5, 50.5, 5, 5);
    tile.waterMask = {255};
    Decoded d = decode(detail::encodeQuantizedMesh(tile));
    ASSERT_EQ(d.extensions.size(), 1u);
    EXPECT_EQ(d.extensions[0].first, 2);
    EXPECT_EQ(d.extensions[0].second, tile.waterMask);

    tile.waterMask.resize(256 * 256);
    for (std::size_t i = 0; i < tile.waterMask.size(); ++i) {
        tile.waterMask[i] = std::uint8_t((i / 256) < 100 ? 0 : (i * 7) % 256); // north rows land
    }
    d = decode(detail::encodeQuantizedMesh(tile));
    ASSERT_EQ(d.extensions.size(), 1u);
    EXPECT_EQ(d.extensions[0].first, 2);
    EXPECT_EQ(d.extensions[0].second, tile.waterMask);
}

TEST(QuantizedMeshTest, MetadataJsonIntact) {
    QuantizedMeshInput tile = grid(5.0, 50.0, 5.5, 50.5, 5, 5);
    tile.metadataJson = R"({"available":[[{"startX":0,"startY":0,"endX":1,"endY":1}]],"name":"Z)"
                        "\xc3\xbc" // u with diaeresis in UTF-8: bytes beyond ASCII pass unchanged
                        R"(rich"})";
    const Decoded d = decode(detail::encodeQuantizedMesh(tile));
    ASSERT_EQ(d.extensions.size(), 1u);
    EXPECT_EQ(d.extensions[0].first, 4);
    const std::vector<std::uint8_t>& data = d.extensions[0].second;
    ASSERT_GE(data.size(), 4u);
    std::uint32_t length;
    std::memcpy(&length, data.data(), 4);
    EXPECT_EQ(length, tile.metadataJson.size());
    EXPECT_EQ(data.size(), 4 + std::size_t(length));
    EXPECT_EQ(std::string(data.begin() + 4, data.end()), tile.metadataJson);
}

TEST(QuantizedMeshTest, AllExtensionsInIdOrderAndNamedForLayerJson) {
    QuantizedMeshInput tile = grid(5.0, 50.0, 5.5, 50.5, 6, 4);
    EXPECT_TRUE(detail::quantizedMeshExtensions(tile).empty());
    tile.normals.assign(tile.positions.size(), glm::vec3(0, 0, 1));
    tile.waterMask = {0};
    tile.metadataJson = "{}";
    const Decoded d = decode(detail::encodeQuantizedMesh(tile));
    ASSERT_EQ(d.extensions.size(), 3u);
    EXPECT_EQ(d.extensions[0].first, 1);
    EXPECT_EQ(d.extensions[0].second.size(), 2 * tile.positions.size());
    EXPECT_EQ(d.extensions[1].first, 2);
    EXPECT_EQ(d.extensions[1].second.size(), 1u);
    EXPECT_EQ(d.extensions[2].first, 4);
    EXPECT_EQ(d.extensions[2].second.size(), 4u + 2u);
    const std::vector<std::string_view> names = detail::quantizedMeshExtensions(tile);
    EXPECT_EQ(names, (std::vector<std::string_view>{"octvertexnormals", "watermask", "metadata"}));
}

// ---- The header's culling volumes --------------------------------------------------------------

std::vector<glm::dvec3> decodedEcef(const QuantizedMeshInput& tile, const Decoded& d) {
    std::vector<glm::dvec3> out;
    for (std::size_t i = 0; i < d.vertexCount(); ++i) {
        const glm::dvec3 p = d.position(tile, i);
        out.push_back(detail::geodeticToEcef(p.x, p.y, p.z));
    }
    return out;
}

void expectSphereHoldsVertices(const QuantizedMeshInput& tile, const Decoded& d) {
    const std::vector<glm::dvec3> ecef = decodedEcef(tile, d);
    glm::dvec3 lo = ecef[0], hi = ecef[0];
    for (const glm::dvec3& p : ecef) {
        EXPECT_LE(glm::length(p - d.sphereCenter), d.sphereRadius * (1 + 1e-12) + 1e-6);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // No larger than the box's sphere (Cesium keeps the smaller of it and Ritter's), and no
    // smaller than half the box's diagonal allows.
    double naive = 0.0;
    for (const glm::dvec3& p : ecef) {
        naive = std::max(naive, glm::length(p - (lo + hi) * 0.5));
    }
    EXPECT_LE(d.sphereRadius, naive * (1 + 1e-12));
    const glm::dvec3 box = hi - lo;
    EXPECT_GE(d.sphereRadius, 0.5 * std::max({box.x, box.y, box.z}));
}

TEST(QuantizedMeshTest, BoundingSphereHoldsEveryVertex) {
    for (const QuantizedMeshInput& tile :
         {grid(10.0, 45.0, 10.703125, 45.703125, 37, 29), grid(-180.0, -90.0, 0.0, 90.0, 33, 33),
          grid(90.0, 0.0, 135.0, 45.0, 19, 23, -400.0, 3000.0)}) {
        expectSphereHoldsVertices(tile, decode(detail::encodeQuantizedMesh(tile)));
    }
}

// CesiumJS's visibility test of a point in (possibly shrunk) ellipsoid-scaled space
// (EllipsoidalOccluder.isScaledSpacePointVisiblePossiblyUnderEllipsoid, written again here).
glm::dvec3 runtimeRadii(float minimumHeight) {
    const glm::dvec3 radii = detail::Wgs84::radii();
    return minimumHeight < 0.0f && detail::Wgs84::kSemiMinorAxis > -minimumHeight
               ? radii + double(minimumHeight)
               : radii;
}
bool scaledPointVisible(const glm::dvec3& point, const glm::dvec3& cameraScaled) {
    const double vh2 = glm::dot(cameraScaled, cameraScaled) - 1.0;
    const glm::dvec3 vt = point - cameraScaled;
    const double vtDotVc = -glm::dot(vt, cameraScaled);
    const bool occluded =
        vh2 < 0.0 ? vtDotVc > 0.0 : vtDotVc > vh2 && vtDotVc * vtDotVc / glm::dot(vt, vt) > vh2;
    return !occluded;
}

struct CullingCount {
    int cameras = 0;
    int culled = 0;     // cameras below whose horizon the point is
    int wrongCulls = 0; // ... though they see a vertex
};

// The camera along the unit scaled-space `direction` just below the distance from which `point`
// comes over its horizon, if it does so between the ground and 10^4 radii.
std::optional<glm::dvec3> justCulled(const glm::dvec3& point, const glm::dvec3& direction) {
    double lo = 1.0 + 1e-7, hi = 1e4;
    if (scaledPointVisible(point, direction * lo) || !scaledPointVisible(point, direction * hi)) {
        return std::nullopt;
    }
    for (int i = 0; i < 80; ++i) {
        const double mid = std::sqrt(lo * hi);
        (scaledPointVisible(point, direction * mid) ? hi : lo) = mid;
    }
    return direction * (lo * (1.0 - 1e-9));
}

// Cameras all round the tile: at random places and heights, and just inside the edge of the
// region from which `point` is culled, where a point too near the ellipsoid culls visible ones.
CullingCount countCulling(const QuantizedMeshInput& tile, const Decoded& d,
                          const glm::dvec3& point) {
    const glm::dvec3 radii = runtimeRadii(d.minimumHeight);
    std::vector<glm::dvec3> vertices;
    for (const glm::dvec3& p : decodedEcef(tile, d)) {
        vertices.push_back(p / radii);
    }
    const double midLon = (tile.west + tile.east) / 2, midLat = (tile.south + tile.north) / 2;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    CullingCount count;
    const auto test = [&](const glm::dvec3& camera) {
        ++count.cameras;
        if (scaledPointVisible(point, camera)) {
            return;
        }
        ++count.culled;
        for (const glm::dvec3& v : vertices) {
            if (scaledPointVisible(v, camera)) {
                ++count.wrongCulls;
                return;
            }
        }
    };
    for (int i = 0; i < 2000; ++i) {
        const double bearing = unit(random) * 2 * kPi;
        const double distance = 180.0 * unit(random); // degrees of arc from the centre
        const double lat = std::clamp(midLat + distance * std::cos(bearing), -89.0, 89.0);
        const double lon = midLon + distance * std::sin(bearing) / std::cos(midLat * kPi / 180);
        const double height = std::pow(10.0, 2.0 + 6.0 * unit(random)); // 100 m .. 100000 km
        const glm::dvec3 camera = detail::geodeticToEcef(lon, lat, height) / radii;
        test(camera);
        if (const auto edge = justCulled(point, glm::normalize(camera))) {
            test(*edge);
        }
    }
    return count;
}

void expectHorizonPointHidesTile(const QuantizedMeshInput& tile) {
    const Decoded d = decode(detail::encodeQuantizedMesh(tile));
    const glm::dvec3 radii = runtimeRadii(d.minimumHeight);
    // Outside the ellipsoid, along the direction to the bounding sphere's centre (scaled space).
    EXPECT_GT(glm::length(d.horizon), 1.0);
    const glm::dvec3 toSphere = glm::normalize(d.sphereCenter / radii);
    EXPECT_LT(glm::length(glm::cross(glm::normalize(d.horizon), toSphere)), 1e-12);
    // The occluder condition for every vertex: seen from the point, it is above the horizon
    // (its direction makes an angle with the point's under the point's horizon plus its own).
    for (const glm::dvec3& p : decodedEcef(tile, d)) {
        const glm::dvec3 s = p / radii;
        const double alpha =
            std::acos(std::clamp(glm::dot(glm::normalize(s), toSphere), -1.0, 1.0));
        const double beta = std::acos(1.0 / std::max(1.0, glm::length(s)));
        const double reach = std::acos(1.0 / glm::length(d.horizon));
        EXPECT_LE(alpha + beta, reach + 1e-9);
    }
    const CullingCount count = countCulling(tile, d, d.horizon);
    EXPECT_EQ(count.wrongCulls, 0);
    EXPECT_GT(count.culled, 100);
    EXPECT_LT(count.culled, count.cameras - 100);
    // The cameras are sharp enough to catch a point nearer the ellipsoid than it may be.
    const double nearer = 1.0 + (glm::length(d.horizon) - 1.0) * 0.8;
    EXPECT_GT(countCulling(tile, d, glm::normalize(d.horizon) * nearer).wrongCulls, 0);
}

TEST(QuantizedMeshTest, HorizonOcclusionPointHidesTheTileOnlyWhenItIsHidden) {
    // Above the ellipsoid: Cesium's computeHorizonCullingPoint on WGS84.
    expectHorizonPointHidesTile(grid(10.0, 45.0, 10.703125, 45.703125, 37, 29, 3000.0, 2500.0));
    // Partly or wholly below it: CesiumJS tests these against the ellipsoid shrunk by the
    // minimum height, and a point made for WGS84 itself fails the camera checks here.
    expectHorizonPointHidesTile(grid(10.0, 45.0, 10.703125, 45.703125, 37, 29, 200.0, 2500.0));
    expectHorizonPointHidesTile(grid(90.0, 0.0, 135.0, 45.0, 19, 23, 0.0, 8000.0));
    expectHorizonPointHidesTile(grid(-60.0, -30.0, -59.0, -29.0, 17, 17, -3000.0, 400.0));
}

TEST(QuantizedMeshTest, HemisphereTileGetsAFarHorizonPoint) {
    // Level 0: no finite point hides a hemisphere; the header's lies far out towards it.
    const QuantizedMeshInput tile = grid(0.0, -90.0, 180.0, 90.0, 33, 33, 0.0, 4000.0);
    const Decoded d = decode(detail::encodeQuantizedMesh(tile));
    EXPECT_GT(glm::length(d.horizon), 1e6);
    const glm::dvec3 dir = glm::normalize(d.horizon);
    EXPECT_GT(dir.y, 0.99); // towards 90 degrees east
    // Seen from any camera 70 km above one of its vertices; hidden from the far side.
    const glm::dvec3 radii = runtimeRadii(d.minimumHeight);
    for (std::size_t i = 0; i < d.vertexCount(); i += 7) {
        const glm::dvec3 p = d.position(tile, i);
        EXPECT_TRUE(scaledPointVisible(d.horizon, detail::geodeticToEcef(p.x, p.y, 7e4) / radii));
    }
    EXPECT_FALSE(scaledPointVisible(d.horizon, detail::geodeticToEcef(-90.0, 0.0, 7e4) / radii));
}

// ---- Bad input ---------------------------------------------------------------------------------

void expectInvalid(const QuantizedMeshInput& tile, const std::string& words) {
    try {
        (void)detail::encodeQuantizedMesh(tile);
        ADD_FAILURE() << "no error for: " << words;
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidValue) << e.what();
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}

TEST(QuantizedMeshTest, BadInputIsRefused) {
    const QuantizedMeshInput good = grid(5.0, 50.0, 5.5, 50.5, 5, 5);
    ASSERT_NO_THROW((void)detail::encodeQuantizedMesh(good));

    QuantizedMeshInput t = good;
    t.positions[3].x = 5.5 + 1e-4;
    expectInvalid(t, "vertex 3 (5.5001, ");
    t = good;
    t.positions[4].y = 49.99;
    expectInvalid(t, "outside the rectangle");
    t = good;
    t.positions[2].z = std::nan("");
    expectInvalid(t, "vertex 2");
    t = good;
    t.indices[7] = std::uint32_t(t.positions.size());
    expectInvalid(t, "index 7 is 25");
    t = good;
    t.indices.pop_back();
    expectInvalid(t, "not a multiple of 3");
    t = good;
    t.normals.assign(t.positions.size() - 1, glm::vec3(0, 0, 1));
    expectInvalid(t, "24 normals for 25 vertices");
    t = good;
    t.normals.assign(t.positions.size(), glm::vec3(0, 0, 1));
    t.normals[6] = glm::vec3(0);
    expectInvalid(t, "normal 6");
    t = good;
    t.waterMask.assign(2, 0);
    expectInvalid(t, "water mask of 2 bytes");
    t.waterMask.assign(256 * 256 + 1, 0);
    expectInvalid(t, "water mask of 65537 bytes");
    t = good;
    t.metadataJson = "[1, 2]";
    expectInvalid(t, "metadata");
    t.metadataJson = "{\"a\": ";
    expectInvalid(t, "metadata");
    t = good;
    t.positions.clear();
    t.indices.clear();
    expectInvalid(t, "no vertices");
    t = good;
    t.east = t.west;
    expectInvalid(t, "rectangle");
    t = good;
    t.north = 91.0;
    expectInvalid(t, "rectangle");
}

} // namespace
} // namespace terrain
