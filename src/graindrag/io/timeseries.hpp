// SPDX-License-Identifier: MIT
// timeseries.csv: one row of intruder and bed observables per output interval (io layer).
#pragma once

#include <fstream>
#include <string>

#include "graindrag/engine/simulation.hpp"

namespace graindrag::io {

/// Appends rows to timeseries.csv. Columns (units in docs/NOTATION.md):
/// step,t,x,y,theta,vx,vy,omega,fx,fy,torque,n_contacts,kinetic_energy,rotational_energy,
/// max_overlap,n_grain_contacts. x, y: intruder centre (unwrapped); fx, fy, torque: the
/// grains' contact force and torque on the intruder. θ is unwrapped (it can exceed ±π).
/// With `bed_stress` (output.bed_stress) four more columns: stress_xx, stress_yy, stress_xy,
/// stress_yx, the bed's mean contact stress over the box (engine::mean_contact_stress of the
/// contacts at the row's step, compressive-positive) [k_n]; each row then costs one pass over
/// the contacts.
class TimeseriesWriter {
public:
    /// Opens `path`; `append` continues an existing file (restart) without a new header, and
    /// throws ConfigError (require_columns) if that file's header has other columns.
    TimeseriesWriter(const std::string& path, bool append, bool bed_stress = false);
    void write(const engine::Simulation& sim);
    void flush() { os_.flush(); }
    /// The header line (without its newline).
    [[nodiscard]] static std::string header(bool bed_stress);
    /// Throws ConfigError if the file at `path` exists, is not empty, and its header is not
    /// header(bed_stress): naming output.bed_stress and the value the run began with when the
    /// header is the other one, the file when it is neither. A resume must write the columns the
    /// run began with. A missing or empty file (a run killed before its first flush) passes.
    static void require_columns(const std::string& path, bool bed_stress);

private:
    std::ofstream os_;
    std::string path_;
    bool bed_stress_ = false;
};

}  // namespace graindrag::io
