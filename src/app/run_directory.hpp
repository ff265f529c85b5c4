// SPDX-License-Identifier: MIT
// Layout of a run's output directory and its manifest (app layer).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace graindrag::app {

/// Paths inside one run directory (README "Outputs").
struct RunDirectory {
    std::filesystem::path root;
    [[nodiscard]] std::filesystem::path config() const { return root / "config.toml"; }
    [[nodiscard]] std::filesystem::path manifest() const { return root / "manifest.json"; }
    [[nodiscard]] std::filesystem::path timeseries() const { return root / "timeseries.csv"; }
    [[nodiscard]] std::filesystem::path checkpoint() const { return root / "checkpoint.bin"; }
    [[nodiscard]] std::filesystem::path snapshots() const { return root / "snapshots"; }
    [[nodiscard]] std::filesystem::path initial_data() const { return root / "initial.data"; }
    /// graindrag's grain id against the input file's, when init.renumber reordered them.
    [[nodiscard]] std::filesystem::path renumbering() const { return root / "renumbering.csv"; }
    [[nodiscard]] std::filesystem::path final_data() const { return root / "final.data"; }
    [[nodiscard]] std::filesystem::path summary() const { return root / "summary.json"; }

    /// Create the directory (after every check passed); `force` replaces an existing one.
    void create(bool force) const;
};

/// Write `j` to `path` (pretty-printed), replacing it atomically.
void write_json(const std::filesystem::path& path, const nlohmann::json& j);
/// Read a JSON file; throws IoError naming the path.
nlohmann::json read_json(const std::filesystem::path& path);
/// Whole file as a string; throws IoError naming the path.
std::string read_text(const std::filesystem::path& path);

}  // namespace graindrag::app
