// SPDX-License-Identifier: MIT
// Steady-state table and drag-law fit of a finished sweep (app layer).
#include "sweep_report.hpp"

#include <fstream>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "config.hpp"
#include "csv_table.hpp"
#include "graindrag/analysis/drag_fit.hpp"
#include "graindrag/analysis/steady_state.hpp"
#include "graindrag/contact/contact_force.hpp"
#include "graindrag/core/error.hpp"
#include "graindrag/theory/collision_model.hpp"
#include "run_directory.hpp"

namespace graindrag::app {
namespace {

namespace fs = std::filesystem;
constexpr const char* force_key = "intruder.drag_force";

struct PointResult {
    std::string status = "not run";
    std::uint64_t steps = 0;
    double wall_time = 0.0;
    analysis::SteadyState steady{};
    bool analysed = false;
    double time_quarter_turn = -1.0;  ///< first t with |θ − θ0| ≥ π/4, −1 if never [τ]
    double final_angle = 0.0;         ///< θ at the end (unwrapped)              [rad]
    RunConfig config{};
};

PointResult analyse_point(const fs::path& dir, double stuck_window) {
    PointResult r;
    if (!fs::exists(dir / "manifest.json")) return r;
    const auto manifest = read_json(dir / "manifest.json");
    r.status = manifest.value("status", "unknown");
    r.steps = manifest.value("step", std::uint64_t{0});
    r.wall_time = manifest.value("wall_time_s", 0.0);
    r.config = load_config_text(read_text(dir / "config.toml"), (dir / "config.toml").string(), {});
    if (r.status != "finished" || !r.config.intruder.present) return r;
    const auto s = read_intruder_series(dir / "timeseries.csv");
    r.steady = analysis::steady_state(s.t, s.x, s.vx, s.theta, stuck_window);
    r.analysed = true;
    // Rotation instability (paper Fig. 2): when the ellipse has first turned by π/4.
    for (std::size_t i = 0; i < s.theta.size(); ++i)
        if (std::abs(s.theta[i] - s.theta.front()) >= std::numbers::pi / 4) {
            r.time_quarter_turn = s.t[i];
            break;
        }
    r.final_angle = s.theta.empty() ? 0.0 : s.theta.back();
    return r;
}

/// Collision-model α for the configuration of a point: e_n of the small-grain–intruder pair from
/// the engine's own contact law (pair damping, reduced mass), e_t = 0 (stated choice: grains
/// leave the surface without tangential rebound).
theory::CollisionModelParams model_params(const RunConfig& c) {
    const double M = c.intruder.mass > 0.0 ? c.intruder.mass : 4.0 * c.intruder.semi_major * c.intruder.semi_minor;
    const double m_r = M / (1.0 + M);
    const auto pair = contact::pair_coefficients(c.engine.contact, m_r);
    theory::CollisionModelParams p;
    p.semi_major = c.intruder.semi_major;
    p.semi_minor = c.intruder.semi_minor;
    p.intruder_mass = M;
    p.packing_fraction = c.system.packing_fraction;
    p.e_n = contact::restitution(pair.eta_n, c.engine.contact.k_n, m_r);
    p.e_t = 0.0;
    return p;
}

void write_drag_law(const fs::path& root, const SweepPlan& plan,
                    const std::vector<std::vector<std::pair<std::string, std::string>>>& points,
                    const std::vector<PointResult>& results) {
    std::map<std::string, std::vector<std::size_t>> groups;  // other swept values → points
    for (std::size_t k = 0; k < points.size(); ++k) {
        std::string label;
        for (const auto& [key, value] : points[k])
            if (key != force_key) label += fmt::format("{}{}={}", label.empty() ? "" : " ", key, value);
        if (results[k].analysed) groups[label.empty() ? "all" : label].push_back(k);
    }
    std::ofstream table(root / "drag_law.csv"), curves(root / "drag_law_curves.csv");
    table << "group,n_points,n_moving,n_fitted,fit_min_speed,largest_stuck_force,smallest_moving_force,yield_force_fit,yield_force_error,"
             "alpha_fit,alpha_error,chi2,dof,alpha_model,e_n_model,e_t_model\n";
    curves << "group,speed,force_fit,force_model\n";
    for (const auto& [label, members] : groups) {
        std::vector<analysis::DragPoint> pts, fit_pts;
        double v_max = 0.0;
        for (std::size_t k : members) {
            const auto& s = results[k].steady;
            // Points below fit_min_speed stay in the F_Y bracket but leave the αV² fit.
            const bool in_fit = !s.stuck && s.speed >= plan.fit_min_speed;
            pts.push_back({results[k].config.intruder.drag_force, s.speed, s.speed_error, !s.stuck});
            if (in_fit) fit_pts.push_back(pts.back());
            v_max = std::max(v_max, s.speed);
        }
        const auto bracket = analysis::bracket_yield_force(pts);
        const auto mp = model_params(results[members.front()].config);
        const double alpha_model = theory::collision_model_alpha(mp);
        analysis::DragFit fit{};
        bool fitted = true;
        try {
            fit = analysis::fit_drag_law(fit_pts);
        } catch (const ConfigError&) {
            fitted = false;
        }
        const auto n_moving = std::count_if(pts.begin(), pts.end(), [](const auto& p) { return p.moving; });
        const auto na = [&](double v, bool ok) { return ok ? fmt::format("{:.6g}", v) : std::string("nan"); };
        fmt::print(table, "\"{}\",{},{},{},{},{},{},{},{},{},{},{},{},{:.6g},{:.6g},{:.3g}\n", label, pts.size(), n_moving,
                   fit_pts.size(), plan.fit_min_speed,
                   na(bracket.largest_stuck_force, bracket.has_stuck), na(bracket.smallest_moving_force, bracket.has_moving),
                   na(fit.yield_force, fitted), na(fit.yield_force_error, fitted), na(fit.alpha, fitted),
                   na(fit.alpha_error, fitted), na(fit.chi2, fitted), fitted ? fit.dof : 0, alpha_model, mp.e_n, mp.e_t);
        const double f_y = fitted ? fit.yield_force : (bracket.has_stuck ? bracket.largest_stuck_force : 0.0);
        for (int i = 0; i <= 50; ++i) {
            const double v = 1.2 * v_max * i / 50.0;
            fmt::print(curves, "\"{}\",{:.6g},{},{:.6g}\n", label, v, na(fit.yield_force + fit.alpha * v * v, fitted),
                       f_y + alpha_model * v * v);
        }
    }
}

/// rotation.csv: how many analysed points ended broadside (paper Fig. 2: θ → ±π/2), i.e. with
/// θ mod π within 0.2 rad of ±π/2, how many of those turned counter-clockwise (final θ > 0), and
/// the mean time of their first π/4 turn.
void write_rotation_summary(const fs::path& root, const std::vector<PointResult>& results) {
    std::size_t n = 0, broadside = 0, turned = 0, plus = 0;
    double t_sum = 0.0;
    for (const auto& r : results) {
        if (!r.analysed) continue;
        ++n;
        const double folded = std::remainder(r.final_angle, std::numbers::pi);  // in [−π/2, π/2]
        if (std::abs(std::abs(folded) - std::numbers::pi / 2) < 0.2) {
            ++broadside;
            plus += r.final_angle > 0.0 ? 1 : 0;  // the direction it turned (θ and θ + π look alike)
        }
        if (r.time_quarter_turn >= 0.0) {
            ++turned;
            t_sum += r.time_quarter_turn;
        }
    }
    std::ofstream out(root / "rotation.csv");
    fmt::print(out, "n_points,n_broadside,fraction_broadside,n_plus_half_pi,n_turned_quarter,mean_time_quarter_turn\n");
    fmt::print(out, "{},{},{:.4g},{},{},{:.6g}\n", n, broadside, n ? static_cast<double>(broadside) / static_cast<double>(n) : 0.0,
               plus, turned, turned ? t_sum / static_cast<double>(turned) : -1.0);
}

}  // namespace

IntruderSeries read_intruder_series(const fs::path& path) {
    const CsvColumns table = read_csv_columns(path);
    return {table["t"], table["x"], table["vx"], table["theta"]};
}

SweepSummary write_sweep_report(const fs::path& root, const SweepPlan& plan,
                                const std::vector<std::vector<std::pair<std::string, std::string>>>& points,
                                const std::function<std::string(std::size_t)>& point_name) {
    SweepSummary summary;
    std::vector<PointResult> results;
    std::ofstream table(root / "sweep.csv");
    table << "point";
    for (const auto& axis : plan.axes) table << "," << axis.key;
    table << ",status,steps,wall_time_s,stuck,speed,speed_error,n_blocks,block_length,correlation_time,"
             "transient_time,theta_mean,theta_spread,time_quarter_turn,theta_final\n";
    bool drag_swept = false;
    for (const auto& axis : plan.axes) drag_swept |= axis.key == force_key;
    for (std::size_t k = 0; k < points.size(); ++k) {
        results.push_back(analyse_point(root / "points" / point_name(k), plan.stuck_window));
        const auto& r = results.back();
        if (r.status == "finished") ++summary.finished;
        else if (r.status == "failed") ++summary.failed;
        else ++summary.unfinished;
        table << point_name(k);
        for (const auto& [key, value] : points[k]) table << "," << value;
        const auto& s = r.steady;
        if (r.analysed)
            fmt::print(table, ",{},{},{:.4g},{},{:.6g},{:.3g},{},{},{:.4g},{:.6g},{:.6g},{:.4g},{:.6g},{:.6g}\n", r.status,
                       r.steps, r.wall_time, s.stuck ? 1 : 0, s.speed, s.speed_error, s.n_blocks, s.block_length,
                       s.correlation_time, s.transient_time, s.angle_mean, s.angle_spread, r.time_quarter_turn,
                       r.final_angle);
        else
            fmt::print(table, ",{},{},{:.4g},,,,,,,,,,,\n", r.status, r.steps, r.wall_time);
    }
    if (drag_swept) write_drag_law(root, plan, points, results);
    write_rotation_summary(root, results);
    return summary;
}

}  // namespace graindrag::app
