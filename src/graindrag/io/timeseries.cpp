// SPDX-License-Identifier: MIT
// Timeseries CSV writer (io layer).
#include "graindrag/io/timeseries.hpp"

#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "graindrag/core/error.hpp"
#include "graindrag/engine/contact_records.hpp"

namespace graindrag::io {

std::string TimeseriesWriter::header(bool bed_stress) {
    std::string h = "step,t,x,y,theta,vx,vy,omega,fx,fy,torque,n_contacts,kinetic_energy,"
                    "rotational_energy,max_overlap,n_grain_contacts";
    if (bed_stress) h += ",stress_xx,stress_yy,stress_xy,stress_yx";
    return h;
}

void TimeseriesWriter::require_columns(const std::string& path, bool bed_stress) {
    std::ifstream in(path);
    std::string first;
    if (!in || !std::getline(in, first) || first.empty()) return;  // nothing written yet
    if (first == header(bed_stress)) return;
    if (first == header(!bed_stress))
        throw ConfigError(fmt::format("output.bed_stress = {}: must be {}, the value the run began with "
                                      "({} has {} stress columns)",
                                      bed_stress, !bed_stress, path, bed_stress ? "no" : "its"));
    throw ConfigError(fmt::format("{}: its first line is not a graindrag timeseries header (\"{}\"); "
                                  "resume only a run directory graindrag wrote", path, first.substr(0, 120)));
}

TimeseriesWriter::TimeseriesWriter(const std::string& path, bool append, bool bed_stress)
    : path_(path), bed_stress_(bed_stress) {
    if (append) require_columns(path, bed_stress);
    os_.open(path, append ? std::ios::app : std::ios::trunc);
    if (!os_) throw IoError(fmt::format("{}: cannot open for writing", path));
    // A run killed before its first flush leaves an empty file: appending then needs the header.
    std::error_code ec;
    const bool empty = !append || std::filesystem::file_size(path, ec) == 0 || ec;
    if (empty) {
        os_ << header(bed_stress) << '\n';
        os_.flush();
    }
}

void TimeseriesWriter::write(const engine::Simulation& sim) {
    const auto& s = sim.state();
    const auto& b = s.intruder;
    const auto o = sim.observe();
    fmt::print(os_, "{},{:.10g},{:.12g},{:.12g},{:.12g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.9g},{:.9g},{:.6g},{}",
               s.step, s.time, b.position.x, b.position.y, b.angle, b.velocity.x, b.velocity.y,
               b.angular_velocity, b.contact_force.x, b.contact_force.y, b.contact_torque,
               b.n_contacts, o.kinetic_energy, o.rotational_energy, o.max_overlap, o.n_contacts);
    if (bed_stress_) {
        // Seventeen significant digits: the LAMMPS cross-check compares them to round-off.
        const auto records = engine::contact_records(sim.params(), s, sim.neighbor_list());
        const auto st = engine::mean_contact_stress(records, s.box.area());
        fmt::print(os_, ",{:.17g},{:.17g},{:.17g},{:.17g}", st.xx, st.yy, st.xy, st.yx);
    }
    os_ << '\n';
    if (!os_) throw IoError(fmt::format("{}: write failed", path_));
}

}  // namespace graindrag::io
