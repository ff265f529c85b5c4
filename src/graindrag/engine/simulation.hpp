// SPDX-License-Identifier: MIT
// The time loop: neighbour list upkeep, force evaluation, integration, health checks (engine).
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

#include "graindrag/engine/forces.hpp"
#include "graindrag/engine/params.hpp"
#include "graindrag/engine/state.hpp"
#include "graindrag/engine/team_balance.hpp"
#include "graindrag/engine/window_snapshot.hpp"

namespace graindrag::engine {

/// Scalar observables of the current state.
struct Observables {
    double kinetic_energy = 0.0;     ///< translational + rotational, grains and intruder [k_n d²]
    double rotational_energy = 0.0;  ///< rotational part                                [k_n d²]
    double max_overlap = 0.0;        ///< of the last force evaluation                   [d]
    std::size_t n_contacts = 0;      ///< touching disk–disk pairs
};

/// How far one step of a wavefront pass has taken its forces (blocks, from the pass's first
/// block on), on a cache line of its own: written by the thread that runs the step, read by
/// the one that runs the next (simulation_wavefront.cpp).
struct alignas(64) WavefrontProgress {
    std::atomic<std::size_t> blocks{0};
};

/// Owns the state and advances it with velocity Verlet (forces from positions r(t+dt) and
/// half-step velocities, the same sequence as LAMMPS's run with fix nve/sphere).
class Simulation {
public:
    /// Validates `params`, builds the neighbour list, and evaluates the forces unless the state
    /// carries them (a restart). Throws ConfigError / SimulationError.
    Simulation(const EngineParams& params, State state);

    /// Advance one step. Throws SimulationError on a centre inside the intruder or an overlap
    /// above params.max_overlap, naming the step and the disk; the state is then not advanced
    /// further and must not be checkpointed.
    void step();
    /// n steps; faster than n × step() (one pass over the disks per step fewer), same result.
    /// Throws as step() does. An allocation that fails inside a wavefront window throws
    /// std::bad_alloc with the state that run() of the steps before the window leaves (the
    /// window undone; the run can go on from it). Elsewhere a failed allocation inside the
    /// team's parallel regions ends the program, as OpenMP does with any exception there.
    void run(std::uint64_t n_steps);
    /// Throws SimulationError if any position, velocity or ω is not finite (O(N)).
    void check_finite() const;

    [[nodiscard]] const State& state() const { return state_; }
    /// The state with the contact history filled in, ready to checkpoint: no copy of the disk
    /// arrays (at N = 10⁶ a copy was 100 MB). The next step empties the springs again.
    [[nodiscard]] const State& checkpoint_state();
    [[nodiscard]] Observables observe() const;
    [[nodiscard]] const EngineParams& params() const { return params_; }
    [[nodiscard]] const NeighborList& neighbor_list() const { return list_; }
    [[nodiscard]] const ForceStats& last_force_stats() const { return stats_; }
    /// Heap bytes the time loop holds: disk state, neighbour list with springs and rebuild
    /// reference, force work space (what `memory_bytes_per_grain` in the manifest reports).
    [[nodiscard]] std::size_t memory_bytes() const {
        return state_.disks.memory_bytes() + list_.memory_bytes() + scratch_.memory_bytes() +
               snapshot_.memory_bytes();
    }

    /// Fix which force blocks each thread of the team runs (TeamBalance::pin; tests and
    /// benchmarks): thread t takes [first_block[t], first_block[t + 1]). Results do not change.
    void pin_team_split(std::vector<std::size_t> first_block);

    /// Most steps of one wavefront pass (temporal blocking, simulation_wavefront.cpp): in a bed
    /// without intruder, run() advances up to this many steps in one pass over the bed (on a
    /// team of threads, each thread a run of consecutive steps of the pass). 0 (the default):
    /// auto, from N = wavefront_min_disks on (wavefront_min_disks_team on a team), as many
    /// steps as keep the fronts' blocks within the cache budget, wavefront_auto_depth to
    /// wavefront_max_depth; 1: never; at most wavefront_max_depth (else ConfigError). Results
    /// do not change.
    void set_wavefront_depth(std::size_t depth);
    /// Most steps of one wavefront window, in passes of the depth: a window of up to
    /// passes × depth steps is saved once, at its start, checked after each pass and undone
    /// whole if a check fails (each pass after the first runs as far as the guard then allows).
    /// 0 … wavefront_max_passes (else ConfigError); 0 (the default): wavefront_auto_passes.
    /// Results do not change.
    void set_wavefront_passes(std::size_t passes);
    /// The bytes of the blocks between a pass's first and last fronts that auto depth keeps
    /// within (the L3 cache one core can use; wavefront_default_cache_budget); > 0, else
    /// ConfigError. Results do not change.
    void set_wavefront_cache_budget(std::size_t bytes);
    /// The window's guard: a pass takes only the steps for which the displacement bound, grown
    /// at `speed_factor` × the last step's max |v| (default 2), stays clear of the skin (a
    /// window starts only if its first pass gets 2). Below 1 windows are undone often (tests
    /// of the undo); above, they are shorter near a rebuild.
    void set_wavefront_guard(double speed_factor);
    /// Tests of the failure path: the forces of force block `block` in step `window_step` of the
    /// next wavefront window that reaches it throw std::bad_alloc, as an allocation that fails
    /// there would (armed until a window fails). run() then throws it with the state of the
    /// window's start, closed as at run()'s end, so that the run can go on from there on its
    /// own trajectory; the window counts as undone (wavefront_rollbacks).
    void inject_wavefront_fault(std::size_t window_step, std::size_t block) {
        wavefront_fault_ = {window_step, block};
    }
    /// How many force blocks ahead of its own the pairs of a block reach (as of the last window
    /// tried, run or declined; 0 before any; diagnostics).
    [[nodiscard]] std::size_t wavefront_block_reach() const { return wavefront_reach_; }
    /// The depth (steps per pass) of the last window tried; 0 before any.
    [[nodiscard]] std::size_t wavefront_fronts() const { return wavefront_fronts_; }
    /// Auto depth for a reach of `reach` blocks, from the bed's current blocks and list: the
    /// fronts' blocks (reach × fronts of them) within the cache budget.
    [[nodiscard]] std::size_t wavefront_auto_fronts(std::size_t reach) const;
    /// Windows run to the end and windows undone (a step in them might have needed a rebuild,
    /// by the displacement bound, or blew up).
    [[nodiscard]] std::uint64_t wavefront_windows() const { return wavefront_windows_; }
    [[nodiscard]] std::uint64_t wavefront_rollbacks() const { return wavefront_rollbacks_; }
    /// Steps taken in the windows run to the end (the rest were ordinary steps).
    [[nodiscard]] std::uint64_t wavefront_window_steps() const { return wavefront_window_steps_; }
    /// Steps of the undone windows (run, then taken again the ordinary way).
    [[nodiscard]] std::uint64_t wavefront_undone_steps() const { return wavefront_undone_steps_; }
    /// Passes run over the force blocks in ascending and in descending order (those of undone
    /// windows included): each pass goes the other way from the last sweep over the bed.
    [[nodiscard]] std::uint64_t wavefront_ascending_passes() const { return wavefront_ascending_passes_; }
    [[nodiscard]] std::uint64_t wavefront_descending_passes() const { return wavefront_descending_passes_; }
    /// Of those, the passes run by a team of two or more threads.
    [[nodiscard]] std::uint64_t wavefront_team_passes() const { return wavefront_team_passes_; }
    static constexpr std::size_t wavefront_max_depth = 16;
    static constexpr std::size_t wavefront_auto_depth = 8;
    static constexpr std::size_t wavefront_max_passes = 16;
    static constexpr std::size_t wavefront_auto_passes = 8;
    static constexpr std::size_t wavefront_min_disks = 65536;
    /// Auto's threshold on a team of threads (docs/performance.md, session 18): below it the
    /// team's ordinary step was as fast or faster in some phases of the VM (at N = 1.6·10⁵ the
    /// windows ran at 0.73–0.76× in one, 1.05–1.19× in another; at 9·10⁴ 0.79–0.89×); from
    /// 3.2·10⁵ on they were 0.91–1.56×, and 1.16–1.95× at 10⁶ (2 threads, paired runs).
    static constexpr std::size_t wavefront_min_disks_team = 262144;
    /// The default of set_wavefront_cache_budget: 7 MiB, below the 8–16 MB of L3 cache that one
    /// core of the development VM streams from at L3 speed (docs/performance.md, session 16).
    static constexpr std::size_t wavefront_default_cache_budget = std::size_t{7} << 20;

private:
    /// Steps [0, max_steps) of run() on a team of threads; returns how many it completed.
    std::uint64_t run_team_steps(std::uint64_t max_steps, bool fused_first);
    /// Up to max_steps steps of run() as one wavefront window (one or more passes); 0 where it
    /// does not apply or the window was undone (the caller then takes a step the ordinary way).
    std::uint64_t run_wavefront_steps(std::uint64_t max_steps, bool fused_first);
    /// Put back the state at the window's start (its snapshot) after `depth` of its steps: a
    /// step would have needed a rebuild or blown up, or one threw; the ordinary step runs next.
    void undo_wavefront_window(std::size_t depth);
    /// How many steps (at most `most`) the wavefront's guard lets a pass take from the
    /// displacement bound `bound` and the last step's max |v|² `speed2`.
    [[nodiscard]] std::size_t wavefront_guarded_steps(double bound, double speed2, std::size_t most) const;
    /// The displacement bound replaced by the exact max |r − r_build| where that is smaller:
    /// the bound sums every step's fastest speed, the exact value (one read of the positions and
    /// the reference, about a tenth of a step) is often well below it. A window's guard takes
    /// it when the bound would shorten a pass; the rebuilds stay at the same steps.
    [[nodiscard]] double wavefront_exact_bound(double bound) const;
    /// The wavefront depth (steps per pass) to use now: 1 (off), the depth set, or for auto
    /// its least, wavefront_auto_depth (wavefront_auto_fronts then sets it per window).
    [[nodiscard]] std::size_t wavefront_depth() const;
    /// One pass of a window: `steps` steps (the window's first..first + steps − 1) over the
    /// force blocks in ascending or descending order (simulation_wavefront.cpp), on a team of
    /// threads from N = min_disks_for_threads on: each thread runs a run of consecutive steps.
    void run_wavefront_pass(bool descending, std::size_t first, std::size_t steps, std::size_t reach,
                            bool fused_first, double* max_speed2, bool* blow_up);
    /// Thread tid's run of such a pass's steps (pass_share), in the one-thread order of the
    /// sweeps; `progress` (one per step; none on one thread) says how far each step's forces
    /// are, `abort` that another thread of the team threw.
    void run_wavefront_pass_ascending(std::size_t first, std::size_t steps, std::size_t reach,
                                      bool fused_first, double* max_speed2, bool* blow_up,
                                      WavefrontProgress* progress, const std::atomic<bool>* abort,
                                      std::size_t tid, std::size_t n_threads);
    void run_wavefront_pass_descending(std::size_t first, std::size_t steps, std::size_t reach,
                                       bool fused_first, double* max_speed2, bool* blow_up,
                                       WavefrontProgress* progress, const std::atomic<bool>* abort,
                                       std::size_t tid, std::size_t n_threads);
    /// A pass's parts for one block: step `step` of the window kicks and drifts block b (after
    /// the spills of the `reach` blocks below, or saving it at the window's first step), or
    /// takes its forces.
    void wavefront_kick_block(std::size_t step, std::size_t b, std::size_t reach, bool fused_first,
                              double* max_speed2);
    void wavefront_forces_of_block(std::size_t step, std::size_t b, bool first_front, bool* blow_up);
    /// Build the neighbour list at the current positions (and reset the displacement bound).
    void rebuild_list();
    /// displacement_bound_ after one more step whose fastest disk had |v|² = max_speed2.
    [[nodiscard]] double grown_displacement_bound(double bound, double max_speed2) const;
    /// Hand the step's measured block and kick-drift times (slot `parity`) to balance_.
    void record_team_loads(std::size_t n_team, std::size_t parity);
    void evaluate_forces(bool mobile_forces_cleared = false);
    /// Throws SimulationError on a centre inside the intruder or a blow-up overlap in stats_.
    void check_force_stats() const;
    EngineParams params_;
    State state_;
    NeighborList list_;
    ForceScratch scratch_;
    ForceStats stats_;
    /// One thread's max |Δr|² of the step, on a cache line of its own.
    struct alignas(64) ThreadMax {
        double value = 0.0;  ///< max |v|² of the thread's disks after the kicks
        double exact = 0.0;  ///< their max |Δr|², when the bound came near the skin
        /// The thread's kick-drift time, by step parity (the master reads one step's while the
        /// thread already times the next).
        std::uint64_t kick_drift_ticks[2] = {0, 0};
    };
    std::vector<ThreadMax> thread_max_;
    /// An upper bound on the largest displacement since the list was built: the exact value
    /// (|r − r_build|, which the kick-drift no longer reads) is taken only when this bound would
    /// make the list stale, so the list is rebuilt at exactly the same steps.
    double displacement_bound_ = 0.0;
    /// The step at whose positions displacement_bound_ is the exact displacement (set by the
    /// rebuild, an ordinary step's exact check and a window's), so a window does not read it again.
    std::uint64_t exact_bound_step_ = ~std::uint64_t{0};
    /// max |v|² after the last step's kicks (the wavefront's guard), unknown (∞) at the start.
    double last_max_speed2_ = std::numeric_limits<double>::infinity();
    TeamBalance balance_;
    std::vector<BlockLoad> block_loads_;
    std::vector<double> kick_drift_ticks_;
    // The wavefront (simulation_wavefront.cpp).
    std::size_t wavefront_depth_ = 0;
    std::size_t wavefront_passes_ = wavefront_auto_passes;  ///< set_wavefront_passes
    std::size_t wavefront_cooldown_ = 0;     ///< ordinary steps to take before the next window
    double wavefront_guard_ = 2.0;           ///< set_wavefront_guard
    std::size_t wavefront_reach_ = 0;        ///< blocks ahead of a block that its pairs reach
    std::size_t wavefront_fronts_ = 0;       ///< depth of the last window tried
    std::size_t wavefront_cache_budget_ = wavefront_default_cache_budget;  ///< set_wavefront_cache_budget
    std::size_t wavefront_reach_build_ = ~std::size_t{0};  ///< list build it was found for
    std::uint64_t wavefront_windows_ = 0, wavefront_rollbacks_ = 0, wavefront_window_steps_ = 0;
    std::uint64_t wavefront_undone_steps_ = 0;
    std::uint64_t wavefront_ascending_passes_ = 0, wavefront_descending_passes_ = 0;
    std::uint64_t wavefront_team_passes_ = 0;
    std::uint64_t wavefront_last_step_ = ~std::uint64_t{0};  ///< the step the last window ended at
    bool wavefront_last_descending_ = false;                 ///< its last pass's direction
    struct WavefrontFault {
        std::size_t step = ~std::size_t{0}, block = ~std::size_t{0};
    } wavefront_fault_;  ///< inject_wavefront_fault (none by default)
    WindowSnapshot snapshot_;
};

}  // namespace graindrag::engine
