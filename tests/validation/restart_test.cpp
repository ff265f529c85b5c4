// SPDX-License-Identifier: MIT
// Determinism: checkpoint/restart and thread count leave the trajectory bit-identical.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#ifdef GRAINDRAG_OPENMP
#include <omp.h>

#include <fmt/format.h>
#endif

#include "../support/scratch_dir.hpp"
#include "../support/largest_overlap.hpp"
#include "../support/two_body.hpp"
#include "graindrag/core/error.hpp"
#include "graindrag/engine/forces.hpp"
#include "graindrag/engine/system_builder.hpp"
#include "graindrag/io/checkpoint.hpp"

using namespace graindrag;
using namespace graindrag::engine;

namespace {
/// The paper's model in miniature: walls, basal friction, a pulled ellipse, friction.
State small_bed() {
    SystemParams sys{.n_grains = 400};
    IntruderParams in{.angle = 0.3, .drag_force = 0.1};
    return build_packed_state(sys, in, PackingParams{.seed = 9});
}
EngineParams model() { return support::paper_params_with_basal_friction(); }
void expect_identical(const State& a, const State& b) {
    ASSERT_EQ(a.step, b.step);
    ASSERT_EQ(a.disks.size(), b.disks.size());
    for (std::size_t i = 0; i < a.disks.size(); ++i) {
        ASSERT_EQ(a.disks.position[i], b.disks.position[i]) << "disk " << i;
        ASSERT_EQ(a.disks.velocity[i], b.disks.velocity[i]) << "disk " << i;
        ASSERT_EQ(a.disks.angular_velocity[i], b.disks.angular_velocity[i]) << "disk " << i;
    }
    EXPECT_EQ(a.intruder.position, b.intruder.position);
    EXPECT_EQ(a.intruder.velocity, b.intruder.velocity);
    EXPECT_EQ(a.intruder.angle, b.intruder.angle);
    EXPECT_EQ(a.intruder.angular_velocity, b.intruder.angular_velocity);
}
}  // namespace

// A run of 2T steps and a run of T steps, checkpointed to disk, read back and resumed for T
// more, end in bit-identical states (the restart rebuilds the neighbour list at once; the
// canonical pair order makes that invisible).
TEST(Restart, ResumedRunIsBitIdentical) {
    const State start = small_bed();
    const std::uint64_t T = 1500;
    Simulation straight(model(), start);
    straight.run(2 * T);

    Simulation first(model(), start);
    first.run(T);
    const support::ScratchDir scratch("restart_test");
    const auto path = (scratch.path() / "checkpoint.bin").string();
    io::write_checkpoint(path, first.checkpoint_state());
    Simulation resumed(model(), io::read_checkpoint(path));
    resumed.run(T);
    ASSERT_GT(straight.neighbor_list().rebuild_count, 3u) << "the test should cross rebuilds";
    ASSERT_GT(straight.state().intruder.position.x, start.intruder.position.x);
    expect_identical(straight.state(), resumed.state());
}

// run(n) fuses each closing half kick into the next step's opening kick and drift; it must give
// exactly the n × step() trajectory (walls, basal friction, intruder, rebuilds included).
TEST(Determinism, RunOfNStepsEqualsNSingleSteps) {
    const State start = small_bed();
    Simulation fused(model(), start), single(model(), start);
    fused.run(700);
    for (int s = 0; s < 700; ++s) single.step();
    ASSERT_GT(fused.neighbor_list().rebuild_count, 2u);
    expect_identical(fused.state(), single.state());
}

// The skin decides only which pairs are screened and when the list is rebuilt: every touching
// pair is in the list for any skin, each disk sums its contacts in the canonical (i, j) order,
// and a spring belongs to its contact. So the trajectory is the same, bit for bit, for any skin
// (the skin is a speed setting, not a model parameter); here 0.1, 0.3 and 0.8 d, with rebuilds
// from every ~10 steps to a few in the run.
TEST(Determinism, TrajectoryDoesNotDependOnTheSkin) {
    const State start = small_bed();
    std::vector<std::size_t> rebuilds;
    std::vector<State> ends;
    for (const double skin : {0.1, 0.3, 0.8}) {
        EngineParams params = model();
        params.skin = skin;
        Simulation sim(params, start);
        sim.run(700);
        rebuilds.push_back(sim.neighbor_list().rebuild_count);
        ends.push_back(sim.state());
    }
    EXPECT_GT(rebuilds[0], 2 * rebuilds[1]) << "the skins should rebuild at different rates";
    EXPECT_GT(rebuilds[1], rebuilds[2]);
    ASSERT_GT(ends[0].intruder.position.x, start.intruder.position.x);
    expect_identical(ends[0], ends[1]);
    expect_identical(ends[0], ends[2]);
}

#ifdef GRAINDRAG_OPENMP
// No atomics or order-dependent reductions in the force path: 1 and 2 threads agree bit for bit.
TEST(Determinism, OneAndTwoThreadsGiveIdenticalTrajectories) {
    // Above min_disks_for_threads, so that the passes really run on two threads.
    const State start = build_packed_state(SystemParams{.n_grains = 2400},
                                           IntruderParams{.angle = 0.3, .drag_force = 0.1},
                                           PackingParams{.seed = 9, .velocity_spread = 0.01});
    ASSERT_GE(start.disks.size(), min_disks_for_threads);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    Simulation one(model(), start);
    one.run(1500);
    omp_set_num_threads(2);
    Simulation two(model(), start);
    two.run(1500);
    omp_set_num_threads(saved);
    ASSERT_GT(one.neighbor_list().rebuild_count, 2u) << "the test should cross rebuilds";
    expect_identical(one.state(), two.state());
}

namespace {
/// The run of `steps` steps from `start` on 1, 2 and 3 threads (3 splits 4 blocks unevenly),
/// each checked by `check` at its end; the thread count restored afterwards.
std::vector<State> run_on_1_2_3_threads(const State& start, std::uint64_t steps,
                                        const std::function<void(const Simulation&)>& check) {
    const int saved = omp_get_max_threads();
    std::vector<State> ends;
    for (int threads : {1, 2, 3}) {
        omp_set_num_threads(threads);
        Simulation sim(model(), start);
        sim.run(steps);
        check(sim);
        ends.push_back(sim.state());
    }
    omp_set_num_threads(saved);
    return ends;
}
}  // namespace

// The force pass cuts the rows into blocks fixed by N alone; contacts across blocks and with
// the wall grains go through spill lists. With 4 blocks on 1, 2 and 3 threads the trajectories
// must still agree bit for bit.
TEST(Determinism, ForceBlocksAndSpillsAreThreadCountIndependent) {
    SystemParams sys{.n_grains = 8400};
    IntruderParams in{.angle = 0.3, .drag_force = 0.2};
    const State start = build_packed_state(sys, in, PackingParams{.seed = 4, .velocity_spread = 0.01});
    ASSERT_EQ(force_block_count(start.disks.n_mobile), 4u);
    const auto ends = run_on_1_2_3_threads(start, 300, [](const Simulation&) {});
    expect_identical(ends[0], ends[1]);
    expect_identical(ends[0], ends[2]);
}

// Which thread runs which blocks (TeamBalance moves the split towards the faster core) must not
// matter either: 2 threads with the most lopsided splits give the 1-thread trajectory.
TEST(Determinism, TeamSplitOfTheForceBlocksDoesNotChangeTheResult) {
    SystemParams sys{.n_grains = 8400};
    IntruderParams in{.angle = 0.3, .drag_force = 0.2};
    const State start = build_packed_state(sys, in, PackingParams{.seed = 4, .velocity_spread = 0.01});
    ASSERT_EQ(force_block_count(start.disks.n_mobile), 4u);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    Simulation one(model(), start);
    one.run(200);
    omp_set_num_threads(2);
    for (const std::vector<std::size_t>& split : {std::vector<std::size_t>{0, 1, 4}, {0, 3, 4}}) {
        Simulation two(model(), start);
        two.pin_team_split(split);
        two.run(200);
        expect_identical(one.state(), two.state());
    }
    Simulation bad(model(), start);
    EXPECT_THROW(bad.pin_team_split({0, 1, 3}), graindrag::ConfigError);
    omp_set_num_threads(saved);
}

// A blow-up (an overlap above params.max_overlap) stops the run at the step where it happens,
// with that step's forces complete, on one thread and inside the two-thread team alike.
TEST(Determinism, BlowUpStopsAtTheSameStepAndStateOnAnyThreadCount) {
    SystemParams sys{.n_grains = 8400};
    IntruderParams in{.angle = 0.3, .drag_force = 0.2};
    const State start = build_packed_state(sys, in, PackingParams{.seed = 4, .velocity_spread = 0.01});
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    // The bound: just below the largest overlap of 300 steps, so that it is crossed mid-run.
    const auto [largest, largest_at] = support::largest_overlap(model(), start, 300);
    ASSERT_GT(largest_at, 20u) << "the largest overlap must come after some steps";
    EngineParams strict = model();
    strict.max_overlap = largest * (1.0 - 1e-9);
    std::vector<State> stopped;
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Simulation sim(strict, start);
        try {
            sim.run(300);
            ADD_FAILURE() << threads << " threads: no blow-up reported";
        } catch (const graindrag::SimulationError& e) {
            EXPECT_NE(std::string(e.what()).find(fmt::format("step {}:", sim.state().step)), std::string::npos)
                << e.what();
            EXPECT_GT(sim.last_force_stats().max_overlap, strict.max_overlap);
        }
        EXPECT_LE(sim.state().step, largest_at);
        EXPECT_GT(sim.state().step, 1u);
        stopped.push_back(sim.state());
    }
    omp_set_num_threads(saved);
    expect_identical(stopped[0], stopped[1]);
    for (std::size_t i = 0; i < stopped[0].disks.size(); ++i) {
        ASSERT_EQ(stopped[0].disks.load[i].force, stopped[1].disks.load[i].force) << "disk " << i;
        ASSERT_EQ(stopped[0].disks.load[i].torque, stopped[1].disks.load[i].torque) << "disk " << i;
    }
}

// The time loop tracks a bound on the displacement (dt max|v| per step) instead of reading the
// rebuild reference in every kick-drift, and takes the exact displacement only when the bound
// comes near the skin: the list must be rebuilt at exactly the steps of the exact criterion.
// The reference is the rare path (an external load of zero), which takes the exact displacement
// every step.
TEST(Determinism, DisplacementBoundRebuildsAtTheExactCriterionsSteps) {
    SystemParams sys{.n_grains = 3000};
    State start = build_packed_state(sys, IntruderParams{.angle = 0.3, .drag_force = 0.2},
                                     PackingParams{.seed = 6, .velocity_spread = 0.03});
    support::dilate(start, 1.02);  // room to move: several rebuilds in the run
    State exact_start = start;
    exact_start.disks.external_force.assign(exact_start.disks.size(), Vec2{});
    exact_start.disks.external_torque.assign(exact_start.disks.size(), 0.0);
    const int saved = omp_get_max_threads();
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Simulation bounded(model(), start), exact(model(), exact_start);
        for (int chunk = 0; chunk < 12; ++chunk) {
            bounded.run(50);
            exact.run(50);
            ASSERT_EQ(bounded.neighbor_list().rebuild_count, exact.neighbor_list().rebuild_count)
                << threads << " threads, after step " << bounded.state().step;
            ASSERT_FALSE(bounded.neighbor_list().stale(bounded.state().box, bounded.state().disks,
                                                       bounded.state().intruder));
        }
        EXPECT_GT(bounded.neighbor_list().rebuild_count, 3u);
        expect_identical(bounded.state(), exact.state());
    }
    omp_set_num_threads(saved);
}

// The same in a sparse, stirred bed, where the blocks take the sparse screening (fewer than 30%
// of the pairs touch) and clear the springs of their opened contacts from their own lists.
TEST(Determinism, SparseScreeningIsThreadCountIndependent) {
    SystemParams sys{.n_grains = 8400};
    State start = build_packed_state(sys, IntruderParams{.present = false},
                                     PackingParams{.seed = 6, .velocity_spread = 0.01});
    support::dilate(start, 1.02);  // room: most pairs do not touch
    const auto ends = run_on_1_2_3_threads(start, 300, [](const Simulation& sim) {
        EXPECT_LT(10 * sim.last_force_stats().n_contacts, 3 * sim.neighbor_list().pairs.size())
            << "the bed must be sparse enough for the sparse screening";
        EXPECT_GT(sim.last_force_stats().n_contacts, 500u);
        EXPECT_GT(sim.neighbor_list().rebuild_count, 1u);
    });
    expect_identical(ends[0], ends[1]);
    expect_identical(ends[0], ends[2]);
}
#endif

TEST(ForceBlocks, CountIsAPowerOfTwoWithAtLeast2048RowsEach) {
    EXPECT_EQ(force_block_count(0), 1u);
    EXPECT_EQ(force_block_count(4095), 1u);
    EXPECT_EQ(force_block_count(4096), 2u);
    EXPECT_EQ(force_block_count(10000), 4u);
    EXPECT_EQ(force_block_count(1000000), 256u);
    for (std::size_t n : {5000u, 70000u, 300000u}) {
        const std::size_t b = force_block_count(n);
        EXPECT_EQ(b & (b - 1), 0u);
        EXPECT_GE(n / b, 2048u);
    }
}

// The same seed gives the same packing; it is overlap-free to the requested tolerance.
TEST(Packing, ReproducibleAndOverlapFree) {
    const State a = small_bed(), b = small_bed();
    expect_identical(a, b);
    Simulation sim(model(), a);
    EXPECT_LT(sim.last_force_stats().max_overlap, 1e-3);
    EXPECT_LT(sim.last_force_stats().max_overlap, 1e-4 * 1.0000001);
}
