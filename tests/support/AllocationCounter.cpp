#include "support/AllocationCounter.hpp"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace terrain::test {
#if defined(__SANITIZE_ADDRESS__)

bool allocationCounterActive() {
    return false;
}

long long liveAllocatedBytes() {
    return 0;
}

long long liveAllocatedBytesOfThisThread() {
    return 0;
}

#else

namespace {

// Relaxed: the total is read only with the other threads' work finished (after a GL finish),
// and each update is one atomic add; no ordering with other memory is needed.
std::atomic<long long> g_live{0};
// The same, for what this thread allocated less what it freed: exact while other threads
// allocate too (the CPU tests' libraries keep pools of threads).
thread_local long long t_live = 0;

} // namespace

bool allocationCounterActive() {
    return true;
}

long long liveAllocatedBytes() {
    return g_live.load(std::memory_order_relaxed);
}

long long liveAllocatedBytesOfThisThread() {
    return t_live;
}

namespace {

// malloc_usable_size, not the requested size: an unsized delete knows only the block, and both
// sides must count the same bytes.
void* counted(void* block) {
    if (block != nullptr) {
        const auto bytes = static_cast<long long>(malloc_usable_size(block));
        g_live.fetch_add(bytes, std::memory_order_relaxed);
        t_live += bytes;
    }
    return block;
}

void release(void* block) noexcept {
    if (block != nullptr) {
        const auto bytes = static_cast<long long>(malloc_usable_size(block));
        g_live.fetch_sub(bytes, std::memory_order_relaxed);
        t_live -= bytes;
        std::free(block);
    }
}

void* allocate(std::size_t size) {
    // The standard's loop: ask the new-handler for memory until it gives up by throwing.
    for (;;) {
        if (void* block = counted(std::malloc(size == 0 ? 1 : size))) {
            return block;
        }
        std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) {
            throw std::bad_alloc();
        }
        handler();
    }
}

void* allocateAligned(std::size_t size, std::align_val_t alignment) {
    const auto align = static_cast<std::size_t>(alignment);
    // aligned_alloc wants a size that is a multiple of the alignment.
    const std::size_t rounded = (size + align - 1) / align * align;
    for (;;) {
        if (void* block = counted(std::aligned_alloc(align, rounded == 0 ? align : rounded))) {
            return block;
        }
        std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) {
            throw std::bad_alloc();
        }
        handler();
    }
}

} // namespace

#endif

} // namespace terrain::test

#if !defined(__SANITIZE_ADDRESS__)

// The replaceable global allocation functions ([new.delete]): every form, so no block is
// allocated by one family and freed by another.
void* operator new(std::size_t size) {
    return terrain::test::allocate(size);
}
void* operator new[](std::size_t size) {
    return terrain::test::allocate(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    try {
        return terrain::test::allocate(size);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
    try {
        return terrain::test::allocate(size);
    } catch (...) {
        return nullptr;
    }
}
void* operator new(std::size_t size, std::align_val_t alignment) {
    return terrain::test::allocateAligned(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
    return terrain::test::allocateAligned(size, alignment);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
    try {
        return terrain::test::allocateAligned(size, alignment);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
    try {
        return terrain::test::allocateAligned(size, alignment);
    } catch (...) {
        return nullptr;
    }
}
void operator delete(void* block) noexcept {
    terrain::test::release(block);
}
void operator delete[](void* block) noexcept {
    terrain::test::release(block);
}
void operator delete(void* block, std::size_t) noexcept {
    terrain::test::release(block);
}
void operator delete[](void* block, std::size_t) noexcept {
    terrain::test::release(block);
}
void operator delete(void* block, const std::nothrow_t&) noexcept {
    terrain::test::release(block);
}
void operator delete[](void* block, const std::nothrow_t&) noexcept {
    terrain::test::release(block);
}
void operator delete(void* block, std::align_val_t) noexcept {
    terrain::test::release(block);
}
void operator delete[](void* block, std::align_val_t) noexcept {
    terrain::test::release(block);
}
void operator delete(void* block, std::size_t, std::align_val_t) noexcept {
    terrain::test::release(block);
}
void operator delete[](void* block, std::size_t, std::align_val_t) noexcept {
    terrain::test::release(block);
}
void operator delete(void* block, std::align_val_t, const std::nothrow_t&) noexcept {
    terrain::test::release(block);
}
void operator delete[](void* block, std::align_val_t, const std::nothrow_t&) noexcept {
    terrain::test::release(block);
}

#endif
