#include "export/GltfChunkStream.hpp"

#include <algorithm>
#include <atomic>

namespace terrain::detail {
namespace {

std::atomic<bool> g_streaming{true};

} // namespace

void setGltfStreaming(bool enabled) {
    g_streaming.store(enabled);
}

bool gltfStreaming() {
    return g_streaming.load();
}

GltfChunkStream::GltfChunkStream(const GltfGrid& grid, const GltfChunkOptions& options,
                                 std::vector<GltfChunk>& chunks, std::size_t threads)
    : m_grid(grid)
    , m_options(options)
    , m_chunks(chunks)
    , m_slotOfChunk(chunks.size(), kNone) {
    threads = std::max<std::size_t>(1, std::min(threads, chunks.size()));
    // One slot per worker plus two ready ahead, so a worker rarely waits for the writer and the
    // writer rarely waits for a worker.
    m_slots.resize(threads + 2);
    for (std::size_t s = m_slots.size(); s-- > 0;) {
        m_freeSlots.push_back(s);
    }
    for (std::size_t t = 0; t < threads; ++t) {
        m_workers.emplace_back([this] { work(); });
    }
}

GltfChunkStream::~GltfChunkStream() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_changed.notify_all();
    for (auto& worker : m_workers) {
        worker.join();
    }
}

void GltfChunkStream::work() {
    for (;;) {
        std::size_t chunk = 0;
        std::size_t slot = 0;
        {
            std::unique_lock lock(m_mutex);
            // Chunks are taken in order, so the one the writer waits for is always taken
            // before any later one: the writer never waits on a chunk no slot is left for.
            m_changed.wait(lock, [&] {
                return m_stop || m_nextChunk == m_chunks.size() || !m_freeSlots.empty();
            });
            if (m_stop || m_nextChunk == m_chunks.size()) {
                return;
            }
            chunk = m_nextChunk++;
            slot = m_freeSlots.back();
            m_freeSlots.pop_back();
        }
        try {
            buildGltfChunk(m_grid, m_options, m_chunks[chunk], m_slots[slot]);
        } catch (...) {
            std::lock_guard lock(m_mutex);
            if (!m_failure) {
                m_failure = std::current_exception();
            }
            m_stop = true;
            m_changed.notify_all();
            return;
        }
        {
            std::lock_guard lock(m_mutex);
            m_slotOfChunk[chunk] = slot;
        }
        m_changed.notify_all();
    }
}

std::span<const std::uint8_t> GltfChunkStream::acquire(std::size_t id) {
    const std::size_t chunk = id / 2;
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return m_failure || m_slotOfChunk[chunk] != kNone; });
    if (m_failure) {
        std::rethrow_exception(m_failure);
    }
    const GltfChunkBytes& bytes = m_slots[m_slotOfChunk[chunk]];
    return id % 2 == 0 ? std::span<const std::uint8_t>(bytes.vertices)
                       : std::span<const std::uint8_t>(bytes.indices);
}

void GltfChunkStream::release(std::size_t id) {
    if (id % 2 == 0) {
        return; // the slot is free once the chunk's indices are written too
    }
    {
        std::lock_guard lock(m_mutex);
        const std::size_t chunk = id / 2;
        m_freeSlots.push_back(m_slotOfChunk[chunk]);
        m_slotOfChunk[chunk] = kNone;
    }
    m_changed.notify_all();
}

} // namespace terrain::detail
