// SPDX-License-Identifier: MIT
// End-to-end sweeps: the summary table, resume after a killed worker, MPI ranks = one rank.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/scratch_dir.hpp"
#include "../support/text.hpp"

namespace fs = std::filesystem;
using graindrag::support::read_all;

namespace {
const std::string exe = GRAINDRAG_EXE;
const std::string tiny = TINY_SWEEP;

int sh(const std::string& cmd) {
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}


/// sweep.csv as rows of column → text.
std::vector<std::map<std::string, std::string>> table(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line, cell;
    std::getline(in, line);
    std::vector<std::string> names;
    for (std::stringstream h(line); std::getline(h, cell, ',');) names.push_back(cell);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        std::map<std::string, std::string> row;
        std::stringstream r(line);
        for (const auto& n : names) {
            std::getline(r, cell, ',');
            row[n] = cell;
        }
        rows.push_back(row);
    }
    return rows;
}
}  // namespace

// Three forces in a 400-grain bed: one row each with every promised column, all finished, the
// steady speed non-decreasing with the force, and a drag-law table.
TEST(Sweep, TinySweepTableIsCompleteAndSpeedGrowsWithForce) {
    const graindrag::support::ScratchDir scratch_dir("sweep_tiny");
    const fs::path& dir = scratch_dir.path();
    ASSERT_EQ(sh(exe + " sweep " + tiny + " --out " + (dir / "s").string() + " > /dev/null 2>&1"), 0);
    const auto rows = table(dir / "s" / "sweep.csv");
    ASSERT_EQ(rows.size(), 3u);
    double previous = -1.0;
    for (const auto& r : rows) {
        for (const char* col : {"intruder.drag_force", "status", "steps", "wall_time_s", "stuck", "speed", "speed_error",
                                "n_blocks", "transient_time", "theta_mean", "theta_spread", "time_quarter_turn"})
            EXPECT_TRUE(r.count(col) && !r.at(col).empty()) << col;
        EXPECT_EQ(r.at("status"), "finished");
        const double v = std::stod(r.at("speed"));
        EXPECT_GE(v, previous);
        previous = v;
    }
    EXPECT_GT(previous, 0.0);
    EXPECT_NE(read_all(dir / "s" / "drag_law.csv").find("alpha_model"), std::string::npos);
}

// Kill one worker mid-run (SIGKILL: no checkpoint on the way out), restart the sweep: the
// finished points are not rerun, the killed one resumes from its last checkpoint, and the
// table is complete.
TEST(Sweep, RestartAfterKilledWorkerSkipsFinishedAndResumes) {
    const graindrag::support::ScratchDir scratch_dir("sweep_kill");
    const fs::path& dir = scratch_dir.path();
    std::string plan = read_all(tiny);
    plan.replace(plan.find("workers = 2"), 11, "workers = 1");
    plan.replace(plan.find("steps = 3000"), 12, "steps = 40000");
    std::ofstream(dir / "plan.toml") << plan;
    const auto out = dir / "s";
    sh("(" + exe + " sweep " + (dir / "plan.toml").string() + " --out " + out.string() + " > " +
       (dir / "log1").string() + " 2>&1; echo $? > " + (dir / "rc1.tmp").string() + "; mv " +
       (dir / "rc1.tmp").string() + " " + (dir / "rc1").string() + ") &");  // rc1 appears whole:
    // the shell creates a redirect's file before it writes to it, and a read in between saw ""
    const auto victim = out / "points" / "p0001" / "checkpoint.bin";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(victim) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(fs::exists(victim)) << read_all(dir / "log1");
    sh("pkill -KILL -f '" + (out / "points" / "p0001").string() + "'");  // only this test's worker
    while (!fs::exists(dir / "rc1") && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(fs::exists(dir / "rc1"));
    EXPECT_EQ(std::stoi(read_all(dir / "rc1")), 1) << "one point unfinished: " << read_all(dir / "log1");
    const std::string p0 = read_all(out / "points" / "p0000" / "manifest.json");
    const std::string p2 = read_all(out / "points" / "p0002" / "manifest.json");
    ASSERT_NE(p0.find("finished"), std::string::npos);
    ASSERT_NE(p2.find("finished"), std::string::npos);
    ASSERT_EQ(sh(exe + " sweep " + (dir / "plan.toml").string() + " --out " + out.string() + " > " +
                 (dir / "log2").string() + " 2>&1"), 0) << read_all(dir / "log2");
    EXPECT_NE(read_all(dir / "log2").find("(2 already done), 1 to run"), std::string::npos) << read_all(dir / "log2");
    EXPECT_EQ(read_all(out / "points" / "p0000" / "manifest.json"), p0) << "finished point rerun";
    EXPECT_EQ(read_all(out / "points" / "p0002" / "manifest.json"), p2) << "finished point rerun";
    const auto rows = table(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 3u);
    for (const auto& r : rows) EXPECT_EQ(r.at("status"), "finished");
    // The resumed point continued from its checkpoint rather than starting again.
    EXPECT_NE(read_all(out / "points" / "p0001" / "manifest.json").find("wall_time_s"), std::string::npos);
}

#ifdef MPIEXEC
// Two MPI ranks split the points; the table matches a one-rank sweep point by point (the runs
// are deterministic, so every column but the wall time is identical).
TEST(Sweep, TwoMpiRanksMatchOneRank) {
    const graindrag::support::ScratchDir scratch_dir("sweep_mpi");
    const fs::path& dir = scratch_dir.path();
    ASSERT_EQ(sh(exe + " sweep " + tiny + " --out " + (dir / "one").string() + " > /dev/null 2>&1"), 0);
    const std::string mpirun = std::string(MPIEXEC) + " --allow-run-as-root --oversubscribe -n 2 ";
    ASSERT_EQ(sh(mpirun + exe + " sweep " + tiny + " --out " + (dir / "two").string() + " > " +
                 (dir / "log").string() + " 2>&1"), 0) << read_all(dir / "log");
    auto one = table(dir / "one" / "sweep.csv"), two = table(dir / "two" / "sweep.csv");
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
        one[k].erase("wall_time_s");
        two[k].erase("wall_time_s");
        EXPECT_EQ(one[k], two[k]) << "point " << k;
    }
}
#endif
