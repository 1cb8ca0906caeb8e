#pragma once

// Bytes held by the program's C++ allocations: the test programs replace the global operator
// new and delete (AllocationCounter.cpp) to keep a running total. Everything the library and
// the tests allocate goes through them (std::vector, std::string, make_unique), while the GL
// driver's own heap (Mesa's C allocations, its rasteriser threads' pools and caches) does not:
// that heap grows and shrinks with the machine's load (+1.1 MB over 10000 frames on one loaded
// run, -1.6 MB on another), so a soak judging the whole heap flakes, one judging this does not.

namespace terrain::test {

// True when the counting operators are in this build (not under AddressSanitizer, whose own
// operator new and delete must stay in place to check new/delete pairs).
bool allocationCounterActive();

// The usable bytes of every block from operator new (all forms) not yet deleted, on any thread;
// 0 when the counter is not active.
long long liveAllocatedBytes();

// What this thread allocated through operator new less what it deleted (blocks it frees that
// another thread allocated count against it): exact while other threads allocate.
long long liveAllocatedBytesOfThisThread();

} // namespace terrain::test
