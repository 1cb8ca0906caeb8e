#include "export/GltfFiles.hpp"

#include <terrain/Error.hpp>

#include "core/AtomicFile.hpp"
#include "export/LittleEndian.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <memory>
#include <unistd.h>

namespace terrain::detail {
namespace {

std::atomic<std::size_t> g_failAfter{0};

// Bytes written between two writeback starts (see OutputFile).
constexpr std::size_t kWritebackSlice = std::size_t(32) << 20;

// A file opened for writing with POSIX calls: large sequential writes without stdio's copy.
// With startWriteback, the disk starts writing each 32 MB slice as soon as it is in the page
// cache (sync_file_range, no waiting), so the fsync of the commit finds most of the file
// already written instead of starting on all of it.
class OutputFile {
public:
    OutputFile(const std::filesystem::path& path, std::string displayName, bool startWriteback)
        : m_name(std::move(displayName))
        , m_startWriteback(startWriteback) {
        m_fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (m_fd < 0) {
            throw Error(ErrorCode::Io,
                        "output '" + m_name + "': cannot create: " + std::strerror(errno));
        }
    }
    ~OutputFile() {
        if (m_fd >= 0) {
            ::close(m_fd);
        }
    }
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void write(const void* data, std::size_t size) {
        const auto* p = static_cast<const std::uint8_t*>(data);
        while (size > 0) {
            std::size_t n = std::min<std::size_t>(size, std::size_t(1) << 26);
            std::size_t budget = g_failAfter.load();
            if (budget != 0) {
                if (n >= budget) {
                    g_failAfter.store(0);
                    throw Error(ErrorCode::BadData, "output '" + m_name + "': write failed: " +
                                                        std::strerror(ENOSPC) + " (injected)");
                }
                g_failAfter.store(budget - n);
            }
            const ssize_t written = ::write(m_fd, p, n);
            if (written < 0) {
                if (errno == EINTR) {
                    continue;
                }
                throw Error(ErrorCode::BadData,
                            "output '" + m_name + "': write failed: " + std::strerror(errno));
            }
            p += written;
            size -= std::size_t(written);
            m_bytes += std::size_t(written);
            if (m_startWriteback && m_bytes - m_writebackFrom >= kWritebackSlice) {
                // Only a hint: an error here shows again, and is reported, at the fsync.
                ::sync_file_range(m_fd, off64_t(m_writebackFrom),
                                  off64_t(m_bytes - m_writebackFrom), SYNC_FILE_RANGE_WRITE);
                m_writebackFrom = m_bytes;
            }
        }
    }
    void close() {
        const int fd = m_fd;
        m_fd = -1;
        if (::close(fd) != 0) {
            throw Error(ErrorCode::BadData,
                        "output '" + m_name + "': close failed: " + std::strerror(errno));
        }
    }
    std::size_t bytes() const { return m_bytes; }

private:
    std::string m_name;
    bool m_startWriteback = false;
    int m_fd = -1;
    std::size_t m_bytes = 0;
    std::size_t m_writebackFrom = 0;
};

// Everything of a .glb before its buffer: the 12-byte header, the JSON chunk (padded with spaces)
// and, when the buffer is not empty, the BIN chunk's 8-byte header. `total` is the file's length.
std::vector<std::uint8_t> glbHead(const nlohmann::json& doc, std::size_t binarySize,
                                  std::size_t& total) {
    std::string json = doc.dump();
    const std::size_t jsonLength = (json.size() + 3) & ~std::size_t(3);
    json.resize(jsonLength, ' ');
    total = 12 + 8 + jsonLength + (binarySize > 0 ? 8 + binarySize : 0);
    std::vector<std::uint8_t> head(20 + jsonLength + (binarySize > 0 ? 8 : 0));
    putU32(head.data(), 0x46546C67U); // "glTF"
    putU32(head.data() + 4, 2);
    putU32(head.data() + 8, std::uint32_t(total)); // checked against 4 GiB by the callers
    putU32(head.data() + 12, std::uint32_t(jsonLength));
    putU32(head.data() + 16, 0x4E4F534AU); // "JSON"
    std::memcpy(head.data() + 20, json.data(), jsonLength);
    if (binarySize > 0) {
        putU32(head.data() + 20 + jsonLength, std::uint32_t(binarySize));
        putU32(head.data() + 24 + jsonLength, 0x004E4942U); // "BIN\0"
    }
    return head;
}

// Writes the buffer pieces, reporting progress per piece.
void writePieces(OutputFile& file, const GltfBinary& binary, GltfPieceSource* source,
                 const std::function<void(double)>& progress, double from) {
    static constexpr std::uint8_t kZeros[4] = {0, 0, 0, 0};
    std::size_t done = 0;
    for (const auto& piece : binary.pieces()) {
        const std::size_t padded = (piece.size + 3) & ~std::size_t(3);
        if (piece.deferred) {
            const std::span<const std::uint8_t> bytes = source->acquire(piece.deferredId);
            if (bytes.size() != piece.size) {
                // The JSON already promised this length: writing other bytes would corrupt
                // every offset after it.
                throw Error(ErrorCode::BadData, "glTF export: internal error: buffer piece " +
                                                    std::to_string(piece.deferredId) + " has " +
                                                    std::to_string(bytes.size()) + " bytes, " +
                                                    std::to_string(piece.size) + " expected");
            }
            file.write(bytes.data(), bytes.size());
            source->release(piece.deferredId);
            file.write(kZeros, padded - piece.size);
        } else {
            file.write(piece.bytes.data(), piece.bytes.size());
        }
        done += padded;
        if (progress && binary.size() > 0) {
            progress(from + (1.0 - from) * 0.95 * double(done) / double(binary.size()));
        }
    }
}

} // namespace

std::size_t GltfBinary::append(std::vector<std::uint8_t>&& bytes) {
    const std::size_t offset = m_size;
    const std::size_t size = bytes.size();
    bytes.resize((size + 3) & ~std::size_t(3), 0);
    m_size += bytes.size();
    m_pieces.push_back(
        {.bytes = std::move(bytes), .size = size, .deferredId = 0, .deferred = false});
    return offset;
}

std::size_t GltfBinary::appendDeferred(std::size_t size, std::size_t id) {
    const std::size_t offset = m_size;
    m_size += (size + 3) & ~std::size_t(3);
    m_pieces.push_back({.bytes = {}, .size = size, .deferredId = id, .deferred = true});
    return offset;
}

std::string uriEncode(const std::string& name) {
    static const char* kHex = "0123456789ABCDEF";
    std::string out;
    for (const unsigned char c : name) {
        if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
            out += char(c);
        } else {
            out += '%';
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    return out;
}

std::vector<std::uint8_t> glbBytes(const nlohmann::json& doc, const GltfBinary& binary) {
    std::size_t total = 0;
    std::vector<std::uint8_t> out = glbHead(doc, binary.size(), total);
    if (total > 0xffffffffULL) {
        throw Error(ErrorCode::LimitExceeded, "glb in memory: " + std::to_string(total) +
                                                  " bytes exceed the 4 GiB limit of .glb");
    }
    out.reserve(total);
    for (const auto& piece : binary.pieces()) {
        if (piece.deferred) {
            // Their bytes exist only while writeGltfFiles runs its piece source.
            throw Error(ErrorCode::InvalidValue,
                        "glb in memory: buffer piece " + std::to_string(piece.deferredId) +
                            " is deferred; only writeGltfFiles can write deferred pieces");
        }
        out.insert(out.end(), piece.bytes.begin(), piece.bytes.end()); // already padded
    }
    return out;
}

void setGltfWriteFailureAfter(std::size_t bytes) {
    g_failAfter.store(bytes);
}

GltfWritten writeGltfFiles(const std::filesystem::path& path, bool glb, const nlohmann::json& doc,
                           const GltfBinary& binary, GltfPieceSource* source,
                           const std::string& binName, const std::vector<GltfImageFile>& images,
                           bool syncToDisk, const std::function<void(double)>& progress,
                           double progressFrom) {
    GltfWritten result;
    // Every temporary exists before the first rename; the destructors remove them on any throw.
    std::vector<std::unique_ptr<AtomicFile>> pending;
    if (glb) {
        std::size_t total = 0;
        const std::vector<std::uint8_t> head = glbHead(doc, binary.size(), total);
        if (total > 0xffffffffULL) {
            throw Error(ErrorCode::LimitExceeded,
                        "output '" + path.string() + "': " + std::to_string(total) +
                            " bytes exceed the 4 GiB limit of .glb; write .gltf instead, or use "
                            "--quantize, --lod or simplification");
        }
        pending.push_back(std::make_unique<AtomicFile>(path));
        OutputFile file(pending.back()->temporaryPath(), path.string(), syncToDisk);
        file.write(head.data(), head.size());
        if (binary.size() > 0) {
            writePieces(file, binary, source, progress, progressFrom);
        }
        file.close();
        result.bytes += file.bytes();
    } else {
        const std::filesystem::path folder = path.parent_path();
        if (binary.size() > 0) {
            const std::filesystem::path binPath = folder / binName;
            pending.push_back(std::make_unique<AtomicFile>(binPath));
            OutputFile file(pending.back()->temporaryPath(), binPath.string(), syncToDisk);
            writePieces(file, binary, source, progress, progressFrom);
            file.close();
            result.bytes += file.bytes();
        }
        for (const GltfImageFile& image : images) {
            const std::filesystem::path imagePath = folder / image.fileName;
            pending.push_back(std::make_unique<AtomicFile>(imagePath));
            OutputFile file(pending.back()->temporaryPath(), imagePath.string(), syncToDisk);
            file.write(image.bytes.data(), image.bytes.size());
            file.close();
            result.bytes += file.bytes();
        }
        // The .gltf last: a reader that finds it finds everything it names.
        const std::string json = doc.dump();
        pending.push_back(std::make_unique<AtomicFile>(path));
        OutputFile file(pending.back()->temporaryPath(), path.string(), syncToDisk);
        file.write(json.data(), json.size());
        file.close();
        result.bytes += file.bytes();
    }
    for (const auto& file : pending) {
        file->commit(syncToDisk);
        result.files.push_back(file->destination());
    }
    if (progress) {
        progress(1.0);
    }
    return result;
}

} // namespace terrain::detail
