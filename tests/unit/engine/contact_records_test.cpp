// SPDX-License-Identifier: MIT
// contact_records: the same contact forces as the force pass, every contact type, right branches.
#include "graindrag/engine/contact_records.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../../support/cluster.hpp"
#include "../../support/two_body.hpp"
#include "graindrag/core/rng.hpp"
#include "graindrag/engine/forces.hpp"
#include "graindrag/geometry/disk_ellipse_contact.hpp"

using namespace graindrag;
using namespace graindrag::engine;


// With dt = 0 the force pass evaluates the law at the same instant as contact_records: each
// disk's load must be the sum of its records (F on i, −F on j), the intruder's force minus the
// sum of its records, for sticking and sliding contacts, both damping models.
TEST(ContactRecords, ForcesAreThoseOfTheForcePass) {
    for (const auto damping : {contact::DampingModel::constant, contact::DampingModel::reduced_mass}) {
        for (std::uint64_t seed : {1, 2}) {
            State s = support::cluster_around_ellipse(seed);
            EngineParams params = support::paper_params();
            params.contact.damping = damping;
            params.dt = 0.0;
            NeighborList list;
            list.build(s.box, s.disks, s.intruder, 0.3);
            Rng rng(seed + 10);
            for (auto& xi : list.pair_spring) xi = rng.uniform(-0.03, 0.03);
            for (auto& xi : list.intruder_spring) xi = rng.uniform(-0.03, 0.03);
            list.mark_springs_edited();
            const auto records = contact_records(params, s, list);
            ForceScratch scratch;
            const auto stats = compute_forces(params, s.box, s.disks, s.intruder, list, scratch);

            std::vector<Vec2> sum(s.disks.size());
            Vec2 on_intruder{};
            std::size_t n_pairs = 0;
            int n_intruder = 0;
            for (const auto& c : records) {
                sum[c.i] += c.force;
                if (c.j == intruder_key) {
                    on_intruder -= c.force;
                    ++n_intruder;
                } else {
                    sum[c.j] -= c.force;
                    ++n_pairs;
                    EXPECT_LT(c.i, c.j);
                }
            }
            ASSERT_EQ(n_pairs, stats.n_contacts);
            ASSERT_EQ(n_intruder, s.intruder.n_contacts);
            ASSERT_GT(n_pairs, 60u);
            ASSERT_GE(n_intruder, 3);
            for (std::size_t i = 0; i < s.disks.size(); ++i) {
                EXPECT_NEAR(sum[i].x, s.disks.load[i].force.x, 1e-12) << "disk " << i;
                EXPECT_NEAR(sum[i].y, s.disks.load[i].force.y, 1e-12) << "disk " << i;
            }
            EXPECT_NEAR(on_intruder.x, s.intruder.contact_force.x, 1e-12);
            EXPECT_NEAR(on_intruder.y, s.intruder.contact_force.y, 1e-12);
        }
    }
}

// Branches: r_i − r_j for a pair; from the contact point (the middle of the overlap) to the
// centre for the intruder, so |b| = r_i − δ/2 along the outward normal.
TEST(ContactRecords, BranchVectors) {
    State s = support::cluster_around_ellipse(3);
    const EngineParams params = support::paper_params();
    NeighborList list;
    list.build(s.box, s.disks, s.intruder, 0.3);
    for (const auto& c : contact_records(params, s, list)) {
        if (c.j != intruder_key) {
            const Vec2 r_ij = s.disks.position[c.i] - s.disks.position[c.j];
            EXPECT_DOUBLE_EQ(c.branch.x, r_ij.x);
            EXPECT_DOUBLE_EQ(c.branch.y, r_ij.y);
            EXPECT_LT(norm(c.branch), s.disks.radius[c.i] + s.disks.radius[c.j]);
        } else {
            const auto g = geometry::disk_ellipse_contact(s.intruder.pose(), s.disks.position[c.i] - s.intruder.position,
                                                          s.disks.radius[c.i]);
            ASSERT_EQ(g.status, geometry::DiskEllipseStatus::touching);
            EXPECT_NEAR(norm(c.branch), s.disks.radius[c.i] - 0.5 * g.overlap, 1e-12);
            EXPECT_NEAR(cross(c.branch, g.normal), 0.0, 1e-12);
            EXPECT_GT(dot(c.branch, g.normal), 0.0);
        }
    }
}

// Two disks at rest pressed together along n = (cos α, sin α): one contact, F = k_n δ n on i,
// b = (r_i + r_j − δ) n, so σ = |b| k_n δ n ⊗ n / A, compressive-positive and symmetric.
TEST(MeanContactStress, TwoDisksPressedTogether) {
    const EngineParams params = support::paper_params();
    for (const double alpha : {0.0, 0.3, 1.2, -2.5}) {
        State s = support::empty_state(50.0);
        const Vec2 n{std::cos(alpha), std::sin(alpha)};
        const double overlap = 0.01, distance = 0.5 + 0.7 - overlap;  // d and 1.4 d
        s.disks.add(0.5 * distance * n, 1.0, false);
        s.disks.add(-0.5 * distance * n, 1.4, false);
        NeighborList list;
        list.build(s.box, s.disks, s.intruder, 0.3);
        const auto records = contact_records(params, s, list);
        ASSERT_EQ(records.size(), 1u);
        const double sign = records[0].i == 0 ? 1.0 : -1.0;  // the record's i is the list's
        EXPECT_NEAR(dot(records[0].branch, sign * n), distance, 1e-14);
        const auto st = mean_contact_stress(records, s.box.area());
        const double scale = distance * params.contact.k_n * overlap / s.box.area();
        EXPECT_NEAR(st.xx, scale * n.x * n.x, 1e-18);
        EXPECT_NEAR(st.yy, scale * n.y * n.y, 1e-18);
        EXPECT_NEAR(st.xy, scale * n.x * n.y, 1e-18);
        EXPECT_NEAR(st.yx, scale * n.x * n.y, 1e-18);
        EXPECT_GT(st.xx + st.yy, 0.0);  // compressive-positive
    }
}

// Angular momentum balance: a pair contact turns its two disks by −b × F in all (the lever arms
// r_i − δ/2 and r_j − δ/2 add up to |b|), so A (σ_xy − σ_yx) = Σ b × F = −Σ_i T_i, the torques
// of the force pass (dt = 0, random springs: sticking and sliding contacts, the fixed grains'
// torques included). The antisymmetric part of the stress is the contacts' torques.
TEST(MeanContactStress, AntisymmetricPartIsTheContactTorques) {
    State s = support::cluster_around_ellipse(5);
    s.intruder.present = false;  // pairs only: then the torques on the disks are all of Σ b × F
    EngineParams params = support::paper_params();
    params.dt = 0.0;
    NeighborList list;
    list.build(s.box, s.disks, s.intruder, 0.3);
    Rng rng(7);
    for (auto& xi : list.pair_spring) xi = rng.uniform(-0.03, 0.03);
    list.mark_springs_edited();
    const auto records = contact_records(params, s, list);
    ForceScratch scratch;
    compute_forces(params, s.box, s.disks, s.intruder, list, scratch);
    ASSERT_GT(records.size(), 60u);
    const double area = s.box.area();
    const auto st = mean_contact_stress(records, area);
    double torque_sum = 0.0, torque_scale = 0.0;
    for (std::size_t i = 0; i < s.disks.size(); ++i) {
        torque_sum += s.disks.load[i].torque;
        torque_scale += std::abs(s.disks.load[i].torque);
    }
    ASSERT_GT(torque_scale, 1e-3);  // the springs make torques worth checking
    // ... and a net torque far above the tolerance, so that a wrong sign or swapped components
    // of the antisymmetric part cannot pass.
    ASSERT_GT(std::abs(torque_sum), 1e-6 * torque_scale) << torque_sum << " of " << torque_scale;
    EXPECT_NEAR(area * (st.xy - st.yx), -torque_sum, 1e-12 * torque_scale);
    EXPECT_GT(st.xx + st.yy, 0.0);
}
