#pragma once

// The terrain chunks of an export built while the file is written: worker threads build chunks
// in order into a few reusable buffers, the writer takes each chunk's bytes as its turn comes and
// hands the buffers back. Memory stays at a few chunks instead of the whole buffer (743 MB at
// 4097^2), and the buffers are page-faulted once instead of once per chunk.

#include "export/GltfFiles.hpp"
#include "export/GltfGeometry.hpp"

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace terrain::detail {

class GltfChunkStream final : public GltfPieceSource {
public:
    // `chunks` are measured (measureGltfChunk) and outlive the stream; building starts at once,
    // on `threads` workers.
    GltfChunkStream(const GltfGrid& grid, const GltfChunkOptions& options,
                    std::vector<GltfChunk>& chunks, std::size_t threads);
    // Stops the workers (after the chunk each is building) and joins them.
    ~GltfChunkStream() override;
    GltfChunkStream(const GltfChunkStream&) = delete;
    GltfChunkStream& operator=(const GltfChunkStream&) = delete;

    // Piece ids: chunk i's vertex bytes, then its index bytes; the writer must take them in
    // this order (the buffer views are laid out so).
    static std::size_t vertexPiece(std::size_t chunk) { return 2 * chunk; }
    static std::size_t indexPiece(std::size_t chunk) { return 2 * chunk + 1; }

    std::span<const std::uint8_t> acquire(std::size_t id) override;
    void release(std::size_t id) override;

private:
    static constexpr std::size_t kNone = ~std::size_t(0);

    void work();

    const GltfGrid& m_grid;
    const GltfChunkOptions& m_options;
    std::vector<GltfChunk>& m_chunks;
    std::vector<GltfChunkBytes> m_slots;
    std::vector<std::size_t> m_freeSlots;
    std::vector<std::size_t> m_slotOfChunk; // kNone until built
    std::size_t m_nextChunk = 0;
    bool m_stop = false;
    std::exception_ptr m_failure;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::vector<std::thread> m_workers;
};

// Test and benchmark hook: false makes exports build every chunk before writing, as simplified
// and compressed ones must (the files are the same; this is the baseline the streaming is
// measured against). Process-wide; default true.
void setGltfStreaming(bool enabled);
bool gltfStreaming();

} // namespace terrain::detail
