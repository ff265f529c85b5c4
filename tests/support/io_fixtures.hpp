// SPDX-License-Identifier: MIT
// Shared by the I/O tests: a per-test temporary directory fixture and a small state with
// awkward numbers that every writer / reader round trip must reproduce exactly.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include <vector>

#include "graindrag/core/error.hpp"
#include "graindrag/engine/state.hpp"
#include "graindrag/engine/system_builder.hpp"
#include "scratch_dir.hpp"
#include "text.hpp"

namespace graindrag::support {

/// A fresh directory for each test (a ScratchDir named after the test: removed when the test
/// passed, kept when it failed).
class TempDirTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        scratch_.emplace(std::string(info->test_suite_name()) + "_" + info->name());
        dir_ = scratch_->path();
    }
    void TearDown() override { scratch_.reset(); }
    [[nodiscard]] std::string file(const std::string& name) const { return (dir_ / name).string(); }
    std::string write_text(const std::string& name, const std::string& text) const {
        const auto p = file(name);
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }
    std::filesystem::path dir_;

private:
    std::optional<ScratchDir> scratch_;
};

/// 2 small and 2 large mobile grains (awkward decimals, non-zero v and ω, one image flag),
/// 3 fixed wall grains at y = ±L_y/2, and an intruder three periods downstream.
inline engine::State small_io_state(bool periodic_y, double lx = 12.3, double ly = 10.7) {
    engine::State s;
    s.box = {lx, ly, periodic_y};
    s.step = 250;
    s.time = 0.1 + 0.2;
    s.disks.add({0.1 + 0.2, -1.0 / 3.0}, 1.0, false, {1e-17, -2.5e-3}, 0.7);
    s.disks.add({-6.15, 2.0 / 7.0}, 1.0, false, {-0.3, 0.4}, -1.0 / 9.0);
    s.disks.add({5.999999999999999, -4.1}, 1.4, false, {3.0e8, -1.0e-300}, 0.0);
    s.disks.add({-0.0, 4.2}, 1.4, false, {0.0, 0.1}, 123.456);
    s.disks.add({-6.15, -0.5 * ly}, 1.0, true);
    s.disks.add({0.0, -0.5 * ly}, 1.0, true);
    // y = +L_y/2 lies outside the primary cell of a periodic box (the reader would wrap it).
    s.disks.add({6.15 - 12.3 / 3.0, periodic_y ? 0.25 * ly : 0.5 * ly}, 1.0, true);
    s.disks.image_x[2] = -3;
    s.intruder.present = true;
    s.intruder.semi_major = 3.0;
    s.intruder.semi_minor = 1.5;
    s.intruder.position = {3.0 * lx + 1.25, 0.5};  // three periods travelled
    s.intruder.angle = std::numbers::pi / 3.0;
    return s;
}

/// Every grain read back equals the state's disk, bit for bit.
inline void expect_same_grains(const engine::State& s, const std::vector<engine::LoadedGrain>& g) {
    ASSERT_EQ(g.size(), s.disks.size());
    for (std::size_t i = 0; i < g.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(g[i].position.x, s.disks.position[i].x);
        EXPECT_EQ(g[i].position.y, s.disks.position[i].y);
        EXPECT_EQ(g[i].diameter, 2.0 * s.disks.radius[i]);
        EXPECT_EQ(g[i].velocity.x, s.disks.velocity[i].x);
        EXPECT_EQ(g[i].velocity.y, s.disks.velocity[i].y);
        EXPECT_EQ(g[i].angular_velocity, s.disks.angular_velocity[i]);
        EXPECT_EQ(g[i].fixed, s.disks.is_fixed(i));
    }
}

/// The message of the IoError that f throws (a test failure if it throws none).
template <class F>
std::string io_error_of(F&& f) {
    try {
        f();
    } catch (const IoError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no IoError thrown";
    return {};
}

}  // namespace graindrag::support
