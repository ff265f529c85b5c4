// SPDX-License-Identifier: MIT
// Streamlines of a planar velocity field, traced by arc length with RK4 (analysis layer).
#pragma once

#include <functional>
#include <optional>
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

}  // namespace graindrag::analysis
