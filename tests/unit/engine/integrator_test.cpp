// SPDX-License-Identifier: MIT
// The fused kick-drift (vector kernel plus scalar tail) against the separate kicks and drift.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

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
        // Below μ_b g h: every third grain, and whole runs of eight (the vector kernel skips
        // the friction's square root for eight grains that all stick).
        const bool slow = i % 3 == 0 || (i / 8) % 4 == 1;
        const double speed = slow ? 1e-4 : 0.5;
        d.add(r, rng.uniform() < 0.5 ? 1.0 : 1.4, false,
              {rng.uniform(-speed, speed), rng.uniform(-speed, speed)}, rng.uniform(-0.2, 0.2));
        const double load = slow ? 1e-4 : 0.3;
        d.load[i].force = {rng.uniform(-load, load), rng.uniform(-load, load)};
        d.load[i].torque = rng.uniform(-0.1, 0.1);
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
                for (const std::size_t n : {1u, 7u, 8u, 13u, 64u, 101u, 200u}) {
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
                        EXPECT_EQ(fused.load[i].force, Vec2{}) << i;
                        EXPECT_EQ(fused.load[i].torque, 0.0) << i;
                        wraps += fused.image_x[i] != 0;
                        stopped += fused.velocity[i] == Vec2{};
                    }
                    EXPECT_EQ(fused.load[n].force, separate.load[n].force);  // fixed grains untouched
                }
            }
        }
    }
    EXPECT_GT(wraps, 20);    // the seams were crossed, both ways
    EXPECT_GT(stopped, 20);  // basal friction stopped the slow grains
}

// The time loop's own calls: a thread's range or a wavefront block, [first, last) anywhere in
// the bed (not on a multiple of the vector width), with max |Δr|² or max |v|² returned. Inside
// the range the disks end as kick_disks (once or twice) then drift_disks leave them, bit for bit;
// outside it nothing changes (the loads neither). With friction the kernels kick chunks of 64
// disks ahead of their drift, so the ranges start and end inside such chunks.
TEST(KickDrift, RangesOfTheBedEqualSeparateKicksAndDrift) {
    const double dt = 0.05, h = 0.5 * dt;
    const geometry::Box box{30.0, 20.0, true};
    const std::size_t n = 200;
    const std::pair<std::size_t, std::size_t> ranges[] = {{3, 190}, {13, 77}, {64, 200}, {0, 5}, {150, 151}, {9, 137}};
    for (const double mu_b_g : {0.0, 0.05}) {
        for (const bool closing_kick : {false, true}) {
            for (const auto& [first, last] : ranges) {
                for (const bool speed : {false, true}) {
                    const Disks start = random_disks(n, box, 5 + first);
                    std::vector<Vec2> reference = start.position;
                    for (Vec2& r : reference) r += Vec2{-0.02, 0.01};
                    Disks fused = start, separate = start;
                    const double got =
                        speed ? kick_drift_disk_range_speed(box, fused, first, last, h, mu_b_g, dt, closing_kick)
                              : kick_drift_disk_range(box, fused, first, last, h, mu_b_g, dt, reference, closing_kick);
                    if (closing_kick) kick_disks(separate, h, mu_b_g);
                    kick_disks(separate, h, mu_b_g);
                    drift_disks(box, separate, dt, reference);
                    std::uint64_t expected_bits = 0;
                    for (std::size_t i = 0; i < fused.size(); ++i) {
                        const bool inside = i >= first && i < last;
                        const Disks& want = inside ? separate : start;
                        EXPECT_EQ(fused.position[i], want.position[i]) << "disk " << i;
                        EXPECT_EQ(fused.velocity[i], want.velocity[i]) << "disk " << i;
                        EXPECT_EQ(fused.angular_velocity[i], want.angular_velocity[i]) << "disk " << i;
                        EXPECT_EQ(fused.angle[i], want.angle[i]) << "disk " << i;
                        EXPECT_EQ(fused.image_x[i], want.image_x[i]) << "disk " << i;
                        EXPECT_EQ(fused.load[i].force, inside ? Vec2{} : start.load[i].force) << "disk " << i;
                        EXPECT_EQ(fused.load[i].torque, inside ? 0.0 : start.load[i].torque) << "disk " << i;
                        if (inside && speed) {
                            // |v|² rounded as the kernel rounds it: two products, then their sum
                            // (volatile, so that this file cannot fuse them into one fma).
                            const volatile double xx = want.velocity[i].x * want.velocity[i].x;
                            const volatile double yy = want.velocity[i].y * want.velocity[i].y;
                            expected_bits = std::max(expected_bits, std::bit_cast<std::uint64_t>(xx + yy));
                        }
                    }
                    if (!speed)
                        expected_bits = std::bit_cast<std::uint64_t>(max_displacement2(box, separate, reference, first, last));
                    EXPECT_EQ(std::bit_cast<std::uint64_t>(got), expected_bits)
                        << "range " << first << "…" << last << (speed ? " (speed)" : "");
                }
            }
        }
    }
}

// Grains whose trial speed lies at the stick threshold μ_b g h, one ulp either side, or
// where the kernel's shortcut (|v|² below (μ_b g h)² less 2⁻⁵⁰) stops applying: the fused
// vector kernel keeps, stops or slows each exactly as apply_basal_friction does.
TEST(KickDrift, FrictionAtTheStickThresholdMatchesTheScalarRule) {
    const double dt = 0.05, h = 0.5 * dt, mu_b_g = 0.05, dv = mu_b_g * h;
    const geometry::Box box{30.0, 20.0, true};
    const double shortcut = std::sqrt(dv * dv * (1.0 - 0x1p-50));
    const double speeds[] = {0.0,
                             1e-300,
                             0.5 * dv,
                             std::nextafter(shortcut, 0.0),
                             shortcut,
                             std::nextafter(shortcut, 1.0),
                             std::nextafter(dv, 0.0),
                             dv,
                             std::nextafter(dv, 1.0),
                             2.0 * dv};
    int moving = 0;
    for (const double s : speeds) {
        for (const bool closing_kick : {false, true}) {
            // Eight grains in a row at this speed (one vector), at angles of 0, 45°, ... so
            // that |v|² also rounds through both components; then eight at rest.
            Disks fused;
            for (int k = 0; k < 16; ++k) {
                const double a = 0.25 * 3.141592653589793 * k;
                const Vec2 v = k < 8 ? Vec2{s * std::cos(a), s * std::sin(a)} : Vec2{};
                fused.add({0.5 * k, 0.0}, 1.0, false, v, 0.0);
            }
            Disks separate = fused;
            const std::vector<Vec2> reference = fused.position;
            kick_drift_disks(box, fused, h, mu_b_g, dt, reference, closing_kick);
            if (closing_kick) kick_disks(separate, h, mu_b_g);
            kick_disks(separate, h, mu_b_g);
            drift_disks(box, separate, dt, reference);
            expect_same_disks(fused, separate);
            for (int k = 0; k < 8; ++k) moving += fused.velocity[k] != Vec2{};
        }
    }
    EXPECT_GT(moving, 8);  // the fastest grains kept moving
}
