// SPDX-License-Identifier: MIT
// Coarse graining: mass, momentum and virial integrate exactly; the line integral against
// quadrature; velocity and kinetic stress of simple ensembles; averaging and restore.
#include "graindrag/analysis/coarse_grain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "graindrag/core/error.hpp"
#include "graindrag/core/rng.hpp"

using namespace graindrag;
using namespace graindrag::analysis;

namespace {

/// Σ over nodes of v(n) h².
template <class F>
double grid_integral(const FieldGrid& g, F&& value) {
    double sum = 0.0;
    for (std::size_t n = 0; n < g.size(); ++n) sum += value(n);
    return sum * g.spacing * g.spacing;
}

FieldSnapshot grains_only(std::span<const Vec2> r, std::span<const Vec2> v, std::span<const double> m) {
    return {r, v, m, {}, {}, {}};
}

}  // namespace

TEST(CoarseGrain, CentredGridCoversTheRequestedSquare) {
    const FieldGrid g = FieldGrid::centred(10.0, 6.0, 0.5);
    EXPECT_EQ(g.nx, 41u);
    EXPECT_EQ(g.ny, 25u);
    EXPECT_DOUBLE_EQ(g.node(0, 0).x, -10.0);
    EXPECT_DOUBLE_EQ(g.node(20, 12).x, 0.0);
    EXPECT_DOUBLE_EQ(g.node(20, 12).y, 0.0);
    EXPECT_DOUBLE_EQ(g.node(40, 24).y, 6.0);
}

// ∫ρ = Σ m and ∫p = Σ m v, to the kernel's cut-off (e⁻⁹ of the mass) and the grid's quadrature
// (spectrally accurate for h = w/4); the velocity of a single grain is its own wherever ρ > 0,
// and its kinetic stress about the local mean is zero.
TEST(CoarseGrain, MassAndMomentumIntegrateToTheirTotals) {
    const FieldGrid g = FieldGrid::centred(20.0, 20.0, 0.5);
    CoarseGrainer cg(g, 2.0);
    const std::vector<Vec2> r{{0.37, -1.21}, {3.3, 4.1}, {-5.05, 2.2}};
    const std::vector<Vec2> v{{0.2, -0.1}, {-0.05, 0.3}, {0.0, 0.01}};
    const std::vector<double> m{1.0, 1.96, 1.0};
    cg.add(grains_only(r, v, m));
    const CoarseFields f = cg.average();
    EXPECT_NEAR(grid_integral(g, [&](std::size_t n) { return f.density[n]; }), 3.96, 3.96 * 2e-4);
    const double px = 0.2 - 1.96 * 0.05, py = -0.1 + 1.96 * 0.3 + 0.01;
    EXPECT_NEAR(grid_integral(g, [&](std::size_t n) { return f.momentum[n].x; }), px, 1e-4);
    EXPECT_NEAR(grid_integral(g, [&](std::size_t n) { return f.momentum[n].y; }), py, 1e-4);

    CoarseGrainer one(g, 2.0);
    one.add(grains_only(std::span(r).first(1), std::span(v).first(1), std::span(m).first(1)));
    const CoarseFields f1 = one.average();
    std::size_t defined = 0;
    for (std::size_t n = 0; n < g.size(); ++n) {
        if (!(f1.density[n] > 0.0)) {
            EXPECT_TRUE(std::isnan(f1.velocity[n].x));
            continue;
        }
        ++defined;
        EXPECT_NEAR(f1.velocity[n].x, 0.2, 1e-12);
        EXPECT_NEAR(f1.velocity[n].y, -0.1, 1e-12);
        EXPECT_NEAR(f1.kinetic_stress[n].xx, 0.0, 1e-15);
    }
    EXPECT_GT(defined, 100u);
}

// Two equal grains on top of each other with opposite velocities ±v: u = 0 and the kinetic
// stress is the momentum flux 2 m v v φ; over two snapshots of one grain at +v and −v the
// time average gives the same (fluctuation about the mean of the snapshots).
TEST(CoarseGrain, KineticStressIsTheMomentumFluxAboutTheMeanFlow) {
    const FieldGrid g = FieldGrid::centred(8.0, 8.0, 0.5);
    const Vec2 p{0.1, 0.2}, v{0.3, -0.4};
    const std::vector<Vec2> r2{p, p}, v2{v, -1.0 * v};
    const std::vector<double> m2{1.0, 1.0};
    CoarseGrainer pair(g, 2.0);
    pair.add(grains_only(r2, v2, m2));
    CoarseGrainer time(g, 2.0);
    time.add(grains_only(std::span(r2).first(1), std::span(v2).first(1), std::span(m2).first(1)));
    time.add(grains_only(std::span(r2).last(1), std::span(v2).last(1), std::span(m2).last(1)));
    const CoarseFields a = pair.average(), b = time.average();
    const std::size_t centre = 16 * g.nx + 16;
    const double phi = std::exp(-norm2(g.node(16, 16) - p) / 4.0) / (std::numbers::pi * 4.0);
    EXPECT_NEAR(a.kinetic_stress[centre].xx, 2.0 * 0.09 * phi, 1e-15);
    EXPECT_NEAR(a.kinetic_stress[centre].xy, -2.0 * 0.12 * phi, 1e-15);
    EXPECT_NEAR(a.kinetic_stress[centre].yy, 2.0 * 0.16 * phi, 1e-15);
    EXPECT_NEAR(b.kinetic_stress[centre].xx, 0.5 * a.kinetic_stress[centre].xx, 1e-15);
    EXPECT_NEAR(b.density[centre], 0.5 * a.density[centre], 1e-15);
    EXPECT_EQ(b.snapshots, 2u);
}

// The contact stress integrates to the virial Σ b ⊗ F, antisymmetric part included.
TEST(CoarseGrain, ContactStressIntegratesToTheVirial) {
    const FieldGrid g = FieldGrid::centred(20.0, 20.0, 0.5);
    CoarseGrainer cg(g, 2.0);
    Rng rng(7);
    std::vector<Vec2> end, branch, force;
    double vxx = 0, vxy = 0, vyx = 0, vyy = 0;
    for (int c = 0; c < 200; ++c) {
        end.push_back({rng.uniform(-6, 6), rng.uniform(-6, 6)});
        const double phi = rng.uniform(0, 2 * std::numbers::pi), len = rng.uniform(0.3, 1.4);
        branch.push_back({len * std::cos(phi), len * std::sin(phi)});
        force.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1)});
        vxx += branch.back().x * force.back().x;
        vxy += branch.back().x * force.back().y;
        vyx += branch.back().y * force.back().x;
        vyy += branch.back().y * force.back().y;
    }
    cg.add({{}, {}, {}, end, branch, force});
    const CoarseFields f = cg.average();
    const double tol = 2e-4 * (std::abs(vxx) + std::abs(vxy) + std::abs(vyy) + 1.0);
    EXPECT_NEAR(grid_integral(g, [&](std::size_t n) { return f.contact_stress[n].xx; }), vxx, tol);
    EXPECT_NEAR(grid_integral(g, [&](std::size_t n) { return f.contact_stress[n].xy; }), 0.5 * (vxy + vyx), tol);
    EXPECT_NEAR(grid_integral(g, [&](std::size_t n) { return f.contact_stress[n].yy; }), vyy, tol);
    EXPECT_NEAR(grid_integral(g, [&](std::size_t n) { return f.contact_stress_antisymmetric[n]; }), 0.5 * (vxy - vyx), tol);
}

// The closed-form line integral against a 4000-point midpoint rule along the segment, at nodes
// on, beside and beyond the segment (and a branch along an axis, where s₀ is exact).
TEST(CoarseGrain, LineIntegralMatchesQuadrature) {
    const FieldGrid g = FieldGrid::centred(6.0, 6.0, 0.5);
    const double w = 1.5;
    for (const Vec2 b : {Vec2{1.2, 0.5}, Vec2{0.0, -1.4}, Vec2{0.9, 0.0}}) {
        const Vec2 end{0.3, -0.2};
        const std::vector<Vec2> e{end}, br{b}, f{{1.0, 0.0}};
        CoarseGrainer cg(g, w);
        cg.add({{}, {}, {}, e, br, f});
        const CoarseFields fields = cg.average();
        for (std::size_t n = 0; n < g.size(); n += 7) {
            const Vec2 node = g.node(n % g.nx, n / g.nx);
            double line = 0.0;
            const int k = 4000;
            for (int s = 0; s < k; ++s) {
                const Vec2 at = end - b + ((s + 0.5) / k) * b;
                line += std::exp(-norm2(node - at) / (w * w)) / (std::numbers::pi * w * w) / k;
            }
            const bool within = norm(node - end) < 3 * w || norm(node - (end - b)) < 3 * w;
            if (!within) continue;
            EXPECT_NEAR(fields.contact_stress[n].xx, b.x * line, 1e-8 * std::abs(b.x) + 1e-16) << n;
            EXPECT_NEAR(fields.contact_stress[n].xy - fields.contact_stress_antisymmetric[n], b.y * line, 1e-8) << n;
        }
    }
}

TEST(CoarseGrain, RestoreContinuesTheSameAverage) {
    const FieldGrid g = FieldGrid::centred(5.0, 5.0, 0.5);
    const std::vector<Vec2> r{{0.5, 0.5}}, v{{0.1, 0.0}};
    const std::vector<double> m{1.0};
    CoarseGrainer a(g, 1.0);
    a.add(grains_only(r, v, m));
    CoarseGrainer b(g, 1.0);
    b.restore(a.snapshots(), a.sums());
    a.add(grains_only(r, v, m));
    b.add(grains_only(r, v, m));
    EXPECT_EQ(a.sums(), b.sums());
    EXPECT_EQ(b.snapshots(), 2u);
    EXPECT_THROW(b.restore(1, std::vector<double>(3)), std::invalid_argument);
}

TEST(CoarseGrain, BadInputIsRejected) {
    EXPECT_THROW(CoarseGrainer(FieldGrid::centred(5, 5, 0.5), 0.0), ConfigError);
    EXPECT_THROW(FieldGrid::centred(5, 5, -1.0), ConfigError);
    CoarseGrainer cg(FieldGrid::centred(5, 5, 0.5), 1.0);
    const std::vector<Vec2> r{{0, 0}}, v{};
    const std::vector<double> m{1.0};
    EXPECT_THROW(cg.add(grains_only(r, v, m)), std::invalid_argument);
}

TEST(CoarseGrain, BilinearInterpolationIsExactForLinearFieldsAndNanOutside) {
    const FieldGrid g = FieldGrid::centred(3.0, 2.0, 0.5);
    std::vector<double> v(g.size());
    for (std::size_t n = 0; n < g.size(); ++n) {
        const Vec2 p = g.node(n % g.nx, n / g.nx);
        v[n] = 2.0 * p.x - 3.0 * p.y + 1.0;
    }
    for (const Vec2 p : {Vec2{0.13, -0.77}, Vec2{3.0, 2.0}, Vec2{-3.0, -2.0}, Vec2{2.9, 1.1}})
        EXPECT_NEAR(interpolate(g, v, p), 2.0 * p.x - 3.0 * p.y + 1.0, 1e-12);
    EXPECT_TRUE(std::isnan(interpolate(g, v, {3.01, 0.0})));
    EXPECT_TRUE(std::isnan(interpolate(g, v, {0.0, -2.5})));
}
