// SPDX-License-Identifier: MIT
// Configuration: embedded defaults, overrides, and errors that name key, value and origin.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../../support/scratch_dir.hpp"
#include "config.hpp"
#include "graindrag/core/error.hpp"

using namespace graindrag;
using namespace graindrag::app;

namespace {
std::string error_of(const std::optional<std::string>& path, const std::vector<std::string>& sets) {
    try {
        load_config(path, sets);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(Config, DefaultsAreThePaperSetup) {
    const auto c = load_config(std::nullopt, {});
    EXPECT_EQ(c.system.n_grains, 10000u);
    EXPECT_DOUBLE_EQ(c.system.packing_fraction, 0.80);
    EXPECT_DOUBLE_EQ(c.intruder.semi_major, 7.5);
    EXPECT_DOUBLE_EQ(c.intruder.semi_minor, 3.75);
    EXPECT_NEAR(c.engine.contact.eta_n, 0.0474022, 1e-7);
    EXPECT_DOUBLE_EQ(c.engine.contact.eta_t, c.engine.contact.eta_n);
    EXPECT_DOUBLE_EQ(c.engine.basal_mu, 0.2);
    EXPECT_DOUBLE_EQ(c.engine.gravity, 1e-4);
    EXPECT_NEAR(c.engine.dt, 2.22269 / 50, 1e-6);  // t_c,min/50
    EXPECT_FALSE(c.system.periodic_y);
}

TEST(Config, SetOverridesAndFilesOverrideOnlyWhatTheyName) {
    const support::ScratchDir scratch("cfg_test");
    const auto path = (scratch.path() / "overrides.toml").string();
    std::ofstream(path) << "[intruder]\ndrag_force = 0.05\n[time]\ndt = 0.01\n";
    const auto c = load_config(path, {"system.n_grains=123", "system.boundary_y=periodic"});
    EXPECT_EQ(c.system.n_grains, 123u);
    EXPECT_TRUE(c.system.periodic_y);
    EXPECT_DOUBLE_EQ(c.intruder.drag_force, 0.05);
    EXPECT_DOUBLE_EQ(c.engine.dt, 0.01);
    EXPECT_DOUBLE_EQ(c.intruder.semi_major, 7.5);
    // The resolved text re-loads to the same configuration.
    const auto again = load_config_text(c.resolved_toml, "resolved", {});
    EXPECT_EQ(again.system.n_grains, 123u);
    EXPECT_DOUBLE_EQ(again.engine.dt, 0.01);
}

TEST(Config, ErrorsNameKeyValueRangeAndOrigin) {
    const support::ScratchDir scratch("cfg_bad");
    const auto path = (scratch.path() / "bad.toml").string();
    std::ofstream(path) << "[system]\n\npacking_fraction = 0.95\n";
    const auto e = error_of(path, {});
    EXPECT_NE(e.find("system.packing_fraction = 0.95"), std::string::npos) << e;
    EXPECT_NE(e.find("(0, 0.9)"), std::string::npos) << e;
    EXPECT_NE(e.find(":3"), std::string::npos) << "line number: " << e;
    EXPECT_NE(error_of(std::nullopt, {"system.nope=1"}).find("unknown key system.nope"), std::string::npos);
    EXPECT_NE(error_of(std::nullopt, {"nosuch.key=1"}).find("unknown table [nosuch]"), std::string::npos);
    EXPECT_NE(error_of(std::nullopt, {"system.n_grains=1.5"}).find("expected an integer"), std::string::npos);
    EXPECT_NE(error_of(std::nullopt, {"contact.damping=viscous"}).find("\"constant\""), std::string::npos);
    EXPECT_NE(error_of(std::nullopt, {"time.dt=0.5"}).find("t_c,min/10"), std::string::npos);
    EXPECT_EQ(error_of(std::nullopt, {"time.dt=0.5", "time.allow_large_dt=true"}), "");
    const auto w = error_of(std::nullopt, {"run.wavefront_steps=17"});
    EXPECT_NE(w.find("run.wavefront_steps = 17"), std::string::npos) << w;
    EXPECT_NE(w.find("[0, 16]"), std::string::npos) << w;
    EXPECT_EQ(load_config(std::nullopt, {"run.wavefront_steps=16"}).wavefront_steps, 16u);
    const auto p = error_of(std::nullopt, {"run.wavefront_passes=17"});
    EXPECT_NE(p.find("run.wavefront_passes = 17"), std::string::npos) << p;
    EXPECT_NE(p.find("[0, 16]"), std::string::npos) << p;
    EXPECT_EQ(load_config(std::nullopt, {"run.wavefront_passes=3"}).wavefront_passes, 3u);
    EXPECT_EQ(load_config(std::nullopt, {}).wavefront_cache_mib, 7u);
    EXPECT_EQ(load_config(std::nullopt, {"run.wavefront_cache_mib=32"}).wavefront_cache_mib, 32u);
    EXPECT_NE(error_of(std::nullopt, {"run.wavefront_cache_mib=0"}).find("run.wavefront_cache_mib"), std::string::npos);
    const auto m = error_of(std::nullopt, {"run.wavefront_cache_mib=5000"});
    EXPECT_NE(m.find("run.wavefront_cache_mib = 5000"), std::string::npos) << m;
    EXPECT_NE(m.find("[1, 4096]"), std::string::npos) << m;
}
