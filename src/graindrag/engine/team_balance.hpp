// SPDX-License-Identifier: MIT
// Which force blocks (and so which disks) each thread of a team takes, by measured speed (engine).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#else
#include <chrono>
#endif

namespace graindrag::engine {

/// A cheap monotonic tick count for the team's timers (the TSC on x86, else steady_clock's
/// nanoseconds): only ratios of ticks measured on the same machine are used.
inline std::uint64_t team_ticks() {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

/// One block's measure of one step, for TeamBalance::record.
struct BlockLoad {
    double ticks = 0.0;     ///< time the block's disk–disk pass took on its thread
    double work = 0.0;      ///< a speed-free size: rows + pairs + 6 × contacts (see record)
    std::size_t rows = 0;   ///< its mobile disks, which its thread also kicks and drifts
};

/// The contiguous runs of force blocks [first_block[t], first_block[t + 1]) that the threads
/// t of a team take, each thread also kicking and drifting the disks of its blocks (so a disk's
/// cache lines stay on one core). Results never depend on it: a block's arithmetic and the
/// order in which its forces are added are fixed, whoever runs it.
///
/// Why: the cores of a VM (or of a shared node) run at different speeds for minutes at a time
/// — on the benchmark machine one ran the same single-thread job 30–45% slower than the other
/// in some hours and within 6% in others — and with an even split the faster thread waits at
/// every synchronisation. After each step record() is given every thread's measured times. Over
/// a window of `settle_steps` steps it takes the median of each thread's slowness (busy time
/// per unit of `work` of its blocks) and of each block's cost (its time plus its rows' share of
/// the kick-drift, at its thread's slowness; medians, so that a step the machine interrupted
/// does not count), and moves to the contiguous split that minimises the predicted slowest
/// thread when that is at least `min_gain` faster than the current one. A move costs the moved
/// disks' cache lines, so the first `warm_up_steps` after it are not measured.
///
/// The split is only as fine as the blocks: with 4 blocks (N = 10⁴) two threads can only go
/// from 2 + 2 to 3 + 1, which pays only when one core is more than twice as slow; from
/// N ≈ 10⁵ on (32 and more blocks) it follows speed differences of a few per cent.
class TeamBalance {
public:
    static constexpr double min_gain = 0.04;   ///< predicted gain that justifies a move
    static constexpr int warm_up_steps = 4;    ///< not measured after a move
    static constexpr int settle_steps = 16;    ///< steps whose medians decide a move

    /// The split for a team of `n_threads` over `n_blocks` blocks; even (as `omp for
    /// schedule(static)` would cut it) on first use and whenever the shape changes.
    const std::vector<std::size_t>& partition(std::size_t n_threads, std::size_t n_blocks);

    /// After a step run with partition(): each block's load, each thread's kick-drift time, and
    /// the disk–intruder time (0 if none) with the thread that ran it. Updates the estimates and
    /// possibly the partition.
    void record(const std::vector<BlockLoad>& blocks, const std::vector<double>& kick_drift_ticks,
                double intruder_ticks);

    /// Fix the split (tests and benchmarks): record() then leaves it alone. `first_block` must
    /// start at 0, end at the block count, and not decrease.
    void pin(std::vector<std::size_t> first_block);

private:
    /// Predicted slowest thread of a split, the intruder's contacts added to thread `extra_on`.
    [[nodiscard]] double makespan(const std::vector<std::size_t>& split, std::size_t extra_on) const;
    /// Best contiguous split (binary search on the makespan with a greedy fill, the intruder on
    /// each thread in turn): the predicted makespan and the split.
    [[nodiscard]] double best_split(std::vector<std::size_t>& split) const;

    std::vector<std::size_t> first_block_;
    std::vector<double> ticks_per_work_;  ///< per thread: its slowness, median of the last window
    std::vector<double> block_cost_;      ///< per block: its cost in units of work, likewise
    double intruder_ticks_ = 0.0;         ///< the disk–intruder contacts' time, likewise
    std::vector<double> slowness_samples_, cost_samples_, intruder_samples_;  ///< the window
    std::size_t n_samples_ = 0;
    int records_since_move_ = 0;
    bool pinned_ = false;
};

}  // namespace graindrag::engine
