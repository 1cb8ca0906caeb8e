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

// Resident set size in bytes (/proc/self/statm) after malloc_trim: reported, and held only to
// the coarse bound below, for memory the heap does not see (a driver's own mappings).
long long residentBytes();

// The bound a soak test holds the rate of live C++ allocations (AllocationCounter.hpp) to: a
// tenth of the smallest leak it must catch, one smallest heap block (16 bytes asked, 24 usable)
// per frame. The count is exact and the frames are deterministic, so quiet and loaded runs alike
// measure 0.00 bytes/frame on both back-ends, and TERRAIN_SOAK_LEAK_BYTES=16 measures 24.
inline constexpr double kSmallLeakBytesPerFrame = 24.0;
inline constexpr double kSoakGrowthBoundBytesPerFrame = kSmallLeakBytesPerFrame / 10.0;
// The resident set's bound: 1 KiB a frame (10 MB over the soak), 15 times the worst quiet
// interval median measured on either back-end (65.5 bytes/frame), so it catches a leaked
// buffer or texture a frame but not the allocator's page noise.
inline constexpr double kSoakResidentBoundBytesPerFrame = 1024.0;

} // namespace terrain::test
