#pragma once

// EXT_meshopt_compression encoding of the export's bufferViews: meshoptimizer's vertex codec for
// vertex streams ("ATTRIBUTES" mode, the bytes as they are, no filter) and its index codec for
// triangle lists ("TRIANGLES" mode). Decoding gives the very bytes that were encoded, except
// that the index codec may rotate a triangle's three indices (winding kept).

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace terrain::detail {

// The bufferView of an EXT_meshopt_compression stream: `encodedLength` bytes at `encodedOffset`
// in the real buffer (0) decode to `count` elements of `stride` bytes at `fallbackOffset` in the
// fallback buffer (1), which has no data. `indices`: a triangle list (TRIANGLES mode, element
// array target, no byteStride); else vertex attributes (ATTRIBUTES mode).
nlohmann::json meshoptBufferView(std::size_t encodedOffset, std::size_t encodedLength,
                                 std::size_t fallbackOffset, std::size_t count, std::size_t stride,
                                 bool indices);

// Bytes such a view takes in the fallback buffer: count * stride, 4-byte aligned.
inline std::size_t meshoptFallbackBytes(std::size_t count, std::size_t stride) {
    return (count * stride + 3) & ~std::size_t(3);
}

// Selects the index codec version EXT_meshopt_compression specifies (1, header byte 0xe1).
// meshoptimizer keeps it as global state: call before encoding threads start.
void setMeshoptIndexVersion();

// `bytes` holds `count` vertices of `stride` bytes (a multiple of 4, as the extension requires).
std::vector<std::uint8_t> encodeMeshoptVertices(const std::vector<std::uint8_t>& bytes,
                                                std::size_t count, std::size_t stride);
// The same into `out` (resized; its capacity is reused from call to call).
void encodeMeshoptVertices(const std::vector<std::uint8_t>& bytes, std::size_t count,
                           std::size_t stride, std::vector<std::uint8_t>& out);

// `bytes` holds `indexCount` indices of `indexSize` (2 or 4) bytes, a triangle list over
// `vertexCount` vertices.
std::vector<std::uint8_t> encodeMeshoptTriangles(const std::vector<std::uint8_t>& bytes,
                                                 std::size_t indexCount, std::size_t indexSize,
                                                 std::size_t vertexCount);
// The same into `out`, with `indices` as the encoder's 32-bit copy (both resized and reused).
void encodeMeshoptTriangles(const std::vector<std::uint8_t>& bytes, std::size_t indexCount,
                            std::size_t indexSize, std::size_t vertexCount,
                            std::vector<std::uint8_t>& out, std::vector<unsigned int>& indices);

} // namespace terrain::detail
