// SPDX-License-Identifier: MIT
// Airy basis around the ellipse: biharmonicity, stress vs finite differences of χ(x, y),
// equilibrium, decay, net force, symmetry and the (ERRATA-corrected) Table sigma_elliptic.
#include "graindrag/theory/airy_ellipse.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "graindrag/core/sym_tensor2.hpp"
#include "graindrag/core/vec2.hpp"
#include "graindrag/theory/elliptic_coordinates.hpp"

namespace graindrag::theory {
namespace {

constexpr double kPi = std::numbers::pi;
const EllipticFrame kPaperFrame(7.5, 3.75);  // R1 = 7.5 (y), R2 = 3.75 (x): c = 6.495, ρ0 = ½ ln 3

/// A scalar function of the Cartesian point.
using ScalarField = std::function<double(Vec2)>;

/// χ(x, y) of a function of (ρ, ϑ), with ϑ continued across the branch cut (ϑ = ±π) around
/// theta_ref so that the H term (∝ ϑ) is smooth inside a finite-difference stencil.
ScalarField chi_field(std::function<double(EllipticPoint)> chi, double theta_ref) {
    return [chi = std::move(chi), theta_ref](Vec2 p) {
        EllipticPoint e = kPaperFrame.to_elliptic(p);
        while (e.theta - theta_ref > kPi) e.theta -= 2.0 * kPi;
        while (e.theta - theta_ref < -kPi) e.theta += 2.0 * kPi;
        return chi(e);
    };
}

ScalarField basis_chi_field(AiryTerm term, double theta_ref) {
    return chi_field([term](EllipticPoint e) { return airy_basis_function(term, e); }, theta_ref);
}

// Central-difference stencils on offsets −3 … 3.
constexpr std::array<double, 7> kD1Order6{-1.0 / 60, 3.0 / 20,  -3.0 / 4, 0.0,
                                          3.0 / 4,   -3.0 / 20, 1.0 / 60};
constexpr std::array<double, 7> kD2Order6{1.0 / 90, -3.0 / 20, 3.0 / 2, -49.0 / 18,
                                          3.0 / 2,  -3.0 / 20, 1.0 / 90};
constexpr std::array<double, 7> kD2Order4{0.0,     -1.0 / 12, 4.0 / 3, -5.0 / 2,
                                          4.0 / 3, -1.0 / 12, 0.0};
constexpr std::array<double, 7> kD4Order4{-1.0 / 6,  2.0, -13.0 / 2, 28.0 / 3,
                                          -13.0 / 2, 2.0, -1.0 / 6};

/// Σ_ij sx_i sy_j f(p + (i h, j h)) / h^order — a tensor-product difference.
double difference(const ScalarField& f, Vec2 p, double h, const std::array<double, 7>& sx,
                  const std::array<double, 7>& sy, int order) {
    double sum = 0.0;
    for (int i = 0; i < 7; ++i) {
        for (int j = 0; j < 7; ++j) {
            const double w = sx[static_cast<std::size_t>(i)] * sy[static_cast<std::size_t>(j)];
            if (w != 0.0) sum += w * f({p.x + (i - 3) * h, p.y + (j - 3) * h});
        }
    }
    return sum / std::pow(h, order);
}

constexpr std::array<double, 7> kIdentity{0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};

/// σ_xx = χ_yy, σ_xy = −χ_xy, σ_yy = χ_xx by sixth-order differences of χ(x, y), step
/// h = 0.005 J (scales with the distance to the foci): relative error < 1e-9 at the test points.
SymTensor2 stress_by_differences(const ScalarField& chi, EllipticPoint e) {
    const Vec2 p = kPaperFrame.to_cartesian(e);
    const double h = 0.005 * std::sqrt(kPaperFrame.jacobian_squared(e));
    return {difference(chi, p, h, kIdentity, kD2Order6, 2),
            -difference(chi, p, h, kD1Order6, kD1Order6, 2),
            difference(chi, p, h, kD2Order6, kIdentity, 2)};
}

/// ΔΔχ and the scale |χ_xxxx| + 2|χ_xxyy| + |χ_yyyy| (fourth-order differences).
struct Bilaplacian {
    double value = 0.0;
    double scale = 0.0;
};
Bilaplacian bilaplacian(const ScalarField& chi, Vec2 p, double h) {
    const double xxxx = difference(chi, p, h, kD4Order4, kIdentity, 4);
    const double yyyy = difference(chi, p, h, kIdentity, kD4Order4, 4);
    const double xxyy = difference(chi, p, h, kD2Order4, kD2Order4, 4);
    return {xxxx + 2.0 * xxyy + yyyy, std::abs(xxxx) + 2.0 * std::abs(xxyy) + std::abs(yyyy)};
}

/// Test points on and outside the surface, all around it (ϑ' = 3π/2 lies on ϑ's branch cut).
std::vector<EllipticPoint> test_points() {
    std::vector<EllipticPoint> points;
    for (double rho : {kPaperFrame.surface_rho(), 0.9, 1.7}) {
        for (double tp : {0.0, 0.7, 1.6, 2.5, kPi, 4.0, 1.5 * kPi, 5.5}) {
            points.push_back(point_at_front_angle(rho, tp));
        }
    }
    return points;
}

double max_abs(const SymTensor2& s) {
    return std::max({std::abs(s.xx), std::abs(s.xy), std::abs(s.yy)});
}

// The two terms as printed in Eq. Psi_assumption, without ERRATA's partners.
double paper_b2(EllipticPoint e) { return std::exp(-4.0 * e.rho) * std::cos(2.0 * e.theta); }
double paper_d3(EllipticPoint e) { return std::exp(-5.0 * e.rho) * std::sin(3.0 * e.theta); }

TEST(AiryEllipse, TermNamesFollowThePaper) {
    const std::array<std::string, kAiryTermCount> names{"E",  "F",  "G",  "H",  "A2",
                                                        "B2", "C1", "C3", "D1", "D3"};
    for (AiryTerm term : kAiryTerms) {
        EXPECT_EQ(std::string(airy_term_name(term)),
                  names[static_cast<std::size_t>(airy_term_index(term))]);
    }
}

TEST(AiryEllipse, FrontAngleIsThetaPlusHalfPi) {
    const EllipticPoint front = point_at_front_angle(1.0, 0.0);
    EXPECT_NEAR(front.theta, -0.5 * kPi, 1e-15);
    const Vec2 xy = kPaperFrame.to_cartesian(front);
    EXPECT_GT(xy.x, 0.0);  // ϑ' = 0 is the front, +x
    EXPECT_NEAR(xy.y, 0.0, 1e-14);
    for (double tp : {-7.0, -0.3, 0.0, 2.0, 1.5 * kPi, 4.9, 6.2, 13.0}) {
        const EllipticPoint e = point_at_front_angle(0.7, tp);
        EXPECT_GT(e.theta, -kPi);
        EXPECT_LE(e.theta, kPi);
        EXPECT_NEAR(std::cos(e.theta), std::cos(tp - 0.5 * kPi), 1e-14);
        EXPECT_NEAR(std::sin(e.theta), std::sin(tp - 0.5 * kPi), 1e-14);
    }
}

TEST(AiryEllipse, DerivativesMatchDifferencesInRhoTheta) {
    // Closed-form (ρ, ϑ) derivatives vs sixth-order differences of χ_k(ρ, ϑ) itself.
    const double h = 1e-3;
    for (AiryTerm term : kAiryTerms) {
        for (const EllipticPoint& p : test_points()) {
            const auto chi = [&](double dr, double dt) {
                return airy_basis_function(term, {p.rho + dr * h, p.theta + dt * h});
            };
            double r = 0, t = 0, rr = 0, tt = 0, rt = 0;
            for (int i = 0; i < 7; ++i) {
                const double o = i - 3;
                r += kD1Order6[static_cast<std::size_t>(i)] * chi(o, 0) / h;
                t += kD1Order6[static_cast<std::size_t>(i)] * chi(0, o) / h;
                rr += kD2Order6[static_cast<std::size_t>(i)] * chi(o, 0) / (h * h);
                tt += kD2Order6[static_cast<std::size_t>(i)] * chi(0, o) / (h * h);
                for (int j = 0; j < 7; ++j) {
                    rt += kD1Order6[static_cast<std::size_t>(i)] *
                          kD1Order6[static_cast<std::size_t>(j)] * chi(o, j - 3) / (h * h);
                }
            }
            const AiryDerivatives d = airy_basis_derivatives(term, p);
            const double scale = 1.0 + std::abs(d.chi);
            EXPECT_NEAR(d.chi_rho, r, 1e-9 * scale) << airy_term_name(term);
            EXPECT_NEAR(d.chi_theta, t, 1e-9 * scale) << airy_term_name(term);
            EXPECT_NEAR(d.chi_rho_rho, rr, 1e-7 * scale) << airy_term_name(term);
            EXPECT_NEAR(d.chi_rho_theta, rt, 1e-7 * scale) << airy_term_name(term);
            EXPECT_NEAR(d.chi_theta_theta, tt, 1e-7 * scale) << airy_term_name(term);
        }
    }
}

/// max |ΔΔχ| over the test points of each ellipse, relative to the largest |χ_xxxx| +
/// 2|χ_xxyy| + |χ_yyyy| on that ellipse (a per-point scale would vanish where a term odd in x
/// has all fourth derivatives zero, x = 0). Step h = 0.006 J: truncation ~ (h/1 d)⁴ near the
/// foci, roundoff ~ 1e-16 |χ|/h⁴ far out.
double worst_bilaplacian(const std::function<double(EllipticPoint)>& chi) {
    double worst = 0.0;
    for (double rho : {kPaperFrame.surface_rho(), 0.9, 1.7}) {
        double value = 0.0, scale = 0.0;
        for (const EllipticPoint& p : test_points()) {
            if (p.rho != rho) continue;
            const double h = 0.006 * std::sqrt(kPaperFrame.jacobian_squared(p));
            const Bilaplacian b =
                bilaplacian(chi_field(chi, p.theta), kPaperFrame.to_cartesian(p), h);
            value = std::max(value, std::abs(b.value));
            scale = std::max(scale, b.scale);
        }
        worst = std::max(worst, value / scale);
    }
    return worst;
}

TEST(AiryEllipse, EveryTermIsBiharmonic) {
    // ΔΔχ(x, y) = 0 by fourth-order differences of χ(x, y) (EllipticFrame::to_elliptic).
    for (AiryTerm term : kAiryTerms) {
        EXPECT_LT(
            worst_bilaplacian([term](EllipticPoint e) { return airy_basis_function(term, e); }),
            2e-5)
            << airy_term_name(term);
    }
}

TEST(AiryEllipse, PrintedB2AndD3AloneAreNotBiharmonic) {
    // ERRATA: e^{−4ρ} cos 2ϑ and e^{−5ρ} sin 3ϑ alone fail ΔΔχ = 0 by O(1) of its parts.
    EXPECT_GT(worst_bilaplacian(paper_b2), 0.05);
    EXPECT_GT(worst_bilaplacian(paper_d3), 0.05);
}

TEST(AiryEllipse, StressEqualsDifferencesOfChiInXY) {
    // The conformal route (airy_scaled_stress) vs σ_xx = χ_yy, σ_yy = χ_xx, σ_xy = −χ_xy.
    for (AiryTerm term : kAiryTerms) {
        for (const EllipticPoint& p : test_points()) {
            const SymTensor2 route = airy_basis_cartesian_stress(kPaperFrame, term, p);
            const SymTensor2 fd = stress_by_differences(basis_chi_field(term, p.theta), p);
            const double tol = 1e-8 * max_abs(route);
            EXPECT_NEAR(route.xx, fd.xx, tol)
                << airy_term_name(term) << " rho " << p.rho << " theta " << p.theta;
            EXPECT_NEAR(route.xy, fd.xy, tol)
                << airy_term_name(term) << " rho " << p.rho << " theta " << p.theta;
            EXPECT_NEAR(route.yy, fd.yy, tol)
                << airy_term_name(term) << " rho " << p.rho << " theta " << p.theta;
            // The elliptic components are the same tensor rotated (EllipticFrame::to_elliptic).
            const EllipticStress e = airy_basis_elliptic_stress(kPaperFrame, term, p);
            const EllipticStress efd = kPaperFrame.to_elliptic(fd, p);
            EXPECT_NEAR(e.rr, efd.rr, 2.0 * tol);
            EXPECT_NEAR(e.rt, efd.rt, 2.0 * tol);
            EXPECT_NEAR(e.tt, efd.tt, 2.0 * tol);
        }
    }
}

TEST(AiryEllipse, StressOfANonBiharmonicFunctionIsStillItsAiryStress) {
    // airy_scaled_stress is the Airy map for any χ, not only the basis: the printed B2 term.
    const auto derivs = [](EllipticPoint e) {
        const double f = std::exp(-4.0 * e.rho), c = std::cos(2.0 * e.theta),
                     s = std::sin(2.0 * e.theta);
        return AiryDerivatives{f * c,        -4.0 * f * c, -2.0 * f * s,
                               16.0 * f * c, 8.0 * f * s,  -4.0 * f * c};
    };
    for (const EllipticPoint& p : test_points()) {
        const EllipticStress s = airy_scaled_stress(derivs(p), p);
        const double w = 1.0 / scaled_stress_factor(kPaperFrame, p);
        const SymTensor2 route =
            kPaperFrame.to_cartesian(EllipticStress{w * s.rr, w * s.rt, w * s.tt}, p);
        const SymTensor2 fd = stress_by_differences(chi_field(paper_b2, p.theta), p);
        const double tol = 1e-8 * max_abs(route);
        EXPECT_NEAR(route.xx, fd.xx, tol);
        EXPECT_NEAR(route.xy, fd.xy, tol);
        EXPECT_NEAR(route.yy, fd.yy, tol);
    }
}

TEST(AiryEllipse, StressIsInEquilibrium) {
    // ∂σ_xx/∂x + ∂σ_xy/∂y = 0 and ∂σ_xy/∂x + ∂σ_yy/∂y = 0 by sixth-order differences of the
    // closed-form Cartesian stress (holds for any Airy function, so it checks the route).
    const double h = 1e-3;
    for (AiryTerm term : kAiryTerms) {
        for (const EllipticPoint& p : test_points()) {
            const Vec2 c = kPaperFrame.to_cartesian(p);
            const auto sigma = [&](double dx, double dy) {
                return airy_basis_cartesian_stress(kPaperFrame, term,
                                                   kPaperFrame.to_elliptic({c.x + dx, c.y + dy}));
            };
            double dxx_dx = 0, dxy_dy = 0, dxy_dx = 0, dyy_dy = 0, scale = 0;
            for (int i = 0; i < 7; ++i) {
                const double w = kD1Order6[static_cast<std::size_t>(i)] / h;
                const SymTensor2 sx = sigma((i - 3) * h, 0.0), sy = sigma(0.0, (i - 3) * h);
                dxx_dx += w * sx.xx;
                dxy_dx += w * sx.xy;
                dxy_dy += w * sy.xy;
                dyy_dy += w * sy.yy;
            }
            scale = std::abs(dxx_dx) + std::abs(dxy_dy) + std::abs(dxy_dx) + std::abs(dyy_dy);
            EXPECT_LT(std::abs(dxx_dx + dxy_dy), 1e-8 * scale) << airy_term_name(term);
            EXPECT_LT(std::abs(dxy_dx + dyy_dy), 1e-8 * scale) << airy_term_name(term);
        }
    }
}

TEST(AiryEllipse, StressDecaysAwayFromTheIntruder) {
    // The paper keeps only terms whose stress → 0 as ρ → ∞ (App. C). With r ~ e^ρ, max_ϑ |σ|
    // ~ e^{−pρ}: p = 1 for the point-force terms G, H (σ ~ 1/r), 2 for E, F, 3 for C1, D1,
    // 4 for A2, B2, 5 for C3, D3.
    const std::array<double, kAiryTermCount> exponent{2, 2, 1, 1, 4, 4, 3, 5, 3, 5};
    const auto max_stress = [](AiryTerm term, double rho) {
        double m = 0.0;
        for (int k = 0; k < 64; ++k) {
            m = std::max(m, max_abs(airy_basis_cartesian_stress(
                                kPaperFrame, term, point_at_front_angle(rho, 2.0 * kPi * k / 64))));
        }
        return m;
    };
    for (AiryTerm term : kAiryTerms) {
        const double p = std::log(max_stress(term, 6.0) / max_stress(term, 8.0)) / 2.0;
        EXPECT_NEAR(p, exponent[static_cast<std::size_t>(airy_term_index(term))], 0.02)
            << airy_term_name(term);
    }
}

TEST(AiryEllipse, OnlyHCarriesANetForce) {
    // ∮ σ·n ds over ρ = const (n = e_ρ, ds = J dϑ) by the spectrally accurate periodic trapezoid
    // rule: (2π/c, 0) for H at every ρ (equilibrium), zero for every other term.
    constexpr int kNodes = 512;
    for (AiryTerm term : kAiryTerms) {
        AiryCoefficients x{};
        x[static_cast<std::size_t>(airy_term_index(term))] = 1.0;
        const double expected = airy_contour_force_x(kPaperFrame, x);
        EXPECT_NEAR(expected, term == AiryTerm::H ? 2.0 * kPi / kPaperFrame.focal_length() : 0.0,
                    1e-15);
        for (double rho : {kPaperFrame.surface_rho(), 1.0, 2.0}) {
            double fx = 0.0, fy = 0.0;
            for (int k = 0; k < kNodes; ++k) {
                const EllipticPoint p{rho, -kPi + 2.0 * kPi * (k + 0.5) / kNodes};
                const SymTensor2 s = airy_cartesian_stress(kPaperFrame, x, p);
                const Vec2 n = kPaperFrame.rho_direction(p);
                const double ds = std::sqrt(kPaperFrame.jacobian_squared(p)) * 2.0 * kPi / kNodes;
                fx += (s.xx * n.x + s.xy * n.y) * ds;
                fy += (s.xy * n.x + s.yy * n.y) * ds;
            }
            EXPECT_NEAR(fx, expected, 1e-12) << airy_term_name(term) << " rho " << rho;
            EXPECT_NEAR(fy, 0.0, 1e-12) << airy_term_name(term) << " rho " << rho;
        }
    }
}

TEST(AiryEllipse, StressIsSymmetricUnderYToMinusY) {
    // "asymmetric parts are also dropped with respect to y ↔ −y" (App. C): σ_xx, σ_yy even,
    // σ_xy odd.
    for (AiryTerm term : kAiryTerms) {
        for (const EllipticPoint& p : test_points()) {
            const Vec2 c = kPaperFrame.to_cartesian(p);
            AiryCoefficients x{};
            x[static_cast<std::size_t>(airy_term_index(term))] = 1.0;
            const SymTensor2 up = airy_cartesian_stress(kPaperFrame, x, c);
            const SymTensor2 down = airy_cartesian_stress(kPaperFrame, x, Vec2{c.x, -c.y});
            const double tol = 1e-12 * (max_abs(up) + 1e-300);
            EXPECT_NEAR(up.xx, down.xx, tol) << airy_term_name(term);
            EXPECT_NEAR(up.yy, down.yy, tol) << airy_term_name(term);
            EXPECT_NEAR(up.xy, -down.xy, tol) << airy_term_name(term);
        }
    }
}

/// (a_n or b_n) of J⁴/c² σ in ϑ', from σ itself evaluated in `frame` (so that the test
/// checks the J⁴/c² normalisation with the frame's own J²): (1/π)∫ for n >= 1, the mean for n = 0.
double scaled_component(const EllipticFrame& frame, AiryTerm term, double rho, char comp, bool sine,
                        int n) {
    constexpr int kNodes = 96;
    double sum = 0.0;
    for (int k = 0; k < kNodes; ++k) {
        const double tp = 2.0 * kPi * k / kNodes;
        const EllipticPoint p = point_at_front_angle(rho, tp);
        const double j2 = frame.jacobian_squared(p);
        const double c2 = frame.focal_length() * frame.focal_length();
        const EllipticStress s = airy_basis_elliptic_stress(frame, term, p);
        const double v = (comp == 'r' ? s.rr : comp == 's' ? s.rt : s.tt) * j2 * j2 / c2;
        sum += v * (sine ? std::sin(n * tp) : std::cos(n * tp));
    }
    return sum * (n == 0 ? 1.0 : 2.0) / kNodes;
}

/// One entry of Table sigma_elliptic: component ('r' = ρρ, 's' = ρϑ, 't' = ϑϑ), harmonic.
struct TableEntry {
    AiryTerm term;
    char comp;
    bool sine;
    int n;
    std::function<double(double)> value;
};

/// Table sigma_elliptic, n <= 3, with ERRATA's three corrected entries. B2 and D3 are the
/// completed terms: their entries untouched by the completion are the printed ones, the others
/// (marked "completed") were derived here with sympy from the completed χ (App. C formulas
/// above; independently confirmed by StressEqualsDifferencesOfChiInXY).
std::vector<TableEntry> corrected_table() {
    using std::exp;
    return {
        // σ_ρρ
        {AiryTerm::E, 'r', false, 0, [](double r) { return (exp(2 * r) - exp(-2 * r)) / 4; }},
        {AiryTerm::F, 'r', false, 0, [](double r) { return (2 + exp(-4 * r)) / 2; }},
        {AiryTerm::A2, 'r', false, 0, [](double r) { return 1.5 * exp(-2 * r); }},
        {AiryTerm::B2, 'r', false, 0, [](double r) { return 1.5 * exp(-4 * r); }},
        {AiryTerm::G, 'r', false, 1,
         [](double r) { return -(exp(3 * r) + exp(-3 * r) - exp(r) - exp(-r)) / 8; }},
        {AiryTerm::H, 'r', false, 1,
         [](double r) { return (2 * (exp(3 * r) + exp(-3 * r)) + 5 * (exp(r) + exp(-r))) / 8; }},
        {AiryTerm::C1, 'r', false, 1, [](double r) { return (exp(r) + exp(-r)) / 2; }},
        {AiryTerm::C3, 'r', false, 1, [](double r) { return -3 * exp(-3 * r); }},
        {AiryTerm::D1, 'r', false, 1,
         [](double r) { return -(4 * exp(-r) - exp(-3 * r) + exp(-5 * r)) / 2; }},
        {AiryTerm::D3, 'r', false, 1, [](double r) { return -3 * exp(-5 * r); }},
        {AiryTerm::F, 'r', false, 2, [](double r) { return exp(2 * r) + exp(-2 * r); }},
        {AiryTerm::A2, 'r', false, 2, [](double r) { return (3 + exp(-4 * r)) / 2; }},
        {AiryTerm::B2, 'r', false, 2,
         [](double r) { return -3 * exp(-2 * r); }},  // completed (printed 2e^{−2ρ})
        {AiryTerm::H, 'r', false, 3, [](double r) { return (exp(r) + exp(-r)) / 8; }},
        {AiryTerm::C3, 'r', false, 3,
         [](double r) { return -(6 * exp(-r) + 3 * exp(-5 * r)) / 2; }},
        {AiryTerm::D1, 'r', false, 3, [](double r) { return -(5 * exp(r) + 4 * exp(-3 * r)) / 2; }},
        {AiryTerm::D3, 'r', false, 3,
         [](double r) { return 4 * exp(-3 * r) - exp(-7 * r); }},  // completed
        // σ_ρϑ
        {AiryTerm::G, 's', true, 1,
         [](double r) { return (3 * exp(r) - 3 * exp(-r) - exp(3 * r) + exp(-3 * r)) / 8; }},
        {AiryTerm::H, 's', true, 1, [](double r) { return (3 * exp(r) - 3 * exp(-r)) / 8; }},
        {AiryTerm::C1, 's', true, 1, [](double r) { return (exp(r) - exp(-r)) / 2; }},
        {AiryTerm::C3, 's', true, 1, [](double r) { return -3 * exp(-3 * r); }},
        {AiryTerm::D1, 's', true, 1,
         [](double r) { return (-3 * exp(-3 * r) + exp(-5 * r)) / 2; }},  // ERRATA
        {AiryTerm::D3, 's', true, 1, [](double r) { return -5 * exp(-5 * r); }},
        {AiryTerm::E, 's', true, 2, [](double) { return -0.5; }},  // ERRATA (printed +1/2)
        {AiryTerm::F, 's', true, 2, [](double r) { return (exp(2 * r) + exp(-2 * r)) / 2; }},
        {AiryTerm::A2, 's', true, 2, [](double r) { return (3 + exp(-4 * r)) / 2; }},
        {AiryTerm::B2, 's', true, 2, [](double r) { return 1.5 * exp(-6 * r); }},  // completed
        {AiryTerm::H, 's', true, 3, [](double r) { return -(exp(r) - exp(-r)) / 8; }},
        {AiryTerm::C3, 's', true, 3, [](double r) { return -(6 * exp(-r) + 3 * exp(-5 * r)) / 2; }},
        {AiryTerm::D1, 's', true, 3, [](double r) { return -1.5 * exp(r); }},
        {AiryTerm::D3, 's', true, 3, [](double r) { return -3 * exp(-7 * r); }},  // completed
        // σ_ϑϑ
        {AiryTerm::E, 't', false, 0, [](double r) { return -(exp(2 * r) - exp(-2 * r)) / 4; }},
        {AiryTerm::F, 't', false, 0, [](double r) { return (2 + exp(-4 * r)) / 2; }},
        {AiryTerm::A2, 't', false, 0, [](double r) { return -1.5 * exp(-2 * r); }},
        {AiryTerm::B2, 't', false, 0, [](double r) { return -4.5 * exp(-4 * r); }},
        {AiryTerm::G, 't', false, 1,
         [](double r) { return -(5 * (exp(r) + exp(-r)) + exp(3 * r) + exp(-3 * r)) / 8; }},
        {AiryTerm::H, 't', false, 1, [](double r) { return -(exp(r) + exp(-r)) / 8; }},
        {AiryTerm::C1, 't', false, 1, [](double r) { return -(exp(r) + exp(-r)) / 2; }},
        {AiryTerm::C3, 't', false, 1, [](double r) { return 3 * exp(-3 * r); }},
        {AiryTerm::D1, 't', false, 1,
         [](double r) { return -(4 * exp(-r) + 5 * exp(-3 * r) + 3 * exp(-5 * r)) / 2; }},
        {AiryTerm::D3, 't', false, 1, [](double r) { return 7 * exp(-5 * r); }},
        {AiryTerm::F, 't', false, 2, [](double r) { return 2 * exp(-2 * r); }},
        {AiryTerm::A2, 't', false, 2,
         [](double r) { return -(3 + exp(-4 * r)) / 2; }},  // ERRATA (printed 2e^{−4ρ})
        {AiryTerm::B2, 't', false, 2,
         [](double r) { return -3 * exp(-2 * r) - 3 * exp(-6 * r); }},  // completed
        {AiryTerm::G, 't', false, 3, [](double r) { return -(exp(r) + exp(-r)) / 4; }},
        {AiryTerm::H, 't', false, 3, [](double r) { return (exp(r) + exp(-r)) / 8; }},
        {AiryTerm::C3, 't', false, 3, [](double r) { return (6 * exp(-r) + 3 * exp(-5 * r)) / 2; }},
        {AiryTerm::D1, 't', false, 3, [](double r) { return (exp(r) - 4 * exp(-3 * r)) / 2; }},
        {AiryTerm::D3, 't', false, 3,
         [](double r) { return 4 * exp(-3 * r) + 5 * exp(-7 * r); }},  // completed
    };
}

TEST(AiryEllipse, ScaledStressMatchesCorrectedTable) {
    // Every n <= 3 component of J⁴/c² σ (J² from EllipticFrame) equals the corrected table, and
    // the components the table leaves blank vanish; the same for two intruders of different c
    // (J⁴/c² σ does not depend on c).
    const std::vector<TableEntry> table = corrected_table();
    for (const EllipticFrame& frame :
         {kPaperFrame, EllipticFrame(15.0, 7.5), EllipticFrame(5.0, 1.0)}) {
        for (double rho : {kPaperFrame.surface_rho(), 0.8, 1.3}) {
            for (AiryTerm term : kAiryTerms) {
                for (char comp : {'r', 's', 't'}) {
                    for (int n = 0; n <= 3; ++n) {
                        for (bool sine : {false, true}) {
                            double expected = 0.0;
                            for (const TableEntry& t : table) {
                                if (t.term == term && t.comp == comp && t.sine == sine && t.n == n)
                                    expected = t.value(rho);
                            }
                            EXPECT_NEAR(scaled_component(frame, term, rho, comp, sine, n), expected,
                                        1e-11)
                                << airy_term_name(term) << " comp " << comp
                                << (sine ? " sin " : " cos ") << n << " rho " << rho << " c "
                                << frame.focal_length();
                        }
                    }
                }
            }
        }
    }
}

TEST(AiryEllipse, PrintedEntriesThatErrataCorrectsAreWrong) {
    const double r = kPaperFrame.surface_rho();
    // σ_ρϑ, E, sin 2ϑ': printed +1/2.
    EXPECT_GT(std::abs(scaled_component(kPaperFrame, AiryTerm::E, r, 's', true, 2) - 0.5), 0.5);
    // σ_ρϑ, D1, sin ϑ': printed (−3e^{−ρ} + e^{−5ρ})/2.
    EXPECT_GT(std::abs(scaled_component(kPaperFrame, AiryTerm::D1, r, 's', true, 1) -
                       (-3 * std::exp(-r) + std::exp(-5 * r)) / 2),
              0.5);
    // σ_ϑϑ, A2, cos 2ϑ': printed −(3 + 2e^{−4ρ})/2.
    EXPECT_GT(std::abs(scaled_component(kPaperFrame, AiryTerm::A2, r, 't', false, 2) +
                       (3 + 2 * std::exp(-4 * r)) / 2),
              0.05);
}

TEST(AiryEllipse, PrintedB2AndD3ColumnsComeFromTheUncompletedTerms) {
    // The table's B2 and D3 entries are those of e^{−4ρ} cos 2ϑ and e^{−5ρ} sin 3ϑ alone (the
    // non-biharmonic terms): the completion changes them.
    const double r = 0.8;
    constexpr int kNodes = 96;
    const auto component = [&](auto derivs, char comp, bool sine, int n) {
        double sum = 0.0;
        for (int k = 0; k < kNodes; ++k) {
            const double tp = 2.0 * kPi * k / kNodes;
            const EllipticPoint p = point_at_front_angle(r, tp);
            const EllipticStress s = airy_scaled_stress(derivs(p), p);
            sum += (comp == 'r'   ? s.rr
                    : comp == 's' ? s.rt
                                  : s.tt) *
                   (sine ? std::sin(n * tp) : std::cos(n * tp));
        }
        return sum * (n == 0 ? 1.0 : 2.0) / kNodes;
    };
    const auto b2 = [](EllipticPoint e) {
        const double f = std::exp(-4.0 * e.rho), c = std::cos(2.0 * e.theta),
                     s = std::sin(2.0 * e.theta);
        return AiryDerivatives{f * c,        -4.0 * f * c, -2.0 * f * s,
                               16.0 * f * c, 8.0 * f * s,  -4.0 * f * c};
    };
    const auto d3 = [](EllipticPoint e) {
        const double f = std::exp(-5.0 * e.rho), c = std::cos(3.0 * e.theta),
                     s = std::sin(3.0 * e.theta);
        return AiryDerivatives{f * s,        -5.0 * f * s,  3.0 * f * c,
                               25.0 * f * s, -15.0 * f * c, -9.0 * f * s};
    };
    using std::exp;
    EXPECT_NEAR(component(b2, 'r', false, 2), 2 * exp(-2 * r), 1e-12);
    EXPECT_NEAR(component(b2, 's', true, 2), (5 * exp(-2 * r) + 3 * exp(-6 * r)) / 2, 1e-12);
    EXPECT_NEAR(component(b2, 't', false, 2), -(5 * exp(-2 * r) + 3 * exp(-6 * r)), 1e-12);
    EXPECT_NEAR(component(d3, 'r', false, 3), -(7 * exp(-3 * r) + 2 * exp(-7 * r)) / 2, 1e-12);
    EXPECT_NEAR(component(d3, 's', true, 3), -(9 * exp(-3 * r) + 6 * exp(-7 * r)) / 2, 1e-12);
    EXPECT_NEAR(component(d3, 't', false, 3), (15 * exp(-3 * r) + 10 * exp(-7 * r)) / 2, 1e-12);
    // The completed terms differ there by O(1).
    EXPECT_GT(
        std::abs(scaled_component(kPaperFrame, AiryTerm::B2, r, 'r', false, 2) - 2 * exp(-2 * r)),
        0.5);
    EXPECT_GT(std::abs(scaled_component(kPaperFrame, AiryTerm::D3, r, 'r', false, 3) +
                       (7 * exp(-3 * r) + 2 * exp(-7 * r)) / 2),
              0.1);
}

TEST(AiryEllipse, TableDropsHarmonicsFourAndFive) {
    // ERRATA: F, A2, B2, C3, D1, D3 also produce n = 4, 5 (e.g. σ_ρρ of F has cos 4ϑ' / 2).
    const double r = kPaperFrame.surface_rho();
    EXPECT_NEAR(scaled_component(kPaperFrame, AiryTerm::F, r, 'r', false, 4), 0.5, 1e-12);
    EXPECT_NEAR(scaled_component(kPaperFrame, AiryTerm::A2, r, 'r', false, 4),
                0.5 * std::exp(-2 * r), 1e-12);
    EXPECT_NEAR(scaled_component(kPaperFrame, AiryTerm::C3, r, 'r', false, 5),
                -1.5 * std::exp(-3 * r), 1e-12);
    EXPECT_NEAR(scaled_component(kPaperFrame, AiryTerm::D1, r, 's', true, 5), -0.5 * std::exp(-r),
                1e-12);
    for (AiryTerm term : {AiryTerm::E, AiryTerm::G, AiryTerm::H, AiryTerm::C1}) {
        for (int n = 4; n <= 8; ++n) {
            EXPECT_NEAR(scaled_component(kPaperFrame, term, r, 'r', false, n), 0.0, 1e-12)
                << airy_term_name(term);
        }
    }
}

TEST(AiryEllipse, ScaledStressFactorIsJToTheFourthOverCSquared) {
    for (const EllipticPoint& p : test_points()) {
        const double j2 = kPaperFrame.jacobian_squared(p);
        const double c = kPaperFrame.focal_length();
        EXPECT_NEAR(scaled_stress_factor(kPaperFrame, p), j2 * j2 / (c * c),
                    1e-12 * j2 * j2 / (c * c));
    }
}

TEST(AiryEllipse, CoefficientSumIsLinear) {
    const AiryCoefficients x{0.3, -1.2, 0.7, 2.0, -0.4, 0.9, 1.1, -0.6, 0.25, -1.5};
    for (const EllipticPoint& p : test_points()) {
        SymTensor2 sum;
        for (AiryTerm term : kAiryTerms) {
            sum += x[static_cast<std::size_t>(airy_term_index(term))] *
                   airy_basis_cartesian_stress(kPaperFrame, term, p);
        }
        const SymTensor2 s = airy_cartesian_stress(kPaperFrame, x, kPaperFrame.to_cartesian(p));
        const double tol = 1e-12 * (1.0 + max_abs(sum));
        EXPECT_NEAR(s.xx, sum.xx, tol);
        EXPECT_NEAR(s.xy, sum.xy, tol);
        EXPECT_NEAR(s.yy, sum.yy, tol);
    }
}

}  // namespace
}  // namespace graindrag::theory
