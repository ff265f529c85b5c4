// SPDX-License-Identifier: MIT
// Entry points of the graindrag subcommands (app layer).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace graindrag::app {

/// Options of `graindrag run`.
struct RunOptions {
    std::optional<std::string> config;   ///< CONFIG.toml overriding the embedded defaults
    std::vector<std::string> sets;       ///< --set table.key=value, applied last
    std::string out = "graindrag-run";   ///< --out DIR
    bool force = false;                  ///< replace an existing DIR
    std::optional<std::string> resume;   ///< --resume DIR: continue from DIR/checkpoint.bin
    bool quiet = false;                  ///< no summary on stdout
};

/// Run (or resume) a simulation. Returns the process exit status: 0 done, 130 interrupted
/// (checkpoint written). Throws ConfigError/IoError (exit 2, nothing written) before the run
/// starts, SimulationError (exit 3, last good checkpoint kept) during it.
int run_command(const RunOptions& options);

}  // namespace graindrag::app

namespace graindrag::app {

/// Options of `graindrag sweep`.
struct SweepOptions {
    std::string plan;                  ///< SWEEP.toml
    std::string out = "graindrag-sweep";  ///< --out DIR (re-running the same command resumes it)
    int workers = -1;                  ///< --workers N overrides sweep.workers
};

/// Run every point of a sweep (in parallel locally, or split over MPI ranks), skipping finished
/// points and resuming interrupted ones, then write DIR/sweep.csv (and drag_law.csv when
/// intruder.drag_force is swept). Returns 0 when every point finished, 1 if some failed,
/// 130 if interrupted.
int sweep_command(const SweepOptions& options);

}  // namespace graindrag::app

namespace graindrag::app {

/// Options of `graindrag figures`.
struct FiguresOptions {
    std::string results = "results";      ///< where the sweeps of configs/sweeps were run
    std::string out = "results/figures";  ///< PNG + PDF
};

/// Fig. 2 (θ(t*) of the instability sweep), Fig. 3 (F_drag vs V, ellipse and circle, fit and
/// collision model) and Figs. 4–8 (conformal map, streamlines, surface stresses, Fourier
/// components, |σ_xy| measured and from the Airy fit) with matplotlib, from the CSV files the
/// sweeps and `graindrag fields` wrote.
int figures_command(const FiguresOptions& options);

}  // namespace graindrag::app

namespace graindrag::app {

/// Options of `graindrag fields`.
struct FieldsOptions {
    std::vector<std::string> runs;      ///< run directories written with [fields] enabled
    std::string out;                    ///< where the analysis goes; default RUN/fields (one run)
    std::size_t surface_samples = 256;  ///< K points on the intruder's surface
    double seed_spacing = 2.0;          ///< [d] between the streamlines' upstream seeds
    double seed_reach = 10.0;           ///< [d] seeds span |y| <= R1 + seed_reach
    double seed_inset = 5.0;            ///< [d] seeds at x = grid edge − inset (upstream, +x)
    double streamline_step = 0.1;       ///< [d] RK4 arc-length step
    double streamline_probe = 2.0;      ///< [d] compare the lines at x = ±(R2 + probe)
    double min_density_fraction = 0.3;  ///< the simulated flow ends where ρ < this × max ρ
    double surface_offset = 0.0;        ///< [d] sample the confocal ellipse through (R2 + offset, 0)
    int max_harmonic = 10;              ///< Fourier components n = 0 … max_harmonic
    bool mirror = false;                ///< average the fields with their mirror image y → −y
};

/// For one run, or the ensemble average of several (the same set-up, e.g. other seeds):
/// streamlines of the averaged flow, the perfect fluid and the Stokes flows from the same
/// seeds (fields/streamlines.csv); stresses on the intruder's surface (fields/surface.csv),
/// their Fourier components and the Airy-stress fit (fields/fourier.csv, airy.json,
/// airy_field.csv). Throws ConfigError if the run wrote no fields.
int fields_command(const FieldsOptions& options);

}  // namespace graindrag::app
