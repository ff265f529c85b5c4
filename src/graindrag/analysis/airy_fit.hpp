// SPDX-License-Identifier: MIT
// Fourier components of the surface stress and the fit of the ten Airy coefficients,
// M X = Σ_surf (paper Sec. 3.4, Eqs. Fourier_sigma and CX_Sigma, ERRATA "Airy stress function")
// (analysis layer).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "graindrag/core/sym_tensor2.hpp"
#include "graindrag/core/vec2.hpp"
#include "graindrag/theory/airy_ellipse.hpp"
#include "graindrag/theory/elliptic_coordinates.hpp"

namespace graindrag::analysis {

/// Conventions shared by every function below.
///  - Samples: K values at the equally spaced front angles ϑ'_k = 2π k / K, k = 0 … K−1
///    (ϑ' = ϑ + π/2, ϑ'_0 = 0 is the front, +x; ϑ' grows counter-clockwise), on one ellipse ρ
///    (the surface ρ0 by default).
///  - Fourier rule, the same for data and basis: for a 2π-periodic f(ϑ'),
///      f(ϑ') = a_0 + Σ_{n>=1} (a_n cos nϑ' + b_n sin nϑ'),
///      a_n, b_n = (1/π) ∫ f cos nϑ', sin nϑ' dϑ'  (n >= 1),  a_0 = (1/2π) ∫ f dϑ',  b_0 = 0,
///    i.e. a_0 is the mean (the paper's (1/π)∫ would make it twice the constant term, ERRATA);
///    integrals by the K-point trapezoid rule, exact for harmonics n + m < K.
///  - The projected quantity is J⁴/c² σ̃ (Eq. Fourier_sigma), J⁴/c² = c² (sinh²ρ + sin²ϑ)².
///  - Sign: whatever the input is in. The paper's σ̃ = σ/(F_drag/(π d)) is compressive-positive
///    (ERRATA); the fit is linear, so compressive-positive data give the coefficients of a
///    compressive-positive field with the usual Airy relations (σ_xx = χ_yy, …).
/// How the ten coefficients are determined from the surface data.
enum class AiryFitMethod {
    /// The paper's: the ten components Σ_surf exactly, X = M⁻¹ Σ_surf (Eq. CX_Sigma).
    paper,
    /// Least squares over the whole profiles: X minimises Σ_k Σ_{ρρ,ρϑ,ϑϑ} (σ̃_k − σ̃_fit,k)²
    /// at the K samples (the physical stress, not J⁴/c² σ̃), i.e. every harmonic the basis
    /// produces (up to n = 7) counts, not only the ten of Σ_surf. Not in the paper.
    least_squares,
};

struct AiryFitOptions {
    int max_harmonic = 10;      ///< n_max of the reported components, >= 3 (Fig. 7: n <= ~10)
    std::optional<double> rho;  ///< ellipse of the samples; unset: the surface ρ0 of the frame
    AiryFitMethod method = AiryFitMethod::paper;
};

/// One stress component of the elliptic frame.
enum class StressComponent : int { rr = 0, rt = 1, tt = 2 };

/// a_0 … a_{n_max} and b_0 … b_{n_max} (b_0 = 0) of one profile.
struct FourierComponents {
    std::vector<double> a;
    std::vector<double> b;
};

/// Components of J⁴/c² σ̃_ρρ, J⁴/c² σ̃_ρϑ, J⁴/c² σ̃_ϑϑ.
struct SurfaceFourierComponents {
    FourierComponents rr;
    FourierComponents rt;
    FourierComponents tt;
    const FourierComponents& operator[](StressComponent s) const;
};

/// One entry of Σ_surf: a_n (sine = false) or b_n (sine = true) of one stress component.
struct SurfaceComponent {
    StressComponent component = StressComponent::rr;
    bool sine = false;
    int n = 0;
};

/// Σ_surf = (a0ρρ, a1ρρ, a2ρρ, a3ρρ, b1ρϑ, b2ρϑ, b3ρϑ, a0ϑϑ, a1ϑϑ, a3ϑϑ) (Eq. CX_Sigma): the
/// rows of M.
inline constexpr std::array<SurfaceComponent, theory::kAiryTermCount> kSigmaSurfComponents{{
    {StressComponent::rr, false, 0},
    {StressComponent::rr, false, 1},
    {StressComponent::rr, false, 2},
    {StressComponent::rr, false, 3},
    {StressComponent::rt, true, 1},
    {StressComponent::rt, true, 2},
    {StressComponent::rt, true, 3},
    {StressComponent::tt, false, 0},
    {StressComponent::tt, false, 1},
    {StressComponent::tt, false, 3},
}};

/// M as M[row][column], rows in the order of kSigmaSurfComponents, columns in the order of X.
using AiryFitMatrix =
    std::array<std::array<double, theory::kAiryTermCount>, theory::kAiryTermCount>;

/// The front angles ϑ'_k = 2π k / K of the K samples.
std::vector<double> surface_sample_angles(int sample_count);

/// a_n, b_n (n = 0 … max_harmonic) of one profile sampled at ϑ'_k = 2πk/K with the rule above.
/// Throws ConfigError if max_harmonic < 0, K < 2 max_harmonic + 1 (not resolved) or a sample is
/// not finite.
FourierComponents fourier_components(std::span<const double> samples, int max_harmonic);

/// Components of J⁴/c² σ̃ from samples of σ̃_ρρ, σ̃_ρϑ, σ̃_ϑϑ at ϑ'_k on options.rho.
/// Throws ConfigError on the checks of fit_airy_stress.
SurfaceFourierComponents surface_fourier_components(const theory::EllipticFrame& frame,
                                                    std::span<const double> sigma_rr,
                                                    std::span<const double> sigma_rt,
                                                    std::span<const double> sigma_tt,
                                                    const AiryFitOptions& options = {});

/// The basis' J⁴/c² σ holds harmonics up to n = 7 (D3); K >= 15 resolves them without aliasing,
/// so that M, and the fit of a field of the basis, do not depend on K.
inline constexpr int kMinSurfaceSamples = 15;

/// M built numerically: column k holds the Σ_surf components of J⁴/c² σ of basis term k
/// (theory::airy_basis_scaled_stress) on the ellipse rho, projected with the K-point rule above
/// (no hand-copied table; J⁴/c² σ does not depend on c). Throws ConfigError unless rho > 0 and
/// K >= kMinSurfaceSamples.
AiryFitMatrix airy_fit_matrix(double rho, int sample_count);

/// Result of fit_airy_stress.
struct AiryFit {
    theory::EllipticFrame frame;              ///< the intruder's elliptic coordinates
    double rho = 0.0;                         ///< ellipse of the samples (ρ0 by default)
    int sample_count = 0;                     ///< K
    int max_harmonic = 0;                     ///< n_max of the component tables
    theory::AiryCoefficients coefficients{};  ///< X = (E, F, G, H, A2, B2, C1, C3, D1, D3)
    AiryFitMatrix matrix{};                   ///< M (rows Σ_surf, columns X)
    AiryFitMethod method = AiryFitMethod::paper;
    double condition_number = 0.0;  ///< 2-norm cond(M) = s_max/s_min (ERRATA: ≈ 100–200 at ρ0)
    /// least_squares only: 2-norm condition number of the 3K × 10 design matrix (0 for paper)
    double design_condition_number = 0.0;
    std::array<double, theory::kAiryTermCount> surface_vector{};  ///< Σ_surf of the data
    SurfaceFourierComponents measured{};  ///< components of the data, n <= n_max
    SurfaceFourierComponents fitted{};    ///< components of the fitted field, same rule
    SurfaceFourierComponents residual{};  ///< measured − fitted (≈ 0 on the Σ_surf entries)
    /// RMS and max |measured − fitted| over the components not in Σ_surf (a_n, b_n of all three
    /// stresses, n <= n_max, except the ten of Σ_surf and the identically zero b_0).
    double unused_residual_rms = 0.0;
    double unused_residual_max = 0.0;
    /// RMS of the measured unused components (the scale of unused_residual_rms).
    double unused_measured_rms = 0.0;
    /// RMS over the K samples and three components of J⁴/c² (σ̃ − σ̃_fit).
    double profile_residual_rms = 0.0;
    /// theory::airy_contour_force_x of X: 2πH/c, the net x-force across any ellipse; π d for a
    /// compressive-positive field that balances the drag.
    double contour_force_x = 0.0;
};

/// Fit X to samples of σ̃_ρρ, σ̃_ρϑ, σ̃_ϑϑ at ϑ'_k = 2πk/K on options.rho: Σ_surf from the data,
/// M from airy_fit_matrix with the same K nodes, X = M⁻¹ Σ_surf (Eigen, full-pivot LU); or,
/// with AiryFitMethod::least_squares, X from the profiles by least squares (Householder QR with
/// column pivoting). Every diagnostic (components, residuals, contour force) is filled in either way.
/// Throws ConfigError if the three sizes differ, K < max(kMinSurfaceSamples, 2 n_max + 1),
/// n_max < 3, a sample is not finite, or rho is not > 0.
AiryFit fit_airy_stress(const theory::EllipticFrame& frame, std::span<const double> sigma_rr,
                        std::span<const double> sigma_rt, std::span<const double> sigma_tt,
                        const AiryFitOptions& options = {});

/// The fitted stress Σ_k X_k σ_k at an elliptic point (same sign convention as the data).
theory::EllipticStress fitted_elliptic_stress(const AiryFit& fit, theory::EllipticPoint p);

/// The fitted stress at a Cartesian point; meaningful outside the intruder (Fig. 8 plots |σ_xy|).
SymTensor2 fitted_cartesian_stress(const AiryFit& fit, Vec2 point);

}  // namespace graindrag::analysis
