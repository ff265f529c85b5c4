// SPDX-License-Identifier: MIT
// Closest point on an ellipse: D. Eberly, "Distance from a point to an ellipse, an ellipsoid, or
// a hyperellipsoid" (Geometric Tools, 2013), 2D case: bisection inside, monotone Newton outside.
//
// Notation (Eberly §2): the query y = (y0, y1) is reflected into the first quadrant; the closest
// point is x = (e0² y0/(t + e0²), e1² y1/(t + e1²)) where t is the largest root of
//   F(t) = (e0 y0/(t + e0²))² + (e1 y1/(t + e1²))² − 1.
// Eberly scales t = e1² s, z_i = y_i/e_i, r0 = (e0/e1)², giving
//   G(s) = (r0 z0/(s + r0))² + (z1/(s + 1))² − 1,   s ∈ [z1 − 1, |(r0 z0, z1)| − 1].
// Deviation from the paper (for accuracy only): we bisect on u = s + 1 instead of s. Near the
// major-axis interior segment the root is s ≈ −1 and x1 = y1/(s + 1) would lose all relative
// precision to the cancellation in s + 1; with u stored directly x1 = y1/u is exact to round-off,
// and s + r0 = u + (r0 − 1) involves no cancellation since r0 ≥ 1. When the bracket spans more
// than a factor 2 we bisect geometrically, so roots as small as z1 (for y1 ≪ 1) are reached in a
// few dozen steps instead of one step per binade.
#include "graindrag/geometry/ellipse_closest_point.hpp"

#include <cmath>
#include <limits>

namespace graindrag::geometry {

namespace {

/// Largest root u = s + 1 of Eberly's G (see file comment) for z0, z1 > 0 and G(0) = g ≠ 0.
/// Bisection to machine precision: stops when the midpoint equals an end point (Eberly's GetRoot
/// criterion) or after a fixed cap that is never reached for finite inputs.
double secular_root(double r0, double z0, double z1, double g) {
    const double n0 = r0 * z0;
    const double rm1 = r0 - 1.0;  // ≥ 0: s + r0 = u + (r0 − 1) without cancellation
    // Inside (g < 0): s ∈ [z1 − 1, 0]; outside: s ∈ [0, |(n0, z1)| − 1] (Eberly, GetRoot).
    if (g > 0.0) {
        // Outside: G is convex and decreasing in u and G(1) = g > 0, so Newton's iterates
        // from u = 1 rise monotonically to the root and never overshoot (a convex function
        // lies above its tangents). Near the boundary, where every contact is, that is 3–6
        // iterations instead of ~55 bisections; the loop ends when round-off stops the rise.
        double u = 1.0;
        for (int i = 0; i < 200; ++i) {
            const double s_r0 = u + rm1;
            const double a = n0 / s_r0;
            const double b = z1 / u;
            const double gu = a * a + b * b - 1.0;
            const double slope = -2.0 * (a * a / s_r0 + b * b / u);  // G'(u) < 0
            const double next = u - gu / slope;
            if (!(next > u)) break;
            u = next;
        }
        return u;
    }
    double u0 = g < 0.0 ? z1 : 1.0;
    double u1 = g < 0.0 ? 1.0 : std::hypot(n0, z1);
    double u = 0.5 * (u0 + u1);
    for (int i = 0; i < 200; ++i) {
        // Geometric mean as a product of roots: u0·u1 itself would underflow for tiny z1.
        u = u1 > 2.0 * u0 ? std::sqrt(u0) * std::sqrt(u1) : 0.5 * (u0 + u1);
        if (u <= u0 || u >= u1) break;  // interval cannot shrink any further
        const double a = n0 / (u + rm1);
        const double b = z1 / u;
        const double gu = a * a + b * b - 1.0;  // G is strictly decreasing in u
        // Branch-free update (the sign of gu is unpredictable); gu == 0 collapses the bracket
        // onto the exact root and the next midpoint test ends the loop.
        u0 = gu >= 0.0 ? u : u0;
        u1 = gu <= 0.0 ? u : u1;
    }
    return u;
}

/// First-quadrant query (y0, y1 ≥ 0), e0 > e1 > 0; Eberly's DistancePointEllipse.
Vec2 closest_first_quadrant(double e0, double e1, double y0, double y1, double z0, double z1,
                            double g) {
    // Subnormal z_i carry too few bits for the root; treat them as 0 (the axis cases), which is
    // exact to within the O(z_i) offset itself.
    constexpr double tiny = std::numeric_limits<double>::min();
    if (z1 >= tiny) {
        if (z0 >= tiny) {
            if (g == 0.0) return {y0, y1};  // already on the boundary
            const double r0 = (e0 / e1) * (e0 / e1);
            const double u = secular_root(r0, z0, z1, g);
            return {r0 * y0 / (u + (r0 - 1.0)), y1 / u};
        }
        return {0.0, e1};  // on the minor axis: the co-vertex
    }
    // On the major axis. Interior points left of the evolute cusp x = (e0² − e1²)/e0 have the
    // off-axis closest point x0 = e0² y0/(e0² − e1²); all others the vertex (e0, 0).
    const double numer0 = e0 * y0;
    const double denom0 = (e0 - e1) * (e0 + e1);
    if (numer0 < denom0) {
        const double xde0 = numer0 / denom0;  // x0/e0
        return {e0 * xde0, e1 * std::sqrt((1.0 - xde0) * (1.0 + xde0))};
    }
    return {e0, 0.0};
}

}  // namespace

ClosestPoint closest_point_on_ellipse(double R1, double R2, Vec2 p) {
    const double z0 = std::fabs(p.x) / R1;
    const double z1 = std::fabs(p.y) / R2;
    const double g = z0 * z0 + z1 * z1 - 1.0;  // implicit function at p (scaled form)
    ClosestPoint out;
    out.inside = g < 0.0;
    if (R1 == R2) {  // circle: radial projection; the centre maps to (R, 0)
        const double r = norm(p);
        out.point = r > 0.0 ? (R1 / r) * p : Vec2{R1, 0.0};
        out.distance = std::fabs(r - R1);
        return out;
    }
    const double y0 = std::fabs(p.x), y1 = std::fabs(p.y);
    const Vec2 q = closest_first_quadrant(R1, R2, y0, y1, z0, z1, g);
    out.point = {std::copysign(q.x, p.x), std::copysign(q.y, p.y)};  // undo the reflection
    const double dx = q.x - y0, dy = q.y - y1;
    out.distance = std::sqrt(dx * dx + dy * dy);
    return out;
}

}  // namespace graindrag::geometry
