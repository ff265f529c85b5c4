// SPDX-License-Identifier: MIT
// graindrag command line: `run` and `config` (app layer).
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands/commands.hpp"
#include "config.hpp"
#include "graindrag/core/error.hpp"
#include "version.hpp"

int main(int argc, char** argv) {
    using namespace graindrag;
    CLI::App cli{"graindrag: drag of an elliptic intruder in a 2D granular bed (DEM)"};
    cli.set_version_flag("--version", fmt::format("graindrag {} ({})", app::version, app::git_revision));
    cli.require_subcommand(1);

    app::RunOptions run;
    auto* run_cmd = cli.add_subcommand("run", "Run a simulation (the embedded default config is the paper's setup)");
    run_cmd->add_option("config", run.config, "TOML file overriding the defaults (see `graindrag config`)");
    run_cmd->add_option("--set", run.sets, "Override one key: --set system.n_grains=2000 (repeatable)");
    run_cmd->add_option("--out", run.out, "Output directory")->capture_default_str();
    run_cmd->add_flag("--force", run.force, "Replace an existing output directory");
    run_cmd->add_option("--resume", run.resume, "Continue the run in DIR from its checkpoint");
    run_cmd->add_flag("--quiet", run.quiet, "No summary line on stdout");

    app::SweepOptions sweep;
    auto* sweep_cmd = cli.add_subcommand("sweep", "Run a parameter sweep (resumable; parallel; MPI ranks split the points)");
    sweep_cmd->add_option("plan", sweep.plan, "SWEEP.toml: a [sweep] table plus shared config tables")->required();
    sweep_cmd->add_option("--out", sweep.out, "Sweep directory (run the same command again to resume)")->capture_default_str();
    sweep_cmd->add_option("--workers", sweep.workers, "Parallel runs (overrides sweep.workers; 0 = one per core)");

    app::FiguresOptions figures;
    auto* figures_cmd = cli.add_subcommand("figures", "Paper Figs. 2-8 (PNG + PDF) from finished sweeps and analysed field runs");
    figures_cmd->add_option("--results", figures.results, "Directory holding instability/, drag-ellipse/, drag-circle/, fields-flow/, fields-stress/")
        ->capture_default_str();
    figures_cmd->add_option("--out", figures.out, "Where the figures go")->capture_default_str();

    app::FieldsOptions fields;
    auto* fields_cmd = cli.add_subcommand(
        "fields", "Streamlines vs theory, surface stresses, Fourier components, Airy fit (paper Secs. 3.3-3.4) "
                  "from a run with [fields] enabled");
    fields_cmd->add_option("runs", fields.runs, "Run directories (written with --set fields.enabled=true); several: "
                                                "their ensemble average (same set-up, e.g. other seeds)")->required();
    fields_cmd->add_option("--out", fields.out, "Where the analysis goes (default RUN/fields; required for several runs)");
    fields_cmd->add_option("--surface-samples", fields.surface_samples, "Points on the intruder's surface")
        ->capture_default_str()->check(CLI::Range(16, 100000));
    fields_cmd->add_option("--seed-spacing", fields.seed_spacing, "Spacing of the streamlines' upstream seeds [d]")
        ->capture_default_str()->check(CLI::PositiveNumber);
    fields_cmd->add_option("--seed-reach", fields.seed_reach, "Seeds span |y| <= R1 + this [d]")
        ->capture_default_str()->check(CLI::NonNegativeNumber);
    fields_cmd->add_option("--streamline-step", fields.streamline_step, "RK4 arc-length step [d]")
        ->capture_default_str()->check(CLI::PositiveNumber);
    fields_cmd->add_option("--min-density", fields.min_density_fraction,
                           "The simulated flow ends where the density falls below this fraction of its maximum")
        ->capture_default_str()->check(CLI::Range(0.0, 1.0));

    fields_cmd->add_option("--surface-offset", fields.surface_offset,
                           "Sample the stresses on the confocal ellipse this far outside the surface along x [d]")
        ->capture_default_str()->check(CLI::NonNegativeNumber);
    fields_cmd->add_option("--max-harmonic", fields.max_harmonic, "Fourier components n = 0 ... this")
        ->capture_default_str()->check(CLI::Range(3, 100));

    fields_cmd->add_flag("--mirror", fields.mirror,
                         "Average the fields with their mirror image y -> -y (an exact symmetry of the model; needs --out)");

    auto* config_cmd = cli.add_subcommand("config", "Print the default configuration as commented TOML");

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = cli.exit(e);
        return code == 0 ? 0 : 2;
    }
    try {
        if (config_cmd->parsed()) {
            std::cout << app::default_config_text();
            return 0;
        }
        if (sweep_cmd->parsed()) return app::sweep_command(sweep);
        if (figures_cmd->parsed()) return app::figures_command(figures);
        if (fields_cmd->parsed()) return app::fields_command(fields);
        return app::run_command(run);
    } catch (const ConfigError& e) {
        fmt::print(stderr, "graindrag: error: {}\n", e.what());
        return 2;
    } catch (const IoError& e) {
        fmt::print(stderr, "graindrag: error: {}\n", e.what());
        return 2;
    } catch (const SimulationError& e) {
        fmt::print(stderr, "graindrag: simulation stopped: {}\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        fmt::print(stderr, "graindrag: internal error: {}\n", e.what());
        return 1;
    }
}
