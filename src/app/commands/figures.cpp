// SPDX-License-Identifier: MIT
// `graindrag figures`: the paper's figures from the CSV tables of finished sweeps and field runs
// (app layer).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "graindrag/core/error.hpp"

namespace graindrag::app {
namespace {
namespace fs = std::filesystem;

/// Run one figure script with Debian's python3 (matplotlib); returns its exit status.
int python(const std::string& script, const std::string& args) {
    const std::string cmd = fmt::format("/usr/bin/python3 {}/{} {}", GRAINDRAG_FIGURE_SCRIPTS, script, args);
    fmt::print(stderr, "figures: {}\n", cmd);
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : 1;
}
}  // namespace

int figures_command(const FiguresOptions& opt) {
    const fs::path results = opt.results, out = opt.out;
    fs::create_directories(out);
    int made = 0, failed = 0;
    // Fig. 2: θ(t*) of every run of the instability sweep.
    if (fs::exists(results / "instability" / "points")) {
        std::string inputs;
        for (const auto& p : fs::directory_iterator(results / "instability" / "points"))
            if (fs::exists(p.path() / "timeseries.csv")) inputs += fmt::format(" {}", (p.path() / "timeseries.csv").string());
        if (!inputs.empty()) {
            (python("fig02_theta.py", fmt::format("--input{} --output {}", inputs, (out / "fig02_theta.png").string())) == 0
                 ? made : failed)++;
        }
    }
    // Fig. 3: drag law of the ellipse and the D = 15 d circle.
    std::string sweeps, labels;
    for (const auto& [dir, label] : {std::pair{"drag-ellipse", "ellipse"}, std::pair{"drag-circle", "circle_D15"}})
        if (fs::exists(results / dir / "sweep.csv")) {
            sweeps += fmt::format(" {}", (results / dir).string());
            labels += fmt::format(" {}", label);
        }
    if (!sweeps.empty())
        (python("fig03_drag_law.py", fmt::format("--sweep{} --label{} --output {}", sweeps, labels,
                                                 (out / "fig03_drag_law.png").string())) == 0 ? made : failed)++;
    // Figs. 4–8: the runs of configs/fields_flow.toml and configs/fields_stress.toml, analysed by
    // `graindrag fields` (fields/streamlines.csv, surface.csv, fourier.csv, airy_field.csv).
    std::string field_args;
    if (fs::exists(results / "fields-flow" / "fields" / "streamlines.csv"))
        field_args += fmt::format(" --flow {}", (results / "fields-flow").string());
    if (fs::exists(results / "fields-stress" / "fields" / "airy_field.csv"))
        field_args += fmt::format(" --stress {}", (results / "fields-stress").string());
    if (!field_args.empty())
        (python("fig_fields.py", fmt::format("{} --out {}", field_args, out.string())) == 0 ? made : failed)++;
    if (made + failed == 0)
        throw ConfigError(fmt::format("--results {}: no finished sweeps (instability, drag-ellipse, drag-circle) "
                                      "or analysed field runs (fields-flow, fields-stress) there; run the sweeps in "
                                      "configs/sweeps and the runs of configs/fields_*.toml first", results.string()));
    fmt::print("figures: {} written to {}, {} failed\n", made, out.string(), failed);
    return failed == 0 ? 0 : 1;
}

}  // namespace graindrag::app
