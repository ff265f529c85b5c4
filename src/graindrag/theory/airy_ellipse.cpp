// SPDX-License-Identifier: MIT
// Airy basis of the elliptic intruder: closed-form (ρ, ϑ) derivatives of the ten terms and their
// stress through the conformal-coordinate identities (theory layer).
#include "graindrag/theory/airy_ellipse.hpp"

#include <cmath>
#include <cstddef>
#include <numbers>

namespace graindrag::theory {
namespace {

/// A function of one variable with its first two derivatives.
struct Factor {
    double f = 0.0;
    double d1 = 0.0;
    double d2 = 0.0;
};

// Radial factors f(ρ).
Factor radial_exp(double a, double rho) {  // e^{aρ}
    const double e = std::exp(a * rho);
    return {e, a * e, a * a * e};
}
Factor radial_linear(double rho) { return {rho, 1.0, 0.0}; }  // ρ
Factor radial_cosh(double rho) {                              // cosh ρ
    return {std::cosh(rho), std::sinh(rho), std::cosh(rho)};
}
Factor radial_rho_sinh(double rho) {  // ρ sinh ρ
    const double s = std::sinh(rho), c = std::cosh(rho);
    return {rho * s, s + rho * c, 2.0 * c + rho * s};
}
Factor unit() { return {1.0, 0.0, 0.0}; }

// Angular factors g(ϑ).
Factor angular_cos(int n, double theta) {  // cos nϑ
    const double c = std::cos(n * theta), s = std::sin(n * theta);
    return {c, -n * s, -n * n * c};
}
Factor angular_sin(int n, double theta) {  // sin nϑ
    const double c = std::cos(n * theta), s = std::sin(n * theta);
    return {s, n * c, -n * n * s};
}
Factor angular_theta_cos(double theta) {  // ϑ cos ϑ
    const double c = std::cos(theta), s = std::sin(theta);
    return {theta * c, c - theta * s, -2.0 * s - theta * c};
}

/// Derivatives of f(ρ) g(ϑ).
AiryDerivatives product(const Factor& f, const Factor& g) {
    return {f.f * g.f, f.d1 * g.f, f.f * g.d1, f.d2 * g.f, f.d1 * g.d1, f.f * g.d2};
}

AiryDerivatives operator+(const AiryDerivatives& a, const AiryDerivatives& b) {
    return {a.chi + b.chi,
            a.chi_rho + b.chi_rho,
            a.chi_theta + b.chi_theta,
            a.chi_rho_rho + b.chi_rho_rho,
            a.chi_rho_theta + b.chi_rho_theta,
            a.chi_theta_theta + b.chi_theta_theta};
}

EllipticStress scaled(double s, const EllipticStress& a) { return {s * a.rr, s * a.rt, s * a.tt}; }

/// J²/c² = ½(cosh 2ρ − cos 2ϑ) = sinh²ρ + sin²ϑ (App. C), without the cancellation near the foci.
double jacobian_squared_over_c2(EllipticPoint p) {
    const double sr = std::sinh(p.rho), st = std::sin(p.theta);
    return sr * sr + st * st;
}

}  // namespace

std::string_view airy_term_name(AiryTerm term) {
    switch (term) {
        case AiryTerm::E:
            return "E";
        case AiryTerm::F:
            return "F";
        case AiryTerm::G:
            return "G";
        case AiryTerm::H:
            return "H";
        case AiryTerm::A2:
            return "A2";
        case AiryTerm::B2:
            return "B2";
        case AiryTerm::C1:
            return "C1";
        case AiryTerm::C3:
            return "C3";
        case AiryTerm::D1:
            return "D1";
        case AiryTerm::D3:
            return "D3";
    }
    return "?";
}

EllipticPoint point_at_front_angle(double rho, double theta_prime) {
    // ϑ = ϑ' − π/2 (paper Sec. 3.4), wrapped into (−π, π] like EllipticFrame::to_elliptic.
    const double two_pi = 2.0 * std::numbers::pi;
    double theta = std::remainder(theta_prime - 0.5 * std::numbers::pi, two_pi);  // [−π, π]
    if (theta <= -std::numbers::pi) theta += two_pi;
    return {rho, theta};
}

AiryDerivatives airy_basis_derivatives(AiryTerm term, EllipticPoint p) {
    const double r = p.rho, t = p.theta;
    // Eq. Psi_assumption, with ERRATA's completions of B2 and D3.
    switch (term) {
        case AiryTerm::E:
            return product(radial_linear(r), unit());
        case AiryTerm::F:
            return product(radial_exp(-2.0, r), unit()) + product(unit(), angular_cos(2, t));
        case AiryTerm::G:
            return product(radial_rho_sinh(r), angular_sin(1, t));
        case AiryTerm::H:
            return product(radial_cosh(r), angular_theta_cos(t));
        case AiryTerm::A2:
            return product(radial_exp(-2.0, r), angular_cos(2, t));
        case AiryTerm::B2:
            return product(radial_exp(-4.0, r), angular_cos(2, t)) +
                   product(radial_exp(-2.0, r), angular_cos(4, t));
        case AiryTerm::C1:
            return product(radial_cosh(r), angular_sin(1, t));
        case AiryTerm::C3:
            return product(radial_exp(-3.0, r), angular_sin(3, t));
        case AiryTerm::D1:
            return product(radial_exp(-3.0, r), angular_sin(1, t)) +
                   product(radial_exp(-1.0, r), angular_sin(3, t));
        case AiryTerm::D3:
            return product(radial_exp(-5.0, r), angular_sin(3, t)) +
                   product(radial_exp(-3.0, r), angular_sin(5, t));
    }
    return {};
}

double airy_basis_function(AiryTerm term, EllipticPoint p) {
    return airy_basis_derivatives(term, p).chi;
}

EllipticStress airy_scaled_stress(const AiryDerivatives& d, EllipticPoint p) {
    // ERRATA "Robust method": σ_ρρ + σ_ϑϑ = (χ_ρρ + χ_ϑϑ)/J²,
    // σ_ϑϑ − σ_ρρ + 2iσ_ρϑ = 4(χ_ww − χ_w coth w)/J², multiplied by J⁴/c² = (c²/4) h².
    const double h = 2.0 * jacobian_squared_over_c2(p);  // cosh 2ρ − cos 2ϑ
    const double s2r = std::sinh(2.0 * p.rho);
    const double s2t = std::sin(2.0 * p.theta);
    return {0.5 * (h * d.chi_theta_theta + s2r * d.chi_rho - s2t * d.chi_theta),
            0.5 * (-h * d.chi_rho_theta + s2t * d.chi_rho + s2r * d.chi_theta),
            0.5 * (h * d.chi_rho_rho - s2r * d.chi_rho + s2t * d.chi_theta)};
}

EllipticStress airy_basis_scaled_stress(AiryTerm term, EllipticPoint p) {
    return airy_scaled_stress(airy_basis_derivatives(term, p), p);
}

double scaled_stress_factor(const EllipticFrame& frame, EllipticPoint p) {
    const double c = frame.focal_length();
    const double j2_over_c2 = jacobian_squared_over_c2(p);
    return c * c * j2_over_c2 * j2_over_c2;
}

EllipticStress airy_basis_elliptic_stress(const EllipticFrame& frame, AiryTerm term,
                                          EllipticPoint p) {
    return scaled(1.0 / scaled_stress_factor(frame, p), airy_basis_scaled_stress(term, p));
}

SymTensor2 airy_basis_cartesian_stress(const EllipticFrame& frame, AiryTerm term, EllipticPoint p) {
    return frame.to_cartesian(airy_basis_elliptic_stress(frame, term, p), p);
}

EllipticStress airy_scaled_stress(const AiryCoefficients& x, EllipticPoint p) {
    AiryDerivatives sum;
    for (AiryTerm term : kAiryTerms) {
        const double xk = x[static_cast<std::size_t>(airy_term_index(term))];
        if (xk == 0.0) continue;
        const AiryDerivatives d = airy_basis_derivatives(term, p);
        sum =
            sum + AiryDerivatives{xk * d.chi,         xk * d.chi_rho,       xk * d.chi_theta,
                                  xk * d.chi_rho_rho, xk * d.chi_rho_theta, xk * d.chi_theta_theta};
    }
    return airy_scaled_stress(sum, p);
}

EllipticStress airy_elliptic_stress(const EllipticFrame& frame, const AiryCoefficients& x,
                                    EllipticPoint p) {
    return scaled(1.0 / scaled_stress_factor(frame, p), airy_scaled_stress(x, p));
}

SymTensor2 airy_cartesian_stress(const EllipticFrame& frame, const AiryCoefficients& x,
                                 EllipticPoint p) {
    return frame.to_cartesian(airy_elliptic_stress(frame, x, p), p);
}

SymTensor2 airy_cartesian_stress(const EllipticFrame& frame, const AiryCoefficients& x,
                                 Vec2 point) {
    return airy_cartesian_stress(frame, x, frame.to_elliptic(point));
}

double airy_contour_force_x(const EllipticFrame& frame, const AiryCoefficients& x) {
    // χ_H = H ϑ cosh ρ cos ϑ = H ϑ y / c: χ_y jumps by 2πH/c once around (ϑ grows
    // counter-clockwise); every other term has a single-valued gradient.
    return 2.0 * std::numbers::pi * x[static_cast<std::size_t>(airy_term_index(AiryTerm::H))] /
           frame.focal_length();
}

}  // namespace graindrag::theory
