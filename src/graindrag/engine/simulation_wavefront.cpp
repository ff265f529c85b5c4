// SPDX-License-Identifier: MIT
// The time loop's wavefront: several steps in one pass over a large bed (engine layer).
//
// Beyond the last-level cache a step costs what it moves through memory (docs/performance.md,
// session 11): about 370 bytes per grain, twice over the disks (kick-drift, then forces). The
// wavefront runs a pass of W steps as W fronts that sweep the force blocks together, each a
// few blocks behind the one before, so that a block's data come from memory once per pass and
// are reused by the W steps while they are still in the cache.
//
// Why the order is allowed. The list is half (i < j) and numbered in space-filling strips, so
// the pairs of block b reach no further than block b + L (L, the reach, found after each
// rebuild). Step k at block b needs the positions of step k in blocks b … b + L and, for its
// kick, the forces of step k − 1 on block b complete: its own contacts (block b's pass) and the
// spills from blocks b − L … b − 1. At sweep t the steps go in order, step k kicking and
// drifting block t − kL and then taking the forces of block t − kL − L: so step k − 1 has just
// taken the forces of block t − kL, the last that step k's kick of that block waits for, and
// step k + 1 kicks block t − kL − L only after step k's forces there. Every step finds what it
// needs done and nothing it reads changed by a later step. The arithmetic per disk is that of
// run()'s ordinary step: the same kick-drift per block range, the same contact law, the spills
// added in the same block order; so the trajectory is the same, bit for bit (tested).
//
// Passes in both directions. A pass's first front reads the whole bed from memory, and at
// N = 1.6·10⁵ it took 2.5× as long per block as the later fronts, which find the blocks in
// the cache (session 16). What the last pass, ordinary step or rebuild touched last is still
// in the L3 cache (8–16 MB here), so each pass sweeps back the way the last one came. In a
// descending pass step k kicks, drifts and takes the forces of block B − 1 − (t − kL) at
// sweep t, all three at once: blocks b + 1 … b + L, whose positions the forces of b need, it
// has drifted before, and step k + 1 reaches them only L sweeps later; the spills into b
// come from blocks b − L … b − 1, which step k − 1 has passed by the time step k kicks b
// (it runs L blocks ahead, and first in each sweep). Each disk again gets its own block's
// contacts, then the spills in block order, as in the ordinary step.
//
// Why it may be undone. run() decides at every step from the step's max |v| whether the list
// is still valid, before that step's forces; in a pass the forces of early blocks come before
// the kicks of late ones. A window of one or more passes therefore saves what it changes
// (WindowSnapshot, range by range as its first step reaches it); each pass takes only as many
// steps as the displacement bound, grown at twice the last max |v|, stays clear of the skin
// for (near the skin the exact displacement, where it is below the bound), and afterwards
// replays run()'s decisions from its steps' max |v|: if a step would have needed a rebuild
// (or its forces blew up) the window is undone and its steps are taken the ordinary way. The
// snapshot costs a stream to memory; several passes share one.
//
// On a team of threads. Each thread runs a run of consecutive steps of each pass (pass_share:
// the first thread fewer, for its first front reads the bed from memory), in the order above,
// so that a block goes from one step to the next in its thread's cache and between threads
// once per block. Before the first step k of its run kicks block b, a thread waits (spinning)
// until step k − 1, the previous thread's last, has taken the forces that the one-thread order
// would have taken before that moment: ascending, those of blocks 0 … b; descending, those of
// blocks B − 1 … b − L. That is all the order above relies on: step k − 1 then neither needs
// block b's positions of before nor adds to its loads or spills, and step k + 1, waiting in
// the same way on step k (or following it in the same thread), does not touch what step k
// still reads. Every addition is again the ordinary step's, in the same order: the trajectory
// is the same, bit for bit, on any number of threads (tested). (On a team an ordinary step
// ends with each thread at the top of its own blocks: the passes' directions then only guess
// where the cache is warm.)
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <new>
#include <thread>
#include <utility>

#include <fmt/format.h>
#ifdef GRAINDRAG_OPENMP
#include <omp.h>
#endif

#include "graindrag/core/error.hpp"
#include "graindrag/engine/integrator.hpp"
#include "graindrag/engine/simulation.hpp"

namespace graindrag::engine {
namespace {

/// The block of row `row` (the blocks' row ranges ascend and tile [0, n_mobile)).
std::size_t block_of(const std::vector<BlockRange>& ranges, std::uint32_t row) {
    const auto it = std::upper_bound(ranges.begin(), ranges.end(), row,
                                     [](std::uint32_t r, const BlockRange& b) { return r < b.row_begin; });
    return static_cast<std::size_t>(it - ranges.begin()) - 1;
}

/// L: how many blocks ahead of its own the partners of a block's pairs lie, at most (the fixed
/// wall grains, which do not move, left out).
std::size_t partner_block_reach(const NeighborList& list, const std::vector<BlockRange>& ranges,
                                std::size_t n_mobile) {
    std::size_t reach = 0;
    for (std::size_t b = 0; b < ranges.size(); ++b) {
        std::uint32_t last = 0;
        for (std::size_t p = ranges[b].pair_begin; p < ranges[b].pair_end; ++p)
            if (list.pairs[p].j < n_mobile) last = std::max(last, list.pairs[p].j);
        if (last >= ranges[b].row_end) reach = std::max(reach, block_of(ranges, last) - b);
    }
    return reach;
}

/// Wait until `progress` reaches `blocks` (another thread's step publishes it with release
/// after each block's forces; the acquire here makes those forces visible).
/// Spins a while (about 30 µs on this CPU), then yields: with more threads than free cores the
/// step waited for needs the core. Returns false once `abort` is set (a thread of the team
/// threw, so the blocks waited for may never come): the waiting thread then leaves its share,
/// so that no step changes a block that the window's first step has not saved.
[[nodiscard]] bool wait_for(const WavefrontProgress& progress, std::size_t blocks, const std::atomic<bool>& abort) {
    for (std::size_t spins = 0; progress.blocks.load(std::memory_order_acquire) < blocks; ++spins) {
        if (abort.load(std::memory_order_relaxed)) return false;
        if (spins >= 1024) {
            std::this_thread::yield();
            continue;
        }
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }
    return true;
}

/// Thread tid's steps [begin, end) of a pass of `steps` on a team of n_threads (at most
/// `steps`): consecutive steps, so that a block goes from one step to the next in its thread's
/// cache, with one hand-over per block between threads. The first front, which reads the bed
/// from memory, counts as 2.4 later ones (its time at N = 10⁶, docs/performance.md, session
/// 17): the first thread takes fewer steps.
std::pair<std::size_t, std::size_t> pass_share(std::size_t steps, std::size_t tid, std::size_t n_threads) {
    if (n_threads < 2) return {0, steps};
    constexpr double first_front = 2.4;
    const double balanced = (static_cast<double>(steps) + first_front - 1.0) / static_cast<double>(n_threads) -
                            (first_front - 1.0);
    const auto n_first = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(0.0, std::round(balanced))), 1,
                                                 steps - (n_threads - 1));
    if (tid == 0) return {0, n_first};
    const std::size_t rest = steps - n_first;
    return {n_first + rest * (tid - 1) / (n_threads - 1), n_first + rest * tid / (n_threads - 1)};
}

}  // namespace

void Simulation::set_wavefront_depth(std::size_t depth) {
    if (depth > wavefront_max_depth)
        throw ConfigError(fmt::format("wavefront depth {}: must be 0 … {} (0 = auto, 1 = off)", depth, wavefront_max_depth));
    wavefront_depth_ = depth;
}

void Simulation::set_wavefront_passes(std::size_t passes) {
    if (passes > wavefront_max_passes)
        throw ConfigError(fmt::format("wavefront passes {}: must be 0 … {} (0 = auto)", passes, wavefront_max_passes));
    wavefront_passes_ = passes == 0 ? wavefront_auto_passes : passes;
}

void Simulation::set_wavefront_cache_budget(std::size_t bytes) {
    if (bytes == 0) throw ConfigError("wavefront cache budget 0 bytes: must be > 0");
    wavefront_cache_budget_ = bytes;
}

void Simulation::set_wavefront_guard(double speed_factor) {
    if (!(speed_factor >= 0.0) || !std::isfinite(speed_factor))
        throw ConfigError(fmt::format("wavefront guard {}: must be a finite factor >= 0", speed_factor));
    wavefront_guard_ = speed_factor;
}

std::size_t Simulation::wavefront_depth() const {
    if (state_.intruder.present) return 1;
    if (wavefront_depth_ > 0) return wavefront_depth_;
    const std::size_t from =
        team_size_for(state_.disks.size()) > 1 ? wavefront_min_disks_team : wavefront_min_disks;
    return state_.disks.n_mobile >= from ? wavefront_auto_depth : 1;
}

std::size_t Simulation::wavefront_guarded_steps(double bound, double speed2, std::size_t most) const {
    const double guard_speed2 = wavefront_guard_ * wavefront_guard_ * speed2;
    std::size_t steps = 0;
    while (steps < most) {
        bound = grown_displacement_bound(bound, guard_speed2);
        if (list_.stale(bound * bound, state_.disks, state_.intruder)) break;
        ++steps;
    }
    return steps;
}

double Simulation::wavefront_exact_bound(double bound) const {
    const Disks& d = state_.disks;
    const double exact2 = max_displacement2(state_.box, d, list_.reference_positions(), 0, d.n_mobile);
    return std::min(bound, std::sqrt(exact2));
}

void Simulation::wavefront_kick_block(std::size_t step, std::size_t b, std::size_t reach, bool fused_first,
                                      double* max_speed2) {
    Disks& d = state_.disks;
    const BlockRange& r = scratch_.ranges[b];
    if (step == 0)
        snapshot_.save_disks(d, r.row_begin, r.row_end);  // the forces of before: complete
    else
        add_block_spills(d, scratch_, b >= reach ? b - reach : 0, b, r.row_begin, r.row_end);
    const double dt = params_.dt;
    const double v2 = kick_drift_disk_range_speed(state_.box, d, r.row_begin, r.row_end, 0.5 * dt,
                                                  params_.basal_mu * params_.gravity, dt, step > 0 || fused_first);
    if (std::isnan(v2) || v2 > max_speed2[step]) max_speed2[step] = v2;  // a NaN wins and stays
}

void Simulation::wavefront_forces_of_block(std::size_t step, std::size_t b, bool first_front, bool* blow_up) {
    const BlockRange& r = scratch_.ranges[b];
    if (step == wavefront_fault_.step && b == wavefront_fault_.block) [[unlikely]]
        throw std::bad_alloc();  // inject_wavefront_fault (tests)
    if (step == 0) snapshot_.save_springs(list_, r.pair_begin, r.pair_end);
    // A pass's first front finds the disks ahead and the springs in memory, as an ordinary step
    // does; the later ones find them in the cache, where the prefetches only cost instructions.
    disk_forces_of_block(params_, state_.box, state_.disks, list_, scratch_, b,
                         first_front ? BlockPrefetch::by_bed_size : BlockPrefetch::none);
    blow_up[step] = blow_up[step] || scratch_.blocks[b].max_overlap > params_.max_overlap;
}

void Simulation::run_wavefront_pass_ascending(std::size_t first, std::size_t steps, std::size_t reach,
                                              bool fused_first, double* max_speed2, bool* blow_up,
                                              WavefrontProgress* progress, const std::atomic<bool>* abort,
                                              std::size_t tid, std::size_t n_threads) {
    const std::size_t n_blocks = scratch_.ranges.size(), lag = reach;
    const std::size_t n_sweeps = n_blocks + reach + (steps - 1) * lag;
    const auto [k_begin, k_end] = pass_share(steps, tid, n_threads);
    for (std::size_t t = 0; t < n_sweeps; ++t) {
        for (std::size_t k = k_begin; k < k_end && k * lag <= t; ++k) {  // the steps in order
            const std::size_t b = t - k * lag;
            if (b < n_blocks) {
                // Step k − 1's forces of 0 … b.
                if (k == k_begin && k > 0 && !wait_for(progress[k - 1], b + 1, *abort)) return;
                wavefront_kick_block(first + k, b, reach, fused_first, max_speed2);
            }
            if (b >= reach && b - reach < n_blocks) {
                wavefront_forces_of_block(first + k, b - reach, k == 0, blow_up);
                if (k + 1 == k_end && k_end < steps) progress[k].blocks.store(b - reach + 1, std::memory_order_release);
            }
        }
    }
}

void Simulation::run_wavefront_pass_descending(std::size_t first, std::size_t steps, std::size_t reach,
                                               bool fused_first, double* max_speed2, bool* blow_up,
                                               WavefrontProgress* progress, const std::atomic<bool>* abort,
                                               std::size_t tid, std::size_t n_threads) {
    const std::size_t n_blocks = scratch_.ranges.size(), lag = reach;
    const std::size_t n_sweeps = n_blocks + (steps - 1) * lag;
    const auto [k_begin, k_end] = pass_share(steps, tid, n_threads);
    for (std::size_t t = 0; t < n_sweeps; ++t) {
        for (std::size_t k = k_begin; k < k_end && k * lag <= t; ++k) {
            const std::size_t from_top = t - k * lag;
            if (from_top >= n_blocks) continue;
            const std::size_t b = n_blocks - 1 - from_top;
            // Step k − 1's forces of B − 1 … b − L (of all blocks near the bottom), counted from the top.
            if (k == k_begin && k > 0 && !wait_for(progress[k - 1], n_blocks - (b >= lag ? b - lag : 0), *abort))
                return;
            wavefront_kick_block(first + k, b, reach, fused_first, max_speed2);
            wavefront_forces_of_block(first + k, b, k == 0, blow_up);
            if (k + 1 == k_end && k_end < steps) progress[k].blocks.store(from_top + 1, std::memory_order_release);
        }
    }
}

void Simulation::run_wavefront_pass(bool descending, std::size_t first, std::size_t steps, std::size_t reach,
                                    bool fused_first, double* max_speed2, bool* blow_up) {
    const auto pass = [&](WavefrontProgress* progress, const std::atomic<bool>* abort, std::size_t tid,
                          std::size_t n_threads) {
        if (descending)
            run_wavefront_pass_descending(first, steps, reach, fused_first, max_speed2, blow_up, progress, abort,
                                          tid, n_threads);
        else
            run_wavefront_pass_ascending(first, steps, reach, fused_first, max_speed2, blow_up, progress, abort,
                                         tid, n_threads);
    };
    const std::size_t n_team = std::min(team_size_for(state_.disks.size()), steps);
    if (n_team < 2) {
        pass(nullptr, nullptr, 0, 1);
        return;
    }
    std::array<WavefrontProgress, wavefront_max_depth> progress;
    std::atomic<bool> abort{false};
    std::exception_ptr failure;  // the first thread's that threw (an allocation), thrown after the team
    std::size_t team = 1;
#ifdef GRAINDRAG_OPENMP
#pragma omp parallel num_threads(static_cast<int>(n_team))
#endif
    {
        // The team may be smaller than asked for: the steps are dealt among those there are.
        const auto n_threads = static_cast<std::size_t>(team_size());
        try {
            pass(progress.data(), &abort, static_cast<std::size_t>(thread_index()), n_threads);
        } catch (...) {
#ifdef GRAINDRAG_OPENMP
#pragma omp critical(graindrag_wavefront_failure)
#endif
            if (!failure) failure = std::current_exception();
            abort.store(true, std::memory_order_relaxed);
        }
        if (thread_index() == 0) team = n_threads;
    }
    if (failure) std::rethrow_exception(failure);
    if (team > 1) ++wavefront_team_passes_;
}

std::size_t Simulation::wavefront_auto_fronts(std::size_t reach) const {
    // The bytes of one block that a front reads and writes: the disks' arrays per row, and per
    // pair (i, j), its spring and r_i + r_j.
    const Disks& d = state_.disks;
    constexpr std::size_t bytes_per_row = 2 * sizeof(Vec2) + sizeof(int) + 5 * sizeof(double) + sizeof(Load);
    constexpr std::size_t bytes_per_pair = sizeof(Pair) + 2 * sizeof(double);
    const std::size_t n_blocks = std::max<std::size_t>(scratch_.ranges.size(), 1);
    const std::size_t block_bytes = (d.n_mobile * bytes_per_row + list_.pairs.size() * bytes_per_pair) / n_blocks;
    const std::size_t footprint = std::max<std::size_t>(reach, 1) * std::max<std::size_t>(block_bytes, 1);
    return std::clamp(wavefront_cache_budget_ / footprint, wavefront_auto_depth, wavefront_max_depth);
}

void Simulation::undo_wavefront_window(std::size_t depth) {
    snapshot_.restore(state_.disks, list_);
    // The blocks' lists of the pairs holding a spring describe the last step of the window:
    // found again at the next evaluation.
    for (ForceBlock& blk : scratch_.blocks) blk.spring_pairs_valid = false;
    ++wavefront_rollbacks_;
    wavefront_undone_steps_ += depth;
    // The ordinary steps that follow (at least one) recompute what the window left in the
    // blocks and the fixed grains' loads (spills, statistics) before reading it.
    wavefront_cooldown_ = std::max<std::size_t>(depth, 1);
}

std::uint64_t Simulation::run_wavefront_steps(std::uint64_t max_steps, bool fused_first) {
    Disks& d = state_.disks;
    if (max_steps < 2 || wavefront_depth() < 2 || !std::isfinite(last_max_speed2_)) return 0;
    // Right after a rebuild (or new springs) the ordinary step finds the springs' pairs first.
    if (forces_need_spring_search(d, list_, scratch_)) return 0;
    prepare_forces(d, list_, scratch_);
    const std::vector<BlockRange>& ranges = scratch_.ranges;
    const std::size_t n_blocks = ranges.size();
    if (wavefront_reach_build_ != list_.rebuild_count) {
        wavefront_reach_ = partner_block_reach(list_, ranges, d.n_mobile);
        wavefront_reach_build_ = list_.rebuild_count;
    }
    const std::size_t reach = wavefront_reach_, lag = reach;  // blocks between the fronts
    const std::size_t fronts = static_cast<std::size_t>(std::min<std::uint64_t>(
        max_steps, wavefront_depth_ > 0 ? wavefront_depth_ : wavefront_auto_fronts(reach)));
    const std::size_t max_depth =
        static_cast<std::size_t>(std::min<std::uint64_t>(max_steps, fronts * wavefront_passes_));
    wavefront_fronts_ = fronts;
    // The guard: the bound grown at twice (wavefront_guard_) the last step's fastest disk must
    // stay clear of the skin for all the pass's steps; near a rebuild the pass is shortened to
    // the steps for which it does.
    std::size_t steps = wavefront_guarded_steps(displacement_bound_, last_max_speed2_, fronts);
    // The bound would shorten the pass: the exact displacement may not (read once per step: an
    // ordinary step that took it leaves it in displacement_bound_).
    if (steps < fronts && exact_bound_step_ != state_.step) {
        displacement_bound_ = wavefront_exact_bound(displacement_bound_);
        exact_bound_step_ = state_.step;
        steps = wavefront_guarded_steps(displacement_bound_, last_max_speed2_, fronts);
    }
    if (steps < 2) return 0;
    // Fronts that do not overlap save nothing (the steps follow each other, block by block):
    // auto depth leaves such beds to the ordinary step; a depth set by hand runs them (tests).
    if (wavefront_depth_ == 0 && (steps - 1) * lag >= n_blocks) return 0;

    const double dt = params_.dt;
    std::array<double, wavefront_max_depth * wavefront_max_passes> max_speed2{};
    std::array<bool, wavefront_max_depth * wavefront_max_passes> blow_up{};
    snapshot_.begin(d, list_);
    clear_fixed_forces(d);  // their spills are added once, by finish_forces after the window
    scratch_.first_block.clear();
    // The window's steps in passes of up to `fronts` steps; the state at the window's start is
    // saved by its first step. In an ascending pass, at sweep t, step k kicks and drifts block
    // t − kL, then takes the forces of block t − kL − L; in a descending one it does both for
    // block B − 1 − (t − kL) (see the header). A pass's first step finds the spills of the step
    // before complete (the previous pass has ended), as its later steps find theirs. After each
    // pass, run()'s decisions for its steps, from their max |v|: the list must have stayed
    // valid (by the bound grown from the pass's start: the exact displacement is read only
    // between passes, not per step) and no step blown up, else the window is undone; then the
    // guard, from the bound reached and the last step's max |v|, sets the next pass's steps
    // (none: the window ends).
    double bound = displacement_bound_;
    bool undo = false;
    std::size_t depth = 0;  // the window's steps so far
    // Passes alternate in direction, each starting where the last sweep over the bed ended, so
    // that the next pass's first front reads first what is still in the cache: after an
    // ordinary step or a rebuild (which end at the top block) descending, after a window that
    // ended at this step the other way from its last pass.
    bool descending = !(wavefront_last_step_ == state_.step && wavefront_last_descending_);
    try {
        while (steps > 0) {
            const std::size_t first = depth;
            run_wavefront_pass(descending, first, steps, reach, fused_first, max_speed2.data(), blow_up.data());
            ++(descending ? wavefront_descending_passes_ : wavefront_ascending_passes_);
            wavefront_last_descending_ = descending;
            descending = !descending;
            depth += steps;
            for (std::size_t step = first; step < depth && !undo; ++step) {
                bound = grown_displacement_bound(bound, max_speed2[step]);
                undo = list_.stale(bound * bound, d, state_.intruder) || blow_up[step];
            }
            if (undo || !std::isfinite(max_speed2[depth - 1])) break;
            const std::size_t most = std::min(fronts, max_depth - depth);
            steps = wavefront_guarded_steps(bound, max_speed2[depth - 1], most);
            if (most >= 2 && steps < most) {
                bound = wavefront_exact_bound(bound);
                steps = wavefront_guarded_steps(bound, max_speed2[depth - 1], most);
            }
            if (steps < 2) break;  // as for the first pass: a single step is left to run()
        }
    } catch (...) {
        // A step of a pass threw (an allocation; the team's other threads have left their
        // shares): the window is undone as for a stale list below, so that the exception leaves
        // the state of the window's start, and the ordinary step runs next.
        wavefront_fault_ = {};
        undo_wavefront_window(depth);  // (the steps of the passes completed)
        throw;
    }
    snapshot_.finish();
    if (undo) {
        undo_wavefront_window(depth);
        return 0;
    }
    for (std::size_t k = 0; k < depth; ++k) {
        state_.step += 1;
        state_.time += dt;
    }
    displacement_bound_ = bound;
    last_max_speed2_ = max_speed2[depth - 1];
    wavefront_last_step_ = state_.step;
    ++wavefront_windows_;
    wavefront_window_steps_ += depth;
    intruder_forces(params_, state_.box, d, state_.intruder, list_, scratch_);  // (none: resets)
    stats_ = finish_forces(d, state_.intruder, list_, scratch_);  // the last step's spills
    check_force_stats();
    return depth;
}

}  // namespace graindrag::engine
