// SPDX-License-Identifier: MIT
// Coarse-grained fields of a run: samples of the state in the intruder's frame, their
// accumulator across restarts, and the fields/ outputs (app layer).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "config.hpp"
#include "graindrag/analysis/coarse_grain.hpp"
#include "graindrag/engine/simulation.hpp"

namespace graindrag::app {

/// Samples the grains and contacts of a running simulation every `fields.every` steps from
/// `fields.start_step` on into an analysis::CoarseGrainer, in the frame of the intruder: origin
/// at its centre, rotated by π/2 − θ so that its major axis lies along y (the paper's production
/// orientation), velocities relative to its own. Without an intruder, the lab frame.
/// Grains: the mobile ones (the wall grains are boundary, not material); contacts: all of them,
/// from engine::contact_records (disk pairs along r_i − r_j, grain–intruder and grain–wall-grain
/// contacts too).
class FieldSampler {
public:
    explicit FieldSampler(const FieldsParams& params);

    /// Steps until the next sample after `step` (for the run loop's chunking).
    [[nodiscard]] std::uint64_t steps_to_next(std::uint64_t step) const;
    [[nodiscard]] bool due(std::uint64_t step) const;
    void sample(const engine::Simulation& sim);
    [[nodiscard]] std::size_t snapshots() const { return grainer_.snapshots(); }

    /// The accumulator (sums, snapshot count, sampled steps) in `dir`/fields/sums.bin, written
    /// beside each checkpoint so that a resumed run continues the same averages.
    void save(const std::filesystem::path& run_dir) const;
    /// Load what save() wrote, if present. Throws IoError if it is unreadable or was written for
    /// another grid or kernel (the [fields] keys must not change across a resume).
    void load_if_present(const std::filesystem::path& run_dir);
    /// fields/fields.csv (every node: density, momentum, velocity, stresses), fields/fields.vtk
    /// (ParaView), fields/fields.json (grid, frame, kernel, samples, the run's F_drag and axes).
    void write(const std::filesystem::path& run_dir, const RunConfig& cfg) const;

private:
    FieldsParams params_;
    analysis::CoarseGrainer grainer_;
    std::uint64_t first_sample_ = 0, last_sample_ = 0;
    // Per-sample work arrays, reused.
    std::vector<Vec2> position_, velocity_, end_, branch_, force_;
    std::vector<double> mass_;
};

}  // namespace graindrag::app
