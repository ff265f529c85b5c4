// SPDX-License-Identifier: MIT
// Contact-network writers: VTK lines and CSV rows, one per touching contact (io layer).
#include "graindrag/io/contact_network.hpp"

#include <cmath>

#include "graindrag/io/text_writer.hpp"

namespace graindrag::io {
namespace {

/// The contact's two ends, its normal and tangential force.
struct ContactGeometry {
    Vec2 end_i, end_j;
    double force_normal = 0.0, force_tangential = 0.0;
};

ContactGeometry geometry_of(const engine::State& s, const engine::ContactRecord& c) {
    const Vec2 r_i = s.disks.position[c.i];
    const Vec2 n = (1.0 / norm(c.branch)) * c.branch;
    return {r_i, r_i - c.branch, dot(c.force, n), dot(c.force, perp(n))};
}

}  // namespace

ContactKind contact_kind(const engine::State& s, const engine::ContactRecord& c) {
    if (c.j == engine::intruder_key) return ContactKind::intruder;
    return s.disks.is_fixed(c.j) || s.disks.is_fixed(c.i) ? ContactKind::wall : ContactKind::grains;
}

void write_contacts_vtk(const std::string& path, const engine::State& s,
                        const std::vector<engine::ContactRecord>& contacts) {
    const std::size_t n = contacts.size();
    TextFileWriter out(path);
    out.print("# vtk DataFile Version 3.0\ngraindrag contacts: step {}, time {}\n"
              "ASCII\nDATASET POLYDATA\nPOINTS {} double\n",
              s.step, s.time, 2 * n);
    std::vector<ContactGeometry> g;
    g.reserve(n);
    for (const auto& c : contacts) {
        g.push_back(geometry_of(s, c));
        out.print("{} {} 0\n{} {} 0\n", g.back().end_i.x, g.back().end_i.y, g.back().end_j.x, g.back().end_j.y);
    }
    out.print("LINES {} {}\n", n, 3 * n);
    for (std::size_t k = 0; k < n; ++k) out.print("2 {} {}\n", 2 * k, 2 * k + 1);
    out.print("CELL_DATA {}\nSCALARS force_normal double 1\nLOOKUP_TABLE default\n", n);
    for (const auto& e : g) out.print("{}\n", e.force_normal);
    out.write("SCALARS force_tangential double 1\nLOOKUP_TABLE default\n");
    for (const auto& e : g) out.print("{}\n", e.force_tangential);
    out.write("SCALARS force_magnitude double 1\nLOOKUP_TABLE default\n");
    for (const auto& c : contacts) out.print("{}\n", norm(c.force));
    out.write("SCALARS kind int 1\nLOOKUP_TABLE default\n");
    for (const auto& c : contacts) out.print("{}\n", static_cast<int>(contact_kind(s, c)));
    out.finish();
}

void write_contacts_csv(const std::string& path, const engine::State& s,
                        const std::vector<engine::ContactRecord>& contacts) {
    TextFileWriter out(path);
    out.write("id1,id2,kind,x1,y1,x2,y2,fx,fy,force_normal,force_tangential\n");
    for (const auto& c : contacts) {
        const ContactGeometry g = geometry_of(s, c);
        const std::size_t id2 = c.j == engine::intruder_key ? 0 : static_cast<std::size_t>(c.j) + 1;
        out.print("{},{},{},{},{},{},{},{},{},{},{}\n", c.i + 1, id2, static_cast<int>(contact_kind(s, c)),
                  g.end_i.x, g.end_i.y, g.end_j.x, g.end_j.y, c.force.x, c.force.y, g.force_normal,
                  g.force_tangential);
    }
    out.finish();
}

}  // namespace graindrag::io
