// SPDX-License-Identifier: MIT
// timeseries.csv: the header with and without the bed's stress, and the check a resume makes.
#include "graindrag/io/timeseries.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../../support/io_fixtures.hpp"
#include "graindrag/core/error.hpp"

using namespace graindrag;

namespace {
std::string error_of(const std::string& path, bool bed_stress) {
    try {
        io::TimeseriesWriter::require_columns(path, bed_stress);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}
class Timeseries : public support::TempDirTest {};
}  // namespace

TEST_F(Timeseries, HeaderAddsTheFourStressColumnsAtTheEnd) {
    const std::string plain = io::TimeseriesWriter::header(false);
    const std::string with = io::TimeseriesWriter::header(true);
    EXPECT_EQ(plain.rfind("step,t,x,y,theta,", 0), 0u);
    EXPECT_EQ(with, plain + ",stress_xx,stress_yy,stress_xy,stress_yx");
}

// A resume passes on a missing or empty file (killed before its first flush) and on its own
// header; the other header names the key and the value the run began with; a foreign first
// line names the file.
TEST_F(Timeseries, ResumeRequiresTheColumnsTheRunBeganWith) {
    const std::string path = file("timeseries.csv");
    EXPECT_EQ(error_of(path, true), "");  // missing
    std::ofstream(path).flush();
    EXPECT_EQ(error_of(path, true), "");  // empty
    std::ofstream(path) << io::TimeseriesWriter::header(false) << "\n0,0\n";
    EXPECT_EQ(error_of(path, false), "");
    const std::string changed = error_of(path, true);
    EXPECT_NE(changed.find("output.bed_stress = true"), std::string::npos) << changed;
    EXPECT_NE(changed.find("must be false"), std::string::npos) << changed;
    std::ofstream(path) << io::TimeseriesWriter::header(true) << "\n";
    EXPECT_EQ(error_of(path, true), "");
    EXPECT_NE(error_of(path, false).find("must be true"), std::string::npos);
    std::ofstream(path) << "id,x,y\n1,2,3\n";
    const std::string foreign = error_of(path, false);
    EXPECT_NE(foreign.find(path), std::string::npos) << foreign;
    EXPECT_NE(foreign.find("not a graindrag timeseries header"), std::string::npos) << foreign;
}
