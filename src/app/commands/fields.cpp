// SPDX-License-Identifier: MIT
// `graindrag fields RUN_DIR`: streamlines against theory, surface stresses, their Fourier
// components and the Airy fit, from the fields a run wrote (paper Secs. 3.3–3.4; app layer).
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "csv_table.hpp"
#include "graindrag/analysis/airy_fit.hpp"
#include "graindrag/analysis/coarse_grain.hpp"
#include "graindrag/analysis/streamlines.hpp"
#include "graindrag/core/error.hpp"
#include "graindrag/theory/airy_ellipse.hpp"
#include "graindrag/theory/elliptic_coordinates.hpp"
#include "graindrag/theory/flow_past_ellipse.hpp"
#include "run_directory.hpp"

namespace graindrag::app {
namespace {
namespace fs = std::filesystem;

/// The time-averaged fields of fields/fields.csv on their grid.
struct GridFields {
    analysis::FieldGrid grid;
    std::vector<double> density, momentum_x, momentum_y, velocity_x, velocity_y, stress_xx, stress_xy, stress_yy;

    /// The columns that average linearly over runs and mirror images (all but the velocity).
    std::array<std::vector<double>*, 6> averaged() {
        return {&density, &momentum_x, &momentum_y, &stress_xx, &stress_xy, &stress_yy};
    }
    /// u = p/ρ at every node (NaN where ρ = 0), after an average of ρ and p.
    void derive_velocity() {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t n = 0; n < density.size(); ++n) {
            velocity_x[n] = density[n] > 0.0 ? momentum_x[n] / density[n] : nan;
            velocity_y[n] = density[n] > 0.0 ? momentum_y[n] / density[n] : nan;
        }
    }
};

GridFields read_fields(const fs::path& dir, const nlohmann::json& meta) {
    const CsvColumns t = read_csv_columns(dir / "fields.csv");
    GridFields f;
    const auto& g = meta.at("grid");
    f.grid = {g.at("x0").get<double>(), g.at("y0").get<double>(), g.at("spacing").get<double>(),
              g.at("nx").get<std::size_t>(), g.at("ny").get<std::size_t>()};
    if (t.rows() != f.grid.size())
        throw IoError(fmt::format("{}: {} rows for a {}×{} grid", (dir / "fields.csv").string(), t.rows(), f.grid.nx, f.grid.ny));
    f.density = t["density"];
    f.momentum_x = t["momentum_x"];
    f.momentum_y = t["momentum_y"];
    f.velocity_x = t["velocity_x"];
    f.velocity_y = t["velocity_y"];
    f.stress_xx = t["stress_xx"];
    f.stress_xy = t["stress_xy"];
    f.stress_yy = t["stress_yy"];
    return f;
}

/// Mean intruder speed over the sampled steps (timeseries.csv), the V of the theories.
double mean_speed(const fs::path& run_dir, std::uint64_t first, std::uint64_t last) {
    const CsvColumns ts = read_csv_columns(run_dir / "timeseries.csv");
    const auto& step = ts["step"];
    const auto& vx = ts["vx"];
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t r = 0; r < ts.rows(); ++r)
        if (step[r] >= static_cast<double>(first) && step[r] <= static_cast<double>(last)) {
            sum += vx[r];
            ++n;
        }
    return n > 0 ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

/// The fields of one run, or the ensemble average of several (independent realisations, e.g.
/// seeds, of the same set-up: same grid, intruder and F_drag): density, momentum and stress
/// averaged with each run's snapshot count as weight, the velocity as averaged momentum over
/// averaged density; V the same weighted mean of the runs' mean speeds.
struct Ensemble {
    GridFields fields;
    nlohmann::json meta;  ///< the first run's fields.json, with the ensemble's runs and snapshots
    double speed = 0.0;
    double half_height = 0.0;  ///< half the box height (of the first run)
};

Ensemble load_ensemble(const std::vector<std::string>& runs) {
    Ensemble e;
    double weight = 0.0;
    std::size_t snapshots = 0;
    for (const std::string& name : runs) {
        const fs::path run = name;
        if (!fs::exists(run / "fields" / "fields.json"))
            throw ConfigError(fmt::format("{}: no fields/fields.json; run with --set fields.enabled=true first", run.string()));
        const nlohmann::json meta = read_json(run / "fields" / "fields.json");
        if (!meta.at("intruder").get<bool>())
            throw ConfigError(fmt::format("{}: the run has no intruder; the surface and streamline analysis needs one", run.string()));
        const GridFields f = read_fields(run / "fields", meta);
        const auto w = static_cast<double>(meta.at("snapshots").get<std::size_t>());
        if (!(w > 0.0)) throw ConfigError(fmt::format("{}: the fields hold no snapshot (the run ended before fields.start_step)", run.string()));
        const double v = mean_speed(run, meta.at("first_sample_step").get<std::uint64_t>(), meta.at("last_sample_step").get<std::uint64_t>());
        if (e.meta.is_null()) {
            e.meta = meta;
            e.fields = f;
            for (std::vector<double>* column : e.fields.averaged()) std::fill(column->begin(), column->end(), 0.0);
            e.half_height = 0.5 * read_json(run / "manifest.json").at("box").at(1).get<double>();
        }
        for (const char* key : {"grid", "semi_major", "semi_minor", "drag_force", "kernel_width"})
            if (meta.at(key) != e.meta.at(key))
                throw ConfigError(fmt::format("{}: fields.json {} = {} differs from {}'s {}; an ensemble needs one set-up",
                                              run.string(), key, meta.at(key).dump(), runs.front(), e.meta.at(key).dump()));
        GridFields run_fields = f;
        const auto sums = e.fields.averaged();
        const auto values = run_fields.averaged();
        for (std::size_t c = 0; c < sums.size(); ++c)
            for (std::size_t n = 0; n < sums[c]->size(); ++n) (*sums[c])[n] += w * (*values[c])[n];
        e.speed += w * v;
        weight += w;
        snapshots += meta.at("snapshots").get<std::size_t>();
    }
    for (std::vector<double>* column : e.fields.averaged())
        for (double& x : *column) x /= weight;
    e.fields.derive_velocity();
    e.speed /= weight;
    e.meta["runs"] = runs;
    e.meta["snapshots"] = snapshots;
    return e;
}

/// Average the fields with their mirror image y → −y (node (k, l) ↔ (k, ny − 1 − l)): ρ, p_x,
/// σ_xx, σ_yy are even, p_y and σ_xy odd. The model is mirror-symmetric (a mirrored start state
/// runs into the mirrored state, docs/results/fields.md), so the mirrored realisation is as
/// likely as the measured one and this halves the noise of the symmetric part.
void mirror_average(GridFields& f) {
    const analysis::FieldGrid& g = f.grid;
    const double top = g.y0 + g.spacing * static_cast<double>(g.ny - 1);
    if (std::abs(top + g.y0) > 1e-9 * g.spacing)
        throw ConfigError(fmt::format("--mirror: the grid's y range [{}, {}] is not symmetric about 0", g.y0, top));
    const auto average = [&](std::vector<double>& v, double parity) {
        for (std::size_t l = 0; l < g.ny / 2; ++l)
            for (std::size_t k = 0; k < g.nx; ++k) {
                double& a = v[l * g.nx + k];
                double& b = v[(g.ny - 1 - l) * g.nx + k];
                const double mean = 0.5 * (a + parity * b);
                a = mean;
                b = parity * mean;
            }
        if (parity < 0.0 && g.ny % 2 == 1)  // the row y = 0 of an odd field is 0
            for (std::size_t k = 0; k < g.nx; ++k) v[(g.ny / 2) * g.nx + k] = 0.0;
    };
    average(f.density, 1.0);
    average(f.momentum_x, 1.0);
    average(f.momentum_y, -1.0);
    average(f.stress_xx, 1.0);
    average(f.stress_yy, 1.0);
    average(f.stress_xy, -1.0);
    f.derive_velocity();
}

/// x²/R2² + y²/R1² < 1: inside the intruder in the fields' frame (major axis along y).
bool inside_ellipse(Vec2 p, double r1, double r2) { return p.x * p.x / (r2 * r2) + p.y * p.y / (r1 * r1) < 1.0; }

}  // namespace

int fields_command(const FieldsOptions& opt) {
    // Every input is checked before anything is written.
    if (opt.runs.empty()) throw ConfigError("fields: name at least one run directory");
    if (opt.runs.size() > 1 && opt.out.empty())
        throw ConfigError(fmt::format("fields: {} runs need --out DIR for their ensemble analysis", opt.runs.size()));
    if (opt.mirror && opt.out.empty())
        throw ConfigError("fields --mirror: give --out DIR (the run's own fields/ keeps the measured fields)");
    Ensemble ensemble = load_ensemble(opt.runs);
    if (opt.mirror) {
        mirror_average(ensemble.fields);
        ensemble.meta["mirror_averaged"] = true;
    }
    const fs::path run = opt.runs.front();
    const fs::path dir = opt.out.empty() ? run / "fields" : fs::path(opt.out);
    fs::create_directories(dir);
    // The ensemble's own fields.json (and the averaged fields.csv), for the figures.
    if (!fs::exists(dir / "fields.csv") || !fs::equivalent(dir, run / "fields")) {
        write_json(dir / "fields.json", ensemble.meta);
        std::ofstream os(dir / "fields.csv");
        os << "x,y,density,momentum_x,momentum_y,velocity_x,velocity_y,stress_xx,stress_xy,stress_yy\n";
        const GridFields& e = ensemble.fields;
        for (std::size_t n = 0; n < e.grid.size(); ++n) {
            const Vec2 p = e.grid.node(n % e.grid.nx, n / e.grid.nx);
            os << fmt::format("{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", p.x, p.y, e.density[n],
                              e.momentum_x[n], e.momentum_y[n], e.velocity_x[n], e.velocity_y[n], e.stress_xx[n],
                              e.stress_xy[n], e.stress_yy[n]);
        }
        if (!os) throw IoError(fmt::format("{}: write failed", (dir / "fields.csv").string()));
    }
    const nlohmann::json& meta = ensemble.meta;
    const double r1 = meta.at("semi_major").get<double>(), r2 = meta.at("semi_minor").get<double>();
    const double drag = meta.at("drag_force").get<double>();
    const GridFields& f = ensemble.fields;
    const analysis::FieldGrid& g = f.grid;
    const double speed = ensemble.speed;
    const double half_height = ensemble.half_height;
    nlohmann::json summary{{"mean_speed", speed}, {"drag_force", drag}, {"semi_major", r1}, {"semi_minor", r2},
                           {"runs", opt.runs}, {"snapshots", meta.at("snapshots")}, {"mirror_averaged", opt.mirror}};

    // 1. Streamlines (paper Fig. 5): the simulation's time-averaged flow in the intruder's frame,
    // the perfect fluid and the Stokes flows, each traced from the same upstream seeds.
    {
        double max_density = 0.0;
        for (double rho : f.density) max_density = std::max(max_density, rho);
        const double min_density = opt.min_density_fraction * max_density;
        const analysis::VelocityField simulation = [&](Vec2 p) -> std::optional<Vec2> {
            if (inside_ellipse(p, r1, r2)) return std::nullopt;
            const double rho = analysis::interpolate(g, f.density, p);
            if (!(rho >= min_density)) return std::nullopt;
            return Vec2{analysis::interpolate(g, f.velocity_x, p), analysis::interpolate(g, f.velocity_y, p)};
        };
        const Vec2 hi = g.node(g.nx - 1, g.ny - 1);
        const auto in_grid = [&](Vec2 p) { return p.x >= g.x0 && p.x <= hi.x && p.y >= g.y0 && p.y <= hi.y; };
        const double v = std::isfinite(speed) && speed != 0.0 ? speed : 1.0;
        const theory::PerfectFluidFlow perfect({r1, r2, v});
        const analysis::VelocityField perfect_field = [&](Vec2 p) -> std::optional<Vec2> {
            if (!in_grid(p) || perfect.inside_body(p)) return std::nullopt;
            return perfect.velocity(p);
        };
        std::vector<std::pair<std::string, analysis::VelocityField>> sources{{"simulation", simulation},
                                                                            {"perfect_fluid", perfect_field}};
        std::optional<theory::StokesFlow> stokes_exact, stokes_table;
        if (r2 < r1 && half_height > r1) {
            const double rho1 = theory::outer_rho_through_height(r1, r2, half_height);
            stokes_exact.emplace(theory::StokesFlowParams{r1, r2, rho1, v, theory::StokesForm::exact});
            stokes_table.emplace(theory::StokesFlowParams{r1, r2, rho1, v, theory::StokesForm::raynor_table});
            summary["stokes_outer_rho"] = rho1;
            for (auto* flow : {&*stokes_exact, &*stokes_table}) {
                const theory::StokesFlow* fl = flow;
                sources.emplace_back(std::string("stokes_") + std::string(theory::stokes_form_name(fl->params().form)),
                                     [fl, in_grid](Vec2 p) -> std::optional<Vec2> {
                                         if (!in_grid(p)) return std::nullopt;
                                         const Vec2 u = fl->velocity(p);
                                         if (!std::isfinite(u.x) || !std::isfinite(u.y)) return std::nullopt;
                                         return u;
                                     });
            }
        }
        std::ofstream os(dir / "streamlines.csv");
        os << "source,line,seed_y,x,y\n";
        const double seed_x = hi.x - opt.seed_inset;
        const double span = r1 + opt.seed_reach;
        // Where each streamline first crosses x = ±(R2 + probe) (in front of and behind the
        // intruder): the theories' deviation from the simulation there, RMS over the seeds whose
        // simulated line reaches that far.
        const double probe_front = r2 + opt.streamline_probe, probe_back = -(r2 + opt.streamline_probe);
        const auto crossing = [](const std::vector<Vec2>& l, double x) {
            for (std::size_t i = 1; i < l.size(); ++i)
                if ((l[i - 1].x - x) * (l[i].x - x) <= 0.0 && l[i - 1].x != l[i].x)
                    return l[i - 1].y + (x - l[i - 1].x) / (l[i].x - l[i - 1].x) * (l[i].y - l[i - 1].y);
            return std::numeric_limits<double>::quiet_NaN();
        };
        std::vector<std::array<double, 2>> deviation2(sources.size(), {0.0, 0.0});
        std::vector<std::array<int, 2>> counted(sources.size(), {0, 0});
        int line = 0;
        for (double y0 = -span; y0 <= span + 1e-9; y0 += opt.seed_spacing, ++line) {
            std::array<double, 2> measured{};
            for (std::size_t src = 0; src < sources.size(); ++src) {
                const auto& [name, field] = sources[src];
                const std::vector<Vec2> l =
                    analysis::trace_streamline(field, {seed_x, y0}, {opt.streamline_step, 4.0 * (hi.x - g.x0), 1e-12});
                for (const Vec2 p : l) os << fmt::format("{},{},{:.6g},{:.9g},{:.9g}\n", name, line, y0, p.x, p.y);
                const std::array<double, 2> at{crossing(l, probe_front), crossing(l, probe_back)};
                if (src == 0) {  // the simulation
                    measured = at;
                    continue;
                }
                for (int side = 0; side < 2; ++side)
                    if (std::isfinite(measured[side]) && std::isfinite(at[side])) {
                        deviation2[src][side] += (at[side] - measured[side]) * (at[side] - measured[side]);
                        ++counted[src][side];
                    }
            }
        }
        if (!os) throw IoError(fmt::format("{}: write failed", (dir / "streamlines.csv").string()));
        summary["streamline_seeds"] = line;
        nlohmann::json deviation{{"probe_x_front", probe_front}, {"probe_x_back", probe_back}};
        for (std::size_t src = 1; src < sources.size(); ++src) {
            const auto rms = [&](int side) {
                return counted[src][side] > 0 ? std::sqrt(deviation2[src][side] / counted[src][side])
                                              : std::numeric_limits<double>::quiet_NaN();
            };
            deviation[sources[src].first] = {{"front_rms", rms(0)}, {"front_lines", counted[src][0]},
                                             {"back_rms", rms(1)}, {"back_lines", counted[src][1]}};
        }
        summary["streamline_deviation_from_simulation"] = deviation;
        summary["streamline_min_density"] = min_density;
        // The whole near field: |u_theory − u_simulation|/V and the angle between them (the
        // streamlines' direction), RMS over the grid nodes within 2 R1 of the centre where both
        // are defined, in front (x > 0) and behind (x < 0).
        std::vector<Vec2> near_nodes;
        const double near_radius = 2.0 * r1;
        for (std::size_t l = 0; l < g.ny; ++l)
            for (std::size_t k = 0; k < g.nx; ++k)
                if (norm(g.node(k, l)) <= near_radius) near_nodes.push_back(g.node(k, l));
        nlohmann::json field_deviation{{"radius", near_radius}};
        for (std::size_t src = 1; src < sources.size(); ++src) {
            const auto d = analysis::rms_difference(sources[src].second, simulation, near_nodes);
            field_deviation[sources[src].first] = {
                {"front_rms_over_v", d.front_rms / v}, {"front_angle_rms", d.front_angle_rms}, {"front_nodes", d.front_points},
                {"back_rms_over_v", d.back_rms / v}, {"back_angle_rms", d.back_angle_rms}, {"back_nodes", d.back_points}};
        }
        summary["flow_field_deviation_from_simulation"] = field_deviation;
    }

    // The conformal map of the perfect fluid (paper Fig. 4): circles |ζ| = r >= c (kind 0; the
    // body r = c is kind 2) and rays arg ζ = const (kind 1) in the ζ plane, and their images
    // z = ζ − a²/ζ.
    {
        const theory::PerfectFluidFlow map({r1, r2, 1.0});
        const double c = map.circle_radius(), a2 = map.map_parameter() * map.map_parameter();
        std::ofstream os(dir / "mapping.csv");
        os << "curve,kind,zeta_re,zeta_im,z_re,z_im\n";
        int curve = 0;
        const auto emit = [&](int kind, std::complex<double> zeta) {
            const std::complex<double> z = zeta - a2 / zeta;
            os << fmt::format("{},{},{:.9g},{:.9g},{:.9g},{:.9g}\n", curve, kind, zeta.real(), zeta.imag(), z.real(), z.imag());
        };
        for (const double r : {1.0, 1.25, 1.5, 2.0, 2.5}) {
            for (int k = 0; k <= 256; ++k) emit(r == 1.0 ? 2 : 0, std::polar(r * c, 2.0 * std::numbers::pi * k / 256));
            ++curve;
        }
        for (int ray = 0; ray < 16; ++ray) {
            for (int k = 0; k <= 64; ++k) emit(1, std::polar(c * (1.0 + 1.5 * k / 64.0), 2.0 * std::numbers::pi * ray / 16));
            ++curve;
        }
        if (!os) throw IoError(fmt::format("{}: write failed", (dir / "mapping.csv").string()));
    }

    // 2. Stresses on the surface (paper Fig. 6), normalised σ̃ = σ/(F_drag/(π d)), at the K
    // front angles ϑ'_k = 2πk/K (ϑ' = ϑ + π/2, 0 at the front), on the surface ρ0 or on the
    // confocal ellipse `surface_offset` further out along x; their Fourier components (Fig. 7)
    // and the Airy fit M X = Σ_surf (Sec. 3.4), evaluated on the grid (Fig. 8).
    if (r2 < r1) {
        const theory::EllipticFrame frame(r1, r2);
        const double rho = std::asinh((r2 + opt.surface_offset) / frame.focal_length());
        const double scale = std::numbers::pi / drag;  // 1/(F_drag/(π d)), d = 1
        const int K = static_cast<int>(opt.surface_samples);
        const std::vector<double> angles = analysis::surface_sample_angles(K);
        std::vector<double> s_rr(angles.size()), s_rt(angles.size()), s_tt(angles.size());
        // The net force the grains exert across the sampled ellipse, ∮ σ̃·e_ρ J dϑ' (π when it
        // balances the drag; less where the kernel reaches into the intruder).
        Vec2 traction{};
        for (std::size_t k = 0; k < angles.size(); ++k) {
            const theory::EllipticPoint e = theory::point_at_front_angle(rho, angles[k]);
            const Vec2 p = frame.to_cartesian(e);
            const SymTensor2 sigma{analysis::interpolate(g, f.stress_xx, p), analysis::interpolate(g, f.stress_xy, p),
                                   analysis::interpolate(g, f.stress_yy, p)};
            if (!std::isfinite(sigma.xx) || !std::isfinite(sigma.xy) || !std::isfinite(sigma.yy))
                throw ConfigError(fmt::format("{}: the surface point ({:.3g}, {:.3g}) lies outside the fields' grid; "
                                              "rerun with larger fields.half_width_x/y", run.string(), p.x, p.y));
            const theory::EllipticStress es = frame.to_elliptic(sigma, e);
            s_rr[k] = scale * es.rr;
            s_rt[k] = scale * es.rt;
            s_tt[k] = scale * es.tt;
            const Vec2 er = frame.rho_direction(e), et = perp(er);
            traction += (std::sqrt(frame.jacobian_squared(e)) * 2.0 * std::numbers::pi / K) * (s_rr[k] * er + s_rt[k] * et);
        }
        // The paper's fit (Σ_surf exactly) and the least-squares one over the whole profiles.
        const analysis::AiryFit fit =
            analysis::fit_airy_stress(frame, s_rr, s_rt, s_tt, {opt.max_harmonic, rho, analysis::AiryFitMethod::paper});
        const analysis::AiryFit fit_ls = analysis::fit_airy_stress(
            frame, s_rr, s_rt, s_tt, {opt.max_harmonic, rho, analysis::AiryFitMethod::least_squares});
        {
            std::ofstream os(dir / "surface.csv");
            os << "theta_prime,x,y,sigma_rr,sigma_rt,sigma_tt,airy_rr,airy_rt,airy_tt,ls_rr,ls_rt,ls_tt\n";
            // Rows in ϑ' ∈ [−π, π) (the back first, as the paper plots it): the samples from K/2 on.
            for (std::size_t r = 0; r < angles.size(); ++r) {
                const std::size_t k = (r + angles.size() / 2) % angles.size();
                const theory::EllipticPoint e = theory::point_at_front_angle(rho, angles[k]);
                const Vec2 p = frame.to_cartesian(e);
                const theory::EllipticStress a = analysis::fitted_elliptic_stress(fit, e);
                const theory::EllipticStress b = analysis::fitted_elliptic_stress(fit_ls, e);
                const double tp = angles[k] >= std::numbers::pi ? angles[k] - 2.0 * std::numbers::pi : angles[k];
                os << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", tp,
                                  p.x, p.y, s_rr[k], s_rt[k], s_tt[k], a.rr, a.rt, a.tt, b.rr, b.rt, b.tt);
            }
            if (!os) throw IoError(fmt::format("{}: write failed", (dir / "surface.csv").string()));
        }
        {
            std::ofstream os(dir / "fourier.csv");
            os << "n,a_rr,b_rr,a_rt,b_rt,a_tt,b_tt,fit_a_rr,fit_b_rt,fit_a_tt\n";
            for (int n = 0; n <= opt.max_harmonic; ++n)
                os << fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", n,
                                  fit.measured.rr.a[n], fit.measured.rr.b[n], fit.measured.rt.a[n], fit.measured.rt.b[n],
                                  fit.measured.tt.a[n], fit.measured.tt.b[n], fit.fitted.rr.a[n], fit.fitted.rt.b[n],
                                  fit.fitted.tt.a[n]);
            if (!os) throw IoError(fmt::format("{}: write failed", (dir / "fourier.csv").string()));
        }
        {
            std::ofstream os(dir / "airy_field.csv");
            os << "x,y,measured_xx,measured_xy,measured_yy,airy_xx,airy_xy,airy_yy,ls_xx,ls_xy,ls_yy\n";
            const double nan = std::numeric_limits<double>::quiet_NaN();
            for (std::size_t l = 0; l < g.ny; ++l)
                for (std::size_t k = 0; k < g.nx; ++k) {
                    const Vec2 p = g.node(k, l);
                    const std::size_t n = l * g.nx + k;
                    const bool outside = !inside_ellipse(p, r1, r2);
                    const SymTensor2 a = outside ? analysis::fitted_cartesian_stress(fit, p) : SymTensor2{nan, nan, nan};
                    const SymTensor2 b = outside ? analysis::fitted_cartesian_stress(fit_ls, p) : SymTensor2{nan, nan, nan};
                    const double m = outside ? scale : nan;
                    os << fmt::format("{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", p.x,
                                      p.y, m * f.stress_xx[n], m * f.stress_xy[n], m * f.stress_yy[n], a.xx, a.xy, a.yy,
                                      b.xx, b.xy, b.yy);
                }
            if (!os) throw IoError(fmt::format("{}: write failed", (dir / "airy_field.csv").string()));
        }
        const auto describe = [&](const analysis::AiryFit& a) {
            nlohmann::json coefficients;
            for (const theory::AiryTerm t : theory::kAiryTerms)
                coefficients[std::string(theory::airy_term_name(t))] = a.coefficients[theory::airy_term_index(t)];
            return nlohmann::json{{"coefficients", coefficients},
                                  {"surface_rho", rho},
                                  {"surface_offset", opt.surface_offset},
                                  {"samples", K},
                                  {"condition_number", a.condition_number},
                                  {"design_condition_number", a.design_condition_number},
                                  {"unused_residual_rms", a.unused_residual_rms},
                                  {"unused_residual_max", a.unused_residual_max},
                                  {"unused_measured_rms", a.unused_measured_rms},
                                  {"profile_residual_rms", a.profile_residual_rms},
                                  {"contour_force_x_over_pi", a.contour_force_x / std::numbers::pi}};
        };
        summary["airy"] = describe(fit);
        summary["airy_least_squares"] = describe(fit_ls);
        summary["surface_traction_over_pi"] = {traction.x / std::numbers::pi, traction.y / std::numbers::pi};
    }
    write_json(dir / "analysis.json", summary);
    fmt::print("fields: streamlines.csv, mapping.csv, surface.csv, fourier.csv, airy_field.csv, analysis.json written to {}\n", dir.string());
    return 0;
}

}  // namespace graindrag::app
