// SPDX-License-Identifier: MIT
// Newton's third law, torque balance and the instability torque for every contact type.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "../../support/cluster.hpp"
#include "../../support/two_body.hpp"
#include "graindrag/contact/contact_force.hpp"
#include "graindrag/core/rng.hpp"
#include "graindrag/engine/forces.hpp"
#include "graindrag/engine/integrator.hpp"
#include "graindrag/geometry/disk_ellipse_contact.hpp"
#include "graindrag/engine/simulation.hpp"
#include "graindrag/engine/system_builder.hpp"

#include <algorithm>

using namespace graindrag;
using namespace graindrag::engine;

namespace {
/// One force evaluation of `s` with the paper's parameters and a freshly built list.
ForceStats forces_of(State& s) {
    NeighborList list;
    list.build(s.box, s.disks, s.intruder, 0.3);
    ForceScratch scratch;
    return compute_forces(support::paper_params(), s.box, s.disks, s.intruder, list, scratch);
}
}  // namespace

// Σ F = 0 and Σ (r × F + τ) = 0 over all bodies (grains, fixed grains, intruder) for one
// force evaluation with sticking and sliding contacts. Lever arms end at the overlap's middle,
// so both hold to round-off; 1e-12 is ~100 ulp of the largest force sums.
TEST(Forces, NewtonThirdLawAndTorqueBalanceForEveryContactType) {
    for (std::uint64_t seed : {1, 2, 3}) {
        State s = support::cluster_around_ellipse(seed);
        auto params = support::paper_params();
        params.contact.mu = 0.2;
        NeighborList list;
        list.build(s.box, s.disks, s.intruder, 0.3);
        // Random pre-loaded springs so that some contacts slide and some stick.
        Rng rng(seed + 100);
        for (auto& xi : list.pair_spring) xi = rng.uniform(-0.02, 0.02);
        for (auto& xi : list.intruder_spring) xi = rng.uniform(-0.02, 0.02);
        ForceScratch scratch;
        const auto stats = compute_forces(params, s.box, s.disks, s.intruder, list, scratch);
        ASSERT_GT(stats.n_contacts, 50u);
        ASSERT_GE(s.intruder.n_contacts, 3);
        Vec2 total = s.intruder.contact_force;
        double angular = cross(s.intruder.position, s.intruder.contact_force) + s.intruder.contact_torque;
        for (std::size_t i = 0; i < s.disks.size(); ++i) {
            total += s.disks.load[i].force;
            angular += cross(s.disks.position[i], s.disks.load[i].force) + s.disks.load[i].torque;
        }
        EXPECT_NEAR(total.x, 0.0, 1e-12);
        EXPECT_NEAR(total.y, 0.0, 1e-12);
        EXPECT_NEAR(angular, 0.0, 1e-11);
        EXPECT_NE(s.disks.load[s.disks.size() - 1].force.y, 0.0) << "the fixed grain must be in contact";
    }
}

// Each disk's load record is the sum of its contacts, every contact computed on its own with
// the scalar law (paper Eqs. 2–3; F on i, −F on j, τ = −a F_t at the overlap's middle), for
// both damping models, and the record's padding stays +0: the vector scatter adds a contact to
// each disk as one (F_x, F_y, τ, 0) record, the spills (the wall grain) through another path.
// Each pair's new spring is the scalar law's too (0 where it does not touch), for k_t = 1 (the
// vector kernel then skips its division by k_t) and k_t = 2/7, through the sparse and the
// dense screening (the block's previous share of contacts faked, as below).
TEST(Forces, EachDisksLoadIsTheSumOfItsContactsAlone) {
    for (const auto damping : {contact::DampingModel::constant, contact::DampingModel::reduced_mass})
    for (const double k_t : {1.0, 2.0 / 7.0})
    for (const bool compact : {false, true}) {
        SCOPED_TRACE(::testing::Message() << "k_t = " << k_t << ", dense screening " << compact);
        State s = support::cluster_around_ellipse(4);
        s.intruder.present = false;  // disk–disk and disk–wall contacts only
        auto params = support::paper_params();
        params.contact.damping = damping;
        params.contact.k_t = k_t;
        NeighborList list;
        list.build(s.box, s.disks, s.intruder, 0.3);
        Rng rng(11);
        for (auto& xi : list.pair_spring) xi = rng.uniform(-0.02, 0.02);  // some stick, some slide
        const std::vector<double> springs = list.pair_spring;
        ForceScratch scratch;
        scratch.blocks.resize(force_block_count(s.disks.n_mobile));
        for (ForceBlock& b : scratch.blocks) {
            b.n_pairs = 10;
            b.n_contacts = compact ? 10 : 0;
        }
        const auto stats = compute_forces(params, s.box, s.disks, s.intruder, list, scratch);
        ASSERT_GT(stats.n_contacts, 50u);
        for (const ForceBlock& b : scratch.blocks)  // false after a dense screening
            ASSERT_EQ(b.spring_pairs_valid, !compact) << "the screening path asked for ran";

        std::vector<Load> expected(s.disks.size());
        const Disks& d = s.disks;
        int sliding = 0;
        for (std::size_t p = 0; p < list.pairs.size(); ++p) {
            const auto [i, j] = list.pairs[p];
            const Vec2 r_ij = s.box.minimum_image(d.position[i], d.position[j]);
            const double dist = norm(r_ij);
            const double overlap = d.radius[i] + d.radius[j] - dist;
            if (overlap <= 0.0) {
                EXPECT_EQ(list.pair_spring[p], 0.0) << "pair " << p << " does not touch";
                continue;
            }
            const Vec2 n = (1.0 / dist) * r_ij, t = perp(n);
            const double a_i = d.radius[i] - 0.5 * overlap, a_j = d.radius[j] - 0.5 * overlap;
            const Vec2 v_ij = d.velocity[i] - d.velocity[j];
            const contact::ContactKinematics kin{
                overlap, dot(v_ij, n),
                dot(v_ij, t) - (a_i * d.angular_velocity[i] + a_j * d.angular_velocity[j])};
            const double m_r = damping == contact::DampingModel::reduced_mass
                                   ? contact::reduced_mass_from_inverse(d.inv_mass[i], d.inv_mass[j])
                                   : 0.5;
            const auto f = contact::contact_force(contact::pair_coefficients(params.contact, m_r), kin,
                                                  springs[p], params.dt);
            EXPECT_NEAR(list.pair_spring[p], f.spring, 1e-14) << "pair " << p;
            sliding += f.sliding;
            const Vec2 force = f.normal * n + f.tangential * t;
            expected[i].force += force;
            expected[j].force -= force;
            expected[i].torque += -a_i * f.tangential;
            expected[j].torque += -a_j * f.tangential;
        }
        for (std::size_t i = 0; i < d.size(); ++i) {
            const Load& got = d.load[i];
            EXPECT_NEAR(got.force.x, expected[i].force.x, 1e-14) << "disk " << i;
            EXPECT_NEAR(got.force.y, expected[i].force.y, 1e-14) << "disk " << i;
            EXPECT_NEAR(got.torque, expected[i].torque, 1e-14) << "disk " << i;
            EXPECT_EQ(std::bit_cast<std::uint64_t>(got.unused), 0u) << "disk " << i;
        }
        EXPECT_NE(d.load.back().force, Vec2{}) << "the wall grain must be in contact";
        EXPECT_GT(sliding, 5) << "the sliding springs (reset through k_t) must be exercised";
    }
}

// Paper Sec. 3.1: a grain pushed against the front of a slightly tilted ellipse (moving +x)
// exerts a torque of the sign of the tilt, so θ ≈ 0 is unstable.
TEST(Forces, GrainOnTiltedEllipseTorqueIncreasesTilt) {
    for (double tilt : {0.05, -0.05, 0.2, -0.2}) {
        State s = support::empty_state();
        s.intruder = support::fixed_intruder(7.5, 3.75, tilt);
        // Grain in front of the intruder on the pulling axis, pressed 0.01 d into the surface.
        // Bisect along the x axis for an overlap of 0.01 d.
        double lo = 3.0, hi = 9.0;
        for (int it = 0; it < 100; ++it) {
            const double mid = 0.5 * (lo + hi);
            const auto g = geometry::disk_ellipse_contact(s.intruder.pose(), {mid, 0.0}, 0.5);
            const bool deep = g.status == geometry::DiskEllipseStatus::centre_inside ||
                              (g.status == geometry::DiskEllipseStatus::touching && g.overlap > 0.01);
            (deep ? lo : hi) = mid;
        }
        s.disks.add({hi, 0.0}, 1.0, false);
        forces_of(s);
        ASSERT_EQ(s.intruder.n_contacts, 1);
        EXPECT_LT(s.intruder.contact_force.x, 0.0);  // the grain resists the pull
        EXPECT_GT(s.intruder.contact_torque * tilt, 0.0) << "tilt " << tilt;
    }
    // No tilt, grain on the axis: no torque.
    State s = support::empty_state();
    s.intruder = support::fixed_intruder(7.5, 3.75, 0.0);
    s.disks.add({7.99, 0.0}, 1.0, false);
    forces_of(s);
    EXPECT_NEAR(s.intruder.contact_torque, 0.0, 1e-15);
}

TEST(Forces, CentreInsideIntruderIsReported) {
    State s = support::empty_state();
    s.intruder = support::fixed_intruder(7.5, 3.75, 0.0);
    s.disks.add({7.0, 0.0}, 1.0, false);
    const auto stats = forces_of(s);
    EXPECT_EQ(stats.inside_intruder, 0);
}

// Which candidate pairs the vectorised screening handles and which fall to its scalar tail
// (the last pairs of a block, when their number is not a multiple of the vector width) depends
// on where the chunks start, i.e. on the list. Shifting every pair by 1…7 places (extra open
// pairs at the front) moves the last pairs between the two paths: every force must stay
// bit-identical.
TEST(Forces, ResultDoesNotDependOnChunkAlignment) {
    SystemParams sys{.n_grains = 3000};
    State s = build_packed_state(sys, IntruderParams{.present = false}, PackingParams{.seed = 5, .velocity_spread = 0.02});
    auto params = support::paper_params();
    Simulation warm(params, s);
    warm.run(50);  // contacts with springs and relative velocities
    const State a0 = warm.checkpoint_state();
    NeighborList list_a;
    list_a.build(a0.box, a0.disks, a0.intruder, 0.3);
    list_a.set_springs(a0.springs);
    State a = a0;
    ForceScratch scratch_a;
    const auto stats_a = compute_forces(params, a.box, a.disks, a.intruder, list_a, scratch_a);
    ASSERT_GT(stats_a.n_contacts, 1000u);
    // The last 8 pairs must include contacts, or the test would not see the tail.
    int tail_contacts = 0;
    for (std::size_t p = list_a.pairs.size() - 8; p < list_a.pairs.size(); ++p) {
        const Pair pr = list_a.pairs[p];
        tail_contacts += norm(a0.box.minimum_image(a0.disks.position[pr.i], a0.disks.position[pr.j])) <
                         a0.disks.radius[pr.i] + a0.disks.radius[pr.j];
    }
    ASSERT_GE(tail_contacts, 2);
    for (int extra = 1; extra <= 7; ++extra) {
        NeighborList list_b;
        list_b.build(a0.box, a0.disks, a0.intruder, 0.3);
        list_b.set_springs(a0.springs);
        for (int e = 0; e < extra; ++e) {  // open pairs (0, j), largest j first, in canonical order
            std::uint32_t j = static_cast<std::uint32_t>(a0.disks.n_mobile - 1);
            while (std::any_of(list_b.pairs.begin(), list_b.pairs.end(),
                               [&](const Pair& p) { return p.i == 0 && p.j == j; }))
                --j;
            const auto at = std::find_if(list_b.pairs.begin(), list_b.pairs.end(),
                                         [&](const Pair& p) { return p.i > 0 || p.j > j; });
            const auto offset = at - list_b.pairs.begin();
            list_b.pairs.insert(at, Pair{0, j});
            list_b.pair_spring.insert(list_b.pair_spring.begin() + offset, 0.0);
            list_b.pair_contact_distance.insert(list_b.pair_contact_distance.begin() + offset,
                                                a0.disks.radius[0] + a0.disks.radius[j]);
        }
        State b = a0;
        ForceScratch scratch_b;
        compute_forces(params, b.box, b.disks, b.intruder, list_b, scratch_b);
        for (std::size_t i = 0; i < a.disks.size(); ++i) {
            ASSERT_EQ(a.disks.load[i].force, b.disks.load[i].force) << "disk " << i << ", shift " << extra;
            ASSERT_EQ(a.disks.load[i].torque, b.disks.load[i].torque) << "disk " << i << ", shift " << extra;
        }
    }
}

// The screening hands the contact law its data in one of two ways, chosen per block from the
// share of touching pairs at the previous evaluation (compress-stored at once, or gathered for
// the touching pairs afterwards). Both must give the same forces, springs and statistics, bit
// for bit, in a dense bed (~45% of pairs touch) and in a sparse one.
TEST(Forces, BothScreeningPathsGiveTheSameResult) {
    for (const double dilation : {1.0, 1.01}) {
        SystemParams sys{.n_grains = 3000};
        State s = build_packed_state(sys, IntruderParams{.present = false},
                                     PackingParams{.seed = 9, .velocity_spread = 0.02});
        support::dilate(s, dilation);  // a sparser bed: the same grains, moved apart
        auto params = support::paper_params();
        Simulation warm(params, s);
        warm.run(30);
        const State start = warm.checkpoint_state();
        std::vector<ForceStats> stats;
        std::vector<State> after;
        std::vector<std::vector<SpringRecord>> springs;
        for (const bool compact : {false, true}) {
            NeighborList list;
            list.build(start.box, start.disks, start.intruder, 0.3);
            list.set_springs(start.springs);
            State st = start;
            ForceScratch scratch;
            scratch.blocks.resize(force_block_count(st.disks.n_mobile));
            for (ForceBlock& b : scratch.blocks) {  // the previous evaluation's share, faked
                b.n_pairs = 10;
                b.n_contacts = compact ? 10 : 0;
            }
            stats.push_back(compute_forces(params, st.box, st.disks, st.intruder, list, scratch));
            after.push_back(st);
            springs.push_back(list.springs());
        }
        ASSERT_GT(stats[0].n_contacts, 100u);
        EXPECT_EQ(stats[0].n_contacts, stats[1].n_contacts);
        EXPECT_EQ(stats[0].max_overlap, stats[1].max_overlap);
        EXPECT_EQ(stats[0].max_overlap_disk, stats[1].max_overlap_disk);
        // Both equal the largest overlap over the touching pairs, the first in (i, j) order
        // (the least disk i), computed here pair by pair with the screening's arithmetic.
        {
            NeighborList list;
            list.build(start.box, start.disks, start.intruder, 0.3);
            double largest = 0.0;
            std::int64_t at = -1;
            for (const Pair& pr : list.pairs) {
                const Vec2 r = start.box.minimum_image_wrapped(start.disks.position[pr.i], start.disks.position[pr.j]);
                const double d2 = std::fma(r.x, r.x, r.y * r.y);
                const double reach = start.disks.radius[pr.i] + start.disks.radius[pr.j];
                if (!(d2 < reach * reach)) continue;
                const double overlap = reach - std::sqrt(d2);
                if (overlap > largest) {
                    largest = overlap;
                    at = pr.i;
                }
            }
            ASSERT_GT(largest, 0.0);
            EXPECT_EQ(stats[0].max_overlap, largest);
            EXPECT_EQ(stats[0].max_overlap_disk, at);
        }
        for (std::size_t i = 0; i < start.disks.size(); ++i) {
            ASSERT_EQ(after[0].disks.load[i].force, after[1].disks.load[i].force) << "disk " << i;
            ASSERT_EQ(after[0].disks.load[i].torque, after[1].disks.load[i].torque) << "disk " << i;
        }
        ASSERT_EQ(springs[0].size(), springs[1].size());
        for (std::size_t k = 0; k < springs[0].size(); ++k)
            EXPECT_EQ(springs[0][k].spring, springs[1][k].spring) << k;
    }
}

// The sparse screening leaves the springs of non-touching pairs alone and clears, from the
// block's list of last evaluation's contacts, those whose contact opened; the dense one clears
// them as it screens. Over many steps of a stirred bed (contacts opening and closing, list
// rebuilds, a block switching between the paths at random), every non-zero spring must belong
// to a touching pair, and the trajectory and springs must equal, bit for bit, those of a run
// that screens densely throughout.
TEST(Forces, SparseScreeningForgetsTheSpringsOfOpenedContacts) {
    SystemParams sys{.n_grains = 3000};
    State s = build_packed_state(sys, IntruderParams{.present = false},
                                 PackingParams{.seed = 4, .velocity_spread = 0.05});
    support::dilate(s, 1.004);  // a little room, so contacts open
    const auto params = support::paper_params();
    const double h = 0.5 * params.dt;
    std::vector<State> end_states;
    std::vector<std::vector<SpringRecord>> end_springs;
    for (const bool mixed : {false, true}) {
        State st = s;
        NeighborList list;
        ForceScratch scratch;
        Rng coin(17);
        list.build(st.box, st.disks, st.intruder, 0.3);
        std::size_t opened = 0, sparse_evaluations = 0;
        std::vector<SpringRecord> before;
        for (int step = 0; step < 400; ++step) {
            kick_disks(st.disks, h, 0.0);
            drift_disks(st.box, st.disks, params.dt);
            if (list.stale(st.box, st.disks, st.intruder)) list.build(st.box, st.disks, st.intruder, 0.3);
            // Fake the previous evaluation's contact share: dense (> 30%) or sparse.
            const bool sparse = mixed && coin.uniform() < 0.7;
            sparse_evaluations += sparse;
            scratch.blocks.resize(force_block_count(st.disks.n_mobile));
            for (ForceBlock& b : scratch.blocks) {
                b.n_pairs = 10;
                b.n_contacts = sparse ? 0 : 10;
            }
            compute_forces(params, st.box, st.disks, st.intruder, list, scratch);
            kick_disks(st.disks, h, 0.0);
            if (!mixed) continue;
            std::size_t touching_with_spring = 0;
            for (std::size_t p = 0; p < list.pairs.size(); ++p) {
                if (list.pair_spring[p] == 0.0) continue;
                const Pair pr = list.pairs[p];
                const double dist = norm(st.box.minimum_image(st.disks.position[pr.i], st.disks.position[pr.j]));
                ASSERT_LT(dist, st.disks.radius[pr.i] + st.disks.radius[pr.j])
                    << "step " << step << ": pair (" << pr.i << ", " << pr.j << ") keeps a spring";
                ++touching_with_spring;
            }
            const auto now = list.springs();
            for (const SpringRecord& r : before)  // contacts of the last step gone now
                opened += std::none_of(now.begin(), now.end(), [&](const SpringRecord& q) {
                    return q.i == r.i && q.j == r.j;
                });
            before = now;
            ASSERT_GT(touching_with_spring, 100u);
        }
        if (mixed) {
            EXPECT_GT(opened, 200u) << "the test must see contacts open";
            EXPECT_GT(sparse_evaluations, 200u);
            EXPECT_GE(list.rebuild_count, 3u) << "and rebuilds";
        }
        end_states.push_back(st);
        end_springs.push_back(list.springs());
    }
    for (std::size_t i = 0; i < s.disks.size(); ++i) {
        ASSERT_EQ(end_states[0].disks.position[i], end_states[1].disks.position[i]) << "disk " << i;
        ASSERT_EQ(end_states[0].disks.velocity[i], end_states[1].disks.velocity[i]) << "disk " << i;
        ASSERT_EQ(end_states[0].disks.angular_velocity[i], end_states[1].disks.angular_velocity[i]);
    }
    ASSERT_EQ(end_springs[0].size(), end_springs[1].size());
    for (std::size_t k = 0; k < end_springs[0].size(); ++k)
        EXPECT_EQ(end_springs[0][k].spring, end_springs[1][k].spring) << k;
}

// add_block_spills (the wavefront's share of finish_forces) adds the spills of the source
// blocks in block order, each list in its own order, to the disks of the range only: the same
// additions as finish_forces, whose sums depend on the order here ((1 + 1e16) − 1e16 = 0, but
// (−1e16 + 1e16) + 1 = 1).
TEST(Forces, BlockSpillsAreAddedInBlockOrderLikeFinishForces) {
    Disks disks;
    for (int i = 0; i < 12; ++i) disks.add({static_cast<double>(i), 0.0}, 1.0, false);
    ForceScratch scratch;
    scratch.blocks.resize(3);
    scratch.blocks[0].spilled = {{1.0, 0.0, 0.5, 9}, {3.0, 1.0, 1.0, 10}};
    scratch.blocks[1].spilled = {{1e16, 2.0, 0.0, 9}, {5.0, 0.0, 0.0, 4}};
    scratch.blocks[2].spilled = {{-1e16, 0.0, -0.25, 9}};
    Disks by_blocks = disks;
    add_block_spills(by_blocks, scratch, 0, 3, 8, 12);  // disks 8…11 only
    const NeighborList list;
    Intruder none;
    none.present = false;
    Disks finished = disks;
    (void)finish_forces(finished, none, list, scratch);
    for (std::uint32_t i = 8; i < 12; ++i) {
        EXPECT_EQ(by_blocks.load[i].force, finished.load[i].force) << i;
        EXPECT_EQ(by_blocks.load[i].torque, finished.load[i].torque) << i;
    }
    EXPECT_EQ(by_blocks.load[9].force.x, 0.0);  // (1 + 1e16) − 1e16, in block order
    EXPECT_EQ(by_blocks.load[4].force.x, 0.0) << "disk 4 lies outside the range";
    Disks reversed = disks;  // the blocks the other way round give another sum
    for (std::size_t b = 3; b-- > 0;) add_block_spills(reversed, scratch, b, b + 1, 8, 12);
    EXPECT_NE(reversed.load[9].force.x, by_blocks.load[9].force.x);
}
