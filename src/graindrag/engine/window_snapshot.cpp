// SPDX-License-Identifier: MIT
// What a window of steps changes, saved as the window's first step reaches it (engine layer).
#include "graindrag/engine/window_snapshot.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace graindrag::engine {
namespace {

/// to[first, last) = from[first, last). Saving a window's ranges writes what is read back only
/// if the window is undone (rarely): non-temporal stores send it to memory without first reading
/// the destination's lines and without evicting the window's working set from the caches.
template <class T>
void copy_range(const std::vector<T>& from, std::vector<T>& to, std::size_t first, std::size_t last,
                bool streaming = false) {
    const auto* src = reinterpret_cast<const char*>(from.data() + first);
    auto* dst = reinterpret_cast<char*>(to.data() + first);
    std::size_t bytes = (last - first) * sizeof(T);
#if defined(__SSE2__)
    if (streaming) {
        // Head up to dst's 16-byte alignment (the elements are 4, 8, 16 or 32 bytes long).
        const std::size_t head = std::min(bytes, (16 - reinterpret_cast<std::uintptr_t>(dst) % 16) % 16);
        std::memcpy(dst, src, head);
        src += head, dst += head, bytes -= head;
        for (; bytes >= 16; src += 16, dst += 16, bytes -= 16)
            _mm_stream_si128(reinterpret_cast<__m128i*>(dst), _mm_loadu_si128(reinterpret_cast<const __m128i*>(src)));
    }
#else
    (void)streaming;
#endif
    std::memcpy(dst, src, bytes);
}

}  // namespace

void WindowSnapshot::begin(const Disks& disks, const NeighborList& list) {
    disk_ranges_.clear();
    spring_ranges_.clear();
    fixed_load_.clear();
    const std::size_t n = disks.n_mobile;
    position_.resize(n);
    velocity_.resize(n);
    image_x_.resize(n);
    angle_.resize(n);
    angular_velocity_.resize(n);
    load_.resize(n);
    spring_.resize(list.pair_spring.size());
    fixed_load_.assign(disks.load.begin() + static_cast<std::ptrdiff_t>(n), disks.load.end());
}

void WindowSnapshot::save_disks(const Disks& disks, std::size_t first, std::size_t last) {
    last = std::min(last, disks.n_mobile);
    if (first >= last) return;
    copy_range(disks.position, position_, first, last, true);
    copy_range(disks.velocity, velocity_, first, last, true);
    copy_range(disks.image_x, image_x_, first, last, true);
    copy_range(disks.angle, angle_, first, last, true);
    copy_range(disks.angular_velocity, angular_velocity_, first, last, true);
    copy_range(disks.load, load_, first, last, true);
    disk_ranges_.push_back({first, last});
}

void WindowSnapshot::save_springs(const NeighborList& list, std::size_t first, std::size_t last) {
    if (first >= last) return;
    copy_range(list.pair_spring, spring_, first, last, true);
    spring_ranges_.push_back({first, last});
}

void WindowSnapshot::finish() const {
#if defined(__SSE2__)
    _mm_sfence();  // the non-temporal stores complete before anything reads them
#endif
}

void WindowSnapshot::restore(Disks& disks, NeighborList& list) const {
    finish();
    for (const Range& r : disk_ranges_) {
        copy_range(position_, disks.position, r.first, r.last);
        copy_range(velocity_, disks.velocity, r.first, r.last);
        copy_range(image_x_, disks.image_x, r.first, r.last);
        copy_range(angle_, disks.angle, r.first, r.last);
        copy_range(angular_velocity_, disks.angular_velocity, r.first, r.last);
        copy_range(load_, disks.load, r.first, r.last);
    }
    for (const Range& r : spring_ranges_) copy_range(spring_, list.pair_spring, r.first, r.last);
    std::copy(fixed_load_.begin(), fixed_load_.end(),
              disks.load.begin() + static_cast<std::ptrdiff_t>(disks.n_mobile));  // (none if begin() threw)
}

std::size_t WindowSnapshot::memory_bytes() const {
    return heap_bytes(position_) + heap_bytes(velocity_) + heap_bytes(image_x_) + heap_bytes(angle_) +
           heap_bytes(angular_velocity_) + heap_bytes(load_) + heap_bytes(fixed_load_) + heap_bytes(spring_) +
           heap_bytes(disk_ranges_) + heap_bytes(spring_ranges_);
}

}  // namespace graindrag::engine
