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
