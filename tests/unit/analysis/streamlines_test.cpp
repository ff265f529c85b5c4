// SPDX-License-Identifier: MIT
// Streamline tracing: straight lines, circles of a rigid rotation, stops at a body or an edge.
#include "graindrag/analysis/streamlines.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
