// The soak test's leak detector on synthetic resident-memory series: it must catch a leak of one
// small object per frame ten times over and let a driver's one-off steps and page noise pass.
#include "support/MemoryGrowth.hpp"

#include <gtest/gtest.h>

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

} // namespace
} // namespace terrain::test
