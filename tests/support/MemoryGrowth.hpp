#pragma once

// How fast a long run's resident memory grows, robust to the one-off steps a GL driver takes
// (a bigger command buffer, a cache that fills once) that a first-to-last difference or a
// least-squares line mistakes for a leak.

#include <vector>

namespace terrain::test {

// Samples of resident bytes taken every `framesPerSample` frames. Returns the median of the
// per-interval growth rates in bytes per frame: a steady leak raises every interval by the same
// amount and so the median, while a step in one interval (or a few, fewer than half) does not
// move it. Needs at least two samples.
double medianGrowthBytesPerFrame(const std::vector<long long>& residentBytes, int framesPerSample);

// The bound a soak test holds that rate to: a tenth of the smallest leak it must catch, one
// small heap object (64 bytes with malloc's header) per frame, so that leak fails it ten times
// over while a quiet run's page-sized noise (one 4 KiB page in 1000 frames is 4 bytes a frame)
// passes.
inline constexpr double kSmallLeakBytesPerFrame = 64.0;
inline constexpr double kSoakGrowthBoundBytesPerFrame = kSmallLeakBytesPerFrame / 10.0;

} // namespace terrain::test
