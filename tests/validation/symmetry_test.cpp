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
// mirror image of the run, to 1e-9 d (a chiral slip, e.g. a sign in the tangential force, the
// torque or the ellipse geometry that does not flip with y, breaks this at once).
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
    double worst = 0.0;
    for (std::size_t i = 0; i < sa.disks.size(); ++i) {
        worst = std::max(worst, std::abs(sa.disks.position[i].x - sb.disks.position[i].x));
        worst = std::max(worst, std::abs(sa.disks.position[i].y + sb.disks.position[i].y));
        EXPECT_NEAR(sa.disks.angular_velocity[i], -sb.disks.angular_velocity[i], 1e-9) << "disk " << i;
    }
    EXPECT_LT(worst, 1e-9);
    EXPECT_NEAR(sa.intruder.position.x, sb.intruder.position.x, 1e-9);
    EXPECT_NEAR(sa.intruder.position.y, -sb.intruder.position.y, 1e-9);
    EXPECT_NEAR(sa.intruder.angle, -sb.intruder.angle, 1e-9);
}
