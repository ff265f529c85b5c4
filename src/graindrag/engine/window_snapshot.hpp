// SPDX-License-Identifier: MIT
// What a window of steps changes, saved as the window's first step reaches it (engine layer).
#pragma once

#include <cstdint>
#include <vector>

#include "graindrag/engine/disks.hpp"
#include "graindrag/engine/neighbor_list.hpp"

namespace graindrag::engine {

/// The mobile disks' dynamic state (position, periodic image, velocity, angle, ω, load) and the
/// pairs' springs at the start of a window of steps that the time loop runs in one pass over
/// the bed (Simulation's wavefront), saved range by range just before the window first changes
/// them, so that the copy costs no pass of its own. restore() puts every saved range back: the
/// window is then undone, bit for bit, and the steps run again one at a time. The fixed grains'
/// loads (the spills the window clears and adds at its end) are saved whole by begin().
class WindowSnapshot {
public:
    /// Forget the ranges, size the copies for `disks` and `list` (no allocation once warm) and
    /// save the fixed grains' loads. Where an allocation throws, nothing is left to restore.
    void begin(const Disks& disks, const NeighborList& list);
    /// Save the disks [first, last) (mobile disks only).
    void save_disks(const Disks& disks, std::size_t first, std::size_t last);
    /// Save the springs of the pairs [first, last).
    void save_springs(const NeighborList& list, std::size_t first, std::size_t last);
    /// After the last save of a window: the copies complete (they bypass the caches).
    void finish() const;
    /// Put back every range saved since begin(), and the fixed grains' loads.
    void restore(Disks& disks, NeighborList& list) const;
    /// Heap bytes held.
    [[nodiscard]] std::size_t memory_bytes() const;

private:
    struct Range {
        std::size_t first = 0, last = 0;
    };
    std::vector<Vec2> position_, velocity_;
    std::vector<int> image_x_;
    std::vector<double> angle_, angular_velocity_;
    std::vector<Load> load_, fixed_load_;
    std::vector<double> spring_;
    std::vector<Range> disk_ranges_, spring_ranges_;
};

}  // namespace graindrag::engine
