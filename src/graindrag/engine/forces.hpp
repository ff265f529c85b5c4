// SPDX-License-Identifier: MIT
// Contact forces of one step: disk–disk, disk–wall grain and disk–intruder (engine layer).
#pragma once

#include <cstdint>
#include <vector>

#include "graindrag/engine/disks.hpp"
#include "graindrag/engine/intruder.hpp"
#include "graindrag/engine/neighbor_list.hpp"
#include "graindrag/engine/params.hpp"
#include "graindrag/geometry/box.hpp"

namespace graindrag::engine {

/// Diagnostics of one force evaluation.
struct ForceStats {
    double max_overlap = 0.0;          ///< largest δ over all contacts         [d]
    std::int64_t max_overlap_disk = -1;  ///< a disk of that contact
    std::int64_t inside_intruder = -1;   ///< a disk whose centre is inside the ellipse, or −1
    std::size_t n_contacts = 0;        ///< touching disk–disk pairs
};

/// The mobile disks [row_begin, row_end) of one force block and their pairs [pair_begin,
/// pair_end) in the neighbour list.
struct BlockRange {
    std::uint32_t row_begin = 0, row_end = 0;
    std::size_t pair_begin = 0, pair_end = 0;
};

/// A force on a disk outside the block that found it (see compute_forces), applied after
/// the blocks in the order it was found.
struct SpilledForce {
    double force_x = 0.0;  ///< [k_n d]
    double force_y = 0.0;
    double torque = 0.0;   ///< [k_n d²]
    std::uint32_t disk = 0;
};

/// One thread's work space for the chunk of pairs in hand, reused by every block it runs and
/// across steps (per thread, not per block: 100 kB per copy, and 16 copies would not fit the
/// core's L2 cache). Cache-line aligned: the threads' copies lie side by side.
struct alignas(64) ContactChunk {
    static constexpr std::size_t chunk = 1024;  ///< pairs screened before their contacts run
    // One entry per touching pair k of the current chunk (structure of arrays, so that the
    // contact law runs as one vector loop):
    std::vector<std::uint32_t> touching;        ///< its pair's offset in the chunk
    std::vector<std::uint32_t> disk_i, disk_j;  ///< its disks (portable build)
    std::vector<Pair> contact_pair;             ///< its disks (i, j) as one record (AVX-512)
    std::vector<double> contact_dx, contact_dy;  ///< r_ij                              [d]
    std::vector<double> contact_dist2;           ///< |r_ij|² (portable build)         [d²]
    std::vector<double> spring;                 ///< ξ before, then after this step      [d]
    std::vector<double> dvx, dvy;               ///< v_i − v_j (portable build only)     [d/τ]
    std::vector<double> fx, fy;                 ///< force on i (portable build)      [k_n d]
    std::vector<double> torque_i, torque_j;     ///< (portable build)              [k_n d²]
    std::vector<double> contact_load;           ///< (F_x, F_y, T_i, T_j) per contact (AVX-512)
    std::vector<double> overlap;                ///< (portable build)                   [d]
    double max_overlap = 0.0;                   ///< the chunk's largest (AVX-512 kernel)   [d]
    std::int64_t max_overlap_contact = -1;      ///< its first contact k, or −1
    std::vector<SpilledForce> chunk_spills;     ///< the chunk's, before they join the block's
    /// Every array at least `n` long (no allocation once sized).
    void size_for(std::size_t n);
    [[nodiscard]] std::size_t memory_bytes() const;
};

/// Per-block state of the disk–disk pass, kept across steps.
/// Cache-line aligned: neighbouring blocks belong to different threads.
struct alignas(64) ForceBlock {
    /// The list's pairs in this block whose spring may be non-zero (those that touched at the
    /// last evaluation), ascending: when such a contact opens its spring is cleared from here,
    /// so that the sparse screening never reads or writes the springs of the other pairs.
    std::vector<std::uint32_t> spring_pairs, next_spring_pairs;
    bool spring_pairs_valid = false;  ///< false after a dense screening (which clears itself)
    std::vector<SpilledForce> spilled;
    double max_overlap = 0.0;
    std::int64_t max_overlap_disk = -1;
    std::size_t n_contacts = 0;  ///< touching pairs of the block at the last evaluation
    std::size_t n_pairs = 0;     ///< its candidate pairs then
    std::uint64_t ticks = 0;     ///< team_ticks() its last evaluation took (TeamBalance)
    /// max (j − i) over the block's pairs of two mobile disks, found after each rebuild: how
    /// far ahead of its rows the block's partners lie in the numbering (the software
    /// prefetch's lookahead).
    std::uint32_t partner_reach = 0;
};

/// Scratch reused across steps (no allocation per step once sized).
struct ForceScratch {
    std::vector<ForceBlock> blocks;
    std::vector<ContactChunk> chunk_work;  ///< one per thread of the largest team
    std::vector<Vec2> intruder_force;     ///< on candidate disk from the intruder
    std::vector<double> intruder_torque;  ///< on the candidate disk
    double intruder_max_overlap = 0.0;    ///< largest disk–intruder δ                [d]
    std::int64_t intruder_max_overlap_disk = -1;
    std::int64_t inside_intruder = -1;    ///< a disk with its centre inside, or −1
    /// The list (and its spring_generation) that the blocks' spring_pairs describe; when the
    /// list was rebuilt or its springs set, the blocks find their spring_pairs again.
    const NeighborList* springs_list = nullptr;
    std::uint64_t springs_generation = 0;
    bool find_spring_pairs = true;  ///< this evaluation finds them (set by prepare_forces)
    /// Each block's rows and pairs, found by prepare_forces when the list was rebuilt.
    std::vector<BlockRange> ranges;
    /// Thread t of a team of T runs the blocks [first_block[t], first_block[t + 1]) (set by the
    /// time loop from TeamBalance); if it does not describe the team and the blocks, the blocks
    /// are cut evenly. Never changes a result.
    std::vector<std::size_t> first_block;
    std::uint64_t intruder_ticks = 0;  ///< team_ticks() the disk–intruder contacts took
    [[nodiscard]] std::size_t memory_bytes() const;
};

/// Rows (first disk of a pair) per block: the mobile disks are cut into a fixed number of
/// contiguous blocks (force_block_range) that depends on n_mobile only — never on the thread count or on the
/// neighbour list — so the summation order, and hence every bit of the result, is the same
/// for any number of threads and across restarts.
std::size_t force_block_count(std::size_t n_mobile);
/// First mobile disk of block b of n_blocks (b = n_blocks: n_mobile): n_mobile·b/n_blocks rounded
/// down to a multiple of 8, so that no cache line of a per-disk array is written by two blocks.
std::uint32_t force_block_first_row(std::size_t n_mobile, std::size_t n_blocks, std::size_t b);

/// Evaluate all contact forces at the current positions and velocities and update the
/// springs (so call exactly once per step).
///
/// Disk–disk pass, one block of rows at a time (blocks run in parallel, no atomics): chunks of
/// the candidate pairs are screened branch-free for overlap and compacted, then the contact
/// law runs over the touching pairs only and adds F to disk i and −F to disk j at once
/// (Newton's third law). A disk j beyond the block (including the fixed wall grains) receives
/// its share through the block's spill list, applied after all blocks in block order. Every
/// disk's force is thus a fixed sequence of additions: its own block's contacts in (i, j)
/// order, then the spills in block order. The intruder's candidates follow, serially in
/// candidate order. `mobile_forces_cleared`: the mobile disks' forces and torques are already
/// zero (kick_drift_disks leaves them so), and only the fixed grains' are cleared here.
ForceStats compute_forces(const EngineParams& params, const geometry::Box& box, Disks& disks,
                          Intruder& intruder, NeighborList& list, ForceScratch& scratch,
                          bool mobile_forces_cleared = false);

/// compute_forces in its parts, for a time loop that runs the disk–disk pass inside a team of
/// threads it has already started (Simulation::run: one parallel region per step instead of
/// two; a fork-join costs ~3 µs on two cores). In order:
///  - prepare_forces (serial): checks the list, sizes the blocks;
///  - the forces of the fixed grains cleared (clear_fixed_forces) and those of the mobile disks
///    too (kick_drift_disks leaves them so);
///  - disk_forces_of_team, called by every thread of the team (each thread its run of blocks,
///    scratch.first_block or an even cut, then the disk–intruder contacts on the first thread
///    done; outside a parallel region one thread does it all); the team must synchronise after it;
///  - finish_forces (serial): the spills, the intruder's forces on the disks, the statistics.
/// The result is compute_forces's, bit for bit.
void prepare_forces(const Disks& disks, const NeighborList& list, ForceScratch& scratch);
void clear_fixed_forces(Disks& disks);
void disk_forces_of_team(const EngineParams& params, const geometry::Box& box, Disks& disks,
                         Intruder& intruder, NeighborList& list, ForceScratch& scratch);
ForceStats finish_forces(Disks& disks, const Intruder& intruder, const NeighborList& list,
                         const ForceScratch& scratch);

/// Whether the next evaluation would look for the pairs that hold a spring anew (the list was
/// rebuilt or its springs set since the last one): prepare_forces's test, without its effect.
[[nodiscard]] bool forces_need_spring_search(const Disks& disks, const NeighborList& list,
                                             const ForceScratch& scratch);
/// Software prefetches of a block's pass (speed only): by the bed's size (the disks ahead of
/// the rows from N = 16384, the springs to be gathered from 65536), or none (all of it is in
/// the cache already).
enum class BlockPrefetch { by_bed_size, none };
/// One force block's part of disk_forces_of_team, on the calling thread's work space, for a
/// time loop that runs the blocks of several steps in its own order (Simulation's wavefront):
/// the same arithmetic, and the block's spill list refilled with this evaluation's spills.
void disk_forces_of_block(const EngineParams& params, const geometry::Box& box, Disks& disks,
                          NeighborList& list, ForceScratch& scratch, std::size_t block,
                          BlockPrefetch prefetch = BlockPrefetch::by_bed_size);
/// disk_forces_of_team's disk–intruder part alone (serial, after the blocks).
void intruder_forces(const EngineParams& params, const geometry::Box& box, const Disks& disks,
                     Intruder& intruder, NeighborList& list, ForceScratch& scratch);
/// The spills of the blocks [first_block, last_block) to the disks [first, last), in block
/// order: finish_forces's spill additions for those disks, where no other block spills to them.
void add_block_spills(Disks& disks, const ForceScratch& scratch, std::size_t first_block,
                      std::size_t last_block, std::uint32_t first, std::uint32_t last);

/// finish_forces's spills and intruder forces for the disks [first, last) only, the same
/// additions in the same order (a team's threads finish their own disks in parallel; the fixed
/// grains and the statistics are left to finish_forces).
void finish_forces_of_rows(Disks& disks, const Intruder& intruder, const NeighborList& list,
                           const ForceScratch& scratch, std::uint32_t first, std::uint32_t last);

/// Elastic energy stored in the contacts: Σ ½ k_n δ² + ½ k_t ξ² over disk–disk and
/// disk–intruder contacts (for the energy-conservation checks; O(pairs), not in the time loop).
double contact_potential_energy(const EngineParams& params, const geometry::Box& box,
                                const Disks& disks, const Intruder& intruder,
                                const NeighborList& list);

}  // namespace graindrag::engine
