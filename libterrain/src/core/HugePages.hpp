#pragma once

#include <cstddef>
#include <vector>

namespace terrain::detail {

// Large buffers on transparent huge pages. A buffer of tens of megabytes written once from end to
// end (a decoded image, a heightfield's samples, its height differences) faults its memory in a
// page at a time as it is first written: 16k faults for 64 MiB of 4 KiB pages, which on a
// virtual machine cost ~10 us each (0.15 s for one 4097^2 float field on the 2-core test
// machine). Asked to, Linux backs the range with 2 MiB pages (transparent huge pages in their
// "madvise" mode, as on that machine and many distributions' kernels), 512 times fewer faults.
// In "always" mode large buffers get them unasked; elsewhere, or with THP off, this does nothing.
//
// Advises the 2 MiB-aligned part of [data, data + bytes); call it before the memory is first
// written (pages already there stay as they are).
void adviseHugePages(void* data, std::size_t bytes);

// `count` value-initialised elements in storage advised as above before they are written.
template <class T>
std::vector<T> hugePageVector(std::size_t count) {
    std::vector<T> v;
    v.reserve(count);
    adviseHugePages(v.data(), count * sizeof(T));
    v.resize(count);
    return v;
}

} // namespace terrain::detail
