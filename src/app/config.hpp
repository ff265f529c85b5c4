// SPDX-License-Identifier: MIT
// TOML configuration → parameter structs; the only place that knows TOML (app layer).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "graindrag/engine/params.hpp"
#include "graindrag/engine/system_builder.hpp"

namespace graindrag::app {

/// What and how often a run writes (configs/default.toml, [output]).
struct OutputParams {
    std::uint64_t timeseries_every = 100;
    std::uint64_t snapshot_every = 20000;
    std::uint64_t checkpoint_every = 50000;
    bool write_dump = true;
    bool write_vtk = false;
    bool bed_stress = false;  ///< timeseries.csv carries the bed's mean contact stress
    bool write_contacts_vtk = false;  ///< each snapshot also writes its contact network (output.contacts)
    bool write_contacts_csv = false;
    std::string progress = "auto";
};

/// Coarse-grained fields sampled during a run (configs/default.toml, [fields]).
struct FieldsParams {
    bool enabled = false;
    std::uint64_t start_step = 0;  ///< first step sampled
    std::uint64_t every = 500;     ///< steps between samples
    double half_width_x = 30.0;    ///< [d]
    double half_width_y = 30.0;    ///< [d]
    double spacing = 0.5;          ///< grid spacing h [d]
    double kernel_width = 2.0;     ///< Gaussian width w [d]
};

/// The fully resolved configuration of one run.
struct RunConfig {
    engine::SystemParams system{};
    engine::IntruderParams intruder{};
    engine::PackingParams packing{};
    engine::EngineParams engine{};
    OutputParams output{};
    FieldsParams fields{};
    std::uint64_t steps = 0;
    double dt_requested = 0.0;  ///< time.dt as given (0 = automatic)
    double dt_fraction = 0.02;
    bool allow_large_dt = false;
    std::string init_file;    ///< empty: generate a packing
    std::string init_format;  ///< "lammps" or "csv" (resolved from "auto")
    bool init_renumber = true;  ///< loaded mobile grains in space-filling order
    int threads = 0;
    std::size_t wavefront_steps = 0;  ///< run.wavefront_steps (Simulation::set_wavefront_depth)
    std::size_t wavefront_passes = 0;  ///< run.wavefront_passes (Simulation::set_wavefront_passes)
    std::size_t wavefront_cache_mib = 7;  ///< run.wavefront_cache_mib (Simulation::set_wavefront_cache_budget)
    std::string resolved_toml;  ///< every key with its final value, for the run directory
};

/// The embedded default configuration, with comments (what `graindrag config` prints).
const std::string& default_config_text();

/// Defaults, overlaid by `config_path` (if any), then by each "table.key=value" in `sets`.
/// Throws ConfigError naming the key, the value, the accepted range and the origin
/// (file:line or --set) for unknown keys, wrong types and out-of-range values.
RunConfig load_config(const std::optional<std::string>& config_path,
                      const std::vector<std::string>& sets);

/// Load from a resolved config text (a run directory's config.toml, for --resume).
RunConfig load_config_text(const std::string& text, const std::string& origin,
                           const std::vector<std::string>& sets);

/// Shortest head-on contact time over the pairs a bed of these grains can form: the lightest
/// pair (two grains of the smallest mass) has the shortest t_c = π/ω (ERRATA closed forms).
double shortest_contact_time(const contact::ContactParams& c, double smallest_grain_mass);

/// Resolve dt: explicit or t_c,min × dt_fraction; error if above t_c,min/10 unless allowed.
double resolve_time_step(double requested, double dt_fraction, bool allow_large_dt,
                         const contact::ContactParams& c, double smallest_grain_mass);

}  // namespace graindrag::app
