// SPDX-License-Identifier: MIT
// Mirror symmetry of the model: a bed mirrored in y runs into the mirrored state (the basis of
// `graindrag fields --mirror` and of the paper's symmetric Fourier picture).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/two_body.hpp"
#include "graindrag/engine/system_builder.hpp"

using namespace graindrag;
using namespace graindrag::engine;

namespace {
/// y → −y for every grain (walls included), the intruder and its angle; v_y, ω → −v_y, −ω.
State mirrored(State s) {
    for (std::size_t i = 0; i < s.disks.size(); ++i) {
        s.disks.position[i].y = -s.disks.position[i].y;
        s.disks.velocity[i].y = -s.disks.velocity[i].y;
        s.disks.angular_velocity[i] = -s.disks.angular_velocity[i];
        s.disks.angle[i] = -s.disks.angle[i];
    }
    s.intruder.position.y = -s.intruder.position.y;
    s.intruder.velocity.y = -s.intruder.velocity.y;
    s.intruder.angle = -s.intruder.angle;
    s.intruder.angular_velocity = -s.intruder.angular_velocity;
    s.intruder.drag_force.y = -s.intruder.drag_force.y;
    s.forces_valid = false;
    return s;
}
}  // namespace

// The paper's model in miniature (walls, basal friction, friction, a pulled ellipse tilted by
// 0.3 rad so that it turns, random start velocities): after 3000 steps the mirrored run is the
// mirror image of the run bit for bit. IEEE rounding is symmetric under a change of sign and
// every sum runs in the same order in both runs (the list is sorted by pair, not by cell), so
// nothing may differ; a chiral slip (a sign in the tangential force, the torque or the
// ellipse geometry that does not flip with y) or an asymmetric treatment of ±y breaks it.
TEST(Symmetry, MirroredBedRunsIntoTheMirroredState) {
    SystemParams sys{.n_grains = 400};
    IntruderParams in{.angle = 0.3, .drag_force = 0.1};
    State start = build_packed_state(sys, in, PackingParams{.seed = 5, .velocity_spread = 0.02});
    EngineParams p = support::paper_params();
    p.basal_mu = 0.2;
    p.gravity = 1e-4;
    Simulation a(p, start);
    Simulation b(p, mirrored(start));
    a.run(3000);
    b.run(3000);
    const State& sa = a.state();
    const State& sb = b.state();
    ASSERT_GT(std::abs(sa.intruder.angle - 0.3), 1e-3) << "the intruder should have turned";
    double worst = 0.0;  // reported on failure: 0 means only the sign of a zero differs
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < sa.disks.size(); ++i) {
        const bool same = sa.disks.position[i].x == sb.disks.position[i].x &&
                          sa.disks.position[i].y == -sb.disks.position[i].y &&
                          sa.disks.velocity[i].x == sb.disks.velocity[i].x &&
                          sa.disks.velocity[i].y == -sb.disks.velocity[i].y &&
                          sa.disks.angular_velocity[i] == -sb.disks.angular_velocity[i];
        if (!same) ++mismatches;
        worst = std::max(worst, std::abs(sa.disks.position[i].x - sb.disks.position[i].x));
        worst = std::max(worst, std::abs(sa.disks.position[i].y + sb.disks.position[i].y));
    }
    EXPECT_EQ(mismatches, 0u) << "largest position difference " << worst << " d";
    EXPECT_EQ(sa.intruder.position.x, sb.intruder.position.x);
    EXPECT_EQ(sa.intruder.position.y, -sb.intruder.position.y);
    EXPECT_EQ(sa.intruder.angle, -sb.intruder.angle);
    EXPECT_EQ(sa.intruder.angular_velocity, -sb.intruder.angular_velocity);
}
