// SPDX-License-Identifier: MIT
// CSV grain files: exact write → read round trip, column order / defaults / comments / CRLF,
// and error messages that name path:line and the column.
#include "graindrag/io/csv_state.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../../support/io_fixtures.hpp"
#include "graindrag/core/error.hpp"

namespace graindrag::io {
namespace {

using support::expect_same_grains;
using support::io_error_of;
using support::small_io_state;

class CsvStateTest : public support::TempDirTest {};

TEST_F(CsvStateTest, RoundTripIsExact) {
    const auto s = small_io_state(false);
    const auto path = file("grains.csv");
    write_csv_grains(path, s);
    expect_same_grains(s, read_csv_grains(path));
}

TEST_F(CsvStateTest, ColumnsInAnyOrderWithDefaultsCommentsAndCrlf) {
    const auto path = write_text("min.csv",
                                 "# exported by some tool\r\n"
                                 "\r\n"
                                 " diameter , y,x ,fixed\r\n"
                                 "1, 2.5 ,-3,0\r\n"
                                 "  # a comment between rows\r\n"
                                 "1.4,-1e-3,+4,1\r\n");
    const auto g = read_csv_grains(path);
    ASSERT_EQ(g.size(), 2u);
    EXPECT_EQ(g[0].position.x, -3.0);
    EXPECT_EQ(g[0].position.y, 2.5);
    EXPECT_EQ(g[0].diameter, 1.0);
    EXPECT_FALSE(g[0].fixed);
    EXPECT_EQ(g[1].position.x, 4.0);
    EXPECT_EQ(g[1].position.y, -1e-3);
    EXPECT_EQ(g[1].diameter, 1.4);
    EXPECT_TRUE(g[1].fixed);
    for (const auto& gr : g) {
        EXPECT_EQ(gr.velocity.x, 0.0);
        EXPECT_EQ(gr.velocity.y, 0.0);
        EXPECT_EQ(gr.angular_velocity, 0.0);
    }
    // A header without rows is a valid, empty configuration.
    EXPECT_TRUE(read_csv_grains(write_text("empty_rows.csv", "x,y,diameter\n")).empty());
}

TEST_F(CsvStateTest, ErrorsNamePathLineAndColumn) {
    struct Case {
        std::string text;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {"x,y\n1,2\n", ":1: header has no 'diameter' column"},
        {"x,y,diameter,radius\n", ":1: header field 4 names unknown column 'radius'"},
        {"x,y,x,diameter\n", ":1: header names column 'x' twice"},
        {"# c\nx,y,diameter\n1,2,1\n1,2\n", ":4: row has 2 fields, expected 3"},
        {"x,y,diameter,vx\n1,2,1,fast\n", ":2: column 'vx' (field 4): 'fast' is not a finite "
                                          "number"},
        {"x,y,diameter\n1,,1\n", ":2: column 'y' (field 2): '' is not a finite number"},
        {"x,y,diameter\n1,2,nan\n", ":2: column 'diameter' (field 3): 'nan' is not a finite"},
        {"x,y,diameter\n1,2,0\n", ":2: column 'diameter' (field 3): 0 must be positive"},
        {"fixed,x,y,diameter\n2,1,2,1\n", ":2: column 'fixed' (field 1): '2' must be 0 or 1"},
        {"# only comments\n\n", ": no header row"},
    };
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const auto path = write_text("case" + std::to_string(k) + ".csv", cases[k].text);
        const auto msg = io_error_of([&] { (void)read_csv_grains(path); });
        EXPECT_NE(msg.find(path + cases[k].expected), std::string::npos)
            << "case " << k << ": " << msg;
    }
}

TEST_F(CsvStateTest, MissingFileAndUnwritablePathNameThePath) {
    const auto missing = file("missing.csv");
    const auto msg = io_error_of([&] { (void)read_csv_grains(missing); });
    EXPECT_NE(msg.find(missing), std::string::npos) << msg;
    const auto bad = file("no_such_dir/out.csv");
    const auto msg2 = io_error_of([&] { write_csv_grains(bad, small_io_state(false)); });
    EXPECT_NE(msg2.find(bad), std::string::npos) << msg2;
}

}  // namespace
}  // namespace graindrag::io
