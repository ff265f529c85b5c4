// SPDX-License-Identifier: MIT
// RK4 streamline tracing in arc length (analysis layer).
#include "graindrag/analysis/streamlines.hpp"

#include <cmath>

#include "graindrag/core/require.hpp"

namespace graindrag::analysis {

std::vector<Vec2> trace_streamline(const VelocityField& u, Vec2 seed, const StreamlineLimits& limits) {
    require(limits.step > 0.0, "streamline step", limits.step, "must be > 0 [d]");
    require(limits.max_length > 0.0, "streamline max_length", limits.max_length, "must be > 0 [d]");
    // The unit tangent u/|u|, or nothing where u is undefined or stagnant.
    const auto tangent = [&](Vec2 r) -> std::optional<Vec2> {
        const auto v = u(r);
        if (!v) return std::nullopt;
        const double speed = norm(*v);
        if (!(speed >= limits.min_speed) || !std::isfinite(speed)) return std::nullopt;
        return (1.0 / speed) * *v;
    };
    std::vector<Vec2> line{seed};
    const double h = limits.step;
    Vec2 r = seed;
    const auto n_steps = static_cast<std::size_t>(std::ceil(limits.max_length / h - 1e-9));
    for (std::size_t n = 0; n < n_steps; ++n) {
        const auto k1 = tangent(r);
        if (!k1) break;
        const auto k2 = tangent(r + 0.5 * h * *k1);
        if (!k2) break;
        const auto k3 = tangent(r + 0.5 * h * *k2);
        if (!k3) break;
        const auto k4 = tangent(r + h * *k3);
        if (!k4) break;
        r += (h / 6.0) * (*k1 + 2.0 * *k2 + 2.0 * *k3 + *k4);
        if (!tangent(r)) break;
        line.push_back(r);
    }
    return line;
}

FieldDifference rms_difference(const VelocityField& a, const VelocityField& b, std::span<const Vec2> points) {
    double sum2[2] = {0.0, 0.0}, angle2[2] = {0.0, 0.0};
    std::size_t count[2] = {0, 0}, angles[2] = {0, 0};
    for (const Vec2 p : points) {
        if (p.x == 0.0) continue;
        const auto u = a(p), v = b(p);
        if (!u || !v) continue;
        const int side = p.x > 0.0 ? 0 : 1;
        sum2[side] += norm2(*u - *v);
        ++count[side];
        if (norm2(*u) > 0.0 && norm2(*v) > 0.0) {
            const double angle = std::atan2(cross(*u, *v), dot(*u, *v));
            angle2[side] += angle * angle;
            ++angles[side];
        }
    }
    const auto rms = [](double sum, std::size_t n) {
        return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN();
    };
    FieldDifference d;
    d.front_points = count[0];
    d.back_points = count[1];
    d.front_rms = rms(sum2[0], count[0]);
    d.back_rms = rms(sum2[1], count[1]);
    d.front_angle_rms = rms(angle2[0], angles[0]);
    d.back_angle_rms = rms(angle2[1], angles[1]);
    return d;
}

}  // namespace graindrag::analysis
