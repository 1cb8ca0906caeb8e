#include <terrain/Error.hpp>
#include <terrain/HeightTileCache.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Log.hpp>

#include <algorithm>
#include <condition_variable>
#include <list>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace terrain {

namespace {

std::string keyText(const HeightTileKey& k) {
    return "(level " + std::to_string(k.level) + ", " + std::to_string(k.x) + ", " +
           std::to_string(k.z) + ")";
}

} // namespace

void HeightTileCacheDesc::validate() const {
    if (threads < 0 || threads > 64) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.streaming.threads: " + std::to_string(threads) +
                        " is invalid; use 1..64, or 0 for 2");
    }
    if (residentLevels < 1 || residentLevels > 8) {
        throw Error(ErrorCode::InvalidValue,
                    "terrain.streaming.residentLevels: " + std::to_string(residentLevels) +
                        " is invalid; use 1..8 (the top level is always resident)");
    }
}

struct HeightTileCache::Impl {
    struct Entry {
        std::shared_ptr<const HeightTile> tile;
        std::list<HeightTileKey>::iterator lru; // unused for pinned tiles
        std::uint64_t lastFrame = 0;
        bool pinned = false;
    };
    struct Pending {
        float priority = 0.0f;
        std::uint64_t frame = 0;
    };

    std::shared_ptr<const HeightTileSource> source;
    HeightTileCacheDesc desc;

    mutable std::mutex mutex;
    mutable std::condition_variable work; // a request queued, or stopping
    mutable std::condition_variable idle; // the queue drained and nothing in flight
    std::unordered_map<HeightTileKey, Entry> resident;
    std::list<HeightTileKey> lru; // front: most recently used; unpinned tiles only
    std::unordered_map<HeightTileKey, Pending> pending;
    std::unordered_set<HeightTileKey> reading;
    std::unordered_set<HeightTileKey> failures;
    std::uint64_t frame = 1;
    bool stopping = false;
    bool loggedFailure = false;
    HeightTileCacheStats stats;
    std::vector<std::jthread> workers;

    // Drops the least recently used tile not used this frame; false when there is none.
    bool evictOne() {
        for (auto it = lru.rbegin(); it != lru.rend(); ++it) {
            Entry& e = resident.at(*it);
            if (e.lastFrame >= frame) {
                // Everything further forward was used later still.
                return false;
            }
            stats.residentBytes -= e.tile->bytes();
            --stats.residentTiles;
            ++stats.evicted;
            resident.erase(*it);
            lru.erase(std::next(it).base());
            return true;
        }
        return false;
    }

    // Keeps a read tile if the budget allows (under the lock).
    void insert(HeightTile&& read) {
        auto tile = std::make_shared<const HeightTile>(std::move(read));
        const std::size_t bytes = tile->bytes();
        while (stats.residentBytes + bytes > desc.cpuBytes) {
            if (!evictOne()) {
                ++stats.discarded;
                return;
            }
        }
        lru.push_front(tile->key);
        resident[tile->key] = Entry{tile, lru.begin(), frame, false};
        stats.residentBytes += bytes;
        ++stats.residentTiles;
        ++stats.loaded;
    }

    // The best queued request that a frame still wants, or false (under the lock).
    bool take(HeightTileKey& key) {
        bool found = false;
        float best = 0.0f;
        for (auto it = pending.begin(); it != pending.end();) {
            if (it->second.frame + 1 < frame) {
                ++stats.stale;
                it = pending.erase(it);
                continue;
            }
            if (!found || it->second.priority < best) {
                found = true;
                best = it->second.priority;
                key = it->first;
            }
            ++it;
        }
        if (found) {
            pending.erase(key);
        } else if (reading.empty()) {
            // Pruning may have emptied the queue: a waitIdle() must hear of it.
            idle.notify_all();
        }
        return found;
    }

    void run() {
        std::unique_lock lock(mutex);
        for (;;) {
            HeightTileKey key;
            work.wait(lock, [&] { return stopping || take(key); });
            if (stopping) {
                return;
            }
            reading.insert(key);
            lock.unlock();
            std::optional<HeightTile> tile;
            std::string error;
            try {
                tile = source->read(key);
            } catch (const Error& e) {
                error = e.what();
            }
            lock.lock();
            reading.erase(key);
            if (tile) {
                insert(std::move(*tile));
            } else {
                failures.insert(key);
                ++stats.failed;
                if (!loggedFailure) {
                    loggedFailure = true;
                    log(LogLevel::Warning,
                        "height tiles of '" + source->info().name + "': tile " + keyText(key) +
                            " cannot be read (" + error +
                            "); its ancestors are drawn in its place, and further failures are "
                            "counted in the streaming stats without a message");
                }
            }
            if (pending.empty() && reading.empty()) {
                idle.notify_all();
            }
        }
    }

    void loadResidentLevels() {
        const HeightTileSourceInfo& info = source->info();
        const int lowest = std::max(0, info.levels - desc.residentLevels);
        for (int level = info.levels - 1; level >= lowest; --level) {
            for (int z = 0; z < info.tilesZ(level); ++z) {
                for (int x = 0; x < info.tilesX(level); ++x) {
                    auto tile = std::make_shared<const HeightTile>(source->read({level, x, z}));
                    stats.pinnedBytes += tile->bytes();
                    stats.residentBytes += tile->bytes();
                    ++stats.residentTiles;
                    resident[tile->key] = Entry{tile, lru.end(), 0, true};
                }
            }
        }
        if (stats.pinnedBytes > desc.cpuBytes) {
            throw Error(ErrorCode::LimitExceeded,
                        "terrain.streaming.cpuBytes: " + std::to_string(desc.cpuBytes) +
                            " bytes cannot hold the " + std::to_string(stats.pinnedBytes) +
                            " bytes of the coarsest " + std::to_string(desc.residentLevels) +
                            " levels of '" + info.name +
                            "'; raise it or lower terrain.streaming.residentLevels");
        }
    }
};

HeightTileCache::HeightTileCache(std::shared_ptr<const HeightTileSource> source,
                                 const HeightTileCacheDesc& desc)
    : m_impl(std::make_unique<Impl>()) {
    desc.validate();
    if (!source) {
        throw Error(ErrorCode::InvalidValue, "height tile cache: no source");
    }
    m_impl->source = std::move(source);
    m_impl->desc = desc;
    m_impl->loadResidentLevels();
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const int threads = desc.threads != 0 ? desc.threads : (cores > 1 ? 2 : 1);
    for (int t = 0; t < threads; ++t) {
        m_impl->workers.emplace_back([impl = m_impl.get()] { impl->run(); });
    }
}

HeightTileCache::~HeightTileCache() {
    {
        const std::lock_guard lock(m_impl->mutex);
        m_impl->stopping = true;
    }
    m_impl->work.notify_all();
    m_impl->workers.clear(); // joins
}

const HeightTileSource& HeightTileCache::source() const {
    return *m_impl->source;
}

const HeightTileCacheDesc& HeightTileCache::desc() const {
    return m_impl->desc;
}

void HeightTileCache::beginFrame() {
    const std::lock_guard lock(m_impl->mutex);
    ++m_impl->frame;
}

std::shared_ptr<const HeightTile> HeightTileCache::request(const HeightTileKey& key,
                                                           float priority) {
    Impl& s = *m_impl;
    bool queued = false;
    {
        const std::lock_guard lock(s.mutex);
        const auto it = s.resident.find(key);
        if (it != s.resident.end()) {
            Impl::Entry& e = it->second;
            e.lastFrame = s.frame;
            if (!e.pinned) {
                s.lru.splice(s.lru.begin(), s.lru, e.lru);
            }
            return e.tile;
        }
        if (s.failures.contains(key) || s.reading.contains(key)) {
            return nullptr;
        }
        auto [p, inserted] = s.pending.try_emplace(key, Impl::Pending{priority, s.frame});
        if (inserted) {
            ++s.stats.requested;
            queued = true;
        } else {
            p->second = {std::min(p->second.priority, priority), s.frame};
        }
    }
    if (queued) {
        s.work.notify_one();
    }
    return nullptr;
}

std::shared_ptr<const HeightTile> HeightTileCache::find(const HeightTileKey& key) const {
    const std::lock_guard lock(m_impl->mutex);
    const auto it = m_impl->resident.find(key);
    return it != m_impl->resident.end() ? it->second.tile : nullptr;
}

std::shared_ptr<const HeightTile> HeightTileCache::nearestResident(const HeightTileKey& key) const {
    const std::lock_guard lock(m_impl->mutex);
    const int levels = m_impl->source->info().levels;
    for (HeightTileKey k = key; k.level < levels; k = k.parent()) {
        const auto it = m_impl->resident.find(k);
        if (it != m_impl->resident.end()) {
            return it->second.tile;
        }
    }
    return nullptr;
}

bool HeightTileCache::failed(const HeightTileKey& key) const {
    const std::lock_guard lock(m_impl->mutex);
    return m_impl->failures.contains(key);
}

void HeightTileCache::waitIdle() const {
    std::unique_lock lock(m_impl->mutex);
    m_impl->idle.wait(lock, [&] { return m_impl->pending.empty() && m_impl->reading.empty(); });
}

HeightTileCacheStats HeightTileCache::stats() const {
    const std::lock_guard lock(m_impl->mutex);
    HeightTileCacheStats s = m_impl->stats;
    s.queued = m_impl->pending.size();
    s.reading = m_impl->reading.size();
    return s;
}

} // namespace terrain
