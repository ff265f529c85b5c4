// SPDX-License-Identifier: MIT
// `graindrag run`: prepare or resume a state, run it, write the run directory (app layer).
#include <csignal>
#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#ifdef GRAINDRAG_OPENMP
#include <omp.h>
#endif

#include "commands.hpp"
#include "config.hpp"
#include "field_sampler.hpp"
#include "graindrag/core/error.hpp"
#include "graindrag/engine/contact_records.hpp"
#include "graindrag/engine/simulation.hpp"
#include "graindrag/io/checkpoint.hpp"
#include "graindrag/io/contact_network.hpp"
#include "graindrag/io/csv_state.hpp"
#include "graindrag/io/lammps_data.hpp"
#include "graindrag/io/snapshot_writer.hpp"
#include "graindrag/io/timeseries.hpp"
#include "progress.hpp"
#include "run_directory.hpp"
#include "version.hpp"

namespace graindrag::app {
namespace {

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }

std::string now_iso() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

/// The initial state from a file or a fresh packing; dt is re-resolved for loaded grains.
/// `input_id`: each disk's id in the input file when init.renumber changed their order, else
/// left empty.
engine::State initial_state(RunConfig& cfg, std::vector<long long>& input_id) {
    input_id.clear();
    if (cfg.init_file.empty()) return engine::build_packed_state(cfg.system, cfg.intruder, cfg.packing);
    engine::State s;
    if (cfg.init_format == "lammps") {
        const auto data = io::read_lammps_data(cfg.init_file, cfg.system.periodic_y);
        s = engine::build_loaded_state(data.box, data.grains, cfg.intruder, cfg.packing.seed,
                                       cfg.init_renumber, &input_id);
    } else {
        const auto grains = io::read_csv_grains(cfg.init_file);
        s = engine::build_loaded_state(engine::box_for(cfg.system, cfg.intruder), grains, cfg.intruder,
                                       cfg.packing.seed, cfg.init_renumber, &input_id);
    }
    // Ids unchanged (a file graindrag wrote, say, with renumber = false): nothing to map.
    bool same_ids = true;
    for (std::size_t i = 0; i < input_id.size() && same_ids; ++i)
        same_ids = input_id[i] == 0 || input_id[i] == static_cast<long long>(i) + 1;
    if (same_ids) input_id.clear();
    double m_min = 1e300;
    for (std::size_t i = 0; i < s.disks.n_mobile; ++i) m_min = std::min(m_min, 1.0 / s.disks.inv_mass[i]);
    cfg.engine.dt = resolve_time_step(cfg.dt_requested, cfg.dt_fraction, cfg.allow_large_dt, cfg.engine.contact, m_min);
    return s;
}

/// Keep only the rows of timeseries.csv up to `step` (a resumed run rewrites the rest).
void truncate_timeseries(const std::filesystem::path& path, std::uint64_t step) {
    std::ifstream in(path);
    std::string line, kept;
    bool header = true;
    while (std::getline(in, line)) {
        if (header || std::stoull(line.substr(0, line.find(','))) <= step) kept += line + "\n";
        header = false;
    }
    in.close();
    std::ofstream(path, std::ios::trunc) << kept;
}

void write_snapshot(const RunDirectory& dir, const RunConfig& cfg, const engine::State& s, const std::string& name) {
    if (cfg.output.write_dump) {
        std::ofstream os(dir.snapshots() / (name + ".dump"));
        io::write_lammps_dump(os, s);
        if (!os) throw IoError(fmt::format("{}: write failed", (dir.snapshots() / name).string()));
    }
    if (cfg.output.write_vtk) {
        io::write_vtk((dir.snapshots() / (name + ".vtk")).string(), s);
        if (s.intruder.present) io::write_intruder_vtk((dir.snapshots() / (name + "_intruder.vtk")).string(), s);
    }
}

/// The frame of the current step: its snapshot and, with output.contacts, its contact network.
void write_frame(const RunDirectory& dir, const RunConfig& cfg, const engine::Simulation& sim) {
    const std::string name = fmt::format("frame_{:09}", sim.state().step);
    write_snapshot(dir, cfg, sim.state(), name);
    if (!cfg.output.write_contacts_vtk && !cfg.output.write_contacts_csv) return;
    const auto contacts = engine::contact_records(sim.params(), sim.state(), sim.neighbor_list());
    if (cfg.output.write_contacts_vtk)
        io::write_contacts_vtk((dir.snapshots() / (name + "_contacts.vtk")).string(), sim.state(), contacts);
    if (cfg.output.write_contacts_csv)
        io::write_contacts_csv((dir.snapshots() / (name + "_contacts.csv")).string(), sim.state(), contacts);
}

struct RunRecord {
    nlohmann::json manifest;
    double x_start = 0.0, t_start = 0.0;
};

/// `loop`: seconds in the time loop (the steps and the outputs due during them, as LAMMPS's
/// "Loop time"); `wall`: that plus the final outputs (checkpoint, last frame, final.data; 2 s
/// at N = 10⁶, 20 ms at 10⁴, which once made a 400-step run of 10⁶ grains look 25% slower).
/// The rates are of the loop. Both times add up over resumed runs.
void finish_manifest(RunRecord& rec, const RunDirectory& dir, const engine::Simulation& sim, std::uint64_t steps_done,
                     double loop, double wall, const std::string& status) {
    rec.manifest["status"] = status;
    rec.manifest["finished"] = now_iso();
    rec.manifest["step"] = sim.state().step;
    rec.manifest["wall_time_s"] = rec.manifest.value("wall_time_s", 0.0) + wall;
    rec.manifest["loop_time_s"] = rec.manifest.value("loop_time_s", 0.0) + loop;
    rec.manifest["steps_per_s"] = loop > 0 ? static_cast<double>(steps_done) / loop : 0.0;
    rec.manifest["particle_steps_per_s"] =
        loop > 0 ? static_cast<double>(steps_done) * static_cast<double>(sim.state().disks.n_mobile) / loop : 0.0;
    const auto n_disks = static_cast<double>(std::max<std::size_t>(sim.state().disks.size(), 1));
    rec.manifest["memory_bytes_per_grain"] = static_cast<double>(sim.memory_bytes()) / n_disks;
    rec.manifest["contacts_per_grain"] =
        static_cast<double>(sim.last_force_stats().n_contacts) / n_disks;
    // Builds of the neighbour list in this invocation (the first at the start included; LAMMPS
    // prints its "Neighbor list builds" likewise).
    rec.manifest["neighbor_list_builds"] = sim.neighbor_list().rebuild_count;
    // Wavefront windows run to the end in this invocation, windows undone, steps taken in windows.
    rec.manifest["wavefront_windows"] = sim.wavefront_windows();
    rec.manifest["wavefront_rollbacks"] = sim.wavefront_rollbacks();
    rec.manifest["wavefront_window_steps"] = sim.wavefront_window_steps();
    rec.manifest["wavefront_undone_steps"] = sim.wavefront_undone_steps();
    rec.manifest["wavefront_ascending_passes"] = sim.wavefront_ascending_passes();
    rec.manifest["wavefront_descending_passes"] = sim.wavefront_descending_passes();
    rec.manifest["wavefront_team_passes"] = sim.wavefront_team_passes();
    rec.manifest["wavefront_block_reach"] = sim.wavefront_block_reach();  // L of the last window tried (0: none)
    rec.manifest["wavefront_depth"] = sim.wavefront_fronts();              // its steps per pass (0: none)
    write_json(dir.manifest(), rec.manifest);
}

/// Steady summary printed and saved at the end: final θ and the mean intruder speed.
void write_summary(const RunDirectory& dir, const engine::Simulation& sim, const RunRecord& rec, bool quiet) {
    const auto& b = sim.state().intruder;
    const double t = sim.state().time - rec.t_start;
    nlohmann::json j{{"step", sim.state().step}, {"time", sim.state().time}};
    if (b.present) {
        const double mean_vx = t > 0 ? (b.position.x - rec.x_start) / t : 0.0;
        j["final_theta"] = b.angle;
        j["final_theta_mod_pi"] = std::remainder(b.angle, M_PI);
        j["mean_speed_x"] = mean_vx;
        j["final_x"] = b.position.x;
        if (!quiet)
            fmt::print("graindrag: {} steps, t = {:.6g} tau; intruder final theta = {:.4f} rad "
                       "({:.4f} mod pi), mean V_x = {:.5g} d/tau over this run\n",
                       sim.state().step, sim.state().time, b.angle, std::remainder(b.angle, M_PI), mean_vx);
    } else if (!quiet) {
        fmt::print("graindrag: {} steps, t = {:.6g} tau; kinetic energy {:.6g}\n", sim.state().step,
                   sim.state().time, sim.observe().kinetic_energy);
    }
    write_json(dir.summary(), j);
}

}  // namespace

int run_command(const RunOptions& opt) {
    // A signal during set-up is honoured at the first step, with a checkpoint.
    stop_requested = 0;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    // 1. Everything that can be wrong with the input is checked before anything is written.
    const bool resuming = opt.resume.has_value();
    RunDirectory dir{resuming ? *opt.resume : opt.out};
    RunConfig cfg;
    engine::State state;
    std::vector<long long> input_id;  // per disk, when init.renumber changed the grains' ids
    if (resuming) {
        if (!std::filesystem::exists(dir.checkpoint()))
            throw ConfigError(fmt::format("--resume {}: no checkpoint.bin there", dir.root.string()));
        cfg = load_config_text(read_text(dir.config()), dir.config().string(), opt.sets);
        io::TimeseriesWriter::require_columns(dir.timeseries().string(), cfg.output.bed_stress);
        state = io::read_checkpoint(dir.checkpoint().string());
        // The time step the run used (it may have been resolved from a loaded file's grains).
        cfg.engine.dt = read_json(dir.manifest()).at("dt").get<double>();
#ifdef GRAINDRAG_OPENMP
        if (cfg.threads > 0) omp_set_num_threads(cfg.threads);
#endif
    } else {
        cfg = load_config(opt.config, opt.sets);
        if (std::filesystem::exists(dir.root) && !opt.force)
            throw ConfigError(fmt::format("--out {}: the directory exists; add --force to replace it or use "
                                          "--resume {} to continue it", dir.root.string(), dir.root.string()));
#ifdef GRAINDRAG_OPENMP
        // run.threads holds for the packing too (its forces do not depend on the thread count).
        if (cfg.threads > 0) omp_set_num_threads(cfg.threads);
#endif
        state = initial_state(cfg, input_id);
    }
    engine::Simulation sim(cfg.engine, std::move(state));
    sim.set_wavefront_depth(cfg.wavefront_steps);
    sim.set_wavefront_passes(cfg.wavefront_passes);
    sim.set_wavefront_cache_budget(cfg.wavefront_cache_mib << 20);
    if (sim.state().step > cfg.steps)
        throw ConfigError(fmt::format("time.steps = {}: the checkpoint is already at step {}", cfg.steps, sim.state().step));
    std::optional<FieldSampler> fields;  // coarse-grained fields, [fields] enabled
    if (cfg.fields.enabled) {
        fields.emplace(cfg.fields);
        if (resuming) fields->load_if_present(dir.root);
    }
    // A checkpoint and, with the fields, their accumulator as of the same step.
    const auto write_checkpoint = [&] {
        io::write_checkpoint(dir.checkpoint().string(), sim.checkpoint_state());
        if (fields) fields->save(dir.root);
    };

    // 2. The run directory.
    RunRecord rec;
    if (resuming) {
        rec.manifest = read_json(dir.manifest());
        truncate_timeseries(dir.timeseries(), sim.state().step);
    } else {
        dir.create(opt.force);
        std::ofstream(dir.config()) << cfg.resolved_toml;
        io::write_lammps_data(dir.initial_data().string(), sim.state());
        if (!input_id.empty()) {  // the outputs' grain ids (i + 1) against the input file's
            std::ofstream map(dir.renumbering());
            map << "id,input_id\n";
            for (std::size_t i = 0; i < input_id.size(); ++i) map << i + 1 << ',' << input_id[i] << '\n';
            if (!map) throw IoError(fmt::format("{}: write failed", dir.renumbering().string()));
        }
        rec.manifest = {{"program", "graindrag"}, {"version", version}, {"git_revision", git_revision},
                        {"seed", cfg.packing.seed}, {"n_grains", sim.state().disks.n_mobile},
                        {"n_fixed", sim.state().disks.size() - sim.state().disks.n_mobile},
                        {"box", {sim.state().box.length_x, sim.state().box.length_y}}, {"dt", cfg.engine.dt},
                        {"started", now_iso()}};
    }
    rec.manifest["status"] = "running";
    rec.manifest["steps_requested"] = cfg.steps;
#ifdef GRAINDRAG_OPENMP
    rec.manifest["threads"] = omp_get_max_threads();
#endif
    write_json(dir.manifest(), rec.manifest);
    io::TimeseriesWriter series(dir.timeseries().string(), resuming, cfg.output.bed_stress);
    if (!resuming) {
        series.write(sim);
        write_frame(dir, cfg, sim);
        if (fields && fields->due(sim.state().step)) fields->sample(sim);  // a resume sampled it before
    }
    rec.x_start = sim.state().intruder.position.x;
    rec.t_start = sim.state().time;

    // 3. The time loop.
    const std::uint64_t first = sim.state().step;
    Progress progress(cfg.output.progress, first, cfg.steps);
    const auto start = std::chrono::steady_clock::now();
    auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    const auto& out = cfg.output;
    try {
        while (sim.state().step < cfg.steps) {
            if (stop_requested) {
                const double loop = wall();
                sim.check_finite();
                write_checkpoint();
                series.flush();
                progress.finish(sim.state().step);
                finish_manifest(rec, dir, sim, sim.state().step - first, loop, wall(), "interrupted");
                fmt::print(stderr, "graindrag: interrupted at step {}; checkpoint written, continue with "
                                   "`graindrag run --resume {}`\n", sim.state().step, dir.root.string());
                return 130;
            }
            // Advance to the next output step in one call (Simulation::run fuses the kicks of
            // consecutive steps), at most 64 steps so that Ctrl-C and progress stay prompt.
            const std::uint64_t now = sim.state().step;
            const auto until_multiple = [now](std::uint64_t every) {
                return every > 0 ? every - now % every : std::numeric_limits<std::uint64_t>::max();
            };
            const std::uint64_t chunk = std::min({cfg.steps - now, std::uint64_t{64},
                                                  until_multiple(out.timeseries_every),
                                                  until_multiple(out.snapshot_every),
                                                  until_multiple(out.checkpoint_every),
                                                  fields ? fields->steps_to_next(now) : std::uint64_t{64}});
            sim.run(chunk);
            const std::uint64_t s = sim.state().step;
            if (fields && fields->due(s)) fields->sample(sim);
            if (s % out.timeseries_every == 0) {
                sim.check_finite();
                series.write(sim);
            }
            if (out.snapshot_every > 0 && s % out.snapshot_every == 0) write_frame(dir, cfg, sim);
            if (s % out.checkpoint_every == 0) {
                sim.check_finite();
                series.flush();  // on disk at least as far as the checkpoint (a resume truncates to it)
                write_checkpoint();
            }
            progress.update(s);
        }
    } catch (const SimulationError& e) {
        const double loop = wall();
        series.flush();
        write_snapshot(dir, cfg, sim.state(), "crash");
        rec.manifest["error"] = e.what();
        finish_manifest(rec, dir, sim, sim.state().step - first, loop, wall(), "failed");
        throw;
    }
    const double loop = wall();
    sim.check_finite();
    progress.finish(sim.state().step);
    series.flush();
    write_checkpoint();
    if (fields) fields->write(dir.root, cfg);
    if (out.snapshot_every == 0 || sim.state().step % out.snapshot_every != 0) write_frame(dir, cfg, sim);
    io::write_lammps_data(dir.final_data().string(), sim.state());
    finish_manifest(rec, dir, sim, sim.state().step - first, loop, wall(), "finished");
    write_summary(dir, sim, rec, opt.quiet);
    return 0;
}

}  // namespace graindrag::app
