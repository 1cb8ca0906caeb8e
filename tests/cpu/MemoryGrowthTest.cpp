// The soak test's leak detector on synthetic resident-memory series: it must catch a leak of one
// small object per frame ten times over and let a driver's one-off steps and page noise pass.
#include "support/MemoryGrowth.hpp"
#include "support/AllocationCounter.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace terrain::test {
namespace {

constexpr int kEvery = 1000;

std::vector<long long> series(double leakPerFrame, long long start = 200'000'000) {
    std::vector<long long> s;
    for (int k = 0; k <= 10; ++k) {
        s.push_back(start + static_cast<long long>(leakPerFrame * k * kEvery));
    }
    return s;
}

TEST(MemoryGrowth, ALeakOfOneSmallObjectPerFrameFailsTheBoundTenTimesOver) {
    const double rate = medianGrowthBytesPerFrame(series(kSmallLeakBytesPerFrame), kEvery);
    EXPECT_DOUBLE_EQ(rate, kSmallLeakBytesPerFrame);
    EXPECT_GE(rate, 10.0 * kSoakGrowthBoundBytesPerFrame);
}

TEST(MemoryGrowth, OneOffStepsOfTheDriverPass) {
    // The failure seen on EGL: +1.9 MB in one interval, flat otherwise; and a second step down.
    std::vector<long long> s = series(0.0);
    for (std::size_t k = 4; k < s.size(); ++k) {
        s[k] += 1949696;
    }
    for (std::size_t k = 8; k < s.size(); ++k) {
        s[k] -= 1600000;
    }
    EXPECT_LE(medianGrowthBytesPerFrame(s, kEvery), kSoakGrowthBoundBytesPerFrame);
}

TEST(MemoryGrowth, PageNoisePasses) {
    std::vector<long long> s = series(0.0);
    const int pages[] = {0, 1, -1, 2, 0, 1, 0, -2, 1, 0, 1};
    for (std::size_t k = 0; k < s.size(); ++k) {
        s[k] += 4096LL * pages[k];
    }
    EXPECT_LE(medianGrowthBytesPerFrame(s, kEvery), kSoakGrowthBoundBytesPerFrame);
}

TEST(MemoryGrowth, ALeakHiddenUnderStepsIsStillCaught) {
    std::vector<long long> s = series(kSmallLeakBytesPerFrame);
    s[5] += 3'000'000; // a step up and back down does not mask the steady slope
    EXPECT_GE(medianGrowthBytesPerFrame(s, kEvery), 10.0 * kSoakGrowthBoundBytesPerFrame);
}

// The soak's measure sees a leak of small objects byte for byte, which the resident set
// (page-sized, moved by trimming) cannot, and returns to where it was when they are freed.
TEST(MemoryGrowth, TheAllocationCounterSeesSmallObjects) {
    if (!allocationCounterActive()) {
        GTEST_SKIP() << "under AddressSanitizer operator new is ASan's, not the counting one";
    }
    std::vector<std::unique_ptr<char[]>> kept;
    kept.reserve(1000);
    // This thread's count is exact; the process's (what the soak reads) also moves with what
    // other threads of the test program's libraries allocate and free meanwhile.
    const long long before = liveAllocatedBytesOfThisThread();
    for (int k = 0; k < 1000; ++k) {
        kept.push_back(std::make_unique<char[]>(16));
    }
    // 16 bytes asked are malloc's smallest block, 24 usable bytes; a block carved from a free
    // chunk too small to split has a few more.
    EXPECT_GE(liveAllocatedBytesOfThisThread() - before, 24 * 1000);
    EXPECT_LE(liveAllocatedBytesOfThisThread() - before, 32 * 1000);
    EXPECT_GE(double(liveAllocatedBytesOfThisThread() - before) / 1000.0,
              10.0 * kSoakGrowthBoundBytesPerFrame);
    kept.clear();
    EXPECT_EQ(liveAllocatedBytesOfThisThread(), before);
}

} // namespace
} // namespace terrain::test
