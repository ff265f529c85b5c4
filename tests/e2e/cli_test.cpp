// SPDX-License-Identifier: MIT
// End-to-end runs of the graindrag executable: bad input, a small dragged-intruder run,
// restart bit-identity through the command line.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/scratch_dir.hpp"
#include "../support/text.hpp"

namespace fs = std::filesystem;
using graindrag::support::csv_numbers;
using graindrag::support::read_all;

namespace {
const std::string exe = GRAINDRAG_EXE;

struct Result {
    int status;
    std::string err;
};

Result run(const std::string& args, const fs::path& dir) {
    const auto err = dir / "stderr.txt";
    const std::string cmd = exe + " " + args + " > " + (dir / "stdout.txt").string() + " 2> " + err.string();
    const int raw = std::system(cmd.c_str());
    std::ifstream in(err);
    std::stringstream buf;
    buf << in.rdbuf();
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, buf.str()};
}


const std::string small = "--set system.n_grains=300 --set output.progress=none ";

/// The number after "key": in a manifest (NaN if absent).
double manifest_number(const std::string& manifest, const std::string& key) {
    const auto at = manifest.find("\"" + key + "\":");
    if (at == std::string::npos) return std::nan("");
    return std::stod(manifest.substr(at + key.size() + 3));
}
}  // namespace

struct BadInput {
    const char* name;
    std::string args;
    const char* must_mention;
};

// Each class of bad input: one clear line naming the key and value, exit 2, nothing written.
TEST(Cli, BadInputIsRejectedWithExitTwoAndWritesNothing) {
    const graindrag::support::ScratchDir scratch_dir("e2e_bad");
    const fs::path& dir = scratch_dir.path();
    {
        std::ofstream(dir / "unknown.toml") << "[system]\nn_grain = 10\n";
        std::ofstream(dir / "type.toml") << "[system]\nn_grains = \"many\"\n";
    }
    const BadInput cases[] = {
        {"unknown key", (dir / "unknown.toml").string(), "system.n_grain"},
        {"wrong type", (dir / "type.toml").string(), "system.n_grains"},
        {"phi too high", "--set system.packing_fraction=0.92", "system.packing_fraction"},
        {"R2 > R1", "--set intruder.semi_minor=9", "intruder.semi_major"},
        {"dt <= 0", "--set time.dt=-0.01", "time.dt"},
        {"dt too large", "--set time.dt=1.5", "time.dt"},
        {"N < 1", "--set system.n_grains=0", "system.n_grains"},
        {"unreadable file", "--set init.file=/nonexistent/grains.csv", "/nonexistent/grains.csv"},
        {"unreadable config", "/nonexistent/config.toml", "/nonexistent/config.toml"},
        {"bad --set", "--set nonsense", "--set"},
        {"fields grid", "--set fields.spacing=-0.5", "fields.spacing"},
        {"fields kernel", "--set fields.kernel_width=0.2 --set fields.spacing=0.5", "fields.spacing"},
    };
    for (const auto& c : cases) {
        const auto out = dir / "out";
        const auto r = run("run " + c.args + " --out " + out.string(), dir);
        EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(c.must_mention), std::string::npos) << c.name << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": one line: " << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.name << " wrote " << out;
    }
    // An existing output directory without --force is refused and left untouched.
    fs::create_directories(dir / "exists");
    std::ofstream(dir / "exists" / "keep.txt") << "x";
    const auto r = run("run " + small + "--out " + (dir / "exists").string(), dir);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--force"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "exists" / "keep.txt"));
    EXPECT_FALSE(fs::exists(dir / "exists" / "config.toml"));
}

// A few hundred grains with the intruder: it moves along +x, overlaps stay small, and the run
// directory has every promised output.
TEST(Cli, SmallRunDragsTheIntruderForward) {
    const graindrag::support::ScratchDir scratch_dir("e2e_small");
    const fs::path& dir = scratch_dir.path();
    const auto out = dir / "run";
    const auto r = run("run " + small + "--set time.steps=4000 --set output.snapshot_every=2000 "
                       "--set output.snapshot_format=both --out " + out.string(), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* f : {"config.toml", "manifest.json", "timeseries.csv", "checkpoint.bin", "initial.data",
                          "final.data", "summary.json", "snapshots/frame_000002000.dump",
                          "snapshots/frame_000004000.vtk", "snapshots/frame_000004000_intruder.vtk"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    std::ifstream ts(out / "timeseries.csv");
    std::string header, line, last;
    std::getline(ts, header);
    EXPECT_EQ(header.rfind("step,t,x,y,theta", 0), 0u);
    double max_overlap = 0.0;
    int rows = 0;
    while (std::getline(ts, line)) {
        last = line;
        ++rows;
        std::stringstream row(line);
        std::string cell;
        for (int c = 0; c < 15; ++c) std::getline(row, cell, ',');
        max_overlap = std::max(max_overlap, std::stod(cell));
    }
    EXPECT_EQ(rows, 41);
    std::stringstream row(last);
    std::string cell;
    for (int c = 0; c < 3; ++c) std::getline(row, cell, ',');
    EXPECT_GT(std::stod(cell), 0.5) << "intruder x after 4000 steps";
    EXPECT_LT(max_overlap, 0.1);
    const std::string manifest = read_all(out / "manifest.json");
    EXPECT_NE(manifest.find("\"status\": \"finished\""), std::string::npos);
    // The rates are of the time loop alone; the final outputs count in wall_time_s only.
    const double loop = manifest_number(manifest, "loop_time_s"), wall = manifest_number(manifest, "wall_time_s");
    EXPECT_GT(loop, 0.0);
    EXPECT_LE(loop, wall);
    EXPECT_NEAR(manifest_number(manifest, "particle_steps_per_s") * loop, 4000.0 * 300.0, 1e-6 * 4000.0 * 300.0);
    EXPECT_NEAR(manifest_number(manifest, "steps_per_s") * loop, 4000.0, 1e-6 * 4000.0);
    // The grains move: the list is rebuilt, but far less often than every step.
    const double builds = manifest_number(manifest, "neighbor_list_builds");
    EXPECT_GE(builds, 2.0);
    EXPECT_LT(builds, 400.0);
}

// 2T straight vs T then --resume to 2T through the command line: identical final states.
TEST(Cli, ResumeGivesBitIdenticalFinalState) {
    const graindrag::support::ScratchDir scratch_dir("e2e_resume");
    const fs::path& dir = scratch_dir.path();
    const std::string common = small + "--set output.checkpoint_every=500 --set output.snapshot_every=0 ";
    ASSERT_EQ(run("run " + common + "--set time.steps=1600 --out " + (dir / "a").string(), dir).status, 0);
    ASSERT_EQ(run("run " + common + "--set time.steps=800 --out " + (dir / "b").string(), dir).status, 0);
    const auto r = run("run --resume " + (dir / "b").string() + " --set time.steps=1600 --set output.progress=none", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_all(dir / "a" / "final.data"), read_all(dir / "b" / "final.data"));
    EXPECT_EQ(read_all(dir / "a" / "timeseries.csv"), read_all(dir / "b" / "timeseries.csv"));
}

// A bed large enough for a team of threads (4000 grains; teams from 2048): 400 steps on 2
// threads straight, and 200 on one thread then --resume to 400 on 2, give the same final
// state and time series, bit for bit (the engine's results do not depend on the thread count,
// across a checkpoint too). Under ThreadSanitizer (scripts/tsan-check.sh) this is the test
// that runs the executable's team paths.
TEST(Cli, ATeamOfThreadsAndAResumeGiveTheOneThreadRun) {
    const graindrag::support::ScratchDir scratch_dir("e2e_team");
    const fs::path& dir = scratch_dir.path();
    const std::string common = "--set system.n_grains=4000 --set output.progress=none "
                               "--set output.checkpoint_every=100 --set output.snapshot_every=0 ";
    ASSERT_EQ(run("run " + common + "--set run.threads=2 --set time.steps=400 --out " + (dir / "a").string(), dir).status,
              0);
    ASSERT_EQ(run("run " + common + "--set run.threads=1 --set time.steps=200 --out " + (dir / "b").string(), dir).status,
              0);
    const auto r = run("run --resume " + (dir / "b").string() +
                           " --set time.steps=400 --set run.threads=2 --set output.progress=none",
                       dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(manifest_number(read_all(dir / "a" / "manifest.json"), "threads"), 2.0);
    EXPECT_EQ(manifest_number(read_all(dir / "b" / "manifest.json"), "threads"), 2.0);
    EXPECT_EQ(read_all(dir / "a" / "final.data"), read_all(dir / "b" / "final.data"));
    EXPECT_EQ(read_all(dir / "a" / "timeseries.csv"), read_all(dir / "b" / "timeseries.csv"));
}

// output.bed_stress: four more columns, the bed's contact stress (positive trace in a bed pressed
// by the pulled intruder), carried through a resume bit for bit (the springs come back with the
// checkpoint); a resume that changes the key is refused before anything is written.
TEST(Cli, BedStressColumnsSurviveAResume) {
    const graindrag::support::ScratchDir scratch_dir("e2e_bed_stress");
    const fs::path& dir = scratch_dir.path();
    const std::string common = small + "--set output.checkpoint_every=500 --set output.snapshot_every=0 "
                                       "--set output.bed_stress=true ";
    ASSERT_EQ(run("run " + common + "--set time.steps=1600 --out " + (dir / "a").string(), dir).status, 0);
    ASSERT_EQ(run("run " + common + "--set time.steps=800 --out " + (dir / "b").string(), dir).status, 0);
    const std::string before = read_all(dir / "b" / "timeseries.csv");
    const auto refused = run("run --resume " + (dir / "b").string() +
                             " --set time.steps=1600 --set output.bed_stress=false --set output.progress=none", dir);
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(refused.err.find("output.bed_stress"), std::string::npos) << refused.err;
    EXPECT_EQ(read_all(dir / "b" / "timeseries.csv"), before);
    const auto r = run("run --resume " + (dir / "b").string() + " --set time.steps=1600 --set output.progress=none", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_all(dir / "a" / "timeseries.csv"), read_all(dir / "b" / "timeseries.csv"));

    std::ifstream ts(dir / "a" / "timeseries.csv");
    std::string header, line;
    std::getline(ts, header);
    EXPECT_NE(header.find(",n_grain_contacts,stress_xx,stress_yy,stress_xy,stress_yx"), std::string::npos) << header;
    int rows = 0, pressed = 0;
    while (std::getline(ts, line)) {
        const std::vector<double> cells = csv_numbers(line);
        ASSERT_EQ(cells.size(), 20u) << line;
        for (double c : cells) EXPECT_TRUE(std::isfinite(c)) << line;
        const double trace = cells[16] + cells[17];
        if (cells[15] > 0 && trace > 0) ++pressed;
        ++rows;
    }
    EXPECT_EQ(rows, 17);
    EXPECT_GE(pressed, 12);
}

// output.contacts: each snapshot's contact network. At a step with both a snapshot and a
// timeseries row, the CSV holds exactly the row's grain–grain and grain–intruder contacts
// (touching depends on the positions only), and its forces on the intruder add up to the row's
// contact force to 3·10⁻³ of it: the files' dashpots see the full-step velocities, the force
// pass the half-step ones, which changes each dashpot force by about γ dt/2 = 2.4·10⁻³ of itself.
TEST(Cli, ContactNetworkMatchesTheTimeseries) {
    const graindrag::support::ScratchDir scratch_dir("e2e_contacts");
    const fs::path& dir = scratch_dir.path();
    const auto r = run("run " + small + "--set time.steps=1200 --set output.snapshot_every=600 "
                       "--set output.contacts=both --out " + (dir / "a").string(), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* f : {"frame_000000000_contacts.vtk", "frame_000000600_contacts.csv", "frame_000001200_contacts.vtk",
                          "frame_000001200_contacts.csv"})
        EXPECT_TRUE(fs::exists(dir / "a" / "snapshots" / f)) << f;
    std::ifstream ts(dir / "a" / "timeseries.csv");
    std::string line;
    std::getline(ts, line);
    std::vector<double> row;
    while (std::getline(ts, line))
        if (line.rfind("1200,", 0) == 0) row = csv_numbers(line);
    ASSERT_EQ(row.size(), 16u);
    std::ifstream csv(dir / "a" / "snapshots" / "frame_000001200_contacts.csv");
    std::getline(csv, line);
    EXPECT_EQ(line, "id1,id2,kind,x1,y1,x2,y2,fx,fy,force_normal,force_tangential");
    int grain_contacts = 0, intruder_contacts = 0;
    double fx = 0.0, fy = 0.0;
    while (std::getline(csv, line)) {
        const std::vector<double> c = csv_numbers(line);
        ASSERT_EQ(c.size(), 11u) << line;
        if (c[1] == 0.0) {
            ++intruder_contacts;
            fx -= c[7];  // the grain's force is on the grain; the intruder feels the opposite
            fy -= c[8];
        } else {
            ++grain_contacts;
        }
    }
    EXPECT_EQ(grain_contacts, static_cast<int>(row[15]));
    EXPECT_EQ(intruder_contacts, static_cast<int>(row[11]));
    ASSERT_GT(intruder_contacts, 0);
    const double scale = std::hypot(row[8], row[9]);
    ASSERT_GT(scale, 1e-3);
    EXPECT_NEAR(fx, row[8], 3e-3 * scale);
    EXPECT_NEAR(fy, row[9], 3e-3 * scale);
    // The drawing script reads it, with the intruder from the run directory.
    const fs::path png = dir / "network.png";
    const std::string draw = std::string("/usr/bin/python3 ") + FIGURE_SCRIPTS + "/contact_network.py --input " +
                             (dir / "a" / "snapshots" / "frame_000001200_contacts.csv").string() + " --output " +
                             png.string() + " --half-width 15 > " + (dir / "draw.txt").string() + " 2>&1";
    ASSERT_EQ(std::system(draw.c_str()), 0) << read_all(dir / "draw.txt");
    EXPECT_GT(fs::file_size(png), 10000u);
    EXPECT_TRUE(fs::exists(dir / "network.pdf"));
}

// Coarse-grained fields: the files appear, the averages of a run resumed half-way are those of
// the straight run (the accumulator travels with the checkpoint), and a resume that changes the
// grid is refused.
TEST(Cli, FieldsAreWrittenAndAResumeContinuesTheSameAverages) {
    const graindrag::support::ScratchDir scratch_dir("e2e_fields");
    const fs::path& dir = scratch_dir.path();
    const std::string common = small + "--set output.checkpoint_every=400 --set output.snapshot_every=0 "
                               "--set fields.enabled=true --set fields.start_step=200 --set fields.every=200 "
                               "--set fields.half_width_x=12 --set fields.half_width_y=12 ";
    ASSERT_EQ(run("run " + common + "--set time.steps=1600 --out " + (dir / "a").string(), dir).status, 0);
    ASSERT_EQ(run("run " + common + "--set time.steps=800 --out " + (dir / "b").string(), dir).status, 0);
    const auto r = run("run --resume " + (dir / "b").string() + " --set time.steps=1600 --set output.progress=none", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* f : {"fields/fields.csv", "fields/fields.vtk", "fields/fields.json", "fields/sums.bin"})
        EXPECT_TRUE(fs::exists(dir / "a" / f)) << f;
    EXPECT_EQ(read_all(dir / "a" / "fields" / "fields.csv"), read_all(dir / "b" / "fields" / "fields.csv"));
    const std::string meta = read_all(dir / "a" / "fields" / "fields.json");
    EXPECT_EQ(manifest_number(meta, "snapshots"), 8.0);  // steps 200, 400, ..., 1600
    EXPECT_EQ(manifest_number(meta, "first_sample_step"), 200.0);
    EXPECT_EQ(read_all(dir / "a" / "fields" / "fields.json"), read_all(dir / "b" / "fields" / "fields.json"));
    std::ifstream csv(dir / "a" / "fields" / "fields.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("x,y,density,momentum_x,momentum_y,velocity_x,velocity_y,stress_xx,stress_xy,stress_yy", 0), 0u);
    // The analysis of those fields: every file, the Airy fit's matrix as conditioned as ERRATA
    // says (cond ≈ 100–200 at ρ0), one streamline per source and seed.
    const auto analysed = run("fields " + (dir / "a").string(), dir);
    ASSERT_EQ(analysed.status, 0) << analysed.err;
    for (const char* f : {"streamlines.csv", "mapping.csv", "surface.csv", "fourier.csv", "airy_field.csv", "analysis.json"})
        EXPECT_TRUE(fs::exists(dir / "a" / "fields" / f)) << f;
    const std::string analysis = read_all(dir / "a" / "fields" / "analysis.json");
    EXPECT_GT(manifest_number(analysis, "condition_number"), 100.0) << analysis;
    EXPECT_LT(manifest_number(analysis, "condition_number"), 250.0) << analysis;
    std::ifstream fourier(dir / "a" / "fields" / "fourier.csv");
    int fourier_rows = -1;
    for (std::string l; std::getline(fourier, l);) ++fourier_rows;
    EXPECT_EQ(fourier_rows, 11);  // n = 0 … 10
    const std::string lines = read_all(dir / "a" / "fields" / "streamlines.csv");
    for (const char* source : {"\nsimulation,", "\nperfect_fluid,", "\nstokes_exact,", "\nstokes_raynor_table,"})
        EXPECT_NE(lines.find(source), std::string::npos) << source;
    // The near-field comparison: each theory's velocity and direction against the simulation,
    // in front and behind, over the nodes where both are defined.
    const auto parsed = nlohmann::json::parse(analysis);
    const auto& near = parsed.at("flow_field_deviation_from_simulation");
    for (const char* theory : {"perfect_fluid", "stokes_exact", "stokes_raynor_table"}) {
        ASSERT_TRUE(near.contains(theory)) << theory;
        for (const char* side : {"front", "back"}) {
            const auto& t = near.at(theory);
            EXPECT_GT(t.at(std::string(side) + "_nodes").get<int>(), 50) << theory << " " << side;
            EXPECT_TRUE(t.at(std::string(side) + "_rms_over_v").is_number()) << theory << " " << side;  // not NaN (null)
            EXPECT_TRUE(t.at(std::string(side) + "_angle_rms").is_number()) << theory << " " << side;
        }
    }
    EXPECT_EQ(run("fields " + (dir / "nowhere").string(), dir).status, 2);
    // An ensemble of two runs (here the straight and the resumed one, the same fields): one
    // analysis of their average in --out, which is required.
    EXPECT_EQ(run("fields " + (dir / "a").string() + " " + (dir / "b").string(), dir).status, 2);
    const auto ensemble = run("fields " + (dir / "a").string() + " " + (dir / "b").string() + " --out " +
                              (dir / "ensemble").string(), dir);
    ASSERT_EQ(ensemble.status, 0) << ensemble.err;
    const std::string ens = read_all(dir / "ensemble" / "analysis.json");
    EXPECT_EQ(manifest_number(ens, "snapshots"), 16.0) << ens;
    EXPECT_NEAR(manifest_number(ens, "condition_number"), manifest_number(analysis, "condition_number"), 1e-9);
    EXPECT_TRUE(fs::exists(dir / "ensemble" / "fields.csv"));
    EXPECT_TRUE(fs::exists(dir / "ensemble" / "fields.json"));
    // --mirror: the averaged field is mirror-symmetric, so the components odd in ϑ' of σ_ρρ
    // and σ_ϑϑ and those even of σ_ρϑ vanish (to the rounding of the 9 written digits).
    EXPECT_EQ(run("fields " + (dir / "a").string() + " --mirror", dir).status, 2);  // needs --out
    ASSERT_EQ(run("fields " + (dir / "a").string() + " --mirror --out " + (dir / "mirror").string(), dir).status, 0);
    std::ifstream mirrored(dir / "mirror" / "fourier.csv");
    std::string row;
    std::getline(mirrored, row);
    ASSERT_EQ(row.rfind("n,a_rr,b_rr,a_rt,b_rt,a_tt,b_tt", 0), 0u) << row;
    double odd = 0.0, even = 0.0;
    while (std::getline(mirrored, row)) {
        std::stringstream cells(row);
        std::string c[7];
        for (auto& v : c) std::getline(cells, v, ',');
        odd = std::max({odd, std::abs(std::stod(c[2])), std::abs(std::stod(c[3])), std::abs(std::stod(c[6]))});
        even = std::max({even, std::abs(std::stod(c[1])), std::abs(std::stod(c[4])), std::abs(std::stod(c[5]))});
    }
    EXPECT_GT(even, 1e-3);
    EXPECT_LT(odd, 1e-6 * even);
    // Figs. 4–8 from those files (matplotlib, Debian's python3): the figures command finds the
    // analysed runs under --results as fields-flow/ and fields-stress/.
    fs::create_directories(dir / "results");
    fs::create_directory_symlink(dir / "a", dir / "results" / "fields-flow");
    fs::create_directory_symlink(dir / "a", dir / "results" / "fields-stress");
    const auto figures = run("figures --results " + (dir / "results").string() + " --out " + (dir / "figures").string(), dir);
    ASSERT_EQ(figures.status, 0) << figures.err;
    for (const char* f : {"fig04_mapping", "fig05_streamlines", "fig06_surface_stress", "fig07_fourier", "fig08_shear_stress"}) {
        EXPECT_GT(fs::file_size(dir / "figures" / (std::string(f) + ".png")), 10000u) << f;
        EXPECT_TRUE(fs::exists(dir / "figures" / (std::string(f) + ".pdf"))) << f;
    }

    const auto changed = run("run --resume " + (dir / "b").string() + " --set time.steps=2000 --set fields.spacing=0.25", dir);
    EXPECT_EQ(changed.status, 2) << changed.err;
    EXPECT_NE(changed.err.find("must not change across a resume"), std::string::npos) << changed.err;
}

// A start state read back from the run's own LAMMPS data file and from a CSV; a plain bed
// without intruder and with periodic y.
TEST(Cli, StartsFromLammpsDataAndCsvAndRunsWithoutIntruder) {
    const graindrag::support::ScratchDir scratch_dir("e2e_files");
    const fs::path& dir = scratch_dir.path();
    ASSERT_EQ(run("run " + small + "--set time.steps=200 --out " + (dir / "a").string(), dir).status, 0);
    const auto from_data = run("run " + small + "--set time.steps=200 --set init.file=" +
                               (dir / "a" / "final.data").string() + " --out " + (dir / "b").string(), dir);
    ASSERT_EQ(from_data.status, 0) << from_data.err;
    EXPECT_NE(read_all(dir / "b" / "manifest.json").find("\"n_grains\": 300"), std::string::npos);
    std::ofstream(dir / "grains.csv") << "x,y,diameter,vx,vy,omega\n0,0,1,0.1,0,0\n2,0,1.4,-0.1,0,0\n";
    const auto from_csv = run("run --set output.progress=none --set intruder.enabled=false --set system.boundary_y=periodic "
                              "--set system.box_length_x=20 --set system.box_length_y=20 --set time.steps=500 --set init.file=" +
                              (dir / "grains.csv").string() + " --out " + (dir / "c").string(), dir);
    ASSERT_EQ(from_csv.status, 0) << from_csv.err;
    const std::string final_data = read_all(dir / "c" / "final.data");
    EXPECT_NE(final_data.find("2 atoms"), std::string::npos) << final_data.substr(0, 400);
    // A packed bed's initial.data is already in graindrag's numbering: no map.
    const auto from_initial = run("run " + small + "--set time.steps=10 --set init.file=" +
                                  (dir / "a" / "initial.data").string() + " --out " + (dir / "d").string(), dir);
    ASSERT_EQ(from_initial.status, 0) << from_initial.err;
    EXPECT_FALSE(fs::exists(dir / "d" / "renumbering.csv"));
    EXPECT_EQ(read_all(dir / "d" / "initial.data").substr(200), read_all(dir / "a" / "initial.data").substr(200));
}

// Grains listed out of space-filling order are renumbered (init.renumber, the default), and
// renumbering.csv maps the outputs' ids to the file's; with renumber = false the file's order
// stays and there is no map. (A packed bed's own initial.data loads unchanged: see above.)
TEST(Cli, LoadedGrainsAreRenumberedWithAMapToTheFilesIds) {
    const graindrag::support::ScratchDir scratch_dir("e2e_renumber");
    const fs::path& dir = scratch_dir.path();
    // Strips of 2 d from y = -10: rows 2 and 3 lie in strip 2 (x ascending), row 1 in strip 7.
    std::ofstream(dir / "grains.csv") << "x,y,diameter\n5,5,1\n-5,-5,1.4\n0,-5,1\n";
    const std::string args = "run --set output.progress=none --set intruder.enabled=false --set system.boundary_y=periodic "
                             "--set system.box_length_x=20 --set system.box_length_y=20 --set time.steps=10 --set init.file=" +
                             (dir / "grains.csv").string();
    ASSERT_EQ(run(args + " --out " + (dir / "a").string(), dir).status, 0);
    EXPECT_EQ(read_all(dir / "a" / "renumbering.csv"), "id,input_id\n1,2\n2,3\n3,1\n");
    const std::string initial = read_all(dir / "a" / "initial.data");
    EXPECT_NE(initial.find("\n1 2 1.4 "), std::string::npos) << "grain 1 is the file's row 2 (1.4 d)";
    ASSERT_EQ(run(args + " --set init.renumber=false --out " + (dir / "b").string(), dir).status, 0);
    EXPECT_FALSE(fs::exists(dir / "b" / "renumbering.csv"));
    EXPECT_NE(read_all(dir / "b" / "initial.data").find("\n2 2 1.4 "), std::string::npos) << "file order kept";
}

// SIGINT mid-run writes a checkpoint and exits 130; resuming finishes the run and matches an
// uninterrupted one byte for byte.
TEST(Cli, InterruptedRunCheckpointsAndResumesIdentically) {
    const graindrag::support::ScratchDir scratch_dir("e2e_sigint");
    const fs::path& dir = scratch_dir.path();
    // A gentle pull: in a 300-grain box the 15 d intruder nearly spans the bed, and at
    // F_drag = 0.1 the force chains to the walls reach the 0.2 d blow-up bound within 10^5 steps.
    // 2·10⁵ steps take 3–4 s here; at 10⁵ the run had become fast enough to finish before the
    // signal and the test skipped.
    const std::string common = small + "--set intruder.drag_force=0.02 --set time.steps=200000 --set output.snapshot_every=0 ";
    // Run under `timeout`, which sends SIGINT after 0.8 s; --preserve-status keeps our code.
    const std::string cmd = "timeout --preserve-status -s INT 0.8 " + exe + " run " + common + "--out " +
                            (dir / "b").string() + " > /dev/null 2> " + (dir / "err.txt").string();
    const int raw = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    if (WEXITSTATUS(raw) == 0) GTEST_SKIP() << "the run finished before the signal (machine too fast)";
    ASSERT_EQ(WEXITSTATUS(raw), 130) << read_all(dir / "err.txt");
    EXPECT_NE(read_all(dir / "b" / "manifest.json").find("interrupted"), std::string::npos);
    ASSERT_EQ(run("run --resume " + (dir / "b").string() + " --set output.progress=none", dir).status, 0);
    ASSERT_EQ(run("run " + common + "--out " + (dir / "a").string(), dir).status, 0);
    EXPECT_EQ(read_all(dir / "a" / "final.data"), read_all(dir / "b" / "final.data"));
    EXPECT_EQ(read_all(dir / "a" / "timeseries.csv"), read_all(dir / "b" / "timeseries.csv"));
}
