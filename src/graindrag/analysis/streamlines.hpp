// SPDX-License-Identifier: MIT
// Streamlines of a planar velocity field, traced by arc length with RK4 (analysis layer).
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "graindrag/core/vec2.hpp"

namespace graindrag::analysis {

/// A velocity field: u(r), or nothing where it is undefined (outside the data, inside a body).
using VelocityField = std::function<std::optional<Vec2>(Vec2)>;

/// How far to trace.
struct StreamlineLimits {
    double step = 0.1;           ///< arc-length step Δs > 0             [d]
    double max_length = 200.0;   ///< stop after this arc length         [d]
    double min_speed = 1e-12;    ///< stop where |u| falls below it       [d/τ]
};

/// The streamline through `seed`, followed downstream: dr/ds = u/|u|, classical RK4 in the
/// arc length s (so slow regions cost no more steps than fast ones). Stops at the first step
/// whose stages leave the field's domain, where |u| < min_speed, or at max_length. The seed
/// is the first point; an undefined or stagnant seed gives just the seed.
/// Throws ConfigError unless step > 0 and max_length > 0.
std::vector<Vec2> trace_streamline(const VelocityField& u, Vec2 seed, const StreamlineLimits& limits);

/// The RMS of |a − b|, and of the angle between a and b (what streamlines show), over sample
/// points, for the points in front of a body moving along +x (x > 0) and behind it (x < 0)
/// apart. A point counts where both fields are defined (for the angle: and non-zero); points on
/// x = 0 count on neither side. NaN for a side without points.
struct FieldDifference {
    double front_rms = std::numeric_limits<double>::quiet_NaN();  ///< [units of u]
    double back_rms = std::numeric_limits<double>::quiet_NaN();
    double front_angle_rms = std::numeric_limits<double>::quiet_NaN();  ///< [rad]
    double back_angle_rms = std::numeric_limits<double>::quiet_NaN();
    std::size_t front_points = 0, back_points = 0;
};
FieldDifference rms_difference(const VelocityField& a, const VelocityField& b, std::span<const Vec2> points);

}  // namespace graindrag::analysis
