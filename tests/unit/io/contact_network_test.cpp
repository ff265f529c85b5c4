// SPDX-License-Identifier: MIT
// Contact-network files: one VTK line and one CSV row per contact, the right ends, kinds and
// force components.
#include "graindrag/io/contact_network.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../../support/cluster.hpp"
#include "../../support/io_fixtures.hpp"
#include "graindrag/engine/contact_records.hpp"
#include "graindrag/engine/neighbor_list.hpp"

using namespace graindrag;
using namespace graindrag::engine;

namespace {
using support::csv_numbers;
using support::lines_of;
using support::read_all;

class ContactNetwork : public support::TempDirTest {};

}  // namespace

// Two grains at rest pressed together along x (δ = 0.01): one line from r_i to r_j, F·n = k_n δ,
// no tangential force, kind 0; the same as a CSV row with the dumps' ids.
TEST_F(ContactNetwork, TwoGrainsGiveOneLineWithTheNormalForce) {
    State s = support::empty_state(50.0);
    s.disks.add({0.0, 0.0}, 1.0, false);
    s.disks.add({-1.19, 0.0}, 1.4, false);  // r_i + r_j − δ = 1.2 − 0.01
    NeighborList list;
    list.build(s.box, s.disks, s.intruder, 0.3);
    const auto contacts = contact_records(support::paper_params(), s, list);
    ASSERT_EQ(contacts.size(), 1u);
    const std::string vtk = file("c.vtk"), csv = file("c.csv");
    io::write_contacts_vtk(vtk, s, contacts);
    io::write_contacts_csv(csv, s, contacts);
    const auto v = lines_of(read_all(vtk));
    EXPECT_EQ(v[4], "POINTS 2 double");
    EXPECT_EQ(v[5], "0 0 0");
    EXPECT_EQ(v[6], "-1.19 0 0");
    EXPECT_EQ(v[7], "LINES 1 3");
    EXPECT_EQ(v[8], "2 0 1");
    EXPECT_EQ(v[9], "CELL_DATA 1");
    EXPECT_NEAR(std::stod(v[12]), 0.01, 1e-15);  // force_normal = k_n δ
    const auto c = lines_of(read_all(csv));
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0], "id1,id2,kind,x1,y1,x2,y2,fx,fy,force_normal,force_tangential");
    const auto row = csv_numbers(c[1]);
    EXPECT_EQ(row[0], 1.0);
    EXPECT_EQ(row[1], 2.0);
    EXPECT_EQ(row[2], 0.0);
    EXPECT_NEAR(row[7], 0.01, 1e-15);
    EXPECT_NEAR(row[9], 0.01, 1e-15);
    EXPECT_EQ(row[10], 0.0);
}

// A cluster around the ellipse with spinning grains and a fixed grain: every contact is one line
// and one row; each row's ends are |b| apart, its (F·n, F·t) is F in the contact's frame, its
// kind names what it joins (id2 = 0 for the intruder), and the VTK file's sections have the
// sizes its header promises.
TEST_F(ContactNetwork, EveryContactOnceWithItsFrameAndKind) {
    const State s = support::cluster_around_ellipse(4);
    NeighborList list;
    list.build(s.box, s.disks, s.intruder, 0.3);
    const auto contacts = contact_records(support::paper_params(), s, list);
    const std::string vtk = file("c.vtk"), csv = file("c.csv");
    io::write_contacts_vtk(vtk, s, contacts);
    io::write_contacts_csv(csv, s, contacts);
    const auto c = lines_of(read_all(csv));
    ASSERT_EQ(c.size(), contacts.size() + 1);
    int kinds[3] = {0, 0, 0};
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        const auto row = csv_numbers(c[k + 1]);
        const ContactRecord& rec = contacts[k];
        EXPECT_EQ(row[0], rec.i + 1.0);
        const Vec2 d{row[3] - row[5], row[4] - row[6]};
        EXPECT_NEAR(norm(d), norm(rec.branch), 1e-12);
        const Vec2 n = (1.0 / norm(d)) * d;
        EXPECT_NEAR(row[9] * n.x - row[10] * n.y, rec.force.x, 1e-12);  // F = F_n n + F_t t, t = ẑ × n
        EXPECT_NEAR(row[9] * n.y + row[10] * n.x, rec.force.y, 1e-12);
        const int kind = static_cast<int>(row[2]);
        ++kinds[kind];
        EXPECT_EQ(kind == 2, row[1] == 0.0) << "row " << k;
        if (kind == 1) {
            EXPECT_TRUE(s.disks.is_fixed(rec.j) || s.disks.is_fixed(rec.i));
        }
    }
    EXPECT_GT(kinds[0], 50);
    EXPECT_EQ(kinds[2], std::count_if(contacts.begin(), contacts.end(),
                                      [](const ContactRecord& r) { return r.j == intruder_key; }));
    EXPECT_GE(kinds[2], 3);
    EXPECT_GE(kinds[1], 1);  // the cluster's grain on its fixed grain
    const auto v = lines_of(read_all(vtk));
    const std::size_t n = contacts.size();
    EXPECT_EQ(v[4], "POINTS " + std::to_string(2 * n) + " double");
    EXPECT_EQ(v[5 + 2 * n], "LINES " + std::to_string(n) + " " + std::to_string(3 * n));
    EXPECT_EQ(v[6 + 3 * n], "CELL_DATA " + std::to_string(n));
    EXPECT_EQ(v.size(), 7 + 3 * n + 4 * (n + 2));  // header, points, lines, four scalar sections
}
