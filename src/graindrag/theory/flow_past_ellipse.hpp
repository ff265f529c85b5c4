// SPDX-License-Identifier: MIT
// Theoretical stream functions around the elliptic intruder: perfect fluid (paper Sec. 3.3) and
// Stokes flow, exact and Raynor's table (App. B, ERRATA), for the streamline figure (theory layer).
#pragma once

#include <complex>
#include <limits>
#include <string_view>

#include "graindrag/core/vec2.hpp"
#include "graindrag/theory/elliptic_coordinates.hpp"

namespace graindrag::theory {

// Frame and signs shared by every flow here (paper Sec. 3.3): the intruder's frame, centre at the
// origin, minor half-axis R2 along x (the pull), major half-axis R1 along y. The intruder moves
// with speed V along +x, so the fluid comes at it with velocity −V x̂: ψ → −V y far away.
// Velocity (u, v) = (∂ψ/∂y, −∂ψ/∂x). Units: lengths in d, V in d/τ, ψ in d²/τ.
//
// Outside the fluid (inside the body; for Stokes flow also beyond the outer boundary ρ1) every
// per-point function returns quiet NaN (a NaN complex / NaN vector), never a number. Points within
// 1e-12 of a boundary (relative on x²/R2² + y²/R1², absolute on ρ: the rounding of points placed
// on it) count as fluid.

/// Parameters of the perfect (potential) fluid past the ellipse.
struct PerfectFluidParams {
    double semi_major = 7.5;   ///< R1, half-axis across the flow (y), R1 >= R2        [d]
    double semi_minor = 3.75;  ///< R2, half-axis along the flow (x), 0 < R2 <= R1     [d]
    double speed = 1.0;        ///< V, intruder speed; the far flow is −V x̂ (any finite) [d/τ]
    /// Throws ConfigError ("perfect_fluid.semi_minor = 9: must be in (0, semi_major = 7.5]").
    void validate() const;
};

/// Perfect fluid past the ellipse (paper Eqs. w_cylinder, mapping; ERRATA "Perfect fluid"):
/// the circle |ζ| = c, c = (R1 + R2)/2, is mapped by z = ζ − a²/ζ, a = sqrt(R1² − R2²)/2 (this
/// c is not the focal length), onto the ellipse; W = −V(ζ + c²/ζ), ψ = Im W, with the robust
/// inverse ζ = (z/2)(1 + sqrt(1 + 4a²/z²)) on the principal branch (cut on the focal segment,
/// inside the body). Equal to the paper's W = Vz/(R1−R2)(R2 − R1 sqrt(1 + (R1²−R2²)/z²)) for
/// R1 > R2; also valid for the circle R1 = R2 (a = 0, ζ = z).
class PerfectFluidFlow {
public:
    /// Validates the parameters (throws ConfigError).
    explicit PerfectFluidFlow(const PerfectFluidParams& params);

    const PerfectFluidParams& params() const { return params_; }
    /// c = (R1 + R2)/2, radius of the circle in the ζ plane [d].
    double circle_radius() const { return c_; }
    /// a = sqrt(R1² − R2²)/2, parameter of the map z = ζ − a²/ζ [d].
    double map_parameter() const { return a_; }

    /// True strictly inside the body: x²/R2² + y²/R1² < 1 − 1e-12. NaN input gives false.
    bool inside_body(Vec2 p) const;
    /// ζ(z) = (z/2)(1 + sqrt(1 + 4a²/z²)), |ζ| >= c in the fluid; NaN inside the body [d].
    std::complex<double> circle_plane(Vec2 p) const;
    /// Complex potential W = φ + iψ = −V(ζ + c²/ζ) [d²/τ]; NaN inside the body.
    std::complex<double> complex_potential(Vec2 p) const;
    /// ψ = Im W [d²/τ]: 0 on the surface, → −V y far away; NaN inside the body.
    double stream_function(Vec2 p) const;
    /// (u, v) = (Re W', −Im W'), W' = dW/dz = −V(ζ² − c²)/(ζ² + a²) [d/τ]; NaN inside the body.
    Vec2 velocity(Vec2 p) const;

private:
    PerfectFluidParams params_;
    double c_ = 0.0;
    double a_ = 0.0;
};

/// Which Stokes stream function a StokesFlow evaluates (say which one a figure shows).
enum class StokesForm {
    /// ERRATA's exact solution Ψ/(U R1) = C [(ρ−ρ0) cosh ρ − cosh ρ0 sinh(ρ−ρ0)] cos ϑ,
    /// C = (cosh ρ1/cosh ρ0)/[(ρ1−ρ0) cosh ρ1 − cosh ρ0 sinh(ρ1−ρ0)]: biharmonic, no slip at
    /// ρ0, Ψ = U y at ρ1 (three conditions for the three biharmonic g(ρ) cos ϑ: g = cosh, sinh,
    /// ρ cosh); it cannot also have ω = 0 on ρ1, and does not.
    exact,
    /// The paper's Table KABCD (after Raynor 2002) with ERRATA's corrections ("B sin ρ" read as
    /// B sinh ρ; A's sech ρ0 bracket led by ρ0, not 1). AN APPROXIMATION: the D term
    /// (cosh³ρ + 6ρ² cosh ρ − 15ρ sinh ρ) cos ϑ is not biharmonic (ERRATA). It satisfies, to
    /// rounding, no slip at ρ0, Ψ = U y at ρ1 (with the scale U R1, see StokesFlow) and ω = 0 at
    /// ρ1 (the vorticity condition that the paper puts at ρ0 belongs at ρ1, ERRATA).
    raynor_table,
};

/// "exact" or "raynor_table" (for file names and figure legends).
std::string_view stokes_form_name(StokesForm form);

/// Smallest accepted ρ1 − ρ0. The table's K·den ∝ (ρ1 − ρ0)³ cancels: its boundary conditions
/// hold to ~2e-6 (relative) at this gap, 4e-9 at 0.01, 7e-12 at 0.1, rounding beyond 1.
inline constexpr double kMinOuterRhoGap = 1e-3;
/// Largest accepted ρ1 (an outer ellipse of half-axis ~ c e^100/2, far beyond any box; keeps
/// cosh³ρ finite).
inline constexpr double kMaxOuterRho = 100.0;

/// Parameters of the Stokes flow between the intruder (ρ = ρ0) and an outer confocal ellipse
/// ρ = ρ1 (paper App. B). Needs a true ellipse, 0 < R2 < R1 (a circle has no elliptic frame).
struct StokesFlowParams {
    double semi_major = 7.5;   ///< R1, half-axis across the flow (y)                  [d]
    double semi_minor = 3.75;  ///< R2, half-axis along the flow (x), 0 < R2 < R1       [d]
    /// ρ1, the outer boundary, in [ρ0 + kMinOuterRhoGap, kMaxOuterRho]. No default: choose it,
    /// e.g. outer_rho_through_height(R1, R2, half the box height).
    double outer_rho = std::numeric_limits<double>::quiet_NaN();
    double speed = 1.0;  ///< V, intruder speed; U = −V (any finite)                    [d/τ]
    StokesForm form = StokesForm::exact;
    /// Throws ConfigError ("stokes_flow.outer_rho = 0.5: must be in [rho0 + 0.001, 100] ...").
    void validate() const;
};

/// The confocal ellipse ρ1 = acosh(h/c) through (0, ±h), c = sqrt(R1² − R2²) (App. C frame):
/// its half-axes are h along y and sqrt(h² − c²) along x. With h = half the box height it is the
/// largest confocal ellipse that fits between the walls. Throws ConfigError unless
/// 0 < R2 < R1 < h.
double outer_rho_through_height(double semi_major, double semi_minor, double half_height);

/// ERRATA's C = (cosh ρ1/cosh ρ0)/[(ρ1−ρ0) cosh ρ1 − cosh ρ0 sinh(ρ1−ρ0)] (dimensionless).
/// Throws ConfigError unless 0 < ρ0 and ρ0 + kMinOuterRhoGap <= ρ1 <= kMaxOuterRho.
double stokes_exact_coefficient(double rho0, double rho1);

/// The paper's Table KABCD with ERRATA's A (dimensionless; z scaled by the focal length).
/// den = cosh ρ1 sinh ρ1 − 2 coth ρ1 + 3ρ1 vanishes at ρ1 ≈ 0.73018; A..D are evaluated from
/// K·den and stay finite through it, while K = (K·den)/den itself is ±∞ there.
struct RaynorTableCoefficients {
    double K = 0.0;  ///< 𝒦
    double A = 0.0;  ///< 𝒜 (corrected: sech ρ0 bracket (ρ0 − ¼(cosh²ρ0 + 6ρ0² − 15ρ0 tanh ρ0)/den))
    double B = 0.0;  ///< ℬ
    double C = 0.0;  ///< 𝒞
    double D = 0.0;  ///< 𝒟
};

/// Coefficients of the corrected table; same parameter rule as stokes_exact_coefficient.
RaynorTableCoefficients raynor_table_coefficients(double rho0, double rho1);

/// The radial factor of Ψ = U R1 g(ρ) cos ϑ and what the velocity and vorticity need.
struct StokesProfile {
    double g = 0.0;   ///< g(ρ)
    double dg = 0.0;  ///< g'(ρ)
    double lg = 0.0;  ///< g''(ρ) − g(ρ): (∂ρ² + ∂ϑ²)(g cos ϑ) = lg cos ϑ
};

/// Stokes stream function around the intruder in the elliptic frame of App. C,
/// x = −c sinh ρ sin ϑ, y = c cosh ρ cos ϑ, c = sqrt(R1² − R2²), surface ρ0 = atanh(R2/R1):
/// Ψ = U R1 g(ρ) cos ϑ with U = −V, so that Ψ = U y = −V y on ρ1 matches the perfect fluid's
/// ψ → −V y. For StokesForm::exact, g = C f(ρ) (ERRATA). For StokesForm::raynor_table,
/// g = A cosh ρ + B sinh ρ + C ρ cosh ρ + D (cosh³ρ + 6ρ² cosh ρ − 15ρ sinh ρ), the
/// corrected table. Its boundary values, found numerically (they hold to 1e-56 in 60-digit
/// arithmetic for 200 random (ρ0, ρ1), so they are identities): g(ρ0) = g'(ρ0) = 0,
/// g(ρ1) = sech ρ0 cosh ρ1, i.e. g cos ϑ = y/R1 on ρ1, and g''(ρ1) = g(ρ1). So the table already
/// is Ψ/(U R1), the normalisation of the exact form: both use the scale U R1, no other factor,
/// and coincide on ρ1 (Ψ = U y there). At paper geometry (ρ1 = 2.2) the table's Ψ exceeds the
/// exact one by up to 8.5% of U y in between (the ratio Ψ/(U y) does not depend on ϑ).
/// Defined on ρ0 <= ρ <= ρ1 (1e-12 slack); NaN elsewhere. Velocity and vorticity are analytic
/// (chain rule through the conformal map, J² = ½ c² (cosh 2ρ − cos 2ϑ)).
class StokesFlow {
public:
    /// Validates the parameters (throws ConfigError).
    explicit StokesFlow(const StokesFlowParams& params);

    const StokesFlowParams& params() const { return params_; }
    const EllipticFrame& frame() const { return frame_; }
    /// U = −V, the velocity of the outer stream Ψ = U y [d/τ].
    double far_velocity() const { return -params_.speed; }
    /// ρ0 <= ρ <= ρ1 (within 1e-12); false for NaN.
    bool in_domain(EllipticPoint e) const;
    /// g, g', g'' − g at ρ (no domain check).
    StokesProfile profile(double rho) const;

    /// Ψ = U R1 g(ρ) cos ϑ [d²/τ]; NaN outside [ρ0, ρ1].
    double stream_function(EllipticPoint e) const;
    double stream_function(Vec2 p) const;
    /// (u, v) = (∂Ψ/∂y, −∂Ψ/∂x), Ψ_x = (Ψ_ρ x_ρ + Ψ_ϑ x_ϑ)/J², Ψ_y = (Ψ_ρ y_ρ + Ψ_ϑ y_ϑ)/J²
    /// [d/τ]; zero on ρ0 (no slip); NaN outside [ρ0, ρ1].
    Vec2 velocity(EllipticPoint e) const;
    Vec2 velocity(Vec2 p) const;
    /// ω = ∂v/∂x − ∂u/∂y = −ΔΨ = −U R1 (g'' − g) cos ϑ/J² [1/τ]; NaN outside [ρ0, ρ1].
    double vorticity(EllipticPoint e) const;
    double vorticity(Vec2 p) const;

private:
    StokesFlowParams params_;
    EllipticFrame frame_;
    double rho0_ = 0.0;
    double exact_c_ = 0.0;           // C of the exact form
    RaynorTableCoefficients table_;  // of the table form
};

}  // namespace graindrag::theory
