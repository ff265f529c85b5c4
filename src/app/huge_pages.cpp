// SPDX-License-Identifier: MIT
// The program's allocation policy: large blocks on transparent huge pages (app layer).
//
// The time loop's arrays of a 10⁵–10⁶-grain bed are megabytes each and read at scattered
// indices (the partners j of a row, the spill targets), so with 4 KiB pages most of those
// reads also missed the TLB. Debian's kernels give huge pages only on request
// (transparent_hugepage = madvise), so every allocation of 2 MiB or more is aligned to 2 MiB and
// marked MADV_HUGEPAGE before it is first touched. Every allocation of 4 KiB or more starts on
// a cache line (64 bytes): glibc's malloc gives 16, and a bed of 10⁴ grains (arrays of 80–320
// kB) had every 64-byte vector load of the kick-drift split over two lines (2–4% of the step,
// docs/performance.md, session 8). Smaller ones go to malloc as before. This
// replaces the global operator new/delete of the graindrag executable only (not of the
// libraries or the tests). Without Linux's madvise it is plain malloc. Under ThreadSanitizer
// (and clang's AddressSanitizer and MemorySanitizer) the sanitizer's runtime brings its own
// operator new, statically linked, so this file compiles to nothing there
// (scripts/tsan-check.sh runs the executable too; GCC's AddressSanitizer, a shared library,
// lets it be).
#if defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(address_sanitizer)
#define GRAINDRAG_SANITIZER_OWNS_NEW 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define GRAINDRAG_SANITIZER_OWNS_NEW 1
#endif

#ifndef GRAINDRAG_SANITIZER_OWNS_NEW
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace {

constexpr std::size_t huge_page = std::size_t{2} << 20;
constexpr std::size_t huge_threshold = std::size_t{2} << 20;
constexpr std::size_t cache_line = 64;
constexpr std::size_t cache_line_from = 4096;

void* allocate(std::size_t n, std::size_t alignment) {
    if (n == 0) n = 1;
    void* p = nullptr;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n >= huge_threshold && alignment <= huge_page) {
        if (posix_memalign(&p, huge_page, n) != 0) return nullptr;
        // Advice only: where the kernel has no huge page to give, the pages stay small.
        (void)madvise(p, n & ~(huge_page - 1), MADV_HUGEPAGE);
        return p;
    }
#endif
    if (n >= cache_line_from && alignment < cache_line) alignment = cache_line;
    if (alignment <= alignof(std::max_align_t)) return std::malloc(n);
    if (posix_memalign(&p, alignment, n) != 0) return nullptr;
    return p;
}

void* allocate_or_throw(std::size_t n, std::size_t alignment) {
    void* p = allocate(n, alignment);
    if (p == nullptr) throw std::bad_alloc();
    return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate_or_throw(n, alignof(std::max_align_t)); }
void* operator new[](std::size_t n) { return allocate_or_throw(n, alignof(std::max_align_t)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, alignof(std::max_align_t)); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, alignof(std::max_align_t)); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate_or_throw(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate_or_throw(n, static_cast<std::size_t>(a)); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return allocate(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

#endif  // GRAINDRAG_SANITIZER_OWNS_NEW
