// SPDX-License-Identifier: MIT
// Closest point on an ellipse to a point in its body frame (geometry layer).
#pragma once

#include "graindrag/core/vec2.hpp"

namespace graindrag::geometry {

/// Result of a point–ellipse distance query, in the ellipse's body frame.
struct ClosestPoint {
    Vec2 point{};          ///< closest point on the boundary x²/R1² + y²/R2² = 1          [d]
    double distance = 0.0; ///< |p − point| ≥ 0                                           [d]
    bool inside = false;   ///< p lies strictly inside the ellipse
};

/// Closest boundary point of the ellipse with semi-axes R1 ≥ R2 > 0 to `p` (body frame),
/// for p inside or outside. Eberly, "Distance from a point to an ellipse, an ellipsoid, or a
/// hyperellipsoid" (2013): the root of the secular function by monotone Newton iteration for p
/// outside and by bisection inside, exact to round-off;
/// handles the axes (including the interior segment between the evolute's cusps on the major
/// axis) and the circle R1 = R2 (radial projection). The point keeps the quadrant of p.
ClosestPoint closest_point_on_ellipse(double R1, double R2, Vec2 p);

}  // namespace graindrag::geometry
