// SPDX-License-Identifier: MIT
// Perfect-fluid and Stokes stream functions past the elliptic intruder, with analytic velocities.
#include "graindrag/theory/flow_past_ellipse.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "graindrag/core/require.hpp"

namespace graindrag::theory {
namespace {

using Complex = std::complex<double>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Slack of the fluid domain: relative on x²/R2² + y²/R1² (perfect fluid), absolute on ρ (Stokes),
/// so that points placed on a boundary and rounded a few ulp across it still count as fluid.
constexpr double kBoundarySlack = 1e-12;

/// δ cosh δ − sinh δ = Σ_{k>=1} 2k δ^{2k+1}/(2k+1)!, without the cancellation for small |δ|.
double delta_cosh_minus_sinh(double delta) {
    if (std::abs(delta) >= 0.5) return delta * std::cosh(delta) - std::sinh(delta);
    const double d2 = delta * delta;
    double term = delta * d2 / 3.0;  // k = 1: 2 δ³/3! = δ³/3
    double sum = 0.0;
    for (int k = 1; k < 40; ++k) {
        const double next = sum + term;
        if (next == sum) break;
        sum = next;
        term *= d2 / (2.0 * k * (2.0 * k + 3.0));  // ratio of the (k+1)-th to the k-th term
    }
    return sum;
}

/// f(ρ) = (ρ−ρ0) cosh ρ − cosh ρ0 sinh(ρ−ρ0) of ERRATA's exact solution, with δ = ρ − ρ0, in
/// the form cosh ρ0 (δ cosh δ − sinh δ) + δ sinh ρ0 sinh δ (both terms >= 0 for δ >= 0);
/// f' = sinh ρ0 sinh δ + δ sinh ρ; f'' − f = 2 sinh ρ.
StokesProfile exact_f(double rho0, double rho) {
    const double delta = rho - rho0;
    const double f =
        std::cosh(rho0) * delta_cosh_minus_sinh(delta) + delta * std::sinh(rho0) * std::sinh(delta);
    const double df = std::sinh(rho0) * std::sinh(delta) + delta * std::sinh(rho);
    return {f, df, 2.0 * std::sinh(rho)};
}

/// The table's ρ-parameter check (shared by the exact C).
void require_rhos(double rho0, double rho1, const char* who) {
    require(std::isfinite(rho0) && rho0 > 0.0, fmt::format("{}.rho0", who), rho0,
            "must be finite and > 0");
    require(
        rho1 >= rho0 + kMinOuterRhoGap && rho1 <= kMaxOuterRho, fmt::format("{}.rho1", who), rho1,
        fmt::format("must be in [rho0 + {}, {}] (rho0 = {})", kMinOuterRhoGap, kMaxOuterRho, rho0));
}

EllipticFrame make_frame(const StokesFlowParams& p) {
    p.validate();
    return EllipticFrame(p.semi_major, p.semi_minor);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Perfect fluid

void PerfectFluidParams::validate() const {
    const std::string k = "perfect_fluid.";
    require(std::isfinite(semi_major) && semi_major > 0.0, k + "semi_major", semi_major,
            "must be finite and > 0");
    require(std::isfinite(semi_minor) && semi_minor > 0.0 && semi_minor <= semi_major,
            k + "semi_minor", semi_minor,
            fmt::format("must be in (0, semi_major = {}]", semi_major));
    require(std::isfinite(speed), k + "speed", speed, "must be finite");
}

PerfectFluidFlow::PerfectFluidFlow(const PerfectFluidParams& params) : params_(params) {
    params_.validate();
    const double r1 = params_.semi_major, r2 = params_.semi_minor;
    c_ = 0.5 * (r1 + r2);                         // paper Sec. 3.3: c = (R1 + R2)/2
    a_ = 0.5 * std::sqrt((r1 - r2) * (r1 + r2));  // a = sqrt(R1² − R2²)/2
}

bool PerfectFluidFlow::inside_body(Vec2 p) const {
    const double sx = p.x / params_.semi_minor, sy = p.y / params_.semi_major;
    return sx * sx + sy * sy < 1.0 - kBoundarySlack;
}

std::complex<double> PerfectFluidFlow::circle_plane(Vec2 p) const {
    if (inside_body(p)) return {kNaN, kNaN};
    const Complex z(p.x, p.y);
    const Complex q = 2.0 * a_ / z;  // (2a/z)², principal sqrt: cut on the focal segment only
    return 0.5 * z * (1.0 + std::sqrt(1.0 + q * q));  // ERRATA robust inverse of z = ζ − a²/ζ
}

std::complex<double> PerfectFluidFlow::complex_potential(Vec2 p) const {
    const Complex zeta = circle_plane(p);
    return -params_.speed * (zeta + c_ * c_ / zeta);  // paper Eq. w_cylinder
}

double PerfectFluidFlow::stream_function(Vec2 p) const { return complex_potential(p).imag(); }

Vec2 PerfectFluidFlow::velocity(Vec2 p) const {
    const Complex zeta = circle_plane(p);
    const Complex z2 = zeta * zeta;
    // W' = dW/dζ / (dz/dζ) = −V (1 − c²/ζ²)/(1 + a²/ζ²) = u − iv
    const Complex dw = -params_.speed * (z2 - c_ * c_) / (z2 + a_ * a_);
    return {dw.real(), -dw.imag()};
}

// ---------------------------------------------------------------------------------------------
// Stokes flow

std::string_view stokes_form_name(StokesForm form) {
    switch (form) {
        case StokesForm::exact:
            return "exact";
        case StokesForm::raynor_table:
            return "raynor_table";
    }
    return "unknown";
}

void StokesFlowParams::validate() const {
    const std::string k = "stokes_flow.";
    require(std::isfinite(semi_major) && semi_major > 0.0, k + "semi_major", semi_major,
            "must be finite and > 0");
    require(std::isfinite(semi_minor) && semi_minor > 0.0 && semi_minor < semi_major,
            k + "semi_minor", semi_minor,
            fmt::format("must be in (0, semi_major = {}) (a circle has no elliptic frame)",
                        semi_major));
    const double rho0 = std::atanh(semi_minor / semi_major);
    require(outer_rho >= rho0 + kMinOuterRhoGap && outer_rho <= kMaxOuterRho, k + "outer_rho",
            outer_rho,
            fmt::format("must be in [rho0 + {}, {}] with rho0 = atanh(R2/R1) = {} (e.g. "
                        "outer_rho_through_height)",
                        kMinOuterRhoGap, kMaxOuterRho, rho0));
    require(std::isfinite(speed), k + "speed", speed, "must be finite");
    require(form == StokesForm::exact || form == StokesForm::raynor_table, k + "form",
            static_cast<int>(form), "must be exact (0) or raynor_table (1)");
}

double outer_rho_through_height(double semi_major, double semi_minor, double half_height) {
    const std::string k = "outer_rho_through_height.";
    require(std::isfinite(semi_major) && semi_major > 0.0, k + "semi_major", semi_major,
            "must be finite and > 0");
    require(semi_minor > 0.0 && semi_minor < semi_major, k + "semi_minor", semi_minor,
            fmt::format("must be in (0, semi_major = {})", semi_major));
    require(std::isfinite(half_height) && half_height > semi_major, k + "half_height", half_height,
            fmt::format("must be finite and > semi_major = {}", semi_major));
    const EllipticFrame frame(semi_major, semi_minor);
    return std::acosh(half_height / frame.focal_length());  // y = c cosh ρ1 at ϑ = 0
}

double stokes_exact_coefficient(double rho0, double rho1) {
    require_rhos(rho0, rho1, "stokes_exact_coefficient");
    // ERRATA: C = (cosh ρ1/cosh ρ0)/[(ρ1−ρ0) cosh ρ1 − cosh ρ0 sinh(ρ1−ρ0)]
    return std::cosh(rho1) / (std::cosh(rho0) * exact_f(rho0, rho1).g);
}

RaynorTableCoefficients raynor_table_coefficients(double rho0, double rho1) {
    require_rhos(rho0, rho1, "raynor_table_coefficients");
    const double ch0 = std::cosh(rho0), sh0 = std::sinh(rho0), th0 = std::tanh(rho0);
    const double ch1 = std::cosh(rho1), sh1 = std::sinh(rho1), th1 = std::tanh(rho1);
    // Table KABCD: the common denominator
    const double den = ch1 * sh1 - 2.0 / th1 + 3.0 * rho1;
    // numerator of the bracket shared by K, A, B:
    // 2 cosh ρ0 sinh ρ0 + 15ρ0 tanh²ρ0 − 3ρ0 − 15 tanh ρ0
    const double n0 = 2.0 * ch0 * sh0 + 15.0 * rho0 * th0 * th0 - 3.0 * rho0 - 15.0 * th0;
    // numerator of A's sech ρ0 bracket: cosh²ρ0 + 6ρ0² − 15ρ0 tanh ρ0
    const double q0 = ch0 * ch0 + 6.0 * rho0 * rho0 - 15.0 * rho0 * th0;
    // numerator of K's first bracket
    const double dq = (ch1 * ch1 - ch0 * ch0) + 6.0 * (rho1 * rho1 - rho0 * rho0) -
                      15.0 * (rho1 * th1 - rho0 * th0);
    // Everything multiplied by den, which removes the pole of K at den = 0 (ρ1 ≈ 0.73018).
    const double p0 = den - 0.25 * n0;  // den · [1 − ¼ n0/den]
    const double k_den = (rho1 - rho0) * den - 0.25 * dq - ch0 * ch0 * (th1 - th0) * p0;
    RaynorTableCoefficients t;
    t.K = k_den / den;
    // ERRATA: the sech ρ0 bracket is (ρ0 − ¼ q0/den), printed as (1 − ¼ q0/den)
    t.A = (sh0 * p0 - (rho0 * den - 0.25 * q0) / ch0) / k_den;
    t.B = -ch0 * p0 / k_den;
    t.C = den / (ch0 * k_den);
    t.D = -0.25 / (ch0 * k_den);
    return t;
}

StokesFlow::StokesFlow(const StokesFlowParams& params)
    : params_(params), frame_(make_frame(params)), rho0_(frame_.surface_rho()) {
    exact_c_ = stokes_exact_coefficient(rho0_, params_.outer_rho);
    table_ = raynor_table_coefficients(rho0_, params_.outer_rho);
}

bool StokesFlow::in_domain(EllipticPoint e) const {
    return e.rho >= rho0_ - kBoundarySlack && e.rho <= params_.outer_rho + kBoundarySlack &&
           std::isfinite(e.theta);
}

StokesProfile StokesFlow::profile(double rho) const {
    if (params_.form == StokesForm::exact) {
        const StokesProfile f = exact_f(rho0_, rho);
        return {exact_c_ * f.g, exact_c_ * f.dg, exact_c_ * f.lg};
    }
    // Table KABCD: g = A cosh ρ + B sinh ρ + C ρ cosh ρ + D h(ρ),
    // h = cosh³ρ + 6ρ² cosh ρ − 15ρ sinh ρ (not biharmonic: h'' − h ≠ const · sinh ρ)
    const RaynorTableCoefficients& t = table_;
    const double ch = std::cosh(rho), sh = std::sinh(rho);
    const double h = ch * ch * ch + 6.0 * rho * rho * ch - 15.0 * rho * sh;
    const double dh = 3.0 * ch * ch * sh + 6.0 * rho * rho * sh - 15.0 * sh - 3.0 * rho * ch;
    const double lh = 6.0 * ch * sh * sh + 2.0 * ch * ch * ch - 18.0 * ch + 24.0 * rho * sh;
    return {t.A * ch + t.B * sh + t.C * rho * ch + t.D * h,
            t.A * sh + t.B * ch + t.C * (ch + rho * sh) + t.D * dh, 2.0 * t.C * sh + t.D * lh};
}

double StokesFlow::stream_function(EllipticPoint e) const {
    if (!in_domain(e)) return kNaN;
    return far_velocity() * params_.semi_major * profile(e.rho).g * std::cos(e.theta);
}

double StokesFlow::stream_function(Vec2 p) const { return stream_function(frame_.to_elliptic(p)); }

Vec2 StokesFlow::velocity(EllipticPoint e) const {
    if (!in_domain(e)) return {kNaN, kNaN};
    const double scale = far_velocity() * params_.semi_major;  // U R1
    const StokesProfile g = profile(e.rho);
    const double cr = std::cosh(e.rho), sr = std::sinh(e.rho);
    const double ct = std::cos(e.theta), st = std::sin(e.theta);
    const double c = frame_.focal_length();
    const double psi_rho = scale * g.dg * ct;
    const double psi_theta = -scale * g.g * st;
    // x_ρ = −c cosh ρ sin ϑ = y_ϑ, x_ϑ = −c sinh ρ cos ϑ = −y_ρ (App. C; conformal map)
    const double x_rho = -c * cr * st, x_theta = -c * sr * ct;
    const double y_rho = -x_theta, y_theta = x_rho;
    const double j2 = frame_.jacobian_squared(e);
    const double psi_x = (psi_rho * x_rho + psi_theta * x_theta) / j2;
    const double psi_y = (psi_rho * y_rho + psi_theta * y_theta) / j2;
    return {psi_y, -psi_x};
}

Vec2 StokesFlow::velocity(Vec2 p) const { return velocity(frame_.to_elliptic(p)); }

double StokesFlow::vorticity(EllipticPoint e) const {
    if (!in_domain(e)) return kNaN;
    // ΔΨ = (Ψ_ρρ + Ψ_ϑϑ)/J² = U R1 (g'' − g) cos ϑ / J²
    return -far_velocity() * params_.semi_major * profile(e.rho).lg * std::cos(e.theta) /
           frame_.jacobian_squared(e);
}

double StokesFlow::vorticity(Vec2 p) const { return vorticity(frame_.to_elliptic(p)); }

}  // namespace graindrag::theory
