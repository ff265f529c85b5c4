// SPDX-License-Identifier: MIT
// Surface Fourier components, the numerically projected matrix M and the Airy-coefficient solve.
#include "graindrag/analysis/airy_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>

#include "graindrag/core/error.hpp"
#include "graindrag/core/require.hpp"

namespace graindrag::analysis {
namespace {

constexpr int kFitHarmonics = 3;  ///< Σ_surf uses n <= 3 (paper Sec. 3.4)

using theory::AiryCoefficients;
using theory::AiryTerm;
using theory::EllipticPoint;
using theory::EllipticStress;
using theory::kAiryTermCount;

std::size_t as_index(int i) { return static_cast<std::size_t>(i); }

double rho_of(const theory::EllipticFrame& frame, const AiryFitOptions& options) {
    const double rho = options.rho.value_or(frame.surface_rho());
    require(std::isfinite(rho) && rho > 0.0, "airy_fit: rho", rho,
            "must be finite and > 0 (the samples' ellipse, ρ0 by default)");
    return rho;
}

void check_sample_count(int sample_count, int max_harmonic) {
    require(max_harmonic >= kFitHarmonics, "airy_fit: max_harmonic", max_harmonic,
            "must be >= 3 (Σ_surf uses n = 0 … 3)");
    require(sample_count >= std::max(kMinSurfaceSamples, 2 * max_harmonic + 1),
            "airy_fit: number of surface samples K", sample_count,
            "must be >= max(15, 2 max_harmonic + 1) (basis harmonics n <= 7 and the reported "
            "n <= max_harmonic must be resolved)");
}

/// Checks the three sample sets and returns K.
int check_samples(std::span<const double> rr, std::span<const double> rt,
                  std::span<const double> tt, int max_harmonic) {
    require(rt.size() == rr.size(), "airy_fit: sigma_rt.size()", rt.size(),
            "must equal sigma_rr.size() = " + std::to_string(rr.size()));
    require(tt.size() == rr.size(), "airy_fit: sigma_tt.size()", tt.size(),
            "must equal sigma_rr.size() = " + std::to_string(rr.size()));
    const int k = static_cast<int>(rr.size());
    check_sample_count(k, max_harmonic);
    for (std::span<const double> s : {rr, rt, tt}) {
        for (std::size_t i = 0; i < s.size(); ++i) {
            require(std::isfinite(s[i]), "airy_fit: stress sample " + std::to_string(i), s[i],
                    "must be finite");
        }
    }
    return k;
}

/// The trapezoid-rule projection of the header on given samples (no checks).
FourierComponents project(std::span<const double> samples, int max_harmonic) {
    const std::size_t k = samples.size();
    FourierComponents out{std::vector<double>(as_index(max_harmonic + 1), 0.0),
                          std::vector<double>(as_index(max_harmonic + 1), 0.0)};
    for (int n = 0; n <= max_harmonic; ++n) {
        double a = 0.0, b = 0.0;
        for (std::size_t i = 0; i < k; ++i) {
            // n i reduced mod K keeps the argument small and the nodes exact.
            const auto ni = static_cast<double>((static_cast<std::size_t>(n) * i) % k);
            const double phase = 2.0 * std::numbers::pi * ni / static_cast<double>(k);
            a += samples[i] * std::cos(phase);
            b += samples[i] * std::sin(phase);
        }
        // (1/π)∫ → 2/K for n >= 1; a_0 is the mean, 1/K (see header).
        const double weight = (n == 0 ? 1.0 : 2.0) / static_cast<double>(k);
        out.a[as_index(n)] = weight * a;
        out.b[as_index(n)] = n == 0 ? 0.0 : weight * b;
    }
    return out;
}

/// J⁴/c² σ̃ at the K nodes (three profiles).
struct ScaledProfiles {
    std::vector<double> rr, rt, tt;
};

ScaledProfiles scale_samples(const theory::EllipticFrame& frame, double rho,
                             std::span<const double> rr, std::span<const double> rt,
                             std::span<const double> tt) {
    const std::vector<double> angles = surface_sample_angles(static_cast<int>(rr.size()));
    ScaledProfiles out{std::vector<double>(rr.size()), std::vector<double>(rr.size()),
                       std::vector<double>(rr.size())};
    for (std::size_t i = 0; i < rr.size(); ++i) {
        const double w =
            theory::scaled_stress_factor(frame, theory::point_at_front_angle(rho, angles[i]));
        out.rr[i] = w * rr[i];
        out.rt[i] = w * rt[i];
        out.tt[i] = w * tt[i];
    }
    return out;
}

/// J⁴/c² σ of a field of the basis at the K nodes.
ScaledProfiles model_profiles(const AiryCoefficients& x, double rho, int sample_count) {
    const std::vector<double> angles = surface_sample_angles(sample_count);
    ScaledProfiles out{std::vector<double>(angles.size()), std::vector<double>(angles.size()),
                       std::vector<double>(angles.size())};
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const EllipticStress s =
            theory::airy_scaled_stress(x, theory::point_at_front_angle(rho, angles[i]));
        out.rr[i] = s.rr;
        out.rt[i] = s.rt;
        out.tt[i] = s.tt;
    }
    return out;
}

SurfaceFourierComponents project_all(const ScaledProfiles& p, int max_harmonic) {
    return {project(p.rr, max_harmonic), project(p.rt, max_harmonic), project(p.tt, max_harmonic)};
}

double component_of(const SurfaceFourierComponents& c, const SurfaceComponent& id) {
    const FourierComponents& f = c[id.component];
    return id.sine ? f.b[as_index(id.n)] : f.a[as_index(id.n)];
}

bool in_sigma_surf(StressComponent s, bool sine, int n) {
    return std::any_of(
        kSigmaSurfComponents.begin(), kSigmaSurfComponents.end(),
        [&](const SurfaceComponent& c) { return c.component == s && c.sine == sine && c.n == n; });
}

FourierComponents difference(const FourierComponents& a, const FourierComponents& b) {
    FourierComponents d = a;
    for (std::size_t i = 0; i < d.a.size(); ++i) {
        d.a[i] -= b.a[i];
        d.b[i] -= b.b[i];
    }
    return d;
}

}  // namespace

const FourierComponents& SurfaceFourierComponents::operator[](StressComponent s) const {
    switch (s) {
        case StressComponent::rr:
            return rr;
        case StressComponent::rt:
            return rt;
        case StressComponent::tt:
            return tt;
    }
    return rr;
}

std::vector<double> surface_sample_angles(int sample_count) {
    require(sample_count >= 1, "airy_fit: number of surface samples K", sample_count,
            "must be >= 1");
    std::vector<double> angles(as_index(sample_count));
    for (int k = 0; k < sample_count; ++k) {
        angles[as_index(k)] = 2.0 * std::numbers::pi * k / sample_count;  // ϑ'_k
    }
    return angles;
}

FourierComponents fourier_components(std::span<const double> samples, int max_harmonic) {
    require(max_harmonic >= 0, "fourier_components: max_harmonic", max_harmonic, "must be >= 0");
    require(samples.size() >= as_index(2 * max_harmonic + 1), "fourier_components: samples.size()",
            samples.size(),
            "must be >= 2 max_harmonic + 1 = " + std::to_string(2 * max_harmonic + 1));
    for (std::size_t i = 0; i < samples.size(); ++i) {
        require(std::isfinite(samples[i]), "fourier_components: sample " + std::to_string(i),
                samples[i], "must be finite");
    }
    return project(samples, max_harmonic);
}

SurfaceFourierComponents surface_fourier_components(const theory::EllipticFrame& frame,
                                                    std::span<const double> sigma_rr,
                                                    std::span<const double> sigma_rt,
                                                    std::span<const double> sigma_tt,
                                                    const AiryFitOptions& options) {
    const double rho = rho_of(frame, options);
    check_samples(sigma_rr, sigma_rt, sigma_tt, options.max_harmonic);
    return project_all(scale_samples(frame, rho, sigma_rr, sigma_rt, sigma_tt),
                       options.max_harmonic);
}

AiryFitMatrix airy_fit_matrix(double rho, int sample_count) {
    require(std::isfinite(rho) && rho > 0.0, "airy_fit_matrix: rho", rho, "must be finite and > 0");
    require(sample_count >= kMinSurfaceSamples, "airy_fit_matrix: number of surface samples K",
            sample_count, "must be >= 15 (basis harmonics n <= 7 resolved)");
    AiryFitMatrix m{};
    for (AiryTerm term : theory::kAiryTerms) {
        AiryCoefficients unit{};
        const auto col = as_index(theory::airy_term_index(term));
        unit[col] = 1.0;
        const SurfaceFourierComponents c =
            project_all(model_profiles(unit, rho, sample_count), kFitHarmonics);
        for (std::size_t row = 0; row < kSigmaSurfComponents.size(); ++row) {
            m[row][col] = component_of(c, kSigmaSurfComponents[row]);
        }
    }
    return m;
}

AiryFit fit_airy_stress(const theory::EllipticFrame& frame, std::span<const double> sigma_rr,
                        std::span<const double> sigma_rt, std::span<const double> sigma_tt,
                        const AiryFitOptions& options) {
    const double rho = rho_of(frame, options);
    const int k = check_samples(sigma_rr, sigma_rt, sigma_tt, options.max_harmonic);
    const int n_max = options.max_harmonic;

    AiryFit fit{.frame = frame};
    fit.rho = rho;
    fit.sample_count = k;
    fit.max_harmonic = n_max;
    const ScaledProfiles data = scale_samples(frame, rho, sigma_rr, sigma_rt, sigma_tt);
    fit.measured = project_all(data, n_max);
    fit.matrix = airy_fit_matrix(rho, k);

    Eigen::Matrix<double, kAiryTermCount, kAiryTermCount> m;
    Eigen::Matrix<double, kAiryTermCount, 1> sigma_surf;
    for (int row = 0; row < kAiryTermCount; ++row) {
        sigma_surf(row) = component_of(fit.measured, kSigmaSurfComponents[as_index(row)]);
        fit.surface_vector[as_index(row)] = sigma_surf(row);
        for (int col = 0; col < kAiryTermCount; ++col)
            m(row, col) = fit.matrix[as_index(row)][as_index(col)];
    }
    const Eigen::JacobiSVD<Eigen::Matrix<double, kAiryTermCount, kAiryTermCount>> svd(m);
    const auto& s = svd.singularValues();
    fit.condition_number = s(0) / s(kAiryTermCount - 1);
    require(std::isfinite(fit.condition_number) && fit.condition_number < 1e12, "airy_fit: cond(M)",
            fit.condition_number,
            "M is singular at this rho; choose the surface ρ0 or another ellipse");
    fit.method = options.method;
    if (options.method == AiryFitMethod::paper) {
        const Eigen::Matrix<double, kAiryTermCount, 1> x = m.fullPivLu().solve(sigma_surf);
        for (int i = 0; i < kAiryTermCount; ++i) fit.coefficients[as_index(i)] = x(i);
    } else {
        // Design matrix: row (component c, sample k) holds σ of each basis term there, i.e.
        // J⁴/c² σ of the term divided by J⁴/c² at the sample.
        const std::vector<double> angles = surface_sample_angles(k);
        const auto rows = static_cast<Eigen::Index>(3 * angles.size());
        Eigen::MatrixXd a(rows, kAiryTermCount);
        Eigen::VectorXd b(rows);
        for (std::size_t i = 0; i < angles.size(); ++i) {
            const theory::EllipticPoint p = theory::point_at_front_angle(rho, angles[i]);
            const double inv_scale = 1.0 / theory::scaled_stress_factor(frame, p);
            const auto r = static_cast<Eigen::Index>(3 * i);
            b(r) = sigma_rr[i];
            b(r + 1) = sigma_rt[i];
            b(r + 2) = sigma_tt[i];
            for (AiryTerm term : theory::kAiryTerms) {
                const EllipticStress e = theory::airy_basis_scaled_stress(term, p);
                const int col = theory::airy_term_index(term);
                a(r, col) = inv_scale * e.rr;
                a(r + 1, col) = inv_scale * e.rt;
                a(r + 2, col) = inv_scale * e.tt;
            }
        }
        const Eigen::JacobiSVD<Eigen::MatrixXd> design(a);
        const auto& sv = design.singularValues();
        fit.design_condition_number = sv(0) / sv(kAiryTermCount - 1);
        require(std::isfinite(fit.design_condition_number) && fit.design_condition_number < 1e12,
                "airy_fit: cond(design)", fit.design_condition_number,
                "the least-squares problem is singular at this rho");
        const Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
        for (int i = 0; i < kAiryTermCount; ++i) fit.coefficients[as_index(i)] = x(i);
    }

    const ScaledProfiles model = model_profiles(fit.coefficients, rho, k);
    fit.fitted = project_all(model, n_max);
    fit.residual = {difference(fit.measured.rr, fit.fitted.rr),
                    difference(fit.measured.rt, fit.fitted.rt),
                    difference(fit.measured.tt, fit.fitted.tt)};

    double sum2 = 0.0, max_abs = 0.0, measured2 = 0.0;
    int count = 0;
    for (StressComponent comp : {StressComponent::rr, StressComponent::rt, StressComponent::tt}) {
        for (int n = 0; n <= n_max; ++n) {
            for (bool sine : {false, true}) {
                if ((sine && n == 0) || in_sigma_surf(comp, sine, n)) continue;
                const SurfaceComponent id{comp, sine, n};
                const double r = component_of(fit.residual, id);
                const double v = component_of(fit.measured, id);
                sum2 += r * r;
                measured2 += v * v;
                max_abs = std::max(max_abs, std::abs(r));
                ++count;
            }
        }
    }
    fit.unused_residual_rms = std::sqrt(sum2 / count);
    fit.unused_residual_max = max_abs;
    fit.unused_measured_rms = std::sqrt(measured2 / count);

    double profile2 = 0.0;
    for (std::size_t i = 0; i < data.rr.size(); ++i) {
        const double drr = data.rr[i] - model.rr[i];
        const double drt = data.rt[i] - model.rt[i];
        const double dtt = data.tt[i] - model.tt[i];
        profile2 += drr * drr + drt * drt + dtt * dtt;
    }
    fit.profile_residual_rms = std::sqrt(profile2 / (3.0 * static_cast<double>(data.rr.size())));
    fit.contour_force_x = theory::airy_contour_force_x(frame, fit.coefficients);
    return fit;
}

theory::EllipticStress fitted_elliptic_stress(const AiryFit& fit, theory::EllipticPoint p) {
    return theory::airy_elliptic_stress(fit.frame, fit.coefficients, p);
}

SymTensor2 fitted_cartesian_stress(const AiryFit& fit, Vec2 point) {
    return theory::airy_cartesian_stress(fit.frame, fit.coefficients, point);
}

}  // namespace graindrag::analysis
