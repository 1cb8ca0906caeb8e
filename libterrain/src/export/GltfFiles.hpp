#pragma once

// The container side of the glTF export: the binary buffer as a list of pieces (so a 700 MB
// buffer is never copied into one block) and the atomic writing of .glb or .gltf + .bin + images.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace terrain::detail {

// Bytes of buffer pieces that are made while the file is written (GltfBinary::appendDeferred):
// the export streams its chunks this way instead of holding all of them in memory.
class GltfPieceSource {
public:
    virtual ~GltfPieceSource() = default;
    // Blocks until piece `id` is made and returns its bytes, valid until release(id). Rethrows
    // what went wrong making it.
    virtual std::span<const std::uint8_t> acquire(std::size_t id) = 0;
    virtual void release(std::size_t id) = 0;
};

// The one glTF buffer, built from pieces that each start 4-byte aligned.
class GltfBinary {
public:
    struct Piece {
        std::vector<std::uint8_t> bytes; // empty for a deferred piece
        std::size_t size = 0;            // without the padding
        std::size_t deferredId = 0;
        bool deferred = false;
    };

    // Appends bytes (padded with zeros to a multiple of 4) and returns their buffer offset.
    std::size_t append(std::vector<std::uint8_t>&& bytes);
    // Appends `size` bytes that the source passed to writeGltfFiles makes as piece `id` during
    // the write; returns their buffer offset.
    std::size_t appendDeferred(std::size_t size, std::size_t id);
    // Total length, a multiple of 4.
    std::size_t size() const { return m_size; }
    const std::vector<Piece>& pieces() const { return m_pieces; }

private:
    std::vector<Piece> m_pieces;
    std::size_t m_size = 0;
};

// An image written beside a .gltf (ignored for .glb, whose images live in the buffer).
struct GltfImageFile {
    std::string fileName; // next to the .gltf; its URI is the percent-encoded name
    std::vector<std::uint8_t> bytes;
};

// Percent-encodes a file name for a glTF URI (RFC 3986 unreserved characters stay).
std::string uriEncode(const std::string& name);

// Writes the asset: for .glb one file (JSON chunk + BIN chunk); for .gltf the JSON, `binName`
// (when the buffer is not empty) and the images. All files are written to temporary names first
// and renamed only after every one succeeded, each flushed to disk first when syncToDisk.
// Deferred pieces come from `source` (may be null when there are none). Progress goes from
// `progressFrom` to 1. Returns the files and their total size.
struct GltfWritten {
    std::vector<std::filesystem::path> files;
    std::size_t bytes = 0;
};
GltfWritten writeGltfFiles(const std::filesystem::path& path, bool glb, const nlohmann::json& doc,
                           const GltfBinary& binary, GltfPieceSource* source,
                           const std::string& binName, const std::vector<GltfImageFile>& images,
                           bool syncToDisk, const std::function<void(double)>& progress,
                           double progressFrom);

// The same .glb as writeGltfFiles writes, in memory: for assets small enough to hold whole (the
// tiles of a 3D Tiles pyramid). `binary` must have no deferred pieces.
std::vector<std::uint8_t> glbBytes(const nlohmann::json& doc, const GltfBinary& binary);

// Test hook: after this many more bytes, the next write fails as a full disk would
// (0 = never; the default). Process-wide.
void setGltfWriteFailureAfter(std::size_t bytes);

} // namespace terrain::detail
