// SPDX-License-Identifier: MIT
// Truncated Airy stress function around the elliptic intruder (paper Sec. 3.4, App. C,
// Eq. Psi_assumption with the ERRATA completions) and the stress of each of its ten terms
// (theory layer).
#pragma once

#include <array>
#include <string_view>

#include "graindrag/core/sym_tensor2.hpp"
#include "graindrag/core/vec2.hpp"
#include "graindrag/theory/elliptic_coordinates.hpp"

namespace graindrag::theory {

/// The ten coefficients of the truncated Airy function, in the paper's order of
/// X = (E, F, G, H, A2, B2, C1, C3, D1, D3) (Eq. CX_Sigma). Each names one basis function χ_k:
///   E  : ρ
///   F  : e^{−2ρ} + cos 2ϑ
///   G  : ρ sinh ρ sin ϑ
///   H  : ϑ cosh ρ cos ϑ                       (ϑ on the branch (−π, π]; the stress is single
///   valued) A2 : e^{−2ρ} cos 2ϑ B2 : e^{−4ρ} cos 2ϑ + e^{−2ρ} cos 4ϑ      (ERRATA completion: +
///   e^{−2ρ} cos 4ϑ) C1 : cosh ρ sin ϑ C3 : e^{−3ρ} sin 3ϑ D1 : e^{−3ρ} sin ϑ + e^{−ρ} sin 3ϑ D3 :
///   e^{−5ρ} sin 3ϑ + e^{−3ρ} sin 5ϑ      (ERRATA completion: + e^{−3ρ} sin 5ϑ)
/// Every χ_k is biharmonic. The paper's printed B2 (e^{−4ρ} cos 2ϑ alone) and D3 (e^{−5ρ} sin 3ϑ
/// alone) are not; their partners come from the paper's own general series (App. C,
/// B_{n−2} e^{2ρ} e^{−nρ} and D_{n−2} e^{2ρ} e^{−nρ} at n = 4, 5).
enum class AiryTerm : int { E = 0, F, G, H, A2, B2, C1, C3, D1, D3 };

/// Number of Airy coefficients (the size of X and of M).
inline constexpr int kAiryTermCount = 10;

/// All terms in the order of X.
inline constexpr std::array<AiryTerm, kAiryTermCount> kAiryTerms{
    AiryTerm::E,  AiryTerm::F,  AiryTerm::G,  AiryTerm::H,  AiryTerm::A2,
    AiryTerm::B2, AiryTerm::C1, AiryTerm::C3, AiryTerm::D1, AiryTerm::D3};

/// X = (E, F, G, H, A2, B2, C1, C3, D1, D3), indexed by airy_term_index.
using AiryCoefficients = std::array<double, kAiryTermCount>;

/// Position of a term in X (E → 0, …, D3 → 9).
constexpr int airy_term_index(AiryTerm term) { return static_cast<int>(term); }

/// The paper's name of a term: "E", "F", "G", "H", "A2", "B2", "C1", "C3", "D1", "D3".
std::string_view airy_term_name(AiryTerm term);

/// The elliptic point of the paper's angle ϑ' = ϑ + π/2 (ϑ' = 0 is the front, +x) on the
/// ellipse ρ: ϑ = ϑ' − π/2 wrapped into (−π, π].
EllipticPoint point_at_front_angle(double rho, double theta_prime);

/// χ and its partial derivatives in (ρ, ϑ) up to second order.
struct AiryDerivatives {
    double chi = 0.0;
    double chi_rho = 0.0;
    double chi_theta = 0.0;
    double chi_rho_rho = 0.0;
    double chi_rho_theta = 0.0;
    double chi_theta_theta = 0.0;
};

/// Closed-form χ_k(ρ, ϑ) and its derivatives (each χ_k is a sum of products f(ρ) g(ϑ)).
/// χ_k is dimensionless as a function of (ρ, ϑ); the coefficient X_k carries stress × length².
AiryDerivatives airy_basis_derivatives(AiryTerm term, EllipticPoint p);

/// χ_k(ρ, ϑ) alone.
double airy_basis_function(AiryTerm term, EllipticPoint p);

/// The c-independent scaled stress J⁴/c² σ (the quantity of Table sigma_elliptic) of any Airy
/// function, from its (ρ, ϑ) derivatives. With f(w) = i c cosh w, w = ρ + iϑ, the conformal
/// identities (ERRATA "Robust method")
///   σ_ρρ + σ_ϑϑ = (χ_ρρ + χ_ϑϑ)/J²,   σ_ϑϑ − σ_ρρ + 2iσ_ρϑ = 4(χ_ww − χ_w coth w)/J²,
/// χ_w = ½(χ_ρ − iχ_ϑ), coth w = (sinh 2ρ − i sin 2ϑ)/(cosh 2ρ − cos 2ϑ), J²/c² = ½(cosh 2ρ −
/// cos 2ϑ) = sinh²ρ + sin²ϑ =: h/2, give
///   J⁴/c² σ_ρρ = ½ (h χ_ϑϑ + sinh 2ρ χ_ρ − sin 2ϑ χ_ϑ),
///   J⁴/c² σ_ϑϑ = ½ (h χ_ρρ − sinh 2ρ χ_ρ + sin 2ϑ χ_ϑ),
///   J⁴/c² σ_ρϑ = ½ (−h χ_ρϑ + sin 2ϑ χ_ρ + sinh 2ρ χ_ϑ).
/// These are the usual Airy relations σ_xx = χ_yy, σ_yy = χ_xx, σ_xy = −χ_xy rotated into
/// (e_ρ, e_ϑ) (verified against finite differences of χ(x, y) in the tests).
EllipticStress airy_scaled_stress(const AiryDerivatives& d, EllipticPoint p);

/// J⁴/c² σ of basis term k in (e_ρ, e_ϑ) components.
EllipticStress airy_basis_scaled_stress(AiryTerm term, EllipticPoint p);

/// The factor J⁴/c² = c² (sinh²ρ + sin²ϑ)² [d²] that turns σ into the table's scaled stress.
double scaled_stress_factor(const EllipticFrame& frame, EllipticPoint p);

/// Stress σ_ρρ, σ_ρϑ, σ_ϑϑ of basis term k (unit coefficient) at p, in units of X_k / d².
/// Sign: the usual Airy relations (σ_xx = χ_yy, …); the stress carries whatever sign convention
/// the coefficients were fitted in (the paper's measured σ̃ is compressive-positive, ERRATA, so
/// coefficients fitted to it give compressive-positive stress). Defined for ρ > 0 away from the
/// foci; physically meaningful outside the intruder, ρ >= ρ0.
EllipticStress airy_basis_elliptic_stress(const EllipticFrame& frame, AiryTerm term,
                                          EllipticPoint p);

/// Stress σ_xx, σ_xy, σ_yy of basis term k at p (App. C, Eqs. sigma_xy_alphabeta).
SymTensor2 airy_basis_cartesian_stress(const EllipticFrame& frame, AiryTerm term, EllipticPoint p);

/// Σ_k X_k J⁴/c² σ_k at p.
EllipticStress airy_scaled_stress(const AiryCoefficients& x, EllipticPoint p);

/// Σ_k X_k σ_k at p in (e_ρ, e_ϑ) components.
EllipticStress airy_elliptic_stress(const EllipticFrame& frame, const AiryCoefficients& x,
                                    EllipticPoint p);

/// Σ_k X_k σ_k at p in Cartesian components.
SymTensor2 airy_cartesian_stress(const EllipticFrame& frame, const AiryCoefficients& x,
                                 EllipticPoint p);

/// Σ_k X_k σ_k at the Cartesian point (x, y) (converted with EllipticFrame::to_elliptic).
SymTensor2 airy_cartesian_stress(const EllipticFrame& frame, const AiryCoefficients& x, Vec2 point);

/// Net x-force ∮ (σ·n)_x ds transmitted across any ellipse ρ = const (n outward, contour
/// counter-clockwise) = jump of χ_y around it = 2π H / c; the net y-force is zero. Only the H
/// term (χ = H ϑ y / c) carries a net force. For compressive-positive σ̃ = σ/(F_drag/(π d)) a
/// field that balances the drag has 2πH/c = π d, i.e. H = c d / 2.
double airy_contour_force_x(const EllipticFrame& frame, const AiryCoefficients& x);

}  // namespace graindrag::theory
