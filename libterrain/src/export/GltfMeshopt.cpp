#include "export/GltfMeshopt.hpp"

#include <terrain/Error.hpp>

#include <meshoptimizer.h>

#include <cstring>
#include <string>

namespace terrain::detail {

nlohmann::json meshoptBufferView(std::size_t encodedOffset, std::size_t encodedLength,
                                 std::size_t fallbackOffset, std::size_t count, std::size_t stride,
                                 bool indices) {
    constexpr int kArrayBuffer = 34962;
    constexpr int kElementArrayBuffer = 34963;
    nlohmann::json view = {{"buffer", 1},
                           {"byteOffset", fallbackOffset},
                           {"byteLength", count * stride},
                           {"target", indices ? kElementArrayBuffer : kArrayBuffer},
                           {"extensions",
                            {{"EXT_meshopt_compression",
                              {{"buffer", 0},
                               {"byteOffset", encodedOffset},
                               {"byteLength", encodedLength},
                               {"byteStride", stride},
                               {"count", count},
                               {"mode", indices ? "TRIANGLES" : "ATTRIBUTES"}}}}}};
    if (!indices) {
        view["byteStride"] = stride; // index views must not have one
    }
    return view;
}

void setMeshoptIndexVersion() {
    meshopt_encodeIndexVersion(1);
}

void encodeMeshoptVertices(const std::vector<std::uint8_t>& bytes, std::size_t count,
                           std::size_t stride, std::vector<std::uint8_t>& out) {
    if (stride % 4 != 0 || bytes.size() < count * stride) {
        throw Error(ErrorCode::LimitExceeded, "glTF export: meshopt vertex stream of " +
                                                  std::to_string(bytes.size()) +
                                                  " bytes does not hold " + std::to_string(count) +
                                                  " vertices of stride " + std::to_string(stride));
    }
    out.resize(meshopt_encodeVertexBufferBound(count, stride));
    const std::size_t size =
        meshopt_encodeVertexBuffer(out.data(), out.size(), bytes.data(), count, stride);
    if (size == 0) {
        throw Error(ErrorCode::LimitExceeded, "glTF export: meshopt vertex encoding failed");
    }
    out.resize(size);
}

std::vector<std::uint8_t> encodeMeshoptVertices(const std::vector<std::uint8_t>& bytes,
                                                std::size_t count, std::size_t stride) {
    std::vector<std::uint8_t> out;
    encodeMeshoptVertices(bytes, count, stride, out);
    return out;
}

void encodeMeshoptTriangles(const std::vector<std::uint8_t>& bytes, std::size_t indexCount,
                            std::size_t indexSize, std::size_t vertexCount,
                            std::vector<std::uint8_t>& out, std::vector<unsigned int>& indices) {
    if ((indexSize != 2 && indexSize != 4) || indexCount % 3 != 0 ||
        bytes.size() < indexCount * indexSize) {
        throw Error(ErrorCode::LimitExceeded,
                    "glTF export: meshopt index stream of " + std::to_string(bytes.size()) +
                        " bytes is not a triangle list of " + std::to_string(indexCount) +
                        " indices of " + std::to_string(indexSize) + " bytes");
    }
    // The encoder takes 32-bit indices whatever the stored size.
    indices.resize(indexCount);
    if (indexSize == 4) {
        std::memcpy(indices.data(), bytes.data(), indexCount * 4);
    } else {
        for (std::size_t i = 0; i < indexCount; ++i) {
            std::uint16_t v;
            std::memcpy(&v, bytes.data() + 2 * i, 2);
            indices[i] = v;
        }
    }
    out.resize(meshopt_encodeIndexBufferBound(indexCount, vertexCount));
    const std::size_t size =
        meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indexCount);
    if (size == 0) {
        throw Error(ErrorCode::LimitExceeded, "glTF export: meshopt index encoding failed");
    }
    out.resize(size);
}

std::vector<std::uint8_t> encodeMeshoptTriangles(const std::vector<std::uint8_t>& bytes,
                                                 std::size_t indexCount, std::size_t indexSize,
                                                 std::size_t vertexCount) {
    std::vector<std::uint8_t> out;
    std::vector<unsigned int> indices;
    encodeMeshoptTriangles(bytes, indexCount, indexSize, vertexCount, out, indices);
    return out;
}

} // namespace terrain::detail
