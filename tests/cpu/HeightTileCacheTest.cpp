// The height tile cache: reads on workers, resident coarsest levels, the byte budget and LRU
// eviction, stale requests, priorities, failures logged once. A gated source lets the tests
// decide when each read finishes, so nothing depends on timing.
#include "support/CapturedWarnings.hpp"

#include <terrain/Error.hpp>
#include <terrain/HeightTileCache.hpp>
#include <terrain/HeightTileSource.hpp>
#include <terrain/Heightfield.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

namespace terrain::test {
namespace {

constexpr int kCacheTile = 16;

// 257 x 257 samples in 16-quad tiles: levels 0..4, 16 x 16 tiles at level 0.
std::shared_ptr<const Heightfield> field() {
    std::vector<float> s(257 * 257);
    for (std::size_t k = 0; k < s.size(); ++k) {
        s[k] = float(k % 257) * 0.1f + float(k / 257) * 0.05f;
    }
    return std::make_shared<Heightfield>(Heightfield::fromSamples(257, 257, std::move(s)));
}

// Tiles of field(), with reads that can be held at a gate, recorded in order, or made to fail.
class TestSource final : public HeightTileSource {
public:
    TestSource()
        : m_inner(HeightTileSource::fromHeightfield(field(), kCacheTile)) {
        m_info = m_inner->info();
    }
    // While closed, reads of level-0 tiles wait (the constructor's coarse reads never do).
    void close() {
        const std::lock_guard lock(m_mutex);
        m_open = false;
    }
    void open() {
        {
            const std::lock_guard lock(m_mutex);
            m_open = true;
        }
        m_changed.notify_all();
    }
    // Lets exactly one waiting read through.
    void step() {
        std::unique_lock lock(m_mutex);
        ++m_tickets;
        m_changed.notify_all();
        m_changed.wait(lock, [&] { return m_tickets == 0; });
    }
    // Waits until `n` reads are waiting at the gate.
    void awaitWaiting(int n) {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_waiting >= n; });
    }
    void failColumn(int x) {
        const std::lock_guard lock(m_mutex);
        m_failColumn = x;
    }
    std::vector<int> readColumns() const {
        const std::lock_guard lock(m_mutex);
        return m_columns;
    }

protected:
    void readPoints(int column0, int row0, int step, int /*count*/,
                    std::span<float> out) const override {
        if (step == 1) {
            std::unique_lock lock(m_mutex);
            ++m_waiting;
            m_changed.notify_all();
            m_changed.wait(lock, [&] { return m_open || m_tickets > 0; });
            if (!m_open) {
                --m_tickets;
            }
            --m_waiting;
            const int x = (column0 + 1) / kCacheTile;
            m_columns.push_back(x);
            m_changed.notify_all();
            if (x == m_failColumn) {
                throw Error(ErrorCode::BadData, "tile column " + std::to_string(x) + " is bad");
            }
        }
        const HeightTile tile =
            m_inner->read({std::countr_zero(unsigned(step)), (column0 / step + 1) / kCacheTile,
                           (row0 / step + 1) / kCacheTile});
        std::copy(tile.heights.begin(), tile.heights.end(), out.begin());
    }

private:
    std::unique_ptr<HeightTileSource> m_inner;
    mutable std::mutex m_mutex;
    mutable std::condition_variable m_changed;
    bool m_open = true;
    mutable int m_tickets = 0;
    mutable int m_waiting = 0;
    int m_failColumn = -1;
    mutable std::vector<int> m_columns;
};

std::size_t tileBytes() {
    HeightTile t;
    t.heights.resize(std::size_t(kCacheTile + 3) * (kCacheTile + 3));
    return t.bytes();
}

TEST(HeightTileCache, TheCoarsestLevelsAreResidentFromTheStart) {
    const auto source = std::make_shared<TestSource>();
    const HeightTileCache cache(source, {.residentLevels = 2});
    ASSERT_EQ(source->info().levels, 5);
    EXPECT_NE(cache.find({4, 0, 0}), nullptr);
    for (int z = 0; z < 2; ++z) {
        for (int x = 0; x < 2; ++x) {
            EXPECT_NE(cache.find({3, x, z}), nullptr);
        }
    }
    EXPECT_EQ(cache.find({2, 0, 0}), nullptr);
    const HeightTileCacheStats s = cache.stats();
    EXPECT_EQ(s.residentTiles, 5u);
    EXPECT_EQ(s.pinnedBytes, 5 * tileBytes());
    EXPECT_EQ(s.residentBytes, s.pinnedBytes);
    // The nearest resident ancestor of any level-0 tile is a level-3 tile.
    EXPECT_EQ(cache.nearestResident({0, 15, 15})->key, (HeightTileKey{3, 1, 1}));
    EXPECT_EQ(cache.nearestResident({3, 1, 0})->key, (HeightTileKey{3, 1, 0}));
}

TEST(HeightTileCache, ARequestedTileIsReadOnceAndThenServedFromMemory) {
    const auto source = std::make_shared<TestSource>();
    HeightTileCache cache(source, {.threads = 2});
    source->close();
    EXPECT_EQ(cache.request({0, 3, 4}, 1.0f), nullptr);
    source->awaitWaiting(1);
    EXPECT_EQ(cache.request({0, 3, 4}, 1.0f), nullptr); // being read: not queued twice
    source->open();
    cache.waitIdle();
    const auto tile = cache.request({0, 3, 4}, 1.0f);
    ASSERT_NE(tile, nullptr);
    EXPECT_EQ(tile->key, (HeightTileKey{0, 3, 4}));
    EXPECT_EQ(tile->heights, source->read({0, 3, 4}).heights);
    const HeightTileCacheStats s = cache.stats();
    EXPECT_EQ(s.requested, 1u);
    EXPECT_EQ(s.loaded, 1u);
    EXPECT_EQ(source->readColumns().size(), 2u); // the cache's read, and this test's own
}

TEST(HeightTileCache, StaysWithinItsBudgetEvictingTheLeastRecentlyUsed) {
    const auto source = std::make_shared<TestSource>();
    const std::size_t pinned = 5 * tileBytes();
    HeightTileCache cache(source, {.cpuBytes = pinned + 3 * tileBytes(), .threads = 1});
    for (int x = 0; x < 6; ++x) {
        cache.beginFrame();
        cache.request({0, x, 0}, 0.0f);
        cache.waitIdle();
        EXPECT_LE(cache.stats().residentBytes, pinned + 3 * tileBytes());
        // Use tile 0 every frame: it stays while older unused ones go.
        cache.request({0, 0, 0}, 0.0f);
    }
    EXPECT_NE(cache.find({0, 0, 0}), nullptr);
    EXPECT_NE(cache.find({0, 5, 0}), nullptr);
    EXPECT_NE(cache.find({0, 4, 0}), nullptr);
    EXPECT_EQ(cache.find({0, 1, 0}), nullptr);
    EXPECT_EQ(cache.find({0, 3, 0}), nullptr);
    const HeightTileCacheStats s = cache.stats();
    EXPECT_EQ(s.loaded, 6u);
    EXPECT_EQ(s.evicted, 3u);
    EXPECT_EQ(s.residentTiles, 8u);
    // The resident levels are never evicted.
    EXPECT_NE(cache.find({4, 0, 0}), nullptr);
}

TEST(HeightTileCache, TilesInUseThisFrameAreNotEvictedForNewOnes) {
    const auto source = std::make_shared<TestSource>();
    const std::size_t pinned = 5 * tileBytes();
    HeightTileCache cache(source, {.cpuBytes = pinned + 2 * tileBytes(), .threads = 1});
    cache.beginFrame();
    for (int x = 0; x < 4; ++x) {
        cache.request({0, x, 0}, float(x));
    }
    cache.waitIdle();
    const HeightTileCacheStats s = cache.stats();
    EXPECT_EQ(s.loaded, 2u);
    EXPECT_EQ(s.discarded, 2u);
    EXPECT_EQ(s.evicted, 0u);
    EXPECT_NE(cache.find({0, 0, 0}), nullptr);
    EXPECT_NE(cache.find({0, 1, 0}), nullptr);
    // The next frame wants the other two: the first two were not used in it and make room.
    cache.beginFrame();
    cache.request({0, 2, 0}, 0.0f);
    cache.request({0, 3, 0}, 0.0f);
    cache.waitIdle();
    EXPECT_NE(cache.find({0, 2, 0}), nullptr);
    EXPECT_NE(cache.find({0, 3, 0}), nullptr);
    EXPECT_EQ(cache.stats().evicted, 2u);
}

TEST(HeightTileCache, WorkersReadTheBestPriorityFirstAndDropStaleRequests) {
    const auto source = std::make_shared<TestSource>();
    HeightTileCache cache(source, {.threads = 1});
    source->close();
    cache.request({0, 9, 0}, 0.0f); // the worker takes it and waits at the gate
    source->awaitWaiting(1);
    cache.request({0, 3, 0}, 3.0f);
    cache.request({0, 1, 0}, 1.0f);
    cache.request({0, 2, 0}, 2.0f);
    source->step(); // 9 done; the worker takes 1, the best
    source->awaitWaiting(1);
    source->step(); // 1 done; it takes 2
    source->awaitWaiting(1);
    // Two frames on and not asked for again: 3 is dropped unread; 4 is new.
    cache.beginFrame();
    cache.beginFrame();
    cache.request({0, 4, 0}, 5.0f);
    source->open();
    cache.waitIdle();
    EXPECT_EQ(source->readColumns(), (std::vector<int>{9, 1, 2, 4}));
    EXPECT_EQ(cache.stats().stale, 1u);
    EXPECT_EQ(cache.find({0, 3, 0}), nullptr);
}

TEST(HeightTileCache, AFailedReadIsLoggedOnceCountedAndNotRetried) {
    std::vector<std::string> warnings;
    const auto source = std::make_shared<TestSource>();
    source->failColumn(7);
    {
        const CapturedWarnings captured;
        HeightTileCache cache(source, {.threads = 2});
        for (int frame = 0; frame < 3; ++frame) {
            cache.beginFrame();
            for (int z = 0; z < 3; ++z) {
                cache.request({0, 7, z}, 0.0f);
                cache.request({0, 6, z}, 0.0f);
            }
            cache.waitIdle();
        }
        EXPECT_TRUE(cache.failed({0, 7, 1}));
        EXPECT_FALSE(cache.failed({0, 6, 1}));
        EXPECT_NE(cache.find({0, 6, 2}), nullptr);
        // Its place keeps its ancestor.
        EXPECT_EQ(cache.nearestResident({0, 7, 1})->key.level, 3);
        const HeightTileCacheStats s = cache.stats();
        EXPECT_EQ(s.failed, 3u);
        EXPECT_EQ(s.loaded, 3u);
        warnings = captured.messages();
    }
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("tile column 7 is bad"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("ancestors are drawn in its place"), std::string::npos);
    // 3 reads of column 7 and 3 of column 6: none retried.
    EXPECT_EQ(source->readColumns().size(), 6u);
}

TEST(HeightTileCache, ABudgetBelowTheResidentLevelsIsAnError) {
    const auto source = std::make_shared<TestSource>();
    try {
        const HeightTileCache cache(source, {.cpuBytes = 4 * tileBytes(), .residentLevels = 2});
        ADD_FAILURE() << "accepted a budget below its resident levels";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
        EXPECT_NE(std::string(e.what()).find("terrain.streaming.cpuBytes"), std::string::npos);
    }
    EXPECT_THROW(HeightTileCache(source, {.threads = -1}), Error);
    EXPECT_THROW(HeightTileCache(source, {.residentLevels = 0}), Error);
}

// Many frames of requests from this thread while four workers read and evict: the budget holds
// throughout (and ThreadSanitizer sees every access of the shared state).
TEST(HeightTileCache, RequestsWhileWorkersReadAndEvictKeepTheBudget) {
    const auto source = std::make_shared<TestSource>();
    const std::size_t budget = 5 * tileBytes() + 20 * tileBytes();
    HeightTileCache cache(source, {.cpuBytes = budget, .threads = 4});
    std::set<std::pair<int, int>> seen;
    for (int frame = 0; frame < 200; ++frame) {
        cache.beginFrame();
        // A window of 4 x 4 tiles sliding across the field and back.
        const int x0 = (frame / 4) % 12;
        for (int z = 0; z < 4; ++z) {
            for (int x = x0; x < x0 + 4; ++x) {
                if (const auto tile = cache.request({0, x, z}, float(z))) {
                    EXPECT_EQ(tile->key, (HeightTileKey{0, x, z}));
                    seen.emplace(x, z);
                }
            }
        }
        const HeightTileCacheStats s = cache.stats();
        ASSERT_LE(s.residentBytes, budget);
        (void)cache.nearestResident({0, x0, 3});
        if (frame % 4 == 1) {
            // Half of each window's frames request while the workers read; then the window's
            // tiles are in, and its other half finds them.
            cache.waitIdle();
        }
    }
    cache.waitIdle();
    EXPECT_GT(seen.size(), 16u);
    EXPECT_GT(cache.stats().evicted, 0u);
}

} // namespace
} // namespace terrain::test
