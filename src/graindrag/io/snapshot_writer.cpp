// SPDX-License-Identifier: MIT
// LAMMPS dump frames and legacy VTK POLYDATA writers, formatted in pieces of about 1 MiB
// (text_writer.hpp); a failing stream is reported at the end of each file.
#include "graindrag/io/snapshot_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <numbers>

#include "graindrag/core/error.hpp"
#include "graindrag/io/text_writer.hpp"
#include "graindrag/io/lammps_data.hpp"

namespace graindrag::io {
namespace {

constexpr std::size_t kOutlinePoints = 128;

}  // namespace

void write_lammps_dump(std::ostream& os, const engine::State& s) {
    const engine::Disks& d = s.disks;
    const LammpsBounds b = lammps_bounds(s.box);
    ChunkedTextWriter out(os, "LAMMPS dump");
    out.print("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", s.step, d.size());
    out.print("ITEM: BOX BOUNDS pp {} pp\n", s.box.periodic_y ? "pp" : "ff");
    out.print("{} {}\n{} {}\n-0.5 0.5\n", b.xlo, b.xhi, b.ylo,
              b.yhi);
    out.write("ITEM: ATOMS id type radius x y z vx vy omegaz ix\n");
    for (std::size_t i = 0; i < d.size(); ++i)
        out.print("{} {} {} {} {} 0 {} {} {} {}\n", i + 1,
              lammps_atom_type(d, i), d.radius[i], d.position[i].x, d.position[i].y,
              d.velocity[i].x, d.velocity[i].y, d.angular_velocity[i], d.image_x[i]);
    out.finish();
}

void write_vtk(const std::string& path, const engine::State& s) {
    const engine::Disks& d = s.disks;
    const std::size_t n = d.size();
    TextFileWriter out(path);
    out.print("# vtk DataFile Version 3.0\ngraindrag grains: step {}, time {}\n"
              "ASCII\nDATASET POLYDATA\nPOINTS {} double\n",
              s.step, s.time, n);
    for (std::size_t i = 0; i < n; ++i)
        out.print("{} {} 0\n", d.position[i].x, d.position[i].y);
    out.print("VERTICES {} {}\n", n, 2 * n);
    for (std::size_t i = 0; i < n; ++i) out.print("1 {}\n", i);
    out.print("POINT_DATA {}\nSCALARS radius double 1\nLOOKUP_TABLE default\n", n);
    for (std::size_t i = 0; i < n; ++i) out.print("{}\n", d.radius[i]);
    out.write("SCALARS type int 1\nLOOKUP_TABLE default\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{}\n", lammps_atom_type(d, i));
    out.write("SCALARS omega double 1\nLOOKUP_TABLE default\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{}\n", d.angular_velocity[i]);
    out.write("VECTORS velocity double\n");
    for (std::size_t i = 0; i < n; ++i)
        out.print("{} {} 0\n", d.velocity[i].x, d.velocity[i].y);
    out.finish();
}

void write_intruder_vtk(const std::string& path, const engine::State& s) {
    const engine::Intruder& in = s.intruder;
    TextFileWriter out(path);
    out.write("# vtk DataFile Version 3.0\n");
    if (!in.present) {
        out.print("graindrag intruder: step {}, none present\nASCII\nDATASET POLYDATA\n"
                  "POINTS 0 double\n",
              s.step);
        out.finish();
        return;
    }
    Vec2 centre = in.position;
    centre.x = std::remainder(centre.x, s.box.length_x);
    if (s.box.periodic_y) centre.y = std::remainder(centre.y, s.box.length_y);
    out.print("graindrag intruder: step {}, time {}, R1 {}, R2 {}, "
              "centre {} {}, angle {}\nASCII\nDATASET POLYDATA\n"
              "POINTS {} double\n",
              s.step, s.time, in.semi_major, in.semi_minor, centre.x, centre.y, in.angle,
              kOutlinePoints);
    const double c = std::cos(in.angle), sn = std::sin(in.angle);
    for (std::size_t k = 0; k < kOutlinePoints; ++k) {
        const double t = 2.0 * std::numbers::pi * static_cast<double>(k) /
                static_cast<double>(kOutlinePoints);
        const double bx = in.semi_major * std::cos(t), by = in.semi_minor * std::sin(t);
        out.print("{} {} 0\n", centre.x + c * bx - sn * by,
              centre.y + sn * bx + c * by);
    }
    // One closed polyline: 129 indices, the first point repeated at the end.
    out.print("LINES 1 {}\n{}", kOutlinePoints + 2, kOutlinePoints + 1);
    for (std::size_t k = 0; k < kOutlinePoints; ++k) out.print(" {}", k);
    out.write(" 0\n");
    out.finish();
}

}  // namespace graindrag::io
