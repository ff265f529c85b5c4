// SPDX-License-Identifier: MIT
// Flow past the ellipse: perfect-fluid ψ (surface, far field, harmonicity, branch trap, circle),
// Stokes Ψ exact and tabulated (no slip, outer stream, biharmonicity, printed-A error), validation.
#include "graindrag/theory/flow_past_ellipse.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "graindrag/core/error.hpp"

namespace graindrag::theory {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

/// (R1, R2) pairs: the paper's 2:1, a slender 5:1, a near-circle, and (perfect fluid only) a
/// circle.
struct Shape {
    double r1;
    double r2;
};
const std::vector<Shape> kEllipses = {{7.5, 3.75}, {5.0, 1.0}, {3.0, 2.9}};

PerfectFluidFlow perfect(Shape s, double speed = 0.7) {
    return PerfectFluidFlow(PerfectFluidParams{s.r1, s.r2, speed});
}

/// Points of the fluid: confocal-like rings x = k R2 cos t, y = k R1 sin t, k > 1, all quadrants
/// (t avoids the axes by a non-round offset so that Re z < 0 and Re z > 0 both occur).
std::vector<Vec2> ring_points(Shape s, std::vector<double> scales, int per_ring = 24) {
    std::vector<Vec2> out;
    for (double k : scales)
        for (int i = 0; i < per_ring; ++i) {
            const double t = 2.0 * kPi * (i + 0.37) / per_ring;
            out.push_back({k * s.r2 * std::cos(t), k * s.r1 * std::sin(t)});
        }
    return out;
}

/// 5-point Laplacian of f at p with step h.
template <class F>
double laplacian_fd(const F& f, Vec2 p, double h) {
    return (f(Vec2{p.x + h, p.y}) + f(Vec2{p.x - h, p.y}) + f(Vec2{p.x, p.y + h}) +
            f(Vec2{p.x, p.y - h}) - 4.0 * f(p)) /
           (h * h);
}

/// 13-point ΔΔf at p with step h (error O(h²)).
template <class F>
double bilaplacian_fd(const F& f, Vec2 p, double h) {
    const auto v = [&](double i, double j) { return f(Vec2{p.x + i * h, p.y + j * h}); };
    return (20.0 * v(0, 0) - 8.0 * (v(1, 0) + v(-1, 0) + v(0, 1) + v(0, -1)) +
            2.0 * (v(1, 1) + v(1, -1) + v(-1, 1) + v(-1, -1)) + v(2, 0) + v(-2, 0) + v(0, 2) +
            v(0, -2)) /
           (h * h * h * h);
}

/// ΔΔf Richardson-extrapolated from steps h and h/2: the O(h²) truncation cancels.
template <class F>
double bilaplacian_richardson(const F& f, Vec2 p, double h) {
    return (4.0 * bilaplacian_fd(f, p, 0.5 * h) - bilaplacian_fd(f, p, h)) / 3.0;
}

/// (∂f/∂y, −∂f/∂x) by central differences with step h.
template <class F>
Vec2 curl_fd(const F& f, Vec2 p, double h) {
    return {(f(Vec2{p.x, p.y + h}) - f(Vec2{p.x, p.y - h})) / (2.0 * h),
            -(f(Vec2{p.x + h, p.y}) - f(Vec2{p.x - h, p.y})) / (2.0 * h)};
}

// ---------------------------------------------------------------------------------------------
// Perfect fluid

TEST(PerfectFluid, SurfaceIsTheZeroStreamline) {
    // Mutant caught: c taken as the focal length, a without the ½, or c ≠ (R1 + R2)/2 — the
    // image of |ζ| = c is then another ellipse and ψ ≠ 0 on the intruder.
    for (Shape s : {kEllipses[0], kEllipses[1], kEllipses[2], Shape{4.0, 4.0}}) {
        const PerfectFluidFlow flow = perfect(s);
        const double scale = 0.7 * s.r1;  // V R1
        for (int i = 0; i < 720; ++i) {
            const double t = 2.0 * kPi * i / 720.0;
            const Vec2 p{s.r2 * std::cos(t), s.r1 * std::sin(t)};
            ASSERT_FALSE(flow.inside_body(p));
            EXPECT_NEAR(flow.stream_function(p), 0.0, 1e-12 * scale) << s.r1 << " " << t;
            EXPECT_NEAR(std::abs(flow.circle_plane(p)), flow.circle_radius(), 1e-12 * s.r1);
        }
        // ... and only there: 10% outside, ψ is far from 0 (except on the x axis, ψ = 0 by
        // symmetry).
        EXPECT_GT(std::abs(flow.stream_function({0.3 * s.r2, 1.1 * s.r1})), 0.01 * scale);
    }
}

TEST(PerfectFluid, FarFieldIsUniformStreamPlusDipole) {
    // W = −V(z + (a² + c²)/z + O(z⁻³)), a² + c² = R1(R1 + R2)/2: ψ + V y = V (a²+c²) y/r²,
    // u − iv = −V(1 − (a²+c²)/z²). Mutants: sign of V, wrong branch for Re z < 0 (ζ → −a²/z),
    // a wrong c or a (wrong dipole strength: checked to 1e-9 of V R1 at r = 1000 R1).
    for (Shape s : {kEllipses[0], kEllipses[1], Shape{4.0, 4.0}}) {
        const double speed = 0.7;
        const PerfectFluidFlow flow = perfect(s, speed);
        const double dipole = s.r1 * (s.r1 + s.r2) / 2.0;
        EXPECT_NEAR(flow.map_parameter() * flow.map_parameter() +
                        flow.circle_radius() * flow.circle_radius(),
                    dipole, 1e-12 * dipole);
        const double r = 1000.0 * s.r1;
        for (int i = 0; i < 16; ++i) {
            const double t = 2.0 * kPi * (i + 0.25) / 16.0;
            const Vec2 p{r * std::cos(t), r * std::sin(t)};
            const double psi = flow.stream_function(p);
            EXPECT_NEAR(psi / (-speed * p.y), 1.0, 1e-5) << t;  // ψ → −V y
            EXPECT_NEAR(psi + speed * p.y, speed * dipole * p.y / (r * r), 1e-9 * speed * s.r1)
                << t;
            const Complex z(p.x, p.y);
            const Complex dw = -speed * (1.0 - dipole / (z * z));
            const Vec2 u = flow.velocity(p);
            EXPECT_NEAR(u.x, dw.real(), 1e-12 * speed) << t;
            EXPECT_NEAR(u.y, -dw.imag(), 1e-12 * speed) << t;
            EXPECT_NEAR(u.x, -speed, 1e-5 * speed) << t;  // u → −V
        }
    }
}

TEST(PerfectFluid, StreamFunctionIsHarmonic) {
    // 5-point Laplacian, h = 1e-3 d: truncation ≲ 2e-6 V/R1 (largest 5% off the flanks, 1 d from a
    // focus), rounding ~1e-7 V/R1; tolerance 1e-5 V/R1. The same stencil on a non-harmonic field of
    // the same size (the Stokes Ψ around the same body) exceeds it by orders of magnitude, so a
    // non-analytic ψ (a conj(), |ζ| or a Re/Im mix-up) would fail.
    const Shape s = kEllipses[0];
    const double speed = 0.7, h = 1e-3;
    const PerfectFluidFlow flow = perfect(s, speed);
    const auto psi = [&](Vec2 p) { return flow.stream_function(p); };
    const double scale = speed / s.r1;
    for (Vec2 p : ring_points(s, {1.05, 1.3, 2.0, 4.0}))
        EXPECT_NEAR(laplacian_fd(psi, p, h), 0.0, 1e-5 * scale) << p.x << " " << p.y;

    StokesFlowParams sp{s.r1, s.r2, 2.5, speed, StokesForm::exact};
    const StokesFlow stokes(sp);
    const auto big_psi = [&](Vec2 p) { return stokes.stream_function(p); };
    double smallest = std::numeric_limits<double>::infinity();
    for (Vec2 p : ring_points(s, {1.3, 2.0}))
        if (std::abs(p.y) > 1.0)  // ΔΨ ∝ cos ϑ vanishes on the x axis
            smallest = std::min(smallest, std::abs(laplacian_fd(big_psi, p, h)));
    EXPECT_GT(smallest, 1e-3 * scale);
}

TEST(PerfectFluid, SurfaceVelocityIsTangentialWithTextbookExtremes) {
    // No flux through the body: u·n = 0 on x²/R2² + y²/R1² = 1. Stagnation points at (±R2, 0);
    // on the flanks (0, ±R1) the speed is V(1 + R1/R2) (2V for a circle), along −x.
    // Mutants: v sign flipped or W' conjugated (u·n ≠ 0), wrong W' formula (flank speed).
    for (Shape s : {kEllipses[0], kEllipses[1], kEllipses[2], Shape{4.0, 4.0}}) {
        const double speed = 0.7;
        const PerfectFluidFlow flow = perfect(s, speed);
        for (int i = 0; i < 360; ++i) {
            const double t = 2.0 * kPi * (i + 0.5) / 360.0;
            const Vec2 p{s.r2 * std::cos(t), s.r1 * std::sin(t)};
            const Vec2 n{p.x / (s.r2 * s.r2), p.y / (s.r1 * s.r1)};
            const Vec2 u = flow.velocity(p);
            EXPECT_NEAR(dot(u, n) / norm(n), 0.0, 1e-12 * speed) << t;
        }
        for (double sign : {1.0, -1.0}) {
            const Vec2 front = flow.velocity({sign * s.r2, 0.0});
            EXPECT_NEAR(norm(front), 0.0, 1e-12 * speed);
            const Vec2 flank = flow.velocity({0.0, sign * s.r1});
            EXPECT_NEAR(flank.x, -speed * (1.0 + s.r1 / s.r2), 1e-12 * speed);
            EXPECT_NEAR(flank.y, 0.0, 1e-12 * speed);
        }
    }
}

TEST(PerfectFluid, VelocityIsTheCurlOfTheStreamFunction) {
    // (u, v) = (∂ψ/∂y, −∂ψ/∂x) by central differences, h = 1e-5 d (error ~1e-10 V); tolerance
    // 1e-7 V. Mutants: v's sign, u/v swapped, W' of another potential.
    for (Shape s : kEllipses) {
        const PerfectFluidFlow flow = perfect(s);
        const auto psi = [&](Vec2 p) { return flow.stream_function(p); };
        for (Vec2 p : ring_points(s, {1.02, 1.5, 3.0})) {
            const Vec2 fd = curl_fd(psi, p, 1e-5);
            const Vec2 u = flow.velocity(p);
            EXPECT_NEAR(u.x, fd.x, 1e-7 * 0.7) << p.x << " " << p.y;
            EXPECT_NEAR(u.y, fd.y, 1e-7 * 0.7) << p.x << " " << p.y;
        }
    }
}

TEST(PerfectFluid, MirrorSymmetries) {
    // Flow along x past a body symmetric in both axes: ψ(−x, y) = ψ(x, y), ψ(x, −y) = −ψ(x, y);
    // hence u even in x and y, v odd in both. Mutant: the naive branch sqrt(z² + k²) breaks the
    // x mirror (see NaiveRewriteFailsForNegativeRealPart).
    for (Shape s : {kEllipses[0], kEllipses[1], Shape{4.0, 4.0}}) {
        const PerfectFluidFlow flow = perfect(s);
        for (Vec2 p : ring_points(s, {1.01, 1.5, 3.0, 10.0})) {
            const double psi = flow.stream_function(p);
            const double tol = 1e-13 * 0.7 * (s.r1 + std::abs(p.y));
            EXPECT_NEAR(flow.stream_function({-p.x, p.y}), psi, tol);
            EXPECT_NEAR(flow.stream_function({p.x, -p.y}), -psi, tol);
            const Vec2 u = flow.velocity(p);
            const Vec2 ux = flow.velocity({-p.x, p.y});
            const Vec2 uy = flow.velocity({p.x, -p.y});
            EXPECT_NEAR(ux.x, u.x, 1e-13);
            EXPECT_NEAR(ux.y, -u.y, 1e-13);
            EXPECT_NEAR(uy.x, u.x, 1e-13);
            EXPECT_NEAR(uy.y, -u.y, 1e-13);
        }
    }
}

/// The paper's Eq. w_elliptic, W = Vz/(R1−R2) (R2 − R1 sqrt(1 + k²/z²)), principal sqrt.
Complex paper_w(Shape s, double speed, Complex z) {
    const double k2 = s.r1 * s.r1 - s.r2 * s.r2;
    return speed * z / (s.r1 - s.r2) * (s.r2 - s.r1 * std::sqrt(1.0 + k2 / (z * z)));
}

/// The "algebraically equal" rewrite z sqrt(1 + k²/z²) = sqrt(z² + k²) (ERRATA's trap).
Complex naive_w(Shape s, double speed, Complex z) {
    const double k2 = s.r1 * s.r1 - s.r2 * s.r2;
    return speed / (s.r1 - s.r2) * (s.r2 * z - s.r1 * std::sqrt(z * z + k2));
}

TEST(PerfectFluid, AgreesWithThePaperFormula) {
    // Mutant caught: any error in ζ(z) or in W(ζ) — two independent formulas must coincide.
    for (Shape s : kEllipses) {
        const PerfectFluidFlow flow = perfect(s);
        for (Vec2 p : ring_points(s, {1.0, 1.01, 1.5, 3.0, 30.0})) {
            const Complex w = flow.complex_potential(p);
            const Complex ref = paper_w(s, 0.7, {p.x, p.y});
            const double tol = 1e-12 * 0.7 * std::abs(ref);
            EXPECT_NEAR(w.real(), ref.real(), tol) << p.x << " " << p.y;
            EXPECT_NEAR(w.imag(), ref.imag(), tol) << p.x << " " << p.y;
        }
    }
}

TEST(PerfectFluid, NaiveRewriteFailsForNegativeRealPart) {
    // ERRATA: z sqrt(1 + k²/z²) → sqrt(z² + k²) picks the wrong sheet for Re z < 0 (the principal
    // sqrt has Re >= 0, so it returns −z sqrt(1 + k²/z²) there). It agrees with us for Re z > 0
    // and is off by O(V R1) behind the intruder: its ψ is not even in x, and ψ ↛ −V y.
    const Shape s = kEllipses[0];
    const double speed = 0.7;
    const PerfectFluidFlow flow = perfect(s, speed);
    for (Vec2 p : ring_points(s, {1.01, 1.5, 3.0, 30.0})) {
        const double ours = flow.stream_function(p);
        const double naive = naive_w(s, speed, {p.x, p.y}).imag();
        if (p.x > 0.0) {
            EXPECT_NEAR(naive, ours, 1e-12 * speed * (s.r1 + std::abs(p.y)));
        } else {
            EXPECT_GT(std::abs(naive - ours), 0.1 * speed * s.r1) << p.x << " " << p.y;
            const double naive_mirror = naive_w(s, speed, {-p.x, p.y}).imag();
            EXPECT_GT(std::abs(naive - naive_mirror), 0.1 * speed * s.r1);
        }
    }
    const Vec2 behind{-1000.0 * s.r1, 300.0};  // far behind: ours → −V y, naive does not
    EXPECT_NEAR(flow.stream_function(behind) / (-speed * behind.y), 1.0, 1e-4);
    EXPECT_GT(std::abs(naive_w(s, speed, {behind.x, behind.y}).imag() / (-speed * behind.y) - 1.0),
              1.0);
}

TEST(PerfectFluid, CircleLimitIsTheTextbookCylinder) {
    // R1 = R2 = R: a = 0, ζ = z, ψ = −V y (1 − R²/r²), u = −V + V R²(x² − y²)/r⁴, v = 2V R² xy/r⁴.
    const double r_body = 4.0, speed = 0.7;
    const PerfectFluidFlow flow = perfect({r_body, r_body}, speed);
    EXPECT_EQ(flow.map_parameter(), 0.0);
    EXPECT_EQ(flow.circle_radius(), r_body);
    for (Vec2 p : ring_points({r_body, r_body}, {1.0, 1.2, 2.0, 10.0})) {
        const double r2 = p.x * p.x + p.y * p.y;
        const double r4 = r2 * r2;
        const double scale = speed * std::sqrt(r2);
        EXPECT_NEAR(flow.stream_function(p), -speed * p.y * (1.0 - r_body * r_body / r2),
                    1e-14 * scale);
        const Vec2 u = flow.velocity(p);
        EXPECT_NEAR(u.x, -speed + speed * r_body * r_body * (p.x * p.x - p.y * p.y) / r4,
                    1e-14 * speed);
        EXPECT_NEAR(u.y, 2.0 * speed * r_body * r_body * p.x * p.y / r4, 1e-14 * speed);
    }
}

TEST(PerfectFluid, InsideTheBodyIsNaN) {
    // Never a plausible number inside: the centre, the focal segment (the sqrt's cut), and a point
    // just inside the surface are NaN; just outside and on the surface are finite.
    const Shape s = kEllipses[0];
    const PerfectFluidFlow flow = perfect(s);
    const double focal = std::sqrt(s.r1 * s.r1 - s.r2 * s.r2);
    for (Vec2 p :
         {Vec2{0.0, 0.0}, Vec2{0.0, 0.9 * focal}, Vec2{0.0, -0.9 * focal},
          Vec2{0.5 * s.r2, 0.5 * s.r1}, Vec2{-0.999999 * s.r2, 0.0}, Vec2{0.0, 0.999999 * s.r1}}) {
        EXPECT_TRUE(flow.inside_body(p)) << p.x << " " << p.y;
        EXPECT_TRUE(std::isnan(flow.stream_function(p)));
        EXPECT_TRUE(std::isnan(flow.velocity(p).x));
        EXPECT_TRUE(std::isnan(flow.velocity(p).y));
        EXPECT_TRUE(std::isnan(flow.complex_potential(p).real()));
        EXPECT_TRUE(std::isnan(flow.circle_plane(p).imag()));
    }
    for (Vec2 p : {Vec2{1.000001 * s.r2, 0.0}, Vec2{s.r2, 0.0}, Vec2{0.0, -s.r1}}) {
        EXPECT_FALSE(flow.inside_body(p));
        EXPECT_TRUE(std::isfinite(flow.stream_function(p)));
        EXPECT_TRUE(std::isfinite(flow.velocity(p).x));
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(std::isnan(flow.stream_function({nan, 1.0})));
}

TEST(PerfectFluid, RejectsBadParameters) {
    const auto rejects = [](PerfectFluidParams p) {
        EXPECT_THROW(p.validate(), ConfigError);
        EXPECT_THROW(PerfectFluidFlow{p}, ConfigError);
    };
    rejects({7.5, 8.0, 1.0});  // major axis must be along y
    rejects({7.5, 0.0, 1.0});
    rejects({0.0, 0.0, 1.0});
    rejects({std::numeric_limits<double>::quiet_NaN(), 1.0, 1.0});
    rejects({7.5, 3.75, std::numeric_limits<double>::infinity()});
    EXPECT_NO_THROW(PerfectFluidParams{}.validate());
    EXPECT_NO_THROW(PerfectFluidFlow(PerfectFluidParams{2.0, 2.0, -1.0}));
    try {
        PerfectFluidParams{7.5, 9.0, 1.0}.validate();
        FAIL() << "no throw";
    } catch (const ConfigError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "perfect_fluid.semi_minor = 9: must be in (0, semi_major = 7.5]");
    }
}

// ---------------------------------------------------------------------------------------------
// Stokes flow

constexpr double kSpeed = 0.7;

StokesFlow stokes(Shape s, double rho1, StokesForm form, double speed = kSpeed) {
    return StokesFlow(StokesFlowParams{s.r1, s.r2, rho1, speed, form});
}

const std::vector<StokesForm> kForms = {StokesForm::exact, StokesForm::raynor_table};

/// ρ1 values to try for a body with surface ρ0: near, moderate (≈ the paper box), far.
std::vector<double> outer_rhos(double rho0) { return {rho0 + 0.3, rho0 + 1.5, 4.0}; }

double rho0_of(Shape s) { return std::atanh(s.r2 / s.r1); }

TEST(StokesFlow, NoSlipOnTheSurface) {
    // Ψ = 0 and ∂Ψ/∂ρ = 0 at ρ0 (hence u = v = 0 there), both forms, to 1e-12 of U R1 and of U.
    // Mutants: a wrong C or bracket in f (f(ρ0) ≠ 0 or f'(ρ0) ≠ 0), a wrong table A or B.
    for (Shape s : kEllipses)
        for (double rho1 : outer_rhos(rho0_of(s)))
            for (StokesForm form : kForms) {
                const StokesFlow flow = stokes(s, rho1, form);
                const double rho0 = flow.frame().surface_rho();
                const double scale = kSpeed * s.r1;
                const StokesProfile g0 = flow.profile(rho0);
                const StokesProfile g1 = flow.profile(rho1);
                EXPECT_NEAR(g0.g, 0.0, 1e-13 * std::abs(g1.g)) << stokes_form_name(form);
                EXPECT_NEAR(g0.dg, 0.0, 1e-13 * std::abs(g1.dg)) << stokes_form_name(form);
                for (int i = 0; i < 360; ++i) {
                    const double t = 2.0 * kPi * (i + 0.5) / 360.0;
                    const Vec2 p{s.r2 * std::cos(t), s.r1 * std::sin(t)};
                    EXPECT_NEAR(flow.stream_function(p), 0.0, 1e-12 * scale);
                    const Vec2 u = flow.velocity(p);
                    EXPECT_NEAR(u.x, 0.0, 1e-12 * kSpeed);
                    EXPECT_NEAR(u.y, 0.0, 1e-12 * kSpeed);
                    const Vec2 ue = flow.velocity(EllipticPoint{rho0, t});
                    EXPECT_NEAR(norm(ue), 0.0, 1e-12 * kSpeed);
                }
                // ... and the fluid does move just off the surface.
                EXPECT_GT(norm(flow.velocity(EllipticPoint{rho0 + 0.05, 0.3})), 1e-4 * kSpeed);
            }
}

TEST(StokesFlow, OuterBoundaryCarriesTheUniformStream) {
    // Ψ = U y with U = −V on ρ1 (both forms: the table scaled by U R1), so Ψ matches the perfect
    // fluid's ψ → −V y. Mutants: U = +V, C without cosh ρ1/cosh ρ0, another table scale.
    for (Shape s : kEllipses)
        for (double rho1 : outer_rhos(rho0_of(s)))
            for (StokesForm form : kForms) {
                const StokesFlow flow = stokes(s, rho1, form);
                EXPECT_EQ(flow.far_velocity(), -kSpeed);
                for (int i = 0; i < 64; ++i) {
                    const EllipticPoint e{rho1, 2.0 * kPi * (i + 0.5) / 64.0 - kPi};
                    const Vec2 p = flow.frame().to_cartesian(e);
                    const double tol =
                        1e-12 * kSpeed * flow.frame().focal_length() * std::cosh(rho1);
                    EXPECT_NEAR(flow.stream_function(e), -kSpeed * p.y, tol)
                        << stokes_form_name(form) << " rho1 = " << rho1;
                    EXPECT_NEAR(flow.stream_function(p), -kSpeed * p.y, tol);
                }
            }
    // Same sign as the perfect fluid everywhere in between (above the axis ψ, Ψ < 0 for V > 0).
    const Shape s = kEllipses[0];
    const PerfectFluidFlow ideal = perfect(s, kSpeed);
    for (StokesForm form : kForms) {
        const StokesFlow flow = stokes(s, 2.0, form);
        for (double y : {7.6, 12.0, 18.0, 23.0}) {
            EXPECT_LT(flow.stream_function(Vec2{0.5, y}), 0.0);
            EXPECT_LT(ideal.stream_function(Vec2{0.5, y}), 0.0);
        }
    }
}

/// Interior test points of the paper geometry with ρ1 = 2.2 (stencils of 0.1 d stay inside),
/// off the x axis (where Ψ ∝ cos ϑ and all its even derivatives vanish by symmetry).
const std::vector<Vec2> kInterior = {{5.0, 3.0},   {-6.0, 4.0},  {2.0, 10.0},  {8.0, 8.0},
                                     {0.5, -14.0}, {10.0, -5.0}, {-3.0, -8.0}, {1.0, 9.0}};

TEST(StokesFlow, ExactFormIsBiharmonicTableFormIsNot) {
    // ΔΔΨ by the 13-point stencil, Richardson-extrapolated from h = 0.1 d and 0.05 d (the O(h²)
    // truncation, up to ~2e-3 |U|/R1³ at h = 0.05, cancels; what is left, O(h⁴) and rounding, is
    // <= 4e-5 |U|/R1³ at these points). Tolerance for the exact form 2e-4 |U|/R1³. The table's D
    // term gives 1.2e-2 … 3.4 |U|/R1³ at the same points (ERRATA: not biharmonic), asserted
    // > 5e-3, so the check can fail.
    const Shape s = kEllipses[0];
    const double scale = kSpeed / (s.r1 * s.r1 * s.r1);
    const StokesFlow exact = stokes(s, 2.2, StokesForm::exact);
    const StokesFlow table = stokes(s, 2.2, StokesForm::raynor_table);
    const auto psi_exact = [&](Vec2 p) { return exact.stream_function(p); };
    const auto psi_table = [&](Vec2 p) { return table.stream_function(p); };
    for (Vec2 p : kInterior) {
        ASSERT_LT(exact.frame().to_elliptic(p).rho, 2.2 - 0.05) << p.x << " " << p.y;
        EXPECT_NEAR(bilaplacian_richardson(psi_exact, p, 0.1), 0.0, 2e-4 * scale)
            << p.x << " " << p.y;
        EXPECT_GT(std::abs(bilaplacian_richardson(psi_table, p, 0.1)), 5e-3 * scale)
            << p.x << " " << p.y;
    }
}

TEST(StokesFlow, VorticityIsMinusLaplacianAndHarmonicOnlyForTheExactForm) {
    // ω = −ΔΨ (analytic) against the 5-point FD Laplacian of Ψ (h = 1e-3 d, tolerance
    // 1e-5 |U|/R1²; observed <= 8e-7), both forms. Then Δω = −ΔΔΨ by 5-point FD of the analytic
    // ω (h = 1e-3 d): < 1e-5 |U|/R1³ for the exact form (observed <= 6e-7), > 5e-3 |U|/R1³ for
    // the table form (observed >= 1.2e-2).
    // Mutants: a wrong g'' − g (e.g. the D term's h'' − h), a J² without the ½.
    const Shape s = kEllipses[0];
    const double h = 1e-3;
    for (StokesForm form : kForms) {
        const StokesFlow flow = stokes(s, 2.2, form);
        const auto psi = [&](Vec2 p) { return flow.stream_function(p); };
        const auto omega = [&](Vec2 p) { return flow.vorticity(p); };
        for (Vec2 p : kInterior) {
            EXPECT_NEAR(flow.vorticity(p), -laplacian_fd(psi, p, h), 1e-5 * kSpeed / (s.r1 * s.r1))
                << stokes_form_name(form) << " " << p.x << " " << p.y;
            const double lap_omega =
                std::abs(laplacian_fd(omega, p, h)) * s.r1 * s.r1 * s.r1 / kSpeed;
            if (form == StokesForm::exact)
                EXPECT_LT(lap_omega, 1e-5) << p.x << " " << p.y;
            else
                EXPECT_GT(lap_omega, 5e-3) << p.x << " " << p.y;
        }
    }
}

TEST(StokesFlow, VelocityIsTheCurlOfTheStreamFunction) {
    // Analytic chain-rule velocity against central differences of Ψ (h = 1e-5 d, error ~1e-9 U),
    // tolerance 1e-7 U, both forms, three geometries. Mutants: x_ϑ/y_ρ sign, J² wrong, v's sign.
    for (Shape s : kEllipses)
        for (StokesForm form : kForms) {
            const double rho1 = rho0_of(s) + 1.5;
            const StokesFlow flow = stokes(s, rho1, form);
            const auto psi = [&](Vec2 p) { return flow.stream_function(p); };
            for (int i = 0; i < 24; ++i)
                for (double frac : {0.1, 0.5, 0.9}) {
                    const EllipticPoint e{rho0_of(s) + frac * (rho1 - rho0_of(s)),
                                          2.0 * kPi * (i + 0.37) / 24.0 - kPi};
                    const Vec2 p = flow.frame().to_cartesian(e);
                    const Vec2 fd = curl_fd(psi, p, 1e-5);
                    const Vec2 u = flow.velocity(p);
                    EXPECT_NEAR(u.x, fd.x, 1e-7 * kSpeed) << stokes_form_name(form);
                    EXPECT_NEAR(u.y, fd.y, 1e-7 * kSpeed) << stokes_form_name(form);
                    const Vec2 ue = flow.velocity(e);
                    EXPECT_NEAR(ue.x, u.x, 1e-12 * kSpeed);
                    EXPECT_NEAR(ue.y, u.y, 1e-12 * kSpeed);
                }
        }
}

TEST(StokesFlow, MirrorSymmetries) {
    // Ψ even in x, odd in y, as ψ. Includes the negative y axis, where to_elliptic sits on the
    // acosh cut (ϑ = ±π): a wrong branch there would break the y mirror.
    const Shape s = kEllipses[0];
    for (StokesForm form : kForms) {
        const StokesFlow flow = stokes(s, 2.2, form);
        std::vector<Vec2> points = ring_points(s, {1.01, 1.5, 2.5});
        points.push_back({0.0, 10.0});
        points.push_back({0.0, 8.0});
        for (Vec2 p : points) {
            const double psi = flow.stream_function(p);
            const double tol = 1e-12 * kSpeed * s.r1;
            EXPECT_NEAR(flow.stream_function(Vec2{-p.x, p.y}), psi, tol) << p.x << " " << p.y;
            EXPECT_NEAR(flow.stream_function(Vec2{p.x, -p.y}), -psi, tol) << p.x << " " << p.y;
            EXPECT_NEAR(flow.velocity(Vec2{p.x, -p.y}).x, flow.velocity(p).x, 1e-12 * kSpeed);
            EXPECT_NEAR(flow.velocity(Vec2{-p.x, p.y}).y, -flow.velocity(p).y, 1e-12 * kSpeed);
        }
    }
}

/// The paper's Table KABCD transcribed literally (brackets "1 − ¼ …/den"), with A's sech ρ0
/// bracket led by `a_lead`: 1 as printed, ρ0 after ERRATA.
RaynorTableCoefficients literal_table(double r0, double r1, double a_lead) {
    using std::cosh, std::sinh, std::tanh;
    const double den = cosh(r1) * sinh(r1) - 2.0 / tanh(r1) + 3.0 * r1;
    const double bracket = 1.0 - 0.25 *
                                     (2.0 * cosh(r0) * sinh(r0) + 15.0 * r0 * tanh(r0) * tanh(r0) -
                                      3.0 * r0 - 15.0 * tanh(r0)) /
                                     den;
    RaynorTableCoefficients t;
    t.K = r1 - r0 -
          0.25 *
              ((cosh(r1) * cosh(r1) - cosh(r0) * cosh(r0)) + 6.0 * (r1 * r1 - r0 * r0) -
               15.0 * (r1 * tanh(r1) - r0 * tanh(r0))) /
              den -
          cosh(r0) * cosh(r0) * (tanh(r1) - tanh(r0)) * bracket;
    t.A =
        (sinh(r0) * bracket -
         (1.0 / cosh(r0)) *
             (a_lead - 0.25 * (cosh(r0) * cosh(r0) + 6.0 * r0 * r0 - 15.0 * r0 * tanh(r0)) / den)) /
        t.K;
    t.B = -cosh(r0) * bracket / t.K;
    t.C = 1.0 / (cosh(r0) * t.K);
    t.D = -0.25 / (cosh(r0) * t.K * den);
    return t;
}

/// g and g' of the table form for given coefficients.
StokesProfile table_g(const RaynorTableCoefficients& t, double r) {
    const double ch = std::cosh(r), sh = std::sinh(r);
    return {t.A * ch + t.B * sh + t.C * r * ch +
                t.D * (ch * ch * ch + 6.0 * r * r * ch - 15.0 * r * sh),
            t.A * sh + t.B * ch + t.C * (ch + r * sh) +
                t.D * (3.0 * ch * ch * sh + 12.0 * r * ch + 6.0 * r * r * sh - 15.0 * sh -
                       15.0 * r * ch),
            0.0};
}

TEST(StokesTable, CoefficientsMatchTheLiteralTableAndAReference) {
    // The library evaluates the table multiplied through by den (finite at den = 0); it must
    // equal the literal transcription with ERRATA's A, and reference values computed separately
    // (numpy, paper geometry ρ0 = ½ ln 3, ρ1 = 2). Mutant: any transcription slip in K … D.
    const double rho0 = 0.5 * std::log(3.0);
    const RaynorTableCoefficients lib = raynor_table_coefficients(rho0, 2.0);
    EXPECT_NEAR(lib.K, 0.6360667524349722, 1e-13);
    EXPECT_NEAR(lib.A, 0.21520390263775457, 1e-13);
    EXPECT_NEAR(lib.B, -1.9640207290132066, 1e-13);
    EXPECT_NEAR(lib.C, 1.3615322613061371, 1e-13);
    EXPECT_NEAR(lib.D, -0.019372606072597033, 1e-15);
    for (Shape s : kEllipses)
        for (double rho1 : outer_rhos(rho0_of(s))) {
            const RaynorTableCoefficients a = raynor_table_coefficients(rho0_of(s), rho1);
            const RaynorTableCoefficients b = literal_table(rho0_of(s), rho1, rho0_of(s));
            for (auto [x, y] :
                 {std::pair{a.K, b.K}, {a.A, b.A}, {a.B, b.B}, {a.C, b.C}, {a.D, b.D}})
                EXPECT_NEAR(x, y, 1e-11 * std::max(1.0, std::abs(y))) << rho1;
        }
}

TEST(StokesTable, SatisfiesNoSlipOuterStreamAndOuterZeroVorticity) {
    // What the corrected table actually satisfies (found numerically, asserted here):
    // g(ρ0) = g'(ρ0) = 0 (no slip), g(ρ1) = sech ρ0 cosh ρ1 (i.e. Ψ/(U R1) = y/R1 on ρ1, so the
    // scale U R1 gives Ψ = U y), g''(ρ1) − g(ρ1) = 0 (ω = 0 on ρ1). The exact form shares the
    // first three but has ω ≠ 0 on ρ1 — so the last check discriminates. Includes ρ1 on both
    // sides of the root of den (≈ 0.73018, reachable for ρ0 < 0.73).
    std::vector<std::pair<Shape, double>> cases;
    for (Shape s : kEllipses)
        for (double rho1 : outer_rhos(rho0_of(s))) cases.push_back({s, rho1});
    cases.push_back({kEllipses[0], 0.70});
    cases.push_back({kEllipses[0], 0.7301787745301673});
    cases.push_back({kEllipses[0], 0.76});
    for (auto [s, rho1] : cases) {
        const StokesFlow table = stokes(s, rho1, StokesForm::raynor_table);
        const StokesFlow exact = stokes(s, rho1, StokesForm::exact);
        const double rho0 = rho0_of(s);
        const double outer = std::cosh(rho1) / std::cosh(rho0);
        const StokesProfile g0 = table.profile(rho0), g1 = table.profile(rho1);
        EXPECT_NEAR(g0.g, 0.0, 1e-12 * outer) << rho1;
        EXPECT_NEAR(g0.dg, 0.0, 1e-12 * outer) << rho1;
        EXPECT_NEAR(g1.g, outer, 1e-12 * outer) << rho1;
        EXPECT_NEAR(g1.lg, 0.0, 1e-10 * outer) << rho1;
        EXPECT_NEAR(exact.profile(rho1).g, outer, 1e-12 * outer) << rho1;
        EXPECT_GT(std::abs(exact.profile(rho1).lg), 0.1 * outer) << rho1;
    }
}

TEST(StokesTable, PrintedAViolatesNoSlip) {
    // The proof of ERRATA's A: with the printed leading 1 in A's sech ρ0 bracket, Ψ(ρ0) =
    // −(1 − ρ0)/K cos ϑ ≠ 0 (paper geometry, ρ1 = 2: −0.71 vs g(ρ1) = 3.3) and ∂Ψ/∂ρ ≠ 0; with ρ0
    // it vanishes. (Both agree only in the accidental case ρ0 = 1.)
    const double rho0 = 0.5 * std::log(3.0);
    for (double rho1 : {1.5, 2.0, 3.0}) {
        const RaynorTableCoefficients printed = literal_table(rho0, rho1, 1.0);
        const RaynorTableCoefficients fixed = literal_table(rho0, rho1, rho0);
        const double outer = std::cosh(rho1) / std::cosh(rho0);
        EXPECT_GT(std::abs(table_g(printed, rho0).g), 0.01 * outer) << rho1;
        EXPECT_GT(std::abs(table_g(printed, rho0).dg), 0.01 * outer) << rho1;
        EXPECT_NEAR(table_g(printed, rho0).g, -(1.0 - rho0) / printed.K, 1e-12 * outer);
        EXPECT_NEAR(table_g(fixed, rho0).g, 0.0, 1e-13 * outer) << rho1;
        EXPECT_NEAR(table_g(fixed, rho0).dg, 0.0, 1e-13 * outer) << rho1;
    }
    const RaynorTableCoefficients at_one = literal_table(1.0, 2.0, 1.0);
    EXPECT_NEAR(table_g(at_one, 1.0).g, 0.0, 1e-13);
}

TEST(StokesTable, FiniteThroughTheRootOfDen) {
    // den = cosh ρ1 sinh ρ1 − 2 coth ρ1 + 3ρ1 = 0 at ρ1* ≈ 0.73018 (> ρ0 for the paper): K has a
    // pole there but A … D are continuous. Mutant: evaluating via K (NaN/∞ or lost digits).
    const double rho0 = 0.5 * std::log(3.0), root = 0.7301787745301673;
    const RaynorTableCoefficients below = raynor_table_coefficients(rho0, root - 1e-9);
    const RaynorTableCoefficients at = raynor_table_coefficients(rho0, root);
    const RaynorTableCoefficients above = raynor_table_coefficients(rho0, root + 1e-9);
    EXPECT_GT(std::abs(below.K), 1e6);
    EXPECT_LT(below.K * above.K, 0.0);
    for (auto [x, y, z] : {std::tuple{below.A, at.A, above.A},
                           {below.B, at.B, above.B},
                           {below.C, at.C, above.C},
                           {below.D, at.D, above.D}}) {
        EXPECT_TRUE(std::isfinite(y));
        EXPECT_NEAR(x, y, 1e-6 * std::max(1.0, std::abs(y)));
        EXPECT_NEAR(z, y, 1e-6 * std::max(1.0, std::abs(y)));
    }
}

TEST(StokesTable, ApproximatesTheExactFormWithinTwelvePercent) {
    // Documented size of the approximation (paper geometry, ρ1 = 2.2, front-back axis ϑ = 0):
    // the table's Ψ lies above the exact one inside the domain, by at most 8.5% of U y (asserted
    // in (5%, 12%)); both vanish on ρ0 and equal U y on ρ1.
    const Shape s = kEllipses[0];
    const StokesFlow exact = stokes(s, 2.2, StokesForm::exact);
    const StokesFlow table = stokes(s, 2.2, StokesForm::raynor_table);
    double worst = 0.0;
    for (double frac = 0.05; frac < 1.0; frac += 0.05) {
        const EllipticPoint e{rho0_of(s) + frac * (2.2 - rho0_of(s)), 0.0};
        const double uy = -kSpeed * exact.frame().to_cartesian(e).y;
        worst = std::max(
            worst, std::abs(table.stream_function(e) - exact.stream_function(e)) / std::abs(uy));
        EXPECT_GT(table.stream_function(e) / uy, exact.stream_function(e) / uy);
    }
    EXPECT_LT(worst, 0.12);
    EXPECT_GT(worst, 0.05);
}

TEST(StokesFlow, OuterRhoThroughHalfHeight) {
    // ρ1 = acosh(h/c): the confocal ellipse through (0, ±h), whose x half-axis is sqrt(h² − c²).
    const Shape s = kEllipses[0];
    const double h = 25.0;
    const double rho1 = outer_rho_through_height(s.r1, s.r2, h);
    const double focal = std::sqrt(s.r1 * s.r1 - s.r2 * s.r2);
    EXPECT_NEAR(rho1, std::acosh(h / focal), 1e-15);
    const StokesFlow flow = stokes(s, rho1, StokesForm::exact);
    EXPECT_NEAR(flow.frame().to_elliptic({0.0, h}).rho, rho1, 1e-14);
    EXPECT_NEAR(flow.frame().to_elliptic({0.0, -h}).rho, rho1, 1e-14);
    EXPECT_NEAR(flow.frame().to_elliptic({std::sqrt(h * h - focal * focal), 0.0}).rho, rho1, 1e-14);
    EXPECT_NEAR(flow.stream_function(Vec2{0.0, h}), -kSpeed * h, 1e-12 * kSpeed * h);
    EXPECT_THROW(outer_rho_through_height(s.r1, s.r2, s.r1), ConfigError);
    EXPECT_THROW(outer_rho_through_height(s.r1, s.r1, 20.0), ConfigError);
}

TEST(StokesFlow, OutsideTheDomainIsNaN) {
    // Inside the body and beyond ρ1 Ψ, u, v, ω are NaN; on both boundaries they are finite.
    const Shape s = kEllipses[0];
    for (StokesForm form : kForms) {
        const StokesFlow flow = stokes(s, 2.0, form);
        const double h = flow.frame().focal_length() * std::cosh(2.0);
        for (Vec2 p : {Vec2{0.0, 0.0}, Vec2{0.5 * s.r2, 0.5 * s.r1}, Vec2{0.0, 0.99999 * s.r1},
                       Vec2{0.0, 1.0001 * h}, Vec2{-40.0, 3.0},
                       Vec2{std::numeric_limits<double>::quiet_NaN(), 1.0}}) {
            EXPECT_TRUE(std::isnan(flow.stream_function(p))) << p.x << " " << p.y;
            EXPECT_TRUE(std::isnan(flow.velocity(p).x));
            EXPECT_TRUE(std::isnan(flow.velocity(p).y));
            EXPECT_TRUE(std::isnan(flow.vorticity(p)));
        }
        for (Vec2 p : {Vec2{0.0, s.r1}, Vec2{-s.r2, 0.0}, Vec2{0.0, -h}}) {
            EXPECT_TRUE(std::isfinite(flow.stream_function(p))) << p.x << " " << p.y;
            EXPECT_TRUE(std::isfinite(flow.vorticity(p)));
        }
        EXPECT_TRUE(std::isnan(flow.stream_function(EllipticPoint{2.0 + 1e-9, 0.0})));
        EXPECT_TRUE(std::isnan(
            flow.stream_function(EllipticPoint{flow.frame().surface_rho() - 1e-9, 0.0})));
    }
    EXPECT_EQ(stokes_form_name(StokesForm::exact), "exact");
    EXPECT_EQ(stokes_form_name(StokesForm::raynor_table), "raynor_table");
}

TEST(StokesFlow, RejectsBadParameters) {
    const auto rejects = [](StokesFlowParams p) {
        EXPECT_THROW(p.validate(), ConfigError);
        EXPECT_THROW(StokesFlow{p}, ConfigError);
    };
    const double rho0 = 0.5 * std::log(3.0);
    // outer_rho has no default
    rejects(StokesFlowParams{});
    rejects({7.5, 7.5, 2.0, 1.0, StokesForm::exact});  // circle: no elliptic frame
    rejects({7.5, 8.0, 2.0, 1.0, StokesForm::exact});
    rejects({7.5, 0.0, 2.0, 1.0, StokesForm::exact});
    rejects({7.5, 3.75, rho0, 1.0, StokesForm::exact});
    rejects({7.5, 3.75, rho0 + 0.5 * kMinOuterRhoGap, 1.0, StokesForm::raynor_table});
    rejects({7.5, 3.75, kMaxOuterRho + 1.0, 1.0, StokesForm::exact});
    rejects({7.5, 3.75, 2.0, std::numeric_limits<double>::quiet_NaN(), StokesForm::exact});
    rejects({7.5, 3.75, 2.0, 1.0, static_cast<StokesForm>(7)});
    EXPECT_NO_THROW(StokesFlow(
        StokesFlowParams{7.5, 3.75, rho0 + kMinOuterRhoGap, 1.0, StokesForm::raynor_table}));
    EXPECT_THROW(stokes_exact_coefficient(rho0, rho0), ConfigError);
    EXPECT_THROW(raynor_table_coefficients(0.0, 2.0), ConfigError);
    EXPECT_THROW(raynor_table_coefficients(rho0, std::numeric_limits<double>::infinity()),
                 ConfigError);
    try {
        StokesFlowParams{}.validate();
        FAIL() << "no throw";
    } catch (const ConfigError& e) {
        EXPECT_EQ(
            std::string(e.what()).rfind("stokes_flow.outer_rho = nan: must be in [rho0 + ", 0), 0u)
            << e.what();
    }
}

}  // namespace
}  // namespace graindrag::theory
