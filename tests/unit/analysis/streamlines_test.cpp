// SPDX-License-Identifier: MIT
// Streamline tracing: straight lines, circles of a rigid rotation, stops at a body or an edge.
#include "graindrag/analysis/streamlines.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "graindrag/core/error.hpp"

using namespace graindrag;
using namespace graindrag::analysis;

TEST(Streamlines, UniformFlowGivesAStraightLineOfTheRequestedLength) {
    const VelocityField u = [](Vec2) -> std::optional<Vec2> { return Vec2{-2.0, 0.0}; };
    const auto line = trace_streamline(u, {5.0, 1.0}, {0.1, 10.0, 1e-12});
    ASSERT_EQ(line.size(), 101u);
    EXPECT_NEAR(line.back().x, -5.0, 1e-9);
    EXPECT_DOUBLE_EQ(line.back().y, 1.0);
}

// u = (−y, x): streamlines are circles. RK4 with Δs = 0.05 on radius 3 keeps the radius to
// ~1e-9 over a full turn; a first-order (Euler) tracer would drift by ~Δs·(2π R)/(2R) ≈ 0.08.
TEST(Streamlines, RigidRotationStaysOnItsCircle) {
    const VelocityField u = [](Vec2 r) -> std::optional<Vec2> { return Vec2{-r.y, r.x}; };
    const auto line = trace_streamline(u, {3.0, 0.0}, {0.05, 2 * std::numbers::pi * 3.0, 1e-12});
    for (const Vec2 p : line) ASSERT_NEAR(norm(p), 3.0, 1e-8);
    EXPECT_NEAR(line.back().x, 3.0, 0.06);
}

TEST(Streamlines, StopsWhereTheFieldEndsOrStagnates) {
    // A body x² + y² < 1 in a flow along −x: the line through y = 0 stops in front of it.
    const VelocityField u = [](Vec2 r) -> std::optional<Vec2> {
        if (norm2(r) < 1.0 || std::abs(r.x) > 10.0) return std::nullopt;
        return Vec2{-1.0, 0.0};
    };
    const auto hit = trace_streamline(u, {5.0, 0.0}, {0.1, 100.0, 1e-12});
    EXPECT_GT(hit.back().x, 1.0);
    EXPECT_LT(hit.back().x, 1.2);
    const auto passes = trace_streamline(u, {5.0, 2.0}, {0.1, 100.0, 1e-12});
    EXPECT_GT(passes.back().x, -10.0);
    EXPECT_LT(passes.back().x, -9.8);
    const VelocityField still = [](Vec2) -> std::optional<Vec2> { return Vec2{}; };
    EXPECT_EQ(trace_streamline(still, {0, 0}, {}).size(), 1u);
    EXPECT_THROW(trace_streamline(still, {0, 0}, {0.0, 1.0, 0.0}), ConfigError);
}

// rms_difference: 0 for a field against itself; a uniform offset δ gives δ on both sides; a
// turned and stretched copy gives its turn as the angle; a field that differs only behind
// (x < 0) leaves the front at 0; points where either field is undefined or on x = 0 are left
// out, and a side without points is NaN.
TEST(FieldDifference, SplitsFrontAndBackAndSkipsUndefinedPoints) {
    const VelocityField flow = [](Vec2 r) -> std::optional<Vec2> {
        if (norm2(r) < 1.0) return std::nullopt;  // a body
        return Vec2{-1.0 + 0.1 * r.y, 0.2 * r.x};
    };
    std::vector<Vec2> points;
    for (int k = -10; k <= 10; ++k)
        for (int l = -10; l <= 10; ++l) points.push_back({0.5 * k, 0.5 * l});
    const auto same = rms_difference(flow, flow, points);
    EXPECT_EQ(same.front_rms, 0.0);
    EXPECT_EQ(same.back_rms, 0.0);
    // 21 × 21 nodes: 21 on x = 0 and 210 on each side, of which 3 lie inside |r| < 1.
    EXPECT_EQ(same.front_points, 207u);
    EXPECT_EQ(same.back_points, 207u);

    const VelocityField offset = [&](Vec2 r) -> std::optional<Vec2> {
        const auto u = flow(r);
        if (!u) return std::nullopt;
        return *u + Vec2{0.03, -0.04};
    };
    const auto shifted = rms_difference(flow, offset, points);
    EXPECT_NEAR(shifted.front_rms, 0.05, 1e-15);
    EXPECT_NEAR(shifted.back_rms, 0.05, 1e-15);
    EXPECT_GT(shifted.front_angle_rms, 0.0);
    EXPECT_NEAR(same.front_angle_rms, 0.0, 1e-15);  // cross(u, u) may round (fused multiply-add)

    // The same field turned by 0.2 rad and scaled by 3: only the angle sees the turn.
    const VelocityField turned = [&](Vec2 r) -> std::optional<Vec2> {
        const auto u = flow(r);
        if (!u) return std::nullopt;
        const double c = std::cos(0.2), s = std::sin(0.2);
        return 3.0 * Vec2{c * u->x - s * u->y, s * u->x + c * u->y};
    };
    const auto rotated = rms_difference(flow, turned, points);
    EXPECT_NEAR(rotated.front_angle_rms, 0.2, 1e-12);
    EXPECT_NEAR(rotated.back_angle_rms, 0.2, 1e-12);

    const VelocityField wake = [&](Vec2 r) -> std::optional<Vec2> {
        const auto u = flow(r);
        if (!u) return std::nullopt;
        return r.x < 0.0 ? *u + Vec2{0.0, 0.3} : *u;
    };
    const auto behind = rms_difference(flow, wake, points);
    EXPECT_EQ(behind.front_rms, 0.0);
    EXPECT_NEAR(behind.back_rms, 0.3, 1e-15);

    const VelocityField front_only = [&](Vec2 r) -> std::optional<Vec2> {
        if (r.x < 0.0) return std::nullopt;
        return flow(r);
    };
    const auto half = rms_difference(flow, front_only, points);
    EXPECT_EQ(half.back_points, 0u);
    EXPECT_TRUE(std::isnan(half.back_rms));
    EXPECT_EQ(half.front_points, 207u);
}
