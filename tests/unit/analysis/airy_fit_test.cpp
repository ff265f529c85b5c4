// SPDX-License-Identifier: MIT
// Airy fit: Fourier rule, M vs the ERRATA-corrected Table components_M, cond(M), round trip,
// independence of K, unused-component residual, evaluation and input validation.
#include "graindrag/analysis/airy_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "graindrag/core/error.hpp"
#include "graindrag/theory/airy_ellipse.hpp"
#include "graindrag/theory/elliptic_coordinates.hpp"

namespace graindrag::analysis {
namespace {

using theory::AiryCoefficients;
using theory::AiryTerm;
using theory::EllipticPoint;
using theory::EllipticStress;

constexpr double kPi = std::numbers::pi;
const theory::EllipticFrame kPaperFrame(7.5, 3.75);

std::size_t idx(int i) { return static_cast<std::size_t>(i); }

/// Samples σ̃_ρρ, σ̃_ρϑ, σ̃_ϑϑ at ϑ'_k = 2πk/K on rho.
struct Samples {
    std::vector<double> rr, rt, tt;
};

/// Samples of the field Σ X_k σ_k, plus an optional extra J⁴/c²-scaled profile per component.
Samples sample_field(const AiryCoefficients& x, int k, double rho,
                     const std::function<EllipticStress(double)>& extra_scaled = {}) {
    Samples s;
    for (double tp : surface_sample_angles(k)) {
        const EllipticPoint p = theory::point_at_front_angle(rho, tp);
        EllipticStress v = theory::airy_elliptic_stress(kPaperFrame, x, p);
        if (extra_scaled) {
            const double w = 1.0 / theory::scaled_stress_factor(kPaperFrame, p);
            const EllipticStress e = extra_scaled(tp);
            v.rr += w * e.rr;
            v.rt += w * e.rt;
            v.tt += w * e.tt;
        }
        s.rr.push_back(v.rr);
        s.rt.push_back(v.rt);
        s.tt.push_back(v.tt);
    }
    return s;
}

AiryCoefficients random_coefficients(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    AiryCoefficients x{};
    for (double& v : x) v = u(rng);
    return x;
}

AiryFit fit(const Samples& s, const AiryFitOptions& options = {}) {
    return fit_airy_stress(kPaperFrame, s.rr, s.rt, s.tt, options);
}

TEST(AiryFit, SampleAnglesStartAtTheFront) {
    const std::vector<double> a = surface_sample_angles(8);
    ASSERT_EQ(a.size(), 8u);
    EXPECT_EQ(a[0], 0.0);
    EXPECT_NEAR(a[2], 0.5 * kPi, 1e-15);
    EXPECT_NEAR(a[7], 7.0 * kPi / 4.0, 1e-15);
}

TEST(AiryFit, FourierRuleHasMeanA0AndOneOverPiElsewhere) {
    // f = 1.5 + 2 cos ϑ' − 0.7 sin 3ϑ' + 0.25 cos 10ϑ': a_0 is the mean (not 2× it).
    for (int k : {21, 32, 63}) {
        std::vector<double> f;
        for (double tp : surface_sample_angles(k)) {
            f.push_back(1.5 + 2.0 * std::cos(tp) - 0.7 * std::sin(3.0 * tp) +
                        0.25 * std::cos(10.0 * tp));
        }
        const FourierComponents c = fourier_components(f, 10);
        ASSERT_EQ(c.a.size(), 11u);
        ASSERT_EQ(c.b.size(), 11u);
        for (int n = 0; n <= 10; ++n) {
            const double a = n == 0 ? 1.5 : n == 1 ? 2.0 : n == 10 ? 0.25 : 0.0;
            const double b = n == 3 ? -0.7 : 0.0;
            EXPECT_NEAR(c.a[idx(n)], a, 1e-14) << "K " << k << " n " << n;
            EXPECT_NEAR(c.b[idx(n)], b, 1e-14) << "K " << k << " n " << n;
        }
    }
}

TEST(AiryFit, SurfaceComponentsAreThoseOfJ4OverC2Sigma) {
    // σ̃ = g(ϑ') / (J⁴/c²) with J from EllipticFrame gives the components of g.
    const int k = 48;
    Samples s;
    const double rho = kPaperFrame.surface_rho();
    const double c2 = kPaperFrame.focal_length() * kPaperFrame.focal_length();
    for (double tp : surface_sample_angles(k)) {
        const double j2 = kPaperFrame.jacobian_squared(theory::point_at_front_angle(rho, tp));
        const double w = c2 / (j2 * j2);
        s.rr.push_back(w * (0.4 + std::cos(2.0 * tp)));
        s.rt.push_back(w * (-0.3 * std::sin(tp)));
        s.tt.push_back(w * (2.0 * std::cos(3.0 * tp) + 0.1 * std::sin(5.0 * tp)));
    }
    const SurfaceFourierComponents c = surface_fourier_components(kPaperFrame, s.rr, s.rt, s.tt);
    EXPECT_NEAR(c.rr.a[0], 0.4, 1e-13);
    EXPECT_NEAR(c.rr.a[2], 1.0, 1e-13);
    EXPECT_NEAR(c.rr.a[1], 0.0, 1e-13);
    EXPECT_NEAR(c.rt.b[1], -0.3, 1e-13);
    EXPECT_NEAR(c.rt.a[0], 0.0, 1e-13);
    EXPECT_NEAR(c.tt.a[3], 2.0, 1e-13);
    EXPECT_NEAR(c.tt.b[5], 0.1, 1e-13);
}

/// Table components_M (1-based indices as printed) with ERRATA's corrections (M_{6,2},
/// M_{8,2}, M_{5,9}) at ρ. Rows 1 and 8 are the constant terms, i.e. our mean a_0. The entries
/// of the completed B2 (column 6) and D3 (column 10) that the completion changes are marked;
/// their values were derived with sympy from the completed χ (confirmed in airy_ellipse_test).
double corrected_printed_m(int i, int j, double r) {
    using std::exp;
    const double e1 = exp(r), em1 = exp(-r), e2 = exp(2 * r), em2 = exp(-2 * r), e3 = exp(3 * r),
                 em3 = exp(-3 * r), em4 = exp(-4 * r), em5 = exp(-5 * r), em6 = exp(-6 * r),
                 em7 = exp(-7 * r);
    switch (100 * i + j) {
        case 101:
            return (e2 - em2) / 4;
        case 102:
            return (2 + em4) / 2;
        case 105:
            return 1.5 * em2;
        case 106:
            return 1.5 * em4;
        case 203:
            return (e1 + em1 - e3 - em3) / 8;
        case 204:
            return (5 * e1 + 5 * em1 + 2 * e3 + 2 * em3) / 8;
        case 207:
            return (e1 + em1) / 2;
        case 208:
            return -3 * em3;
        case 209:
            return -(4 * em1 - em3 + em5) / 2;
        case 210:
            return -3 * em5;
        case 302:
            return e2 + em2;
        case 305:
            return (3 + em4) / 2;
        case 306:
            return -3 * em2;  // completed B2 (printed 2e^{−2ρ})
        case 404:
            return (e1 + em1) / 8;
        case 408:
            return -(6 * em1 + 3 * em5) / 2;
        case 409:
            return -(5 * e1 + 4 * em3) / 2;
        case 410:
            return 4 * em3 - em7;  // completed D3 (printed −(7e^{−3ρ}+2e^{−7ρ})/2)
        case 503:
            return (3 * e1 - 3 * em1 - e3 + em3) / 8;
        case 504:
            return (3 * e1 - 3 * em1) / 8;
        case 507:
            return (e1 - em1) / 2;
        case 508:
            return -3 * em3;
        case 509:
            return -(3 * em3 - em5) / 2;  // ERRATA (printed −(3e^{−ρ} − e^{−5ρ})/2)
        case 510:
            return -5 * em5;
        case 601:
            return -0.5;
        case 602:
            return (e2 + em2) / 2;  // ERRATA (printed /8)
        case 605:
            return (3 + em4) / 2;
        case 606:
            return 1.5 * em6;  // completed B2 (printed (5e^{−2ρ}+3e^{−6ρ})/2)
        case 704:
            return -(e1 - em1) / 8;
        case 708:
            return -(6 * em1 + 3 * em5) / 2;
        case 709:
            return -1.5 * e1;
        case 710:
            return -3 * em7;  // completed D3 (printed −(9e^{−3ρ}+6e^{−7ρ})/2)
        case 801:
            return -(e2 - em2) / 4;
        case 802:
            return (2 + em4) / 2;  // ERRATA (printed with a minus sign)
        case 805:
            return -1.5 * em2;
        case 806:
            return -4.5 * em4;
        case 903:
            return -(5 * e1 + 5 * em1 + e3 + em3) / 8;
        case 904:
            return -(e1 + em1) / 8;
        case 907:
            return -(e1 + em1) / 2;
        case 908:
            return 3 * em3;
        case 909:
            return -(4 * em1 + 5 * em3 + 3 * em5) / 2;
        case 910:
            return 7 * em5;
        case 1003:
            return -(e1 + em1) / 4;
        case 1004:
            return (e1 + em1) / 8;
        case 1008:
            return (6 * em1 + 3 * em5) / 2;
        case 1009:
            return (e1 - 4 * em3) / 2;
        case 1010:
            return 4 * em3 + 5 * em7;  // completed D3 (printed (15e^{−3ρ}+10e^{−7ρ})/2)
        default:
            return 0.0;  // blank in the table
    }
}

TEST(AiryFit, MatrixMatchesCorrectedTable) {
    for (double rho : {kPaperFrame.surface_rho(), 0.8}) {
        const AiryFitMatrix m = airy_fit_matrix(rho, 64);
        for (int i = 1; i <= 10; ++i) {
            for (int j = 1; j <= 10; ++j) {
                EXPECT_NEAR(m[idx(i - 1)][idx(j - 1)], corrected_printed_m(i, j, rho), 1e-12)
                    << "M_{" << i << "," << j << "} rho " << rho;
            }
        }
    }
}

TEST(AiryFit, PrintedEntriesThatErrataCorrectsAreWrong) {
    const double r = kPaperFrame.surface_rho();
    const AiryFitMatrix m = airy_fit_matrix(r, 64);
    EXPECT_GT(std::abs(m[5][1] - (std::exp(2 * r) + std::exp(-2 * r)) / 8), 0.5);   // M_{6,2}
    EXPECT_GT(std::abs(m[7][1] + (2 + std::exp(-4 * r)) / 2), 1.0);                 // M_{8,2}
    EXPECT_GT(std::abs(m[4][8] + (3 * std::exp(-r) - std::exp(-5 * r)) / 2), 0.3);  // M_{5,9}
}

TEST(AiryFit, PaperOneOverPiA0IsTwiceRowsOneAndEight) {
    // ERRATA: with (1/π)∫ as printed, a_0 is twice the constant term that rows 1 and 8 list.
    const double r = kPaperFrame.surface_rho();
    const AiryFitMatrix m = airy_fit_matrix(r, 64);
    constexpr int kNodes = 64;
    for (AiryTerm term : theory::kAiryTerms) {
        double rr = 0.0, tt = 0.0;
        for (int k = 0; k < kNodes; ++k) {
            const EllipticStress s = theory::airy_basis_scaled_stress(
                term, theory::point_at_front_angle(r, 2.0 * kPi * k / kNodes));
            rr += s.rr * (2.0 * kPi / kNodes) / kPi;  // (1/π)∫ dϑ'
            tt += s.tt * (2.0 * kPi / kNodes) / kPi;
        }
        const auto j = idx(theory::airy_term_index(term));
        EXPECT_NEAR(rr, 2.0 * m[0][j], 1e-12) << theory::airy_term_name(term);
        EXPECT_NEAR(tt, 2.0 * m[7][j], 1e-12) << theory::airy_term_name(term);
    }
}

TEST(AiryFit, MatrixDoesNotDependOnK) {
    const double r = kPaperFrame.surface_rho();
    const AiryFitMatrix ref = airy_fit_matrix(r, 256);
    for (int k : {15, 16, 21, 37}) {
        const AiryFitMatrix m = airy_fit_matrix(r, k);
        for (int i = 0; i < 10; ++i) {
            for (int j = 0; j < 10; ++j)
                EXPECT_NEAR(m[idx(i)][idx(j)], ref[idx(i)][idx(j)], 1e-13) << k;
        }
    }
    // Below K = 15 the basis harmonic n = 7 (D3) aliases onto the n = 3 rows.
    EXPECT_THROW(airy_fit_matrix(r, 14), ConfigError);
}

TEST(AiryFit, ConditionNumberAtTheSurface) {
    // ERRATA: cond ≈ 100–200 at ρ0. Measured 2-norm condition number 165.87 (independent of K).
    for (int k : {21, 64, 200}) {
        const AiryFit f = fit(sample_field(random_coefficients(1), k, kPaperFrame.surface_rho()));
        EXPECT_GE(f.condition_number, 100.0);
        EXPECT_LE(f.condition_number, 200.0);
        EXPECT_NEAR(f.condition_number, 165.87, 0.01) << k;
    }
}

TEST(AiryFit, RoundTripRecoversCoefficients) {
    for (std::uint64_t seed : {7u, 8u, 9u}) {
        const AiryCoefficients x = random_coefficients(seed);
        const AiryFit f = fit(sample_field(x, 64, kPaperFrame.surface_rho()));
        for (int i = 0; i < 10; ++i) EXPECT_NEAR(f.coefficients[idx(i)], x[idx(i)], 1e-9) << i;
        EXPECT_LT(f.unused_residual_max, 1e-12);
        EXPECT_LT(f.profile_residual_rms, 1e-12);
        EXPECT_GT(f.unused_measured_rms, 1e-2);  // the basis has n = 4 … 7 content to reproduce
        EXPECT_EQ(f.sample_count, 64);
        EXPECT_EQ(f.max_harmonic, 10);
        EXPECT_DOUBLE_EQ(f.rho, kPaperFrame.surface_rho());
        for (int i = 0; i < 10; ++i) {
            const SurfaceComponent& id = kSigmaSurfComponents[idx(i)];
            const FourierComponents& c = f.measured[id.component];
            EXPECT_DOUBLE_EQ(f.surface_vector[idx(i)], id.sine ? c.b[idx(id.n)] : c.a[idx(id.n)]);
        }
    }
}

TEST(AiryFit, RoundTripOnAnotherEllipse) {
    const AiryCoefficients x = random_coefficients(11);
    AiryFitOptions options;
    options.rho = 1.1;
    const AiryFit f = fit(sample_field(x, 40, 1.1), options);
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(f.coefficients[idx(i)], x[idx(i)], 1e-9) << i;
    // Fitting the same samples as if they lay on ρ0 gives other coefficients.
    const AiryFit wrong = fit(sample_field(x, 40, 1.1));
    double diff = 0.0;
    for (int i = 0; i < 10; ++i)
        diff = std::max(diff, std::abs(wrong.coefficients[idx(i)] - x[idx(i)]));
    EXPECT_GT(diff, 0.1);
}

TEST(AiryFit, FitIsInsensitiveToTheNumberOfSamples) {
    // Model field plus a harmonic beyond the fit (n = 9 in J⁴/c² σ̃_ρρ, n = 8 in σ̃_ρϑ): X is
    // the same for every K that resolves them.
    const AiryCoefficients x = random_coefficients(3);
    const auto extra = [](double tp) {
        return EllipticStress{0.3 * std::cos(9.0 * tp), 0.2 * std::sin(8.0 * tp), 0.0};
    };
    const AiryFit ref = fit(sample_field(x, 512, kPaperFrame.surface_rho(), extra));
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(ref.coefficients[idx(i)], x[idx(i)], 1e-9);
    EXPECT_NEAR(ref.residual.rr.a[9], 0.3, 1e-12);
    EXPECT_NEAR(ref.residual.rt.b[8], 0.2, 1e-12);
    EXPECT_NEAR(ref.unused_residual_max, 0.3, 1e-12);
    for (int k : {21, 24, 33, 100, 257}) {
        const AiryFit f = fit(sample_field(x, k, kPaperFrame.surface_rho(), extra));
        for (int i = 0; i < 10; ++i) {
            EXPECT_NEAR(f.coefficients[idx(i)], ref.coefficients[idx(i)], 1e-11) << "K " << k;
        }
        EXPECT_NEAR(f.residual.rr.a[9], 0.3, 1e-12) << "K " << k;
    }
}

TEST(AiryFit, ComponentsOutsideSigmaSurfOnlyEnterTheResidual) {
    const AiryCoefficients x = random_coefficients(5);
    const double r = kPaperFrame.surface_rho();
    // a_2 of σ̃_ϑϑ is not in Σ_surf: X unchanged, the residual shows it.
    const AiryFit f = fit(sample_field(x, 64, r, [](double tp) {
        return EllipticStress{0.0, 0.0, 0.05 * std::cos(2.0 * tp)};
    }));
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(f.coefficients[idx(i)], x[idx(i)], 1e-9);
    EXPECT_NEAR(f.residual.tt.a[2], 0.05, 1e-12);
    EXPECT_NEAR(f.unused_residual_max, 0.05, 1e-12);
    EXPECT_GT(f.profile_residual_rms, 0.01);
    // a_2 of σ̃_ρρ is in Σ_surf: X moves by M⁻¹ e_3 δ, and the fitted a_2 follows the data.
    const AiryFit g = fit(sample_field(x, 64, r, [](double tp) {
        return EllipticStress{0.05 * std::cos(2.0 * tp), 0.0, 0.0};
    }));
    double moved = 0.0;
    for (int i = 0; i < 10; ++i)
        moved = std::max(moved, std::abs(g.coefficients[idx(i)] - x[idx(i)]));
    EXPECT_GT(moved, 1e-3);
    EXPECT_NEAR(g.fitted.rr.a[2], g.measured.rr.a[2], 1e-12);
    for (int i = 0; i < 10; ++i) {
        double mx = 0.0;
        for (int j = 0; j < 10; ++j)
            mx += g.matrix[idx(i)][idx(j)] * (g.coefficients[idx(j)] - x[idx(j)]);
        EXPECT_NEAR(mx, i == 2 ? 0.05 : 0.0, 1e-12) << i;
    }
}

TEST(AiryFit, FittedStressEvaluatesTheField) {
    const AiryCoefficients x = random_coefficients(21);
    const AiryFit f = fit(sample_field(x, 64, kPaperFrame.surface_rho()));
    for (Vec2 p : {Vec2{6.0, 0.0}, Vec2{-4.0, 9.0}, Vec2{2.0, -12.0}, Vec2{20.0, 15.0}}) {
        const SymTensor2 a = fitted_cartesian_stress(f, p);
        const SymTensor2 b = theory::airy_cartesian_stress(kPaperFrame, x, p);
        const double tol = 1e-9 * (std::abs(b.xx) + std::abs(b.xy) + std::abs(b.yy));
        EXPECT_NEAR(a.xx, b.xx, tol);
        EXPECT_NEAR(a.xy, b.xy, tol);
        EXPECT_NEAR(a.yy, b.yy, tol);
    }
    // On the surface the fitted elliptic stress is the data itself.
    const Samples s = sample_field(x, 64, kPaperFrame.surface_rho());
    const std::vector<double> angles = surface_sample_angles(64);
    for (std::size_t k = 0; k < angles.size(); k += 7) {
        const EllipticStress e = fitted_elliptic_stress(
            f, theory::point_at_front_angle(kPaperFrame.surface_rho(), angles[k]));
        EXPECT_NEAR(e.rr, s.rr[k], 1e-10 * (1.0 + std::abs(s.rr[k])));
        EXPECT_NEAR(e.rt, s.rt[k], 1e-10 * (1.0 + std::abs(s.rt[k])));
        EXPECT_NEAR(e.tt, s.tt[k], 1e-10 * (1.0 + std::abs(s.tt[k])));
    }
}

TEST(AiryFit, ContourForceOfADragBalancingField) {
    // H = c d / 2 transmits π d across every ellipse (= F_drag in units of F_drag/(π d)).
    AiryCoefficients x = random_coefficients(4);
    x[idx(theory::airy_term_index(AiryTerm::H))] = 0.5 * kPaperFrame.focal_length();
    const AiryFit f = fit(sample_field(x, 64, kPaperFrame.surface_rho()));
    EXPECT_NEAR(f.contour_force_x, kPi, 1e-9);
}

TEST(AiryFit, RejectsBadInput) {
    const Samples s = sample_field(random_coefficients(2), 32, kPaperFrame.surface_rho());
    std::vector<double> short_rt(s.rt.begin(), s.rt.end() - 1);
    try {
        fit_airy_stress(kPaperFrame, s.rr, short_rt, s.tt);
        ADD_FAILURE() << "no exception for mismatched sizes";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("sigma_rt.size() = 31"), std::string::npos)
            << e.what();
    }
    std::vector<double> short_tt(s.tt.begin(), s.tt.end() - 2);
    EXPECT_THROW(fit_airy_stress(kPaperFrame, s.rr, s.rt, short_tt), ConfigError);
    EXPECT_THROW(surface_fourier_components(kPaperFrame, s.rr, short_rt, s.tt), ConfigError);
    // K = 20 < 2·10 + 1 for the default n_max = 10, fine with n_max = 9.
    const Samples s20 = sample_field(random_coefficients(2), 20, kPaperFrame.surface_rho());
    EXPECT_THROW(fit(s20), ConfigError);
    AiryFitOptions nine;
    nine.max_harmonic = 9;
    EXPECT_NO_THROW(fit(s20, nine));
    // K = 14 < 15 even for n_max = 3.
    AiryFitOptions three;
    three.max_harmonic = 3;
    EXPECT_THROW(fit(sample_field(random_coefficients(2), 14, kPaperFrame.surface_rho()), three),
                 ConfigError);
    EXPECT_NO_THROW(
        fit(sample_field(random_coefficients(2), 15, kPaperFrame.surface_rho()), three));
    AiryFitOptions two;
    two.max_harmonic = 2;
    EXPECT_THROW(fit(s, two), ConfigError);
    AiryFitOptions bad_rho;
    bad_rho.rho = -0.1;
    EXPECT_THROW(fit(s, bad_rho), ConfigError);
    Samples nan = s;
    nan.tt[5] = std::nan("");
    EXPECT_THROW(fit(nan), ConfigError);
    EXPECT_THROW(fourier_components(std::vector<double>(4, 1.0), 2), ConfigError);
    EXPECT_THROW(fourier_components(std::vector<double>(5, 1.0), -1), ConfigError);
    EXPECT_NO_THROW(fourier_components(std::vector<double>(5, 1.0), 2));
}

/// Σ_k Σ_components (σ̃_data − σ̃_fit)² of a fit at its samples (the physical stress).
double stress_misfit(const Samples& s, const AiryCoefficients& x, double rho) {
    const std::vector<double> angles = surface_sample_angles(static_cast<int>(s.rr.size()));
    double sum = 0.0;
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const EllipticStress v =
            theory::airy_elliptic_stress(kPaperFrame, x, theory::point_at_front_angle(rho, angles[i]));
        sum += (s.rr[i] - v.rr) * (s.rr[i] - v.rr) + (s.rt[i] - v.rt) * (s.rt[i] - v.rt) +
               (s.tt[i] - v.tt) * (s.tt[i] - v.tt);
    }
    return sum;
}

// The least-squares variant recovers a field of the basis exactly, like the paper's 10 × 10
// solve; on data with content outside the basis it has the smaller profile misfit, and its
// misfit is a minimum (every coordinate step of its X increases it).
TEST(AiryFit, LeastSquaresRecoversABasisFieldAndMinimisesTheMisfit) {
    AiryFitOptions ls;
    ls.method = AiryFitMethod::least_squares;
    const double rho0 = kPaperFrame.surface_rho();
    const AiryCoefficients x = random_coefficients(21);
    const AiryFit exact = fit(sample_field(x, 64, rho0), ls);
    EXPECT_EQ(exact.method, AiryFitMethod::least_squares);
    EXPECT_GT(exact.design_condition_number, 1.0);
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(exact.coefficients[idx(i)], x[idx(i)], 1e-9) << i;

    const auto extra = [](double tp) {
        return EllipticStress{0.8 * std::cos(4.0 * tp) + 0.5 * std::cos(6.0 * tp), 0.4 * std::sin(5.0 * tp),
                              0.6 * std::cos(2.0 * tp)};
    };
    const Samples data = sample_field(x, 128, rho0, extra);
    const AiryFit paper = fit(data);
    const AiryFit least = fit(data, ls);
    const double m_paper = stress_misfit(data, paper.coefficients, rho0);
    const double m_least = stress_misfit(data, least.coefficients, rho0);
    EXPECT_LT(m_least, m_paper);
    EXPECT_GT(m_least, 0.0);
    for (int i = 0; i < 10; ++i)
        for (double step : {-1e-4, 1e-4}) {
            AiryCoefficients moved = least.coefficients;
            moved[idx(i)] += step;
            EXPECT_GT(stress_misfit(data, moved, rho0), m_least) << "coefficient " << i << " step " << step;
        }
}

}  // namespace
}  // namespace graindrag::analysis
