// SPDX-License-Identifier: MIT
// Gaussian coarse graining of grains and contacts onto a grid (analysis layer).
#include "graindrag/analysis/coarse_grain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "graindrag/core/require.hpp"

namespace graindrag::analysis {
namespace {

constexpr double cutoff_widths = 3.0;  // φ is cut off at 3w

/// Index range [first, last) of grid coordinates x0 + k h within [lo, hi].
struct NodeRange {
    std::size_t first = 0, last = 0;
};
NodeRange nodes_within(double origin, double h, std::size_t n, double lo, double hi) {
    const double a = std::ceil((lo - origin) / h), b = std::floor((hi - origin) / h);
    if (b < 0.0 || a > static_cast<double>(n) - 1.0 || a > b) return {};
    return {static_cast<std::size_t>(std::max(a, 0.0)),
            static_cast<std::size_t>(std::min(b, static_cast<double>(n) - 1.0)) + 1};
}

}  // namespace

FieldGrid FieldGrid::centred(double half_x, double half_y, double spacing) {
    require(spacing > 0.0, "fields.spacing", spacing, "must be > 0 [d]");
    require(half_x > 0.0, "fields.half_width_x", half_x, "must be > 0 [d]");
    require(half_y > 0.0, "fields.half_width_y", half_y, "must be > 0 [d]");
    const auto kx = static_cast<std::size_t>(std::ceil(half_x / spacing - 1e-9));
    const auto ky = static_cast<std::size_t>(std::ceil(half_y / spacing - 1e-9));
    return {-spacing * static_cast<double>(kx), -spacing * static_cast<double>(ky), spacing, 2 * kx + 1, 2 * ky + 1};
}

void FieldGrid::validate() const {
    require(spacing > 0.0, "fields.spacing", spacing, "must be > 0 [d]");
    require(nx >= 2, "fields grid nx", nx, "must be >= 2");
    require(ny >= 2, "fields grid ny", ny, "must be >= 2");
}

CoarseGrainer::CoarseGrainer(FieldGrid grid, double width) : grid_(grid), width_(width) {
    grid_.validate();
    require(width > 0.0, "fields.kernel_width", width, "must be > 0 [d]");
    sums_.assign(accumulators_per_node * grid_.size(), 0.0);
}

void CoarseGrainer::add(const FieldSnapshot& s) {
    if (s.velocity.size() != s.position.size() || s.mass.size() != s.position.size())
        throw std::invalid_argument(fmt::format("coarse graining: {} positions, {} velocities, {} masses",
                                                s.position.size(), s.velocity.size(), s.mass.size()));
    if (s.contact_branch.size() != s.contact_end.size() || s.contact_force.size() != s.contact_end.size())
        throw std::invalid_argument(fmt::format("coarse graining: {} contact ends, {} branches, {} forces",
                                                s.contact_end.size(), s.contact_branch.size(), s.contact_force.size()));
    const double w = width_, w2 = w * w, h = grid_.spacing;
    const double reach = cutoff_widths * w;
    const double norm = 1.0 / (std::numbers::pi * w2);  // ∫φ d²r = 1
    const std::size_t nx = grid_.nx;
    // Grains: mass, momentum, momentum flux at each node within 3w. The Gaussian factorises,
    // exp(−|q|²/w²) = exp(−q_x²/w²) exp(−q_y²/w²): 2 × 6w/h exponentials per grain instead of
    // (6w/h)².
    std::vector<double> gauss_x, gauss_y;
    for (std::size_t g = 0; g < s.position.size(); ++g) {
        const Vec2 r = s.position[g], v = s.velocity[g];
        const double m = s.mass[g];
        const NodeRange kx = nodes_within(grid_.x0, h, nx, r.x - reach, r.x + reach);
        const NodeRange ky = nodes_within(grid_.y0, h, grid_.ny, r.y - reach, r.y + reach);
        if (kx.first == kx.last || ky.first == ky.last) continue;
        gauss_x.resize(kx.last - kx.first);
        gauss_y.resize(ky.last - ky.first);
        for (std::size_t k = kx.first; k < kx.last; ++k) {
            const double q = grid_.node(k, 0).x - r.x;
            gauss_x[k - kx.first] = std::exp(-q * q / w2);
        }
        for (std::size_t l = ky.first; l < ky.last; ++l) {
            const double q = grid_.node(0, l).y - r.y;
            gauss_y[l - ky.first] = m * norm * std::exp(-q * q / w2);
        }
        for (std::size_t l = ky.first; l < ky.last; ++l)
            for (std::size_t k = kx.first; k < kx.last; ++k) {
                const Vec2 q = grid_.node(k, l) - r;
                if (norm2(q) > reach * reach) continue;
                const double mphi = gauss_x[k - kx.first] * gauss_y[l - ky.first];
                double* a = &sums_[accumulators_per_node * (l * nx + k)];
                a[0] += mphi;
                a[1] += mphi * v.x;
                a[2] += mphi * v.y;
                a[3] += mphi * v.x * v.x;
                a[4] += mphi * v.x * v.y;
                a[5] += mphi * v.y * v.y;
            }
    }
    // Contacts: b ⊗ F times the line integral ∫₀¹ φ(q − s b) ds, q = node − (end − b) (exact:
    // with s₀ = q·b/|b|² and the squared distance d⊥² of the node from the line,
    // ∫ = exp(−d⊥²/w²) (w/|b|)(√π/2)[erf(|b|(1 − s₀)/w) + erf(|b| s₀/w)] · 1/(π w²)).
    for (std::size_t c = 0; c < s.contact_end.size(); ++c) {
        const Vec2 b = s.contact_branch[c], f = s.contact_force[c];
        const Vec2 start = s.contact_end[c] - b;
        const double lo_x = std::min(start.x, s.contact_end[c].x), hi_x = std::max(start.x, s.contact_end[c].x);
        const double lo_y = std::min(start.y, s.contact_end[c].y), hi_y = std::max(start.y, s.contact_end[c].y);
        const NodeRange kx = nodes_within(grid_.x0, h, nx, lo_x - reach, hi_x + reach);
        const NodeRange ky = nodes_within(grid_.y0, h, grid_.ny, lo_y - reach, hi_y + reach);
        const double b2 = norm2(b), blen = std::sqrt(b2);
        for (std::size_t l = ky.first; l < ky.last; ++l)
            for (std::size_t k = kx.first; k < kx.last; ++k) {
                const Vec2 q = grid_.node(k, l) - start;
                double line;
                if (blen < 1e-12 * w) {
                    const double q2 = norm2(q);
                    if (q2 > reach * reach) continue;
                    line = norm * std::exp(-q2 / w2);
                } else {
                    const double s0 = dot(q, b) / b2;
                    const double s_near = std::clamp(s0, 0.0, 1.0);
                    const double near2 = norm2(q - s_near * b);  // nearest point of the segment
                    if (near2 > reach * reach) continue;
                    const double perp2 = std::max(norm2(q) - s0 * s0 * b2, 0.0);
                    line = norm * std::exp(-perp2 / w2) * (w / blen) * (0.5 * std::sqrt(std::numbers::pi)) *
                           (std::erf(blen * (1.0 - s0) / w) + std::erf(blen * s0 / w));
                }
                double* a = &sums_[accumulators_per_node * (l * nx + k)];
                a[6] += line * b.x * f.x;
                a[7] += line * b.x * f.y;
                a[8] += line * b.y * f.x;
                a[9] += line * b.y * f.y;
            }
    }
    ++snapshots_;
}

CoarseFields CoarseGrainer::average() const {
    CoarseFields out;
    out.grid = grid_;
    out.snapshots = snapshots_;
    const std::size_t n = grid_.size();
    out.density.resize(n);
    out.momentum.resize(n);
    out.velocity.resize(n);
    out.kinetic_stress.resize(n);
    out.contact_stress.resize(n);
    out.contact_stress_antisymmetric.resize(n);
    const double inv = snapshots_ > 0 ? 1.0 / static_cast<double>(snapshots_) : 0.0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        const double* a = &sums_[accumulators_per_node * i];
        const double rho = a[0] * inv;
        out.density[i] = rho;
        const Vec2 u = rho > 0.0 ? Vec2{a[1] * inv / rho, a[2] * inv / rho} : Vec2{nan, nan};
        out.momentum[i] = {a[1] * inv, a[2] * inv};
        out.velocity[i] = u;
        out.kinetic_stress[i] = rho > 0.0 ? SymTensor2{a[3] * inv - rho * u.x * u.x, a[4] * inv - rho * u.x * u.y,
                                                       a[5] * inv - rho * u.y * u.y}
                                          : SymTensor2{};
        out.contact_stress[i] = {a[6] * inv, 0.5 * (a[7] + a[8]) * inv, a[9] * inv};
        out.contact_stress_antisymmetric[i] = 0.5 * (a[7] - a[8]) * inv;
    }
    return out;
}

void CoarseGrainer::restore(std::size_t snapshots, std::vector<double> sums) {
    if (sums.size() != sums_.size())
        throw std::invalid_argument(fmt::format("coarse graining: restoring {} sums into a grid of {}", sums.size(), sums_.size()));
    snapshots_ = snapshots;
    sums_ = std::move(sums);
}

double interpolate(const FieldGrid& g, std::span<const double> v, Vec2 r) {
    const double fx = (r.x - g.x0) / g.spacing, fy = (r.y - g.y0) / g.spacing;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (!(fx >= 0.0 && fy >= 0.0 && fx <= static_cast<double>(g.nx - 1) && fy <= static_cast<double>(g.ny - 1))) return nan;
    const auto k = std::min(static_cast<std::size_t>(fx), g.nx - 2);
    const auto l = std::min(static_cast<std::size_t>(fy), g.ny - 2);
    const double tx = fx - static_cast<double>(k), ty = fy - static_cast<double>(l);
    const std::size_t i = l * g.nx + k;
    return (1 - tx) * (1 - ty) * v[i] + tx * (1 - ty) * v[i + 1] + (1 - tx) * ty * v[i + g.nx] + tx * ty * v[i + g.nx + 1];
}

}  // namespace graindrag::analysis
