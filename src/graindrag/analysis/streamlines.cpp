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

}  // namespace graindrag::analysis
