// SPDX-License-Identifier: MIT
// Verlet neighbour list with skin, built from a cell list, carrying the tangential springs
// across rebuilds (engine layer).
#pragma once

#include <cstdint>
#include <vector>

#include "graindrag/core/vec2.hpp"
#include "graindrag/engine/disks.hpp"
#include "graindrag/engine/intruder.hpp"
#include "graindrag/geometry/box.hpp"

namespace graindrag::engine {

/// Candidate pair (i < j) within r_i + r_j + skin at build time.
struct Pair {
    std::uint32_t i = 0;
    std::uint32_t j = 0;
};

/// A tangential spring that outlives a rebuild, keyed by its pair (`j` = intruder_key for the
/// intruder). This is also the checkpoint format of the contact history.
struct SpringRecord {
    std::uint32_t i = 0;
    std::uint32_t j = 0;
    double spring = 0.0;  ///< ξ along t [d]
};
inline constexpr std::uint32_t intruder_key = 0xffffffffu;

/// Half neighbour list in canonical order: pairs sorted by (i, j). Canonical order makes the
/// force sums independent of when the list was rebuilt, so a restarted run (which rebuilds at
/// once) is bit-identical to an uninterrupted one, and of the thread count.
/// Semantics of the history match LAMMPS's fix neigh/history: a spring belongs to its pair and
/// is merged into the new list by (i, j); it is zeroed when the contact opens.
class NeighborList {
public:
    /// Rebuild pairs and intruder candidates; keeps the springs of surviving pairs.
    void build(const geometry::Box& box, const Disks& disks, const Intruder& intruder,
               double skin);
    /// True once some disk may have moved into range unseen: 2 max|Δr_i| > skin, or
    /// max|Δr_i| + |Δr_0| > skin for the intruder candidates.
    [[nodiscard]] bool stale(const geometry::Box& box, const Disks& disks,
                             const Intruder& intruder) const;
    /// The same test when max|Δr_i|² is already known (drift_disks computes it on the way).
    [[nodiscard]] bool stale(double max_displacement2, const Disks& disks, const Intruder& intruder) const;
    /// Disk positions at the last build (the reference of the rebuild criterion).
    [[nodiscard]] const std::vector<Vec2>& reference_positions() const { return reference_position_; }
    [[nodiscard]] bool built() const { return built_; }
    /// Heap bytes held, including the work space kept for the next build.
    [[nodiscard]] std::size_t memory_bytes() const;

    /// Contact history (non-zero springs only), sorted; and its inverse for a restart.
    [[nodiscard]] std::vector<SpringRecord> springs() const;
    void set_springs(const std::vector<SpringRecord>& records);

    // Plain arrays for the force kernels (read by engine/forces.cpp).
    std::vector<Pair> pairs;                    ///< sorted (i, j), i < j
    std::vector<double> pair_spring;            ///< ξ per pair                     [d]
    /// r_i + r_j per pair, summed as the screening would (radius[i] + radius[j]): read in
    /// sequence, it saves the screening two gathers per pair.                         [d]
    std::vector<double> pair_contact_distance;
    /// Renewed (to a value unique in the process) by build() and set_springs(): the force pass
    /// then finds again which pairs hold a spring, for it clears only those when their contact
    /// opens. Call mark_springs_edited() after editing pair_spring by hand.
    std::uint64_t spring_generation = 0;
    void mark_springs_edited();
    std::vector<std::uint32_t> intruder_candidates;  ///< disks near the intruder, sorted
    std::vector<double> intruder_spring;        ///< ξ per candidate                [d]
    std::size_t rebuild_count = 0;

private:
    /// The pairs, their springs (carried from old_contacts_) and contact distances, and the
    /// reference positions.
    void build_pairs(const geometry::Box& box, const Disks& disks, double skin);
    void build_pairs_brute_force(const geometry::Box& box, const Disks& disks, double skin);
    std::vector<Vec2> reference_position_;
    // Reused buffers (allocated again only when a count outgrows them by 6%, reserve_pair_room).
    std::vector<Pair> old_contacts_;           ///< the last list's pairs with a spring, in a build
    std::vector<double> old_contact_springs_;  ///< their springs
    std::vector<std::uint32_t> old_candidates_;  ///< the last intruder candidates, in a build
    std::vector<double> old_candidate_springs_;  ///< their springs
    /// One thread's rows of a build, on its own cache line: the threads grow them concurrently,
    /// and vector headers sharing a line made every growth a cache-line transfer.
    struct alignas(64) ThreadRows {
        std::vector<Pair> pairs;
        std::vector<std::uint32_t> cell_slot;  ///< the binning's counts, then next slots, per cell
    };
    std::vector<ThreadRows> thread_pairs_;
    std::vector<int> cell_of_;
    std::vector<std::uint32_t> cell_start_, cell_members_;
    std::vector<Vec2> cell_position_;
    std::vector<double> cell_radius_;
    Vec2 reference_intruder_{};
    double skin_ = 0.0;
    bool built_ = false;
};

}  // namespace graindrag::engine
