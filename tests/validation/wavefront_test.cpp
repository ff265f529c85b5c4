// SPDX-License-Identifier: MIT
// The wavefront (several steps per pass over the bed) gives the ordinary time loop's trajectory.
#include <gtest/gtest.h>

#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#ifdef GRAINDRAG_OPENMP
#include <omp.h>
#endif

#include <fmt/format.h>

#include "../support/largest_overlap.hpp"
#include "../support/two_body.hpp"
#include "graindrag/core/error.hpp"
#include "graindrag/engine/forces.hpp"
#include "graindrag/engine/simulation.hpp"
#include "graindrag/engine/system_builder.hpp"

using namespace graindrag;
using namespace graindrag::engine;

namespace {
/// The time loop on one thread, the thread count restored after.
class OneThread {
public:
#ifdef GRAINDRAG_OPENMP
    OneThread() : saved_(omp_get_max_threads()) { omp_set_num_threads(1); }
    ~OneThread() { omp_set_num_threads(saved_); }
private:
    int saved_;
#endif
};

/// A team of `n` threads for the time loop, the thread count restored after.
class Threads {
public:
#ifdef GRAINDRAG_OPENMP
    explicit Threads(int n) : saved_(omp_get_max_threads()) { omp_set_num_threads(n); }
    ~Threads() { omp_set_num_threads(saved_); }
private:
    int saved_;
#else
    explicit Threads(int) {}
#endif
};

EngineParams model() { return support::paper_params_with_basal_friction(); }

/// Every position, periodic image, velocity, angle, ω and load the same, bit for bit.
void expect_identical(const State& a, const State& b) {
    ASSERT_EQ(a.step, b.step);
    ASSERT_EQ(a.time, b.time);
    ASSERT_EQ(a.disks.size(), b.disks.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.disks.size(); ++i)
        differ += !(a.disks.position[i] == b.disks.position[i] && a.disks.velocity[i] == b.disks.velocity[i] &&
                    a.disks.image_x[i] == b.disks.image_x[i] && a.disks.angle[i] == b.disks.angle[i] &&
                    a.disks.angular_velocity[i] == b.disks.angular_velocity[i] &&
                    a.disks.load[i].force == b.disks.load[i].force && a.disks.load[i].torque == b.disks.load[i].torque);
    EXPECT_EQ(differ, 0u) << "of " << a.disks.size() << " disks";
}

/// The contact histories the same, record by record (pairs and spring values).
void expect_same_springs(const Simulation& a, const Simulation& b) {
    const auto sa = a.neighbor_list().springs(), sb = b.neighbor_list().springs();
    ASSERT_EQ(sa.size(), sb.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < sa.size(); ++k)
        differ += !(sa[k].i == sb[k].i && sa[k].j == sb[k].j && sa[k].spring == sb[k].spring);
    EXPECT_EQ(differ, 0u) << "of " << sa.size() << " springs";
}

/// A simulation of `start` whose time loop takes passes of up to `depth` steps (1: none) in
/// windows of up to `passes` × `depth` steps, run for `steps` steps in one call.
std::unique_ptr<Simulation> run_with_depth(const State& start, std::size_t depth, std::uint64_t steps,
                                           std::size_t passes = 1) {
    auto sim = std::make_unique<Simulation>(model(), start);
    sim->set_wavefront_depth(depth);
    sim->set_wavefront_passes(passes);
    sim->run(steps);
    return sim;
}

/// A bed without intruder: 8400 grains (4 force blocks), a gas of random velocities in room
/// to move (rebuilds, sparse and dense blocks).
State gas(bool periodic_y) {
    State s = build_packed_state(SystemParams{.n_grains = 8400, .periodic_y = periodic_y},
                                 IntruderParams{.present = false},
                                 PackingParams{.seed = 6, .velocity_spread = 0.02});
    support::dilate(s, 1.01);
    return s;
}
}  // namespace

// Passes of 2, 3, 4 and 8 steps, one or several to a window (in both directions over the
// blocks), give the ordinary loop's trajectory over many rebuilds, in a fully periodic bed
// (folded numbering, spills across the y boundary) and between bumpy walls with basal
// friction (spills to the fixed wall grains, whose loads are compared too).
TEST(Wavefront, WindowsGiveTheOrdinaryTrajectoryBitForBit) {
    const OneThread one_thread;
    for (const bool periodic_y : {true, false}) {
        const State start = gas(periodic_y);
        ASSERT_EQ(force_block_count(start.disks.n_mobile), 4u);
        const auto ordinary_run = run_with_depth(start, 1, 400);
        const Simulation& ordinary = *ordinary_run;
        EXPECT_EQ(ordinary.wavefront_windows(), 0u);
        EXPECT_GT(ordinary.neighbor_list().rebuild_count, 3u) << "the test should cross rebuilds";
        std::uint64_t windows_of_one_pass = 0;
        for (const auto& [depth, passes] : {std::pair<std::size_t, std::size_t>{2, 1}, {3, 1}, {4, 1}, {8, 1},
                                           {2, 4}, {3, 8}, {8, 8}}) {
            SCOPED_TRACE(fmt::format("periodic_y = {}, depth {}, passes {}", periodic_y, depth, passes));
            Simulation windowed(model(), start);
            windowed.set_wavefront_depth(depth);
            windowed.set_wavefront_passes(passes);
            for (int chunk = 0; chunk < 4; ++chunk) windowed.run(100);  // windows cut at run()'s end
            EXPECT_GT(windowed.wavefront_window_steps(), 200u) << "most steps should run in windows";
            EXPECT_LE(windowed.wavefront_window_steps(), windowed.wavefront_windows() * depth * passes);
            // Passes in both directions: within a window they alternate, and a window that
            // follows another at once (one that took its most steps) goes the other way from
            // that one's last pass; after an ordinary step, descending.
            EXPECT_GT(windowed.wavefront_ascending_passes(), windowed.wavefront_windows() / 4);
            EXPECT_GT(windowed.wavefront_descending_passes(), windowed.wavefront_windows() / 4);
            if (passes > 1) {  // windows of more than one pass
                EXPECT_GT(windowed.wavefront_window_steps(), windowed.wavefront_windows() * depth);
                EXPECT_GT(windowed.wavefront_ascending_passes(), windowed.wavefront_windows() / 2);
                EXPECT_GT(windowed.wavefront_descending_passes(), windowed.wavefront_windows() / 2);
            }
            if (depth == 8 && passes == 1) windows_of_one_pass = windowed.wavefront_windows();
            if (depth == 8 && passes == 8) {  // the guard lets later passes go on: fewer, longer windows
                EXPECT_LT(2 * windowed.wavefront_windows(), windows_of_one_pass);
            }
            EXPECT_EQ(windowed.neighbor_list().rebuild_count, ordinary.neighbor_list().rebuild_count);
            EXPECT_EQ(windowed.last_force_stats().n_contacts, ordinary.last_force_stats().n_contacts);
            EXPECT_EQ(windowed.last_force_stats().max_overlap, ordinary.last_force_stats().max_overlap);
            expect_identical(windowed.state(), ordinary.state());
            expect_same_springs(windowed, ordinary);
            // Then on, in runs of `depth` steps, to the end of one that a window took whole: the
            // loads (the wall grains' too) are then those the window left, not an ordinary step's.
            std::uint64_t extra = 0;
            bool last_in_window = false;
            while (!last_in_window && extra < 20 * depth) {
                const std::uint64_t before = windowed.wavefront_window_steps();
                windowed.run(depth);
                extra += depth;
                last_in_window = windowed.wavefront_window_steps() == before + depth;
            }
            ASSERT_TRUE(last_in_window) << "no run of " << depth << " steps taken by one window";
            const auto ordinary_on = run_with_depth(start, 1, 400 + extra);
            expect_identical(windowed.state(), ordinary_on->state());
            expect_same_springs(windowed, *ordinary_on);
        }
    }
}

// Windows undone and the run going on: with no margin in the guard, windows start right up to
// a rebuild and are undone when one of their steps needed it, in their first pass or (with
// several passes) in a later one; the ordinary steps that follow (which find the springs' pairs
// again) and the later windows still give the ordinary run.
TEST(Wavefront, UndoneWindowsLeaveTheOrdinaryTrajectory) {
    const OneThread one_thread;
    const State start = gas(true);
    const auto ordinary_run = run_with_depth(start, 1, 400);
    const Simulation& ordinary = *ordinary_run;
    for (const std::size_t passes : {1u, 4u}) {
        SCOPED_TRACE(fmt::format("passes {}", passes));
        Simulation windowed(model(), start);
        windowed.set_wavefront_depth(4);
        windowed.set_wavefront_passes(passes);
        windowed.set_wavefront_guard(0.0);
        // Compared after every window's worth of steps: a spring left behind by an undo would be
        // cleared at the next rebuild.
        Simulation ordinary_chunks(model(), start);
        ordinary_chunks.set_wavefront_depth(1);
        const std::uint64_t chunk_steps = 4 * passes;
        for (std::uint64_t done = 0; done < 400; done += chunk_steps) {
            windowed.run(chunk_steps);
            ordinary_chunks.run(chunk_steps);
            SCOPED_TRACE(fmt::format("after step {}", windowed.state().step));
            ASSERT_NO_FATAL_FAILURE(expect_same_springs(windowed, ordinary_chunks));
        }
        EXPECT_GE(windowed.wavefront_rollbacks(), 3u) << "the test should undo windows";
        EXPECT_GT(windowed.wavefront_windows(), 80u / passes);
        if (passes > 1) {
            EXPECT_GT(windowed.wavefront_window_steps(), 4 * windowed.wavefront_windows()) << "windows of several passes";
            // More undone steps than first passes hold: some window was undone after a later pass.
            EXPECT_GT(windowed.wavefront_undone_steps(), 4 * windowed.wavefront_rollbacks());
        }
        EXPECT_EQ(windowed.neighbor_list().rebuild_count, ordinary.neighbor_list().rebuild_count);
        expect_identical(windowed.state(), ordinary.state());
        expect_same_springs(windowed, ordinary);
    }
    Simulation sim(model(), start);
    EXPECT_THROW(sim.set_wavefront_guard(-1.0), graindrag::ConfigError);
    EXPECT_THROW(sim.set_wavefront_passes(Simulation::wavefront_max_passes + 1), graindrag::ConfigError);
    EXPECT_THROW(sim.set_wavefront_depth(Simulation::wavefront_max_depth + 1), graindrag::ConfigError);
}

// Near a rebuild the guard (the displacement bound grown at twice the last max |v|) would
// shorten the passes to nothing some steps before the list goes stale, for the bound sums every
// step's fastest speed: the windows then take the exact displacement instead, and leave to
// ordinary steps only the last few before each rebuild. The rebuilds come at the same steps.
TEST(Wavefront, ExactDisplacementLetsWindowsRunUpToTheRebuilds) {
    const OneThread one_thread;
    const State start = gas(true);
    const auto ordinary_run = run_with_depth(start, 1, 400);
    const auto windowed_run = run_with_depth(start, 8, 400, 8);
    const Simulation& windowed = *windowed_run;
    const std::uint64_t rebuilds = windowed.neighbor_list().rebuild_count - 1;  // (the first build)
    ASSERT_GE(rebuilds, 3u) << "the test should cross rebuilds";
    EXPECT_EQ(windowed.neighbor_list().rebuild_count, ordinary_run->neighbor_list().rebuild_count);
    const std::uint64_t ordinary_steps = 400 - windowed.wavefront_window_steps();
    // Per rebuild: its own step and the two to five before it whose passes would take fewer
    // than two steps (the guard grows the bound at twice the speed), about 4.7 on average here;
    // and the run's first step. With the bound alone 44 ordinary steps ran for the 7 rebuilds,
    // with the exact displacement 33 (the same in the native, portable, AVX2 and clang builds);
    // the limit, 5.5 per rebuild, lies between the two.
    EXPECT_LE(2 * ordinary_steps, 11 * rebuilds + 2) << ordinary_steps << " ordinary steps, " << rebuilds << " rebuilds";
    expect_identical(windowed.state(), ordinary_run->state());
}

// Spills from two blocks back: a long, narrow periodic bed whose strips hold ~1300 grains, so
// that a block's pairs reach two blocks ahead (L = 2, as at N = 10⁶) and each kick adds the
// spills of two source blocks, in block order.
TEST(Wavefront, PairsReachingTwoBlocksAheadGiveTheOrdinaryTrajectory) {
    const OneThread one_thread;
    State start = build_packed_state(SystemParams{.n_grains = 8400, .aspect_ratio = 50.0, .periodic_y = true},
                                     IntruderParams{.present = false},
                                     PackingParams{.seed = 3, .velocity_spread = 0.02});
    support::dilate(start, 1.01);
    const auto ordinary_run = run_with_depth(start, 1, 200);
    const Simulation& ordinary = *ordinary_run;
    for (const std::size_t passes : {1u, 4u}) {  // a later pass's first step adds two blocks' spills too
        SCOPED_TRACE(fmt::format("passes {}", passes));
        const auto windowed_run = run_with_depth(start, 3, 200, passes);
        const Simulation& windowed = *windowed_run;
        EXPECT_EQ(windowed.wavefront_block_reach(), 2u);
        EXPECT_GT(windowed.wavefront_windows(), 20u / passes);
        EXPECT_GT(windowed.wavefront_descending_passes(), 0u);
        if (passes > 1) {
            EXPECT_GT(windowed.wavefront_ascending_passes(), 0u);
        }
        expect_identical(windowed.state(), ordinary.state());
        expect_same_springs(windowed, ordinary);
    }
}

// On a team of threads each thread runs a run of consecutive steps of every pass, its first
// step waiting on the previous thread's last: the trajectory is the one thread's, bit for bit,
// in both directions over the blocks, periodic and between walls, with pairs reaching no
// block, one and two blocks ahead, for teams of 2 and 3 (more threads than the development
// VM's 2 cores), and with windows undone.
TEST(Wavefront, TeamsOfThreadsGiveTheOneThreadTrajectory) {
#ifndef GRAINDRAG_OPENMP
    GTEST_SKIP() << "built without OpenMP";
#endif
    State narrow = build_packed_state(SystemParams{.n_grains = 8400, .aspect_ratio = 50.0, .periodic_y = true},
                                      IntruderParams{.present = false},
                                      PackingParams{.seed = 3, .velocity_spread = 0.02});
    support::dilate(narrow, 1.01);
    State one_block = build_packed_state(SystemParams{.n_grains = 3000, .periodic_y = true},
                                         IntruderParams{.present = false},
                                         PackingParams{.seed = 5, .velocity_spread = 0.02});
    support::dilate(one_block, 1.01);
    ASSERT_EQ(force_block_count(one_block.disks.n_mobile), 1u);
    struct Run {
        std::size_t depth, passes;
        double guard;
        int threads;
    };
    struct Bed {
        const char* name;
        State start;
        std::size_t reach;  // blocks ahead that the pairs reach
        std::vector<Run> runs;
    };
    const std::vector<Bed> beds = {
        {"periodic", gas(true), 1, {{2, 1, 2.0, 2}, {3, 8, 2.0, 2}, {8, 8, 2.0, 2}, {8, 8, 2.0, 3}, {4, 4, 0.0, 2}}},
        {"walls", gas(false), 1, {{3, 8, 2.0, 2}, {8, 1, 2.0, 3}}},
        {"narrow", narrow, 2, {{3, 4, 2.0, 2}}},
        {"one block", one_block, 0, {{4, 2, 2.0, 2}}},
    };
    for (const Bed& bed : beds) {
        std::unique_ptr<Simulation> one;
        {
            const OneThread one_thread;
            one = run_with_depth(bed.start, 1, 300);
        }
        for (const Run& r : bed.runs) {
            SCOPED_TRACE(fmt::format("{} bed, depth {}, passes {}, guard {}, {} threads", bed.name, r.depth, r.passes,
                                     r.guard, r.threads));
            const Threads team(r.threads);
            Simulation windowed(model(), bed.start);
            windowed.set_wavefront_depth(r.depth);
            windowed.set_wavefront_passes(r.passes);
            windowed.set_wavefront_guard(r.guard);
            for (int chunk = 0; chunk < 3; ++chunk) windowed.run(100);
            EXPECT_EQ(windowed.wavefront_block_reach(), bed.reach);
            EXPECT_GT(windowed.wavefront_window_steps(), 100u) << "most steps should run in windows";
            EXPECT_GT(windowed.wavefront_team_passes(), windowed.wavefront_windows() / 2) << "passes on a team";
            EXPECT_GT(windowed.wavefront_ascending_passes(), 0u);
            EXPECT_GT(windowed.wavefront_descending_passes(), 0u);
            if (r.guard == 0.0) {
                EXPECT_GE(windowed.wavefront_rollbacks(), 2u) << "the test should undo windows";
            }
            EXPECT_EQ(windowed.neighbor_list().rebuild_count, one->neighbor_list().rebuild_count);
            EXPECT_EQ(windowed.last_force_stats().n_contacts, one->last_force_stats().n_contacts);
            EXPECT_EQ(windowed.last_force_stats().max_overlap, one->last_force_stats().max_overlap);
            expect_identical(windowed.state(), one->state());
            expect_same_springs(windowed, *one);
        }
    }
}

// An allocation that fails inside a window (injected: the forces of one block in one step
// throw std::bad_alloc) on one thread and on teams of 2 and 3, in the first step of a pass
// (the thread whose steps the others wait for), in a later thread's share (the thread after
// it waits for its blocks) and in a window's second pass: run() throws it rather than ending
// the program or hanging in the team's waits, and leaves the state that run() of as many steps
// would (the window undone, the step before it closed): the same disks, fixed grains' loads and
// springs, bit for bit. From there the run goes on, windows again, to the ordinary trajectory.
TEST(Wavefront, AFailedAllocationInAWindowLeavesTheStateOfItsStart) {
    struct Fault {
        std::size_t window_step, block;
        int threads;
    };
    struct Bed {
        const char* name;
        State start;
        std::vector<Fault> faults;
    };
    // Passes of 8 steps (where the guard leaves them whole): on 3 threads steps 0–1, 2–4 and 5–7
    // (pass_share), on 2 threads 0–2 and 3–7.
    std::vector<Fault> periodic_faults = {{0, 0, 1}, {5, 2, 1}, {0, 0, 2}, {6, 1, 2}, {0, 0, 3}, {2, 1, 3},
                                          {7, 3, 3}, {9, 2, 3}};
    std::vector<Fault> wall_faults = {{1, 2, 2}, {2, 0, 3}};
#ifndef GRAINDRAG_OPENMP
    std::erase_if(periodic_faults, [](const Fault& f) { return f.threads > 1; });
    wall_faults.clear();
#endif
    const std::vector<Bed> beds = {{"periodic", gas(true), periodic_faults}, {"walls", gas(false), wall_faults}};
    for (const Bed& bed : beds) {
        std::size_t inside_a_run = 0;  // failures in a window that started inside run(): the closing kick
        for (const Fault& f : bed.faults) {
            SCOPED_TRACE(fmt::format("{} bed, fault in step {} block {}, {} threads", bed.name, f.window_step,
                                     f.block, f.threads));
            const Threads team(f.threads);
            Simulation windowed(model(), bed.start);
            windowed.set_wavefront_depth(8);
            windowed.set_wavefront_passes(8);
            windowed.run(40);
            const std::uint64_t windows_before = windowed.wavefront_windows();
            const std::uint64_t rollbacks_before = windowed.wavefront_rollbacks();
            windowed.inject_wavefront_fault(f.window_step, f.block);
            EXPECT_THROW(windowed.run(200), std::bad_alloc);
            const std::uint64_t failed_at = windowed.state().step;
            EXPECT_GE(failed_at, 40u);
            EXPECT_LT(failed_at, 240u);
            inside_a_run += failed_at > 40;
            EXPECT_GT(windowed.wavefront_rollbacks(), rollbacks_before) << "the failed window is undone";
            // The one-thread ordinary loop, stopped at the same step.
            std::unique_ptr<Simulation> ordinary;
            {
                const OneThread one_thread;
                ordinary = run_with_depth(bed.start, 1, failed_at);
            }
            expect_identical(windowed.state(), ordinary->state());
            expect_same_springs(windowed, *ordinary);
            // On from there: the fault is spent, windows run again.
            windowed.run(300 - failed_at);
            {
                const OneThread one_thread;
                ordinary->run(300 - failed_at);
            }
            EXPECT_GT(windowed.wavefront_windows(), windows_before);
            if (f.threads > 1) {
                EXPECT_GT(windowed.wavefront_team_passes(), 0u);
            }
            EXPECT_EQ(windowed.neighbor_list().rebuild_count, ordinary->neighbor_list().rebuild_count);
            expect_identical(windowed.state(), ordinary->state());
            expect_same_springs(windowed, *ordinary);
        }
        if (!bed.faults.empty()) {
            EXPECT_GT(inside_a_run, 0u) << "no failure in a window that started inside run()";
        }
    }
}

// A blow-up inside a window: the window is undone and the run stops where the ordinary loop
// stops, with the same state and forces and the same message.
TEST(Wavefront, BlowUpInsideAWindowStopsAtTheOrdinaryStep) {
    const OneThread one_thread;
    const State start = gas(true);
    const auto [largest, largest_at] = support::largest_overlap(model(), start, 200);
    ASSERT_GT(largest_at, 20u) << "the largest overlap must come after some steps";
    EngineParams strict = model();
    strict.max_overlap = largest * (1.0 - 1e-9);
    std::vector<State> stopped;
    std::vector<std::string> messages;
    for (const auto& [depth, passes] : {std::pair<std::size_t, std::size_t>{1, 1}, {4, 1}, {2, 8}}) {
        Simulation sim(strict, start);
        sim.set_wavefront_depth(depth);
        sim.set_wavefront_passes(passes);
        try {
            sim.run(200);
            ADD_FAILURE() << "depth " << depth << ", passes " << passes << ": no blow-up reported";
        } catch (const graindrag::SimulationError& e) {
            messages.emplace_back(e.what());
        }
        if (depth > 1) {
            EXPECT_GT(sim.wavefront_windows(), 0u);
            EXPECT_GE(sim.wavefront_rollbacks(), 1u);
        }
        if (passes > 1) {  // the blow-up found after a later pass: the whole window undone
            EXPECT_GT(sim.wavefront_undone_steps(), depth * sim.wavefront_rollbacks());
        }
        stopped.push_back(sim.state());
    }
    ASSERT_EQ(messages.size(), 3u);
    for (std::size_t k = 1; k < 3; ++k) {
        EXPECT_EQ(messages[0], messages[k]);
        expect_identical(stopped[0], stopped[k]);
    }
}

// Auto depth: as many fronts as keep the blocks between the first and the last within the
// cache budget, fewer where the pairs reach further, never fewer than the auto minimum nor
// more than the maximum.
TEST(Wavefront, AutoDepthKeepsTheFrontsBlocksWithinTheCacheBudget) {
    const OneThread one_thread;
    Simulation sim(model(), gas(true));
    sim.set_wavefront_depth(2);
    sim.run(20);
    ASSERT_GT(sim.wavefront_windows(), 0u);
    EXPECT_EQ(sim.wavefront_fronts(), 2u) << "a depth set by hand is kept";
    // 4 blocks of 2100 grains: about 0.35 MB each, so 16 fit the 7 MiB budget at a reach of 1.
    EXPECT_EQ(sim.wavefront_auto_fronts(1), Simulation::wavefront_max_depth);
    const std::size_t at_two = sim.wavefront_auto_fronts(2), at_three = sim.wavefront_auto_fronts(3);
    EXPECT_LT(at_two, Simulation::wavefront_max_depth);
    EXPECT_GT(at_two, at_three) << "three blocks of reach leave room for fewer fronts than two";
    EXPECT_EQ(sim.wavefront_auto_fronts(100), Simulation::wavefront_auto_depth);
    // A smaller cache: fewer fronts for the same blocks, down to the minimum.
    sim.set_wavefront_cache_budget(Simulation::wavefront_default_cache_budget / 2);
    EXPECT_LT(sim.wavefront_auto_fronts(1), Simulation::wavefront_max_depth);
    EXPECT_GT(sim.wavefront_auto_fronts(1), Simulation::wavefront_auto_depth);
    sim.set_wavefront_cache_budget(std::size_t{1} << 20);
    EXPECT_EQ(sim.wavefront_auto_fronts(1), Simulation::wavefront_auto_depth);
    EXPECT_THROW(sim.set_wavefront_cache_budget(0), graindrag::ConfigError);
}

// The depth by hand and automatic: on for large beds without intruder, off with one.
TEST(Wavefront, RunsOnlyWithoutIntruder) {
    const OneThread one_thread;
    const State start = build_packed_state(SystemParams{.n_grains = 400}, IntruderParams{.angle = 0.3},
                                           PackingParams{.seed = 9});
    Simulation sim(model(), start);
    sim.set_wavefront_depth(4);
    sim.run(50);
    EXPECT_EQ(sim.wavefront_windows(), 0u) << "the intruder couples every block: no windows";
}
