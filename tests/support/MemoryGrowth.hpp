#pragma once

// How fast a long run's memory grows, robust to the one-off steps a GL driver takes (a bigger
// command buffer, a cache that fills once) that a first-to-last difference or a least-squares
// line mistakes for a leak.

#include <vector>

namespace terrain::test {

// Samples of bytes (heap in use, or resident) taken every `framesPerSample` frames. Returns the
// median of the per-interval growth rates in bytes per frame: a steady leak raises every interval
// by the same amount and so the median, while a step in one interval (or a few, fewer than half)
// does not move it. Needs at least two samples.
double medianGrowthBytesPerFrame(const std::vector<long long>& samples, int framesPerSample);

// Bytes of the heap's arenas in use (glibc's mallinfo2 uordblks, all arenas): where a leaked
// small object lives. Unlike the resident set it does not move when free lists fragment or get
// trimmed (a quiet run's resident set wandered by 16 pages per 1000 frames in more than half the
// intervals). Large blocks, which malloc maps one by one, are left out: the driver's streamed
// buffers (160 KB of rain instances orphaned every frame) are in flight zero, one or two at a
// time, which moved a sample by +-100 KB. The soak takes the lowest of many samples in each
// interval, so what is in flight only for a while does not count either.
long long heapBytesInUse();
// Keeps the lowest of the samples given since the last take().
class HeapFloor {
public:
    void sample();
    long long take();

private:
    long long m_lowest = -1;
};
// Resident set size in bytes (/proc/self/statm) after malloc_trim: reported, and held only to
// the coarse bound below, for memory the heap does not see (a driver's own mappings).
long long residentBytes();

// The bound a soak test holds the heap's rate to: a tenth of the smallest leak it must catch,
// one small heap object (64 bytes with malloc's header) per frame. Measured on llvmpipe: quiet
// runs give -0.08..0 bytes/frame on both back-ends; TERRAIN_SOAK_LEAK_BYTES=48 gives 36.9 (the
// driver's pools move the floor by some 27 KB an interval), failing the bound 5.8 times over.
inline constexpr double kSmallLeakBytesPerFrame = 64.0;
inline constexpr double kSoakGrowthBoundBytesPerFrame = kSmallLeakBytesPerFrame / 10.0;
// The resident set's bound: 1 KiB a frame (10 MB over the soak), 15 times the worst quiet
// interval median measured on either back-end (65.5 bytes/frame), so it catches a leaked
// buffer or texture a frame but not the allocator's page noise.
inline constexpr double kSoakResidentBoundBytesPerFrame = 1024.0;

} // namespace terrain::test
