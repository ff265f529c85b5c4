// SPDX-License-Identifier: MIT
// LAMMPS data files: exact write → read round trips (walls and periodic boxes), reading a
// foreign off-centre file with image flags and skipped sections, and the error messages.
#include "graindrag/io/lammps_data.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../../support/io_fixtures.hpp"
#include "graindrag/core/error.hpp"

namespace graindrag::io {
namespace {

using support::expect_same_grains;
using support::io_error_of;
using support::read_all;
using support::small_io_state;

class LammpsDataTest : public support::TempDirTest {};




/// The two numbers of the header line ending in `keywords` ("xlo xhi", ...).
std::pair<double, double> bounds_line(const std::string& text, const std::string& keywords) {
    const auto end = text.find(" " + keywords + "\n");
    if (end == std::string::npos) return {0.0, 0.0};
    const auto start = text.rfind('\n', end) + 1;
    std::istringstream is(text.substr(start, end - start));
    std::pair<double, double> b;
    is >> b.first >> b.second;
    return b;
}

TEST_F(LammpsDataTest, WallBoxRoundTripIsExact) {
    const auto s = small_io_state(false);
    const auto path = file("walls.data");
    write_lammps_data(path, s);
    const LoadedData d = read_lammps_data(path, false);
    EXPECT_EQ(d.box.length_x, s.box.length_x);
    EXPECT_EQ(d.box.length_y, s.box.length_y);
    EXPECT_FALSE(d.box.periodic_y);
    expect_same_grains(s, d.grains);
}

TEST_F(LammpsDataTest, PeriodicBoxRoundTripIsExact) {
    const auto s = small_io_state(true);
    const auto path = file("periodic.data");
    write_lammps_data(path, s);
    const LoadedData d = read_lammps_data(path, true);
    EXPECT_EQ(d.box.length_x, s.box.length_x);
    EXPECT_EQ(d.box.length_y, s.box.length_y);
    EXPECT_TRUE(d.box.periodic_y);
    expect_same_grains(s, d.grains);
}

TEST_F(LammpsDataTest, WallMarginRoundTripIsExactWhenTheBoundRounds) {
    // L_y/2 + 1 crosses a binade (63.85 → 64.85), so yhi − ylo − 2 is off in the last bit;
    // the recorded exact length restores it.
    const auto s = small_io_state(false, 12.3, 127.7);
    const auto path = file("rounding.data");
    write_lammps_data(path, s);
    const LoadedData d = read_lammps_data(path, false);
    EXPECT_EQ(d.box.length_y, 127.7);
    expect_same_grains(s, d.grains);
}

TEST_F(LammpsDataTest, FileIsSelfDescribingForLammps) {
    const auto path = file("walls.data");
    write_lammps_data(path, small_io_state(false));
    const std::string text = read_all(path);
    EXPECT_NE(text.find("written by graindrag"), std::string::npos);
    EXPECT_NE(text.find("set type * density/disc 1.2732395447351628"), std::string::npos);
    EXPECT_NE(text.find("nve/sphere disc"), std::string::npos);
    EXPECT_NE(text.find("intruder is not written"), std::string::npos);
    EXPECT_NE(text.find("widened by 1 d"), std::string::npos);
    EXPECT_NE(text.find("\n7 atoms\n3 atom types\n"), std::string::npos);
    EXPECT_EQ(bounds_line(text, "xlo xhi"), (std::pair{-6.15, 6.15}));
    EXPECT_EQ(bounds_line(text, "ylo yhi"), (std::pair{-(5.35 + 1.0), 5.35 + 1.0}));
    EXPECT_NE(text.find("\n-0.5 0.5 zlo zhi\n"), std::string::npos);
    EXPECT_NE(text.find("\nAtoms # sphere\n\n"), std::string::npos);
    EXPECT_NE(text.find("\nVelocities\n\n"), std::string::npos);
    // Types 1 small, 2 large, 3 fixed; density 4/π on every line.
    EXPECT_NE(text.find("\n1 1 1 1.2732395447351628 "), std::string::npos);
    EXPECT_NE(text.find("\n3 2 1.4 1.2732395447351628 "), std::string::npos);
    EXPECT_NE(text.find("\n7 3 1 1.2732395447351628 "), std::string::npos);
    // Comments only in the header, where LAMMPS strips them.
    const auto atoms = text.find("Atoms # sphere");
    EXPECT_EQ(text.find('#', atoms + 8), std::string::npos);

    const auto periodic = file("periodic.data");
    write_lammps_data(periodic, small_io_state(true));
    const std::string ptext = read_all(periodic);
    EXPECT_EQ(ptext.find("widened"), std::string::npos);
    EXPECT_EQ(bounds_line(ptext, "ylo yhi"), (std::pair{-5.35, 5.35}));
}

TEST_F(LammpsDataTest, ForeignOffCentreFileIsCentredAndKeepsItsYLength) {
    const auto path = write_text("foreign.data",
                                 "LAMMPS data file via write_data, version 2Aug2023\n"
                                 "\n"
                                 "3 atoms\n"
                                 "3 atom types\n"
                                 "0 bonds\n"
                                 "\n"
                                 "0.0 10.0 xlo xhi\n"
                                 "2.0 10.0 ylo yhi  # with a comment\n"
                                 "-0.5 0.5 zlo zhi\n"
                                 "0 0 0 xy xz yz\n"
                                 "\n"
                                 "Masses\n"
                                 "\n"
                                 "1 1\n2 1.96\n3 1\n"
                                 "\n"
                                 "Atoms # sphere\n"
                                 "\n"
                                 "3 3 1 1.2732395447351628 5 2.5 0 0 0 0\n"
                                 "1 1 1 1 1.5 4 0 1 0 0\n"
                                 "2 2 1.4 1 9.5 9.25 0\n");
    const LoadedData d = read_lammps_data(path, false);
    EXPECT_EQ(d.box.length_x, 10.0);
    EXPECT_EQ(d.box.length_y, 8.0);  // not written by graindrag: no margin is subtracted
    ASSERT_EQ(d.grains.size(), 3u);
    // Sorted by id, shifted by −(5, 6), no Velocities section → zero velocities.
    EXPECT_EQ(d.grains[0].position.x, -3.5);
    EXPECT_EQ(d.grains[0].position.y, -2.0);
    EXPECT_FALSE(d.grains[0].fixed);
    EXPECT_EQ(d.grains[1].position.x, 4.5);
    EXPECT_EQ(d.grains[1].position.y, 3.25);
    EXPECT_EQ(d.grains[1].diameter, 1.4);
    EXPECT_EQ(d.grains[2].position.x, 0.0);
    EXPECT_EQ(d.grains[2].position.y, -3.5);
    EXPECT_TRUE(d.grains[2].fixed);
    for (const auto& g : d.grains) {
        EXPECT_EQ(g.velocity.x, 0.0);
        EXPECT_EQ(g.angular_velocity, 0.0);
    }
}

TEST_F(LammpsDataTest, PeriodicReadWrapsPositionsOutsideTheCell) {
    const auto path = write_text("outside.data",
                                 "title\n2 atoms\n1 atom types\n-5 5 xlo xhi\n-4 4 ylo yhi\n"
                                 "Atoms\n1 1 1 1 5.5 -4.5 0\n2 1 1 1 -1 4 0\n");
    const LoadedData d = read_lammps_data(path, true);
    ASSERT_EQ(d.grains.size(), 2u);
    EXPECT_EQ(d.grains[0].position.x, -4.5);
    EXPECT_EQ(d.grains[0].position.y, 3.5);
    EXPECT_EQ(d.grains[1].position.x, -1.0);
    EXPECT_EQ(d.grains[1].position.y, -4.0);
    EXPECT_FALSE(d.grains[0].fixed);  // only type 3 is fixed
}

TEST_F(LammpsDataTest, MissingFileNamesThePath) {
    const auto path = file("does_not_exist.data");
    const auto msg = io_error_of([&] { (void)read_lammps_data(path, false); });
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("no such file"), std::string::npos) << msg;
}

TEST_F(LammpsDataTest, BadFieldCountNamesPathLineAndExpectedFields) {
    const auto path = write_text("in.data",
                                 "title\n\n2 atoms\n3 atom types\n-1 1 xlo xhi\n-1 1 ylo yhi\n"
                                 "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n"
                                 "1 1 1 1 0 0 0\n"
                                 "2 1 1 0.5\n");
    const auto msg = io_error_of([&] { (void)read_lammps_data(path, false); });
    EXPECT_NE(msg.find(path + ":12: Atoms line has 4 fields, expected 7 (id type diameter "
                              "density x y z)"),
              std::string::npos)
        << msg;
}

TEST_F(LammpsDataTest, TruncatedFileIsReported) {
    const auto s = small_io_state(false);
    const auto full = file("full.data");
    write_lammps_data(full, s);
    std::string text = read_all(full);
    // Cut inside the Atoms section: drop everything after the third atom line.
    const auto atoms = text.find("Atoms # sphere\n\n") + 16;
    std::size_t cut = atoms;
    for (int k = 0; k < 3; ++k) cut = text.find('\n', cut) + 1;
    const auto path = write_text("truncated.data", text.substr(0, cut));
    const auto msg = io_error_of([&] { (void)read_lammps_data(path, false); });
    EXPECT_NE(msg.find(path + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unexpected end of file: Atoms section has 3 of the 7 lines"),
              std::string::npos)
        << msg;

    // Cut inside the Velocities section.
    const auto vel = text.find("Velocities\n\n") + 12;
    const auto path2 = write_text("truncated2.data", text.substr(0, text.find('\n', vel) + 1));
    const auto msg2 = io_error_of([&] { (void)read_lammps_data(path2, false); });
    EXPECT_NE(msg2.find("Velocities section has 1 of the 7 lines"), std::string::npos) << msg2;
}

TEST_F(LammpsDataTest, MalformedContentIsRejectedWithLineNumbers) {
    const std::string head =
        "title\n2 atoms\n3 atom types\n-1 1 xlo xhi\n-1 1 ylo yhi\n-0.5 0.5 zlo zhi\n";
    struct Case {
        std::string body;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {"Atoms # atomic\n1 1 0 0 0\n", ":7: Atoms section style 'atomic' is not supported"},
        {"Atoms\n1 1 1 1 0 0 0\n2 4 1 1 0 0 0\n", ":9: atom type 4 is outside 1..3"},
        {"Atoms\n1 1 1 1 0 abc 0\n", ":8: y 'abc' is not a finite number"},
        {"Atoms\n1 1 -1 1 0 0 0\n", ":8: diameter -1 must be positive"},
        {"Atoms\n1 1 1 1 0 0 0\n1 1 1 1 0.5 0 0\n", ":9: atom id 1 appears twice"},
        {"Atoms\n1 1 1 1 0 0 0\n2 1 1 1 0 0 0\n3 1 1 1 0 0 0\n", ":10: more Atoms lines"},
        {"Atoms\n1 1 1 1 0 0 0\nVelocities\n", ":9: Atoms section ends after 1 lines"},
        {"Atoms\n1 1 1 1 0 0 0\n2 1 1 1 0 0 0\nVelocities\n1 0 0 0 0 0 0\n3 0 0 0 0 0 0\n",
         ":12: Velocities line for atom id 3"},
        {"Atoms\n1 1 1 1 0 0 0\n2 1 1 1 0 0 0\nBonds\n", ":10: unsupported section"},
        {"", ": no Atoms section, expected 2 atoms"},
    };
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const auto path = write_text("case" + std::to_string(k) + ".data", head + cases[k].body);
        const auto msg = io_error_of([&] { (void)read_lammps_data(path, false); });
        EXPECT_NE(msg.find(path + cases[k].expected), std::string::npos)
            << "case " << k << ": " << msg;
    }
    const auto no_box = write_text("nobox.data", "title\n0 atoms\n");
    EXPECT_NE(io_error_of([&] { (void)read_lammps_data(no_box, false); })
                  .find("header has no 'xlo xhi' line"),
              std::string::npos);
}

TEST_F(LammpsDataTest, WriteToUnwritablePathThrows) {
    const auto path = file("no_such_dir/out.data");
    const auto msg = io_error_of([&] { write_lammps_data(path, small_io_state(false)); });
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

}  // namespace
}  // namespace graindrag::io
