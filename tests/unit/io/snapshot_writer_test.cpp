// SPDX-License-Identifier: MIT
// Snapshot writers: LAMMPS dump frames parse (items, counts, values, appended frames), the
// grain VTK file has one point/vertex/datum per disk, the intruder outline is a closed ellipse.
#include "graindrag/io/snapshot_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../../support/io_fixtures.hpp"
#include "graindrag/core/error.hpp"

namespace graindrag::io {
namespace {

using support::lines_of;
using support::read_all;
using support::small_io_state;

class SnapshotWriterTest : public support::TempDirTest {};

TEST(SnapshotWriter, DumpFrameHasTheLammpsItemsAndParses) {
    const auto s = small_io_state(false);
    std::ostringstream os;
    write_lammps_dump(os, s);
    const auto l = lines_of(os.str());
    ASSERT_EQ(l.size(), 9u + 7u);
    EXPECT_EQ(l[0], "ITEM: TIMESTEP");
    EXPECT_EQ(l[1], "250");
    EXPECT_EQ(l[2], "ITEM: NUMBER OF ATOMS");
    EXPECT_EQ(l[3], "7");
    EXPECT_EQ(l[4], "ITEM: BOX BOUNDS pp ff pp");
    EXPECT_EQ(l[8], "ITEM: ATOMS id type radius x y z vx vy omegaz ix");
    double lo = 0, hi = 0;
    std::istringstream(l[5]) >> lo >> hi;
    EXPECT_EQ(lo, -6.15);
    EXPECT_EQ(hi, 6.15);
    std::istringstream(l[6]) >> lo >> hi;
    EXPECT_EQ(lo, -(5.35 + 1.0));  // walls: widened by 1 d as in the data file
    EXPECT_EQ(hi, 5.35 + 1.0);
    std::istringstream(l[7]) >> lo >> hi;
    EXPECT_EQ(lo, -0.5);
    EXPECT_EQ(hi, 0.5);
    const int expected_type[7] = {1, 1, 2, 2, 3, 3, 3};
    for (std::size_t i = 0; i < 7; ++i) {
        SCOPED_TRACE(i);
        std::istringstream is(l[9 + i]);
        long id = 0, type = 0, ix = 0;
        double radius = 0, x = 0, y = 0, z = 1, vx = 0, vy = 0, omega = 0;
        is >> id >> type >> radius >> x >> y >> z >> vx >> vy >> omega >> ix;
        ASSERT_FALSE(is.fail());
        std::string rest;
        EXPECT_FALSE(is >> rest) << "extra column '" << rest << "'";
        EXPECT_EQ(id, static_cast<long>(i + 1));
        EXPECT_EQ(type, expected_type[i]);
        EXPECT_EQ(radius, s.disks.radius[i]);
        EXPECT_EQ(x, s.disks.position[i].x);
        EXPECT_EQ(y, s.disks.position[i].y);
        EXPECT_EQ(z, 0.0);
        EXPECT_EQ(vx, s.disks.velocity[i].x);
        EXPECT_EQ(vy, s.disks.velocity[i].y);
        EXPECT_EQ(omega, s.disks.angular_velocity[i]);
        EXPECT_EQ(ix, s.disks.image_x[i]);
    }
}

TEST(SnapshotWriter, PeriodicDumpFramesAppend) {
    auto s = small_io_state(true);
    std::ostringstream os;
    write_lammps_dump(os, s);
    s.step = 500;
    write_lammps_dump(os, s);
    const auto l = lines_of(os.str());
    ASSERT_EQ(l.size(), 2u * (9u + 7u));
    EXPECT_EQ(l[4], "ITEM: BOX BOUNDS pp pp pp");
    EXPECT_EQ(l[16], "ITEM: TIMESTEP");
    EXPECT_EQ(l[17], "500");
    double lo = 0, hi = 0;
    std::istringstream(l[6]) >> lo >> hi;
    EXPECT_EQ(lo, -5.35);
    EXPECT_EQ(hi, 5.35);
}

TEST(SnapshotWriter, FailedStreamThrows) {
    std::ostringstream os;
    os.setstate(std::ios::badbit);
    EXPECT_THROW(write_lammps_dump(os, small_io_state(false)), IoError);
}

TEST_F(SnapshotWriterTest, VtkHasOnePointVertexAndDatumPerDisk) {
    const auto s = small_io_state(false);
    const auto path = file("grains.vtk");
    write_vtk(path, s);
    const auto l = lines_of(read_all(path));
    ASSERT_GE(l.size(), 5u);
    EXPECT_EQ(l[0], "# vtk DataFile Version 3.0");
    EXPECT_EQ(l[2], "ASCII");
    EXPECT_EQ(l[3], "DATASET POLYDATA");
    EXPECT_EQ(l[4], "POINTS 7 double");
    const auto at = [&](const std::string& header) {
        for (std::size_t k = 0; k < l.size(); ++k)
            if (l[k] == header) return k;
        ADD_FAILURE() << "no line '" << header << "'";
        return l.size();
    };
    const std::size_t vertices = at("VERTICES 7 14");
    EXPECT_EQ(vertices, 5u + 7u);
    EXPECT_EQ(l[vertices + 1], "1 0");
    EXPECT_EQ(l[vertices + 7], "1 6");
    const std::size_t point_data = at("POINT_DATA 7");
    EXPECT_EQ(point_data, vertices + 8);
    const std::size_t radius = at("SCALARS radius double 1");
    const std::size_t type = at("SCALARS type int 1");
    const std::size_t omega = at("SCALARS omega double 1");
    const std::size_t velocity = at("VECTORS velocity double");
    EXPECT_EQ(radius, point_data + 1);
    EXPECT_EQ(type, radius + 2 + 7);
    EXPECT_EQ(omega, type + 2 + 7);
    EXPECT_EQ(velocity, omega + 2 + 7);
    EXPECT_EQ(l.size(), velocity + 1 + 7);
    EXPECT_EQ(l[type + 2], "1");
    EXPECT_EQ(l[type + 4], "2");
    EXPECT_EQ(l[type + 8], "3");
    double x = 0, y = 0, z = 1;
    std::istringstream(l[5]) >> x >> y >> z;
    EXPECT_EQ(x, s.disks.position[0].x);
    EXPECT_EQ(y, s.disks.position[0].y);
    EXPECT_EQ(z, 0.0);
}

TEST_F(SnapshotWriterTest, IntruderOutlineIsAClosedEllipseInsideTheBox) {
    const auto s = small_io_state(false);
    const auto path = file("intruder.vtk");
    write_intruder_vtk(path, s);
    const auto l = lines_of(read_all(path));
    ASSERT_EQ(l.size(), 5u + 128u + 2u);
    EXPECT_EQ(l[3], "DATASET POLYDATA");
    EXPECT_EQ(l[4], "POINTS 128 double");
    EXPECT_EQ(l[5 + 128], "LINES 1 130");
    std::istringstream conn(l[5 + 129]);
    std::vector<long> idx;
    for (long v = 0; conn >> v;) idx.push_back(v);
    ASSERT_EQ(idx.size(), 130u);
    EXPECT_EQ(idx[0], 129);
    for (long k = 0; k < 128; ++k) EXPECT_EQ(idx[static_cast<std::size_t>(k + 1)], k);
    EXPECT_EQ(idx[129], 0);

    const double cx = 1.25, cy = 0.5;  // x wrapped from 3 L_x + 1.25
    const double c = std::cos(s.intruder.angle), sn = std::sin(s.intruder.angle);
    for (std::size_t k = 0; k < 128; ++k) {
        double x = 0, y = 0, z = 1;
        std::istringstream(l[5 + k]) >> x >> y >> z;
        const double bx = c * (x - cx) + sn * (y - cy), by = -sn * (x - cx) + c * (y - cy);
        EXPECT_NEAR(bx * bx / 9.0 + by * by / 2.25, 1.0, 1e-12) << k;
        EXPECT_EQ(z, 0.0);
    }
}

TEST_F(SnapshotWriterTest, NoIntruderGivesAnEmptyDataset) {
    auto s = small_io_state(true);
    s.intruder.present = false;
    const auto path = file("none.vtk");
    write_intruder_vtk(path, s);
    const auto l = lines_of(read_all(path));
    ASSERT_EQ(l.size(), 5u);
    EXPECT_EQ(l[4], "POINTS 0 double");
}

TEST_F(SnapshotWriterTest, UnwritablePathNamesThePath) {
    const auto path = file("no_such_dir/x.vtk");
    try {
        write_vtk(path, small_io_state(false));
        ADD_FAILURE() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
}

}  // namespace
}  // namespace graindrag::io
