// SPDX-License-Identifier: MIT
// Elliptic coordinates around the intruder, x + iy = i c cosh(ρ + iϑ) (paper App. C), and the
// rotation of a stress into them (theory layer).
#pragma once

#include <cmath>
#include <complex>
#include <numbers>

#include "graindrag/core/require.hpp"
#include "graindrag/core/sym_tensor2.hpp"
#include "graindrag/core/vec2.hpp"

namespace graindrag::theory {

/// A point in elliptic coordinates: ρ >= 0 labels the confocal ellipses, ϑ ∈ (−π, π] the
/// hyperbolae. The intruder's surface is ρ = ρ0; the front (+x, the drag direction) is ϑ = −π/2,
/// i.e. ϑ' = ϑ + π/2 = 0 (the paper's ϑ').
struct EllipticPoint {
    double rho = 0.0;
    double theta = 0.0;
};

/// A stress in the elliptic frame (e_ρ, e_ϑ): σ_ρρ, σ_ρϑ, σ_ϑϑ.
struct EllipticStress {
    double rr = 0.0;
    double rt = 0.0;
    double tt = 0.0;
};

/// The elliptic coordinates of an intruder at the paper's production orientation θ = π/2: the
/// major half-axis R1 along y (across the pull), the minor R2 along x (the pull).
/// x = −c sinh ρ sin ϑ, y = c cosh ρ cos ϑ, with the focal length c = sqrt(R1² − R2²) (App. C),
/// so that ρ0 = atanh(R2/R1) = ½ ln((R1 + R2)/(R1 − R2)) is the surface (ρ0 = ½ ln 3 for the
/// paper's R1 = 2R2). Units: lengths in d.
class EllipticFrame {
public:
    /// Throws ConfigError unless 0 < semi_minor < semi_major (a circle has no elliptic frame).
    EllipticFrame(double semi_major, double semi_minor) : r1_(semi_major), r2_(semi_minor) {
        require(semi_minor > 0.0 && semi_minor < semi_major, "intruder.semi_minor", semi_minor,
                "the elliptic frame needs 0 < R2 < R1 (R1 = semi_major); a circle has none");
        c_ = std::sqrt((r1_ - r2_) * (r1_ + r2_));
        rho0_ = std::atanh(r2_ / r1_);
    }

    double semi_major() const { return r1_; }
    double semi_minor() const { return r2_; }
    /// c = sqrt(R1² − R2²) [d].
    double focal_length() const { return c_; }
    /// ρ0 = atanh(R2/R1), the intruder's surface.
    double surface_rho() const { return rho0_; }

    /// (x, y) of (ρ, ϑ): x = −c sinh ρ sin ϑ, y = c cosh ρ cos ϑ.
    Vec2 to_cartesian(EllipticPoint e) const {
        return {-c_ * std::sinh(e.rho) * std::sin(e.theta), c_ * std::cosh(e.rho) * std::cos(e.theta)};
    }

    /// (ρ, ϑ) of (x, y): ρ + iϑ = acosh(−i z/c) on the principal branch (ρ >= 0, ϑ ∈ (−π, π]).
    /// Exact inverse of to_cartesian for ρ > 0; on the focal segment (ρ = 0) ϑ and −ϑ coincide.
    EllipticPoint to_elliptic(Vec2 p) const {
        const std::complex<double> w = std::acosh(std::complex<double>(p.y, -p.x) / c_);
        // acosh's principal value has Re >= 0; a point on the cut (x = 0, |y| < c) can come back
        // with ϑ = −π instead of π: the same point.
        return {w.real(), w.imag() <= -std::numbers::pi ? std::numbers::pi : w.imag()};
    }

    /// J² = x_ρ² + x_ϑ² = ½ c² (cosh 2ρ − cos 2ϑ) (App. C), the conformal scale factor squared.
    double jacobian_squared(EllipticPoint e) const {
        return 0.5 * c_ * c_ * (std::cosh(2.0 * e.rho) - std::cos(2.0 * e.theta));
    }

    /// Unit vector e_ρ = (cos γ, sin γ) = (−c cosh ρ sin ϑ, c sinh ρ cos ϑ)/J (App. C, Eq. for γ);
    /// e_ϑ = ẑ × e_ρ = (−sin γ, cos γ).
    Vec2 rho_direction(EllipticPoint e) const {
        const Vec2 v{-std::cosh(e.rho) * std::sin(e.theta), std::sinh(e.rho) * std::cos(e.theta)};
        return (1.0 / std::sqrt(v.x * v.x + v.y * v.y)) * v;
    }

    /// σ_ρρ = e_ρ·σ·e_ρ, σ_ρϑ = e_ρ·σ·e_ϑ, σ_ϑϑ = e_ϑ·σ·e_ϑ (the inverse of App. C's
    /// σ_xx = σ_ρρ cos²γ + σ_ϑϑ sin²γ − 2σ_ρϑ sin γ cos γ, ...).
    EllipticStress to_elliptic(const SymTensor2& s, EllipticPoint e) const {
        const Vec2 er = rho_direction(e);
        const double c = er.x, sn = er.y;
        return {s.xx * c * c + 2.0 * s.xy * sn * c + s.yy * sn * sn,
                (s.yy - s.xx) * sn * c + s.xy * (c * c - sn * sn),
                s.xx * sn * sn - 2.0 * s.xy * sn * c + s.yy * c * c};
    }

    /// σ_xx, σ_xy, σ_yy of an elliptic stress (App. C, Eqs. sigma_xy_alphabeta).
    SymTensor2 to_cartesian(const EllipticStress& s, EllipticPoint e) const {
        const Vec2 er = rho_direction(e);
        const double c = er.x, sn = er.y;
        return {s.rr * c * c + s.tt * sn * sn - 2.0 * s.rt * sn * c,
                (s.rr - s.tt) * sn * c + s.rt * (c * c - sn * sn),
                s.rr * sn * sn + s.tt * c * c + 2.0 * s.rt * sn * c};
    }

private:
    double r1_;
    double r2_;
    double c_ = 0.0;
    double rho0_ = 0.0;
};

}  // namespace graindrag::theory
