// SPDX-License-Identifier: MIT
// The fused kick-drift (vector kernel plus scalar tail) against the separate kicks and drift.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "graindrag/core/rng.hpp"
#include "graindrag/engine/integrator.hpp"

using namespace graindrag;
using namespace graindrag::engine;

namespace {

/// n mobile disks (plus two fixed ones) with random state, some of them about to cross the
/// periodic seams, some slower than the basal friction can hold.
Disks random_disks(std::size_t n, const geometry::Box& box, std::uint64_t seed) {
    Rng rng(seed);
    Disks d;
    for (std::size_t i = 0; i < n; ++i) {
        const double hx = 0.5 * box.length_x, hy = 0.5 * box.length_y;
        Vec2 r{rng.uniform(-hx, hx), rng.uniform(-hy, hy)};
        if (i % 5 == 0) r.x = (i % 10 == 0 ? hx : -hx) - (i % 10 == 0 ? 1e-3 : -1e-3);
        if (i % 7 == 0) r.y = (i % 14 == 0 ? hy : -hy) - (i % 14 == 0 ? 1e-3 : -1e-3);
        const double speed = i % 3 == 0 ? 1e-4 : 0.5;  // the first below μ_b g h
        d.add(r, rng.uniform() < 0.5 ? 1.0 : 1.4, false,
              {rng.uniform(-speed, speed), rng.uniform(-speed, speed)}, rng.uniform(-0.2, 0.2));
        const double load = i % 3 == 0 ? 1e-4 : 0.3;
        d.force[i] = {rng.uniform(-load, load), rng.uniform(-load, load)};
        d.torque[i] = rng.uniform(-0.1, 0.1);
    }
    d.add({0.0, 0.0}, 1.0, true);
    d.add({1.0, 0.0}, 1.4, true);
    return d;
}

void expect_same_disks(const Disks& a, const Disks& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a.position[i], b.position[i]) << "disk " << i;
        EXPECT_EQ(a.velocity[i], b.velocity[i]) << "disk " << i;
        EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << "disk " << i;
        EXPECT_EQ(a.angle[i], b.angle[i]) << "disk " << i;
        EXPECT_EQ(a.image_x[i], b.image_x[i]) << "disk " << i;
    }
}

}  // namespace

// kick_drift_disks is kick_disks (once or twice) then drift_disks, bit for bit, for any length
// of the vector part and of its scalar remainder, with and without basal friction and periodic
// y; it leaves the mobile forces at zero and reports the same max |Δr|².
TEST(KickDrift, FusedEqualsSeparateKicksAndDrift) {
    const double dt = 0.05, h = 0.5 * dt;
    int wraps = 0, stopped = 0;
    for (const bool periodic_y : {false, true}) {
        const geometry::Box box{30.0, 20.0, periodic_y};
        for (const double mu_b_g : {0.0, 0.05}) {
            for (const bool closing_kick : {false, true}) {
                for (const std::size_t n : {1u, 7u, 8u, 13u, 64u, 101u}) {
                    Disks fused = random_disks(n, box, 17 + n);
                    Disks separate = fused;
                    std::vector<Vec2> reference = fused.position;
                    for (Vec2& r : reference) r += Vec2{0.01, -0.02};
                    const double max_fused =
                        kick_drift_disks(box, fused, h, mu_b_g, dt, reference, closing_kick);
                    if (closing_kick) kick_disks(separate, h, mu_b_g);
                    kick_disks(separate, h, mu_b_g);
                    const double max_separate = drift_disks(box, separate, dt, reference);
                    expect_same_disks(fused, separate);
                    EXPECT_EQ(std::bit_cast<std::uint64_t>(max_fused), std::bit_cast<std::uint64_t>(max_separate));
                    for (std::size_t i = 0; i < n; ++i) {
                        EXPECT_EQ(fused.force[i], Vec2{}) << i;
                        EXPECT_EQ(fused.torque[i], 0.0) << i;
                        wraps += fused.image_x[i] != 0;
                        stopped += fused.velocity[i] == Vec2{};
                    }
                    EXPECT_EQ(fused.force[n], separate.force[n]);  // fixed grains untouched
                }
            }
        }
    }
    EXPECT_GT(wraps, 20);    // the seams were crossed, both ways
    EXPECT_GT(stopped, 20);  // basal friction stopped the slow grains
}
