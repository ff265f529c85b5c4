// SPDX-License-Identifier: MIT
// TOML parsing, overlaying and validation of the run configuration (app layer).
#include "config.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "graindrag/core/error.hpp"
#include "graindrag/engine/simulation.hpp"

namespace graindrag::app {

extern const char* const embedded_default_config;  // generated from configs/default.toml

const std::string& default_config_text() {
    static const std::string text = embedded_default_config;
    return text;
}

namespace {

using Origins = std::map<std::string, std::string>;

std::string type_name(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a number";
        case toml::node_type::boolean: return "true or false";
        case toml::node_type::string: return "a string";
        case toml::node_type::table: return "a table";
        case toml::node_type::array: return "an array";
        default: return "a date/time";
    }
}

std::string where(const toml::node& n, const std::string& origin) {
    const auto& src = n.source();
    if (src.begin.line == 0 || origin == "--set") return origin;
    return fmt::format("{}:{}", origin, src.begin.line);
}

std::string show(const toml::node& n) {
    std::ostringstream os;
    if (n.is_string()) os << '"' << n.as_string()->get() << '"';
    else if (n.is_integer()) os << n.as_integer()->get();
    else if (n.is_floating_point()) os << n.as_floating_point()->get();
    else if (n.is_boolean()) os << (n.as_boolean()->get() ? "true" : "false");
    else os << "(" << type_name(n) << ")";
    return os.str();
}

void insert_scalar(toml::table& t, const std::string& key, const toml::node& v) {
    if (v.is_integer()) t.insert_or_assign(key, v.as_integer()->get());
    else if (v.is_floating_point()) t.insert_or_assign(key, v.as_floating_point()->get());
    else if (v.is_boolean()) t.insert_or_assign(key, v.as_boolean()->get());
    else if (v.is_string()) t.insert_or_assign(key, v.as_string()->get());
}

/// Assign one overriding value, checking that the key exists and the type matches.
void assign(toml::table& merged, const std::string& table, const std::string& key,
            const toml::node& value, const std::string& origin, Origins& origins) {
    const std::string full = table + "." + key;
    toml::table* target = merged[table].as_table();
    const toml::node* current = target ? target->get(key) : nullptr;
    if (!current)
        throw ConfigError(fmt::format("unknown key {} ({}); `graindrag config` lists every key",
                                      full, where(value, origin)));
    const bool auto_or_number = current->is_string() && current->as_string()->get() == "auto" &&
                                (value.is_floating_point() || value.is_integer());
    if (auto_or_number) {  // keys defaulting to "auto" also take a number
        target->insert_or_assign(key, value.is_integer() ? static_cast<double>(value.as_integer()->get())
                                                         : value.as_floating_point()->get());
    } else if (current->is_floating_point() && value.is_integer()) {
        target->insert_or_assign(key, static_cast<double>(value.as_integer()->get()));
    } else if (current->type() != value.type()) {
        throw ConfigError(fmt::format("{} = {} ({}): expected {}", full, show(value),
                                      where(value, origin), type_name(*current)));
    } else {
        insert_scalar(*target, key, value);
    }
    origins[full] = where(value, origin);
}

void overlay(toml::table& merged, const toml::table& user, const std::string& origin,
             Origins& origins) {
    for (auto&& [tkey, tnode] : user) {
        const std::string table(tkey.str());
        if (!tnode.is_table())
            throw ConfigError(fmt::format("{} = {} ({}): top-level keys are not allowed; put it in "
                                          "a table such as [system]",
                                          table, show(tnode), where(tnode, origin)));
        if (!merged[table].is_table())
            throw ConfigError(fmt::format("unknown table [{}] ({}); `graindrag config` lists every "
                                          "table", table, where(tnode, origin)));
        for (auto&& [key, value] : *tnode.as_table())
            assign(merged, table, std::string(key.str()), value, origin, origins);
    }
}

void apply_set(toml::table& merged, const std::string& set, Origins& origins) {
    const auto eq = set.find('=');
    const auto dot = set.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
        throw ConfigError(fmt::format("--set {}: expected table.key=value, e.g. system.n_grains=2000", set));
    const std::string table = set.substr(0, dot), key = set.substr(dot + 1, eq - dot - 1);
    const std::string text = set.substr(eq + 1);
    toml::table parsed;
    try {
        parsed = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
        parsed = toml::parse("v = \"" + text + "\"");  // bare words are strings
    }
    if (!merged[table].is_table())
        throw ConfigError(fmt::format("unknown table [{}] (--set {})", table, set));
    assign(merged, table, key, *parsed.get("v"), "--set", origins);
}

toml::table parse_text(const std::string& text, const std::string& origin) {
    try {
        return toml::parse(text, origin);
    } catch (const toml::parse_error& e) {
        throw ConfigError(fmt::format("{}:{}: {}", origin, e.source().begin.line, e.description()));
    }
}

/// Typed access to the merged table; types were checked by `assign`.
struct Getter {
    const toml::table& t;
    double num(const char* tbl, const char* key) const { return *t[tbl][key].value<double>(); }
    std::int64_t integer(const char* tbl, const char* key) const { return *t[tbl][key].value<std::int64_t>(); }
    bool flag(const char* tbl, const char* key) const { return *t[tbl][key].value<bool>(); }
    std::string str(const char* tbl, const char* key) const { return *t[tbl][key].value<std::string>(); }
};

[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& rule) {
    throw ConfigError(fmt::format("{} = {}: {}", key, value, rule));
}

std::uint64_t count(const Getter& g, const char* tbl, const char* key, std::int64_t min) {
    const auto v = g.integer(tbl, key);
    if (v < min) bad(fmt::format("{}.{}", tbl, key), std::to_string(v), fmt::format("must be >= {}", min));
    return static_cast<std::uint64_t>(v);
}

std::string choice(const Getter& g, const char* tbl, const char* key,
                   std::initializer_list<const char*> allowed) {
    const auto v = g.str(tbl, key);
    std::string list;
    for (const char* a : allowed) {
        if (v == a) return v;
        list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", a);
    }
    bad(fmt::format("{}.{}", tbl, key), fmt::format("\"{}\"", v), "must be one of " + list);
}

void fill_system(const Getter& g, RunConfig& c) {
    c.system.n_grains = count(g, "system", "n_grains", 1);
    c.system.packing_fraction = g.num("system", "packing_fraction");
    c.system.large_fraction = g.num("system", "large_fraction");
    c.system.diameter_ratio = g.num("system", "diameter_ratio");
    c.system.aspect_ratio = g.num("system", "aspect_ratio");
    c.system.periodic_y = choice(g, "system", "boundary_y", {"walls", "periodic"}) == "periodic";
    c.system.phi_counts_intruder = g.flag("system", "phi_counts_intruder");
    c.system.box_length_x = g.num("system", "box_length_x");
    c.system.box_length_y = g.num("system", "box_length_y");
    c.system.validate();
    c.intruder.present = g.flag("intruder", "enabled");
    c.intruder.semi_major = g.num("intruder", "semi_major");
    c.intruder.semi_minor = g.num("intruder", "semi_minor");
    c.intruder.angle = g.num("intruder", "angle");
    c.intruder.angle_noise = g.num("intruder", "angle_noise");
    c.intruder.drag_force = g.num("intruder", "drag_force");
    c.intruder.mass = g.num("intruder", "mass");
    c.intruder.inertia = g.num("intruder", "inertia");
    c.intruder.validate();
}

void fill_contact(const Getter& g, RunConfig& c) {
    auto& p = c.engine.contact;
    p.k_n = g.num("contact", "k_n");
    p.k_t = g.num("contact", "k_t");
    p.mu = g.num("contact", "mu");
    p.damping = choice(g, "contact", "damping", {"constant", "reduced_mass"}) == "constant"
                    ? contact::DampingModel::constant
                    : contact::DampingModel::reduced_mass;
    const double eta_n = g.num("contact", "eta_n"), eta_t = g.num("contact", "eta_t");
    // η_n is defined on the small–small pair (m_r = m/2), the reference of both damping models.
    p.eta_n = eta_n >= 0.0 ? eta_n
                           : contact::normal_damping_from_restitution(g.num("contact", "restitution"), p.k_n, 0.5);
    p.eta_t = eta_t >= 0.0 ? eta_t : p.eta_n;
    p.validate();
    c.engine.basal_mu = g.num("basal", "mu_b");
    c.engine.gravity = g.num("basal", "g");
    if (!(c.engine.basal_mu >= 0.0)) bad("basal.mu_b", fmt::format("{}", c.engine.basal_mu), "must be >= 0");
    if (!(c.engine.gravity >= 0.0)) bad("basal.g", fmt::format("{}", c.engine.gravity), "must be >= 0");
}

void fill_run(const Getter& g, RunConfig& c) {
    c.steps = count(g, "time", "steps", 0);
    if (const auto dt = g.t["time"]["dt"].value<double>()) {
        c.dt_requested = *dt;
        if (!(c.dt_requested > 0.0) || !std::isfinite(c.dt_requested))
            bad("time.dt", fmt::format("{}", c.dt_requested), "must be > 0 (or \"auto\")");
    } else if (g.str("time", "dt") != "auto") {
        bad("time.dt", fmt::format("\"{}\"", g.str("time", "dt")), "must be a number > 0 or \"auto\"");
    }
    c.dt_fraction = g.num("time", "dt_fraction");
    c.allow_large_dt = g.flag("time", "allow_large_dt");
    if (!(c.dt_fraction > 0.0 && c.dt_fraction <= 1.0))
        bad("time.dt_fraction", fmt::format("{}", c.dt_fraction), "must be in (0, 1]");
    c.engine.skin = g.num("neighbor", "skin");
    if (!(c.engine.skin > 0.0 && c.engine.skin <= 5.0))
        bad("neighbor.skin", fmt::format("{}", c.engine.skin), "must be in (0, 5]");
    c.packing.seed = count(g, "init", "seed", 0);
    c.packing.max_overlap = g.num("init", "max_overlap");
    if (!(c.packing.max_overlap > 0.0 && c.packing.max_overlap <= 1e-3))
        bad("init.max_overlap", fmt::format("{}", c.packing.max_overlap), "must be in (0, 1e-3]");
    c.packing.velocity_spread = g.num("init", "velocity_spread");
    if (!(c.packing.velocity_spread >= 0.0 && c.packing.velocity_spread <= 1.0))
        bad("init.velocity_spread", fmt::format("{}", c.packing.velocity_spread), "must be in [0, 1]");
    c.init_file = g.str("init", "file");
    c.init_format = choice(g, "init", "format", {"auto", "lammps", "csv"});
    c.init_renumber = g.flag("init", "renumber");
    if (c.init_format == "auto" && !c.init_file.empty()) {
        const auto ext = c.init_file.substr(c.init_file.find_last_of('.') + 1);
        if (ext == "csv") c.init_format = "csv";
        else if (ext == "data" || ext == "lmp" || ext == "lammps") c.init_format = "lammps";
        else bad("init.file", fmt::format("\"{}\"", c.init_file), "extension must be .csv, .data or .lmp, or set init.format");
    }
    c.output.timeseries_every = count(g, "output", "timeseries_every", 1);
    c.output.snapshot_every = count(g, "output", "snapshot_every", 0);
    c.output.checkpoint_every = count(g, "output", "checkpoint_every", 1);
    const auto fmt_choice = choice(g, "output", "snapshot_format", {"dump", "vtk", "both"});
    c.output.write_dump = fmt_choice != "vtk";
    c.output.write_vtk = fmt_choice != "dump";
    c.output.progress = choice(g, "output", "progress", {"auto", "bar", "lines", "none"});
    c.output.bed_stress = g.flag("output", "bed_stress");
    const auto contacts_choice = choice(g, "output", "contacts", {"none", "vtk", "csv", "both"});
    c.output.write_contacts_vtk = contacts_choice == "vtk" || contacts_choice == "both";
    c.output.write_contacts_csv = contacts_choice == "csv" || contacts_choice == "both";
    c.fields.enabled = g.flag("fields", "enabled");
    c.fields.start_step = count(g, "fields", "start_step", 0);
    c.fields.every = count(g, "fields", "every", 1);
    c.fields.half_width_x = g.num("fields", "half_width_x");
    c.fields.half_width_y = g.num("fields", "half_width_y");
    c.fields.spacing = g.num("fields", "spacing");
    c.fields.kernel_width = g.num("fields", "kernel_width");
    for (const auto& [key, v] : {std::pair{"half_width_x", c.fields.half_width_x}, {"half_width_y", c.fields.half_width_y},
                                 {"spacing", c.fields.spacing}, {"kernel_width", c.fields.kernel_width}})
        if (!(v > 0.0 && v <= 1e4)) bad(fmt::format("fields.{}", key), fmt::format("{}", v), "must be in (0, 1e4] [d]");
    if (c.fields.spacing > c.fields.kernel_width)
        bad("fields.spacing", fmt::format("{}", c.fields.spacing),
            fmt::format("must be <= fields.kernel_width = {} (a coarser grid undersamples the kernel)", c.fields.kernel_width));
    if (c.fields.half_width_x / c.fields.spacing > 4000 || c.fields.half_width_y / c.fields.spacing > 4000)
        bad("fields.spacing", fmt::format("{}", c.fields.spacing), "gives more than 8001 nodes per axis; use a coarser grid");
    c.threads = static_cast<int>(count(g, "run", "threads", 0));
    c.wavefront_steps = static_cast<std::size_t>(count(g, "run", "wavefront_steps", 0));
    if (c.wavefront_steps > engine::Simulation::wavefront_max_depth)
        bad("run.wavefront_steps", fmt::format("{}", c.wavefront_steps),
            fmt::format("must be in [0, {}] (0 = auto, 1 = off)", engine::Simulation::wavefront_max_depth));
    c.wavefront_passes = static_cast<std::size_t>(count(g, "run", "wavefront_passes", 0));
    if (c.wavefront_passes > engine::Simulation::wavefront_max_passes)
        bad("run.wavefront_passes", fmt::format("{}", c.wavefront_passes),
            fmt::format("must be in [0, {}] (0 = auto)", engine::Simulation::wavefront_max_passes));
    c.wavefront_cache_mib = static_cast<std::size_t>(count(g, "run", "wavefront_cache_mib", 1));
    if (c.wavefront_cache_mib > 4096)
        bad("run.wavefront_cache_mib", fmt::format("{}", c.wavefront_cache_mib), "must be in [1, 4096] [MiB]");
    c.engine.max_overlap = g.num("run", "max_overlap");
    if (!(c.engine.max_overlap > 0.0 && c.engine.max_overlap < 1.0))
        bad("run.max_overlap", fmt::format("{}", c.engine.max_overlap), "must be in (0, 1)");
}

RunConfig resolve(const toml::table& merged, const Origins& origins) {
    RunConfig c;
    const Getter g{merged};
    try {
        fill_system(g, c);
        fill_contact(g, c);
        fill_run(g, c);
        const double m_min = c.system.large_fraction < 1.0 ? 1.0 : c.system.diameter_ratio * c.system.diameter_ratio;
        c.engine.dt = resolve_time_step(c.dt_requested, c.dt_fraction, c.allow_large_dt, c.engine.contact, m_min);
    } catch (const ConfigError& e) {
        // Append where the offending key was set, when it was not the default.
        const std::string msg = e.what();
        const auto key = msg.substr(0, msg.find(' '));
        const auto it = origins.find(key);
        if (it != origins.end()) throw ConfigError(msg + " (" + it->second + ")");
        throw;
    }
    std::ostringstream os;
    os << "# graindrag resolved configuration: every key with the value this run used\n" << merged << "\n";
    c.resolved_toml = os.str();
    return c;
}

RunConfig load(const std::string& base_text, const std::string& base_origin,
               const std::optional<std::string>& path, const std::vector<std::string>& sets) {
    toml::table merged = parse_text(default_config_text(), "default");
    Origins origins;
    if (base_origin != "default") overlay(merged, parse_text(base_text, base_origin), base_origin, origins);
    if (path) {
        std::ifstream in(*path);
        if (!in) throw ConfigError(fmt::format("{}: cannot read the config file", *path));
        std::stringstream buf;
        buf << in.rdbuf();
        overlay(merged, parse_text(buf.str(), *path), *path, origins);
    }
    for (const auto& s : sets) apply_set(merged, s, origins);
    return resolve(merged, origins);
}

}  // namespace

RunConfig load_config(const std::optional<std::string>& config_path, const std::vector<std::string>& sets) {
    return load("", "default", config_path, sets);
}

RunConfig load_config_text(const std::string& text, const std::string& origin,
                           const std::vector<std::string>& sets) {
    return load(text, origin, std::nullopt, sets);
}

double shortest_contact_time(const contact::ContactParams& c, double smallest_grain_mass) {
    const double m_r = 0.5 * smallest_grain_mass;
    const double eta = c.damping == contact::DampingModel::reduced_mass ? c.eta_n * m_r / 0.5 : c.eta_n;
    return contact::contact_time(eta, c.k_n, m_r);
}

double resolve_time_step(double requested, double dt_fraction, bool allow_large_dt,
                         const contact::ContactParams& c, double smallest_grain_mass) {
    const double t_c = shortest_contact_time(c, smallest_grain_mass);
    const double dt = requested > 0.0 ? requested : dt_fraction * t_c;
    if (dt > t_c / 10.0 && !allow_large_dt)
        throw ConfigError(fmt::format("time.dt = {:.6g}: must be <= t_c,min/10 = {:.6g} tau for a stable "
                                      "contact (set time.allow_large_dt = true to force)",
                                      dt, t_c / 10.0));
    return dt;
}

}  // namespace graindrag::app
