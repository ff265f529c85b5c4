// SPDX-License-Identifier: MIT
// Timeseries CSV writer (io layer).
#include "graindrag/io/timeseries.hpp"

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "graindrag/core/error.hpp"

namespace graindrag::io {

TimeseriesWriter::TimeseriesWriter(const std::string& path, bool append)
    : os_(path, append ? std::ios::app : std::ios::trunc), path_(path) {
    if (!os_) throw IoError(fmt::format("{}: cannot open for writing", path));
    // A run killed before its first flush leaves an empty file: appending then needs the header.
    std::error_code ec;
    const bool empty = !append || std::filesystem::file_size(path, ec) == 0 || ec;
    if (empty) {
        os_ << "step,t,x,y,theta,vx,vy,omega,fx,fy,torque,n_contacts,kinetic_energy,"
               "rotational_energy,max_overlap,n_grain_contacts\n";
        os_.flush();
    }
}

void TimeseriesWriter::write(const engine::Simulation& sim) {
    const auto& s = sim.state();
    const auto& b = s.intruder;
    const auto o = sim.observe();
    fmt::print(os_, "{},{:.10g},{:.12g},{:.12g},{:.12g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.9g},{:.9g},{:.6g},{}\n",
               s.step, s.time, b.position.x, b.position.y, b.angle, b.velocity.x, b.velocity.y,
               b.angular_velocity, b.contact_force.x, b.contact_force.y, b.contact_torque,
               b.n_contacts, o.kinetic_energy, o.rotational_energy, o.max_overlap, o.n_contacts);
    if (!os_) throw IoError(fmt::format("{}: write failed", path_));
}

}  // namespace graindrag::io
