// SPDX-License-Identifier: MIT
// Initial-state construction: box, walls, intruder, random placement and growth (engine layer).
#include "graindrag/engine/system_builder.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "graindrag/core/error.hpp"
#include "graindrag/core/rng.hpp"
#include "graindrag/engine/packing.hpp"
#include "graindrag/geometry/disk_ellipse_contact.hpp"

namespace graindrag::engine {
namespace {
[[noreturn]] void reject(const char* key, double value, const char* rule) {
    throw ConfigError(fmt::format("{} = {}: {}", key, value, rule));
}
}  // namespace

void SystemParams::validate() const {
    if (n_grains < 1) reject("system.n_grains", static_cast<double>(n_grains), "must be >= 1");
    if (!(packing_fraction > 0.0 && packing_fraction < 0.9))
        reject("system.packing_fraction", packing_fraction,
               "must be in (0, 0.9): above 0.9 no overlap-free bidisperse packing exists");
    if (!(large_fraction >= 0.0 && large_fraction <= 1.0))
        reject("system.large_fraction", large_fraction, "must be in [0, 1]");
    if (!(diameter_ratio >= 1.0 && diameter_ratio <= 10.0))
        reject("system.diameter_ratio", diameter_ratio, "must be in [1, 10]");
    if (!(aspect_ratio > 0.0 && aspect_ratio <= 100.0))
        reject("system.aspect_ratio", aspect_ratio, "must be in (0, 100]");
    if (box_length_x < 0.0) reject("system.box_length_x", box_length_x, "must be >= 0");
    if (box_length_y < 0.0) reject("system.box_length_y", box_length_y, "must be >= 0");
    if ((box_length_x > 0.0) != (box_length_y > 0.0))
        reject("system.box_length_x", box_length_x, "set both box lengths or neither");
}

void IntruderParams::validate() const {
    if (!present) return;
    if (!(semi_minor > 0.0)) reject("intruder.semi_minor", semi_minor, "must be > 0");
    if (!(semi_major >= semi_minor))
        reject("intruder.semi_major", semi_major, "must be >= intruder.semi_minor (R1 >= R2)");
    if (!std::isfinite(angle)) reject("intruder.angle", angle, "must be finite");
    if (!(angle_noise >= 0.0)) reject("intruder.angle_noise", angle_noise, "must be >= 0");
    if (!std::isfinite(drag_force)) reject("intruder.drag_force", drag_force, "must be finite");
    if (mass < 0.0) reject("intruder.mass", mass, "must be >= 0 (0 = paper value)");
    if (inertia < 0.0) reject("intruder.inertia", inertia, "must be >= 0 (0 = paper value)");
}

geometry::Box box_for(const SystemParams& s, const IntruderParams& in) {
    s.validate();
    if (s.box_length_x > 0.0) return {s.box_length_x, s.box_length_y, s.periodic_y};
    const double n_large = std::round(s.large_fraction * static_cast<double>(s.n_grains));
    const double n_small = static_cast<double>(s.n_grains) - n_large;
    double solid = std::numbers::pi / 4.0 * (n_small + n_large * s.diameter_ratio * s.diameter_ratio);
    if (in.present && s.phi_counts_intruder) solid += std::numbers::pi * in.semi_major * in.semi_minor;
    const double target = solid / s.packing_fraction;  // available area
    const double a = s.aspect_ratio;
    // Walls: a L_y (L_y − 1) = target  →  L_y = (1 + √(1 + 4 target/a)) / 2.
    const double ly = s.periodic_y ? std::sqrt(target / a) : 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * target / a));
    return {a * ly, ly, s.periodic_y};
}

void add_wall_grains(const geometry::Box& box, Disks& disks) {
    const auto n_per_wall = static_cast<std::size_t>(std::floor(box.length_x));
    if (n_per_wall < 3)
        throw ConfigError(fmt::format("box length L_x = {} d is too short for bumpy walls", box.length_x));
    const double spacing = box.length_x / static_cast<double>(n_per_wall);
    for (double wall_y : {-0.5 * box.length_y, 0.5 * box.length_y})
        for (std::size_t k = 0; k < n_per_wall; ++k)
            disks.add({-0.5 * box.length_x + (static_cast<double>(k) + 0.5) * spacing, wall_y}, 1.0, true);
}

Intruder make_intruder(const IntruderParams& p, std::uint64_t seed) {
    p.validate();
    Intruder b;
    b.present = p.present;
    b.semi_major = p.semi_major;
    b.semi_minor = p.semi_minor;
    b.set_paper_mass();
    if (p.mass > 0.0) b.mass = p.mass;
    if (p.inertia > 0.0) b.inertia = p.inertia;
    else if (p.mass > 0.0) b.inertia = b.mass * (b.semi_major * b.semi_major + b.semi_minor * b.semi_minor) / 4.0;
    b.drag_force = {p.drag_force, 0.0};
    Rng rng(seed ^ 0x5eed1ab5u);  // separate stream from the placement
    b.angle = p.angle + (p.angle_noise > 0.0 ? rng.uniform(-p.angle_noise, p.angle_noise) : 0.0);
    return b;
}

State build_packed_state(const SystemParams& system, const IntruderParams& intruder_params,
                         const PackingParams& packing) {
    State state;
    state.box = box_for(system, intruder_params);
    state.intruder = make_intruder(intruder_params, packing.seed);
    Rng rng(packing.seed);
    const std::size_t n = system.n_grains;
    const auto n_large = static_cast<std::size_t>(std::round(system.large_fraction * static_cast<double>(n)));
    std::vector<double> diameters(n, 1.0);
    std::fill(diameters.begin(), diameters.begin() + static_cast<std::ptrdiff_t>(n_large), system.diameter_ratio);
    for (std::size_t i = n; i > 1; --i)  // Fisher–Yates with the portable generator
        std::swap(diameters[i - 1], diameters[static_cast<std::size_t>(rng.uniform() * static_cast<double>(i))]);

    // Random placement at reduced radii, outside the intruder and between the walls.
    const geometry::Box& box = state.box;
    const double y_half = box.periodic_y ? 0.5 * box.length_y : 0.5 * box.length_y - 1.0;
    Disks& d = state.disks;
    const double s0 = packing.initial_scale;
    for (std::size_t i = 0; i < n; ++i) {
        for (int attempt = 0;; ++attempt) {
            const Vec2 p{rng.uniform(-0.5, 0.5) * box.length_x, rng.uniform(-y_half, y_half)};
            const auto g = geometry::disk_ellipse_contact(state.intruder.pose(), p, 0.5 * s0 * diameters[i] + 0.1);
            if (!state.intruder.present || g.status == geometry::DiskEllipseStatus::separated) {
                d.add(p, s0 * diameters[i], false);
                break;
            }
            if (attempt > 1000) throw SimulationError("could not place grains outside the intruder");
        }
    }
    if (!box.periodic_y) add_wall_grains(box, d);

    // Grow radii in stages, relaxing overlaps after each (loose tolerance until the last).
    std::size_t used = 0;
    for (int stage = 1; stage <= packing.growth_stages; ++stage) {
        const double scale = s0 + (1.0 - s0) * stage / packing.growth_stages;
        for (std::size_t i = 0; i < n; ++i) d.radius[i] = 0.5 * scale * diameters[i];
        const double tol = stage == packing.growth_stages ? packing.max_overlap : 1.0e-2;
        used += relax_overlaps(box, d, state.intruder, tol, packing.max_iterations - used);
    }
    // Restore the true masses and inertia of the full-size grains, numbering them in space-
    // filling order (rows of 2 d strips, space_filling_order): neighbours get nearby indices,
    // so a thread's pairs and its disks share cache lines instead of bouncing between cores.
    const std::vector<std::size_t> order =
        space_filling_order(box, std::vector<Vec2>(d.position.begin(), d.position.begin() + static_cast<std::ptrdiff_t>(n)));
    Disks full;
    for (std::size_t i : order) full.add(d.position[i], diameters[i], false);
    if (!box.periodic_y) add_wall_grains(box, full);
    state.disks = std::move(full);
    // Optional random start velocities (a granular gas, benchmarks), zero total momentum.
    if (packing.velocity_spread > 0.0) {
        Vec2 momentum{};
        for (std::size_t i = 0; i < n; ++i) {
            state.disks.velocity[i] = packing.velocity_spread * Vec2{rng.normal(), rng.normal()};
            momentum += (1.0 / state.disks.inv_mass[i]) * state.disks.velocity[i];
        }
        double mass = 0.0;
        for (std::size_t i = 0; i < n; ++i) mass += 1.0 / state.disks.inv_mass[i];
        for (std::size_t i = 0; i < n; ++i) state.disks.velocity[i] -= (1.0 / mass) * momentum;
    }
    return state;
}

std::vector<std::size_t> space_filling_order(const geometry::Box& box, const std::vector<Vec2>& positions) {
    std::vector<std::size_t> order(positions.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    constexpr double strip_width = 2.0;  // [d], also the width of the cells along x below
    const auto n_strips = static_cast<long>(std::ceil(box.length_y / strip_width));
    const auto n_cells = static_cast<long>(std::ceil(box.length_x / strip_width));
    // Folded place of interval k of n: 0, n−1, 1, n−2, … at places 0, 1, 2, 3, …, so that both
    // neighbours of every interval, across the periodic boundary included, lie within two places.
    const auto folded = [](long k, long n) {
        k = std::clamp<long>(k, 0, n - 1);  // (a coordinate at +L/2 after rounding)
        return std::min(2 * k, 2 * (n - k) - 1);
    };
    const auto strip_of = [&](std::size_t i) {
        return static_cast<long>(std::floor((positions[i].y + 0.5 * box.length_y) / strip_width));
    };
    // Between walls: strips from the bottom up, x ascending and descending in turn.
    // Periodic in y (and x), both directions are folded: the strips are visited 0, S−1, 1, S−2, …
    // and, within every strip in the same way, the cells of 2 d along x 0, C−1, 1, C−2, …, x
    // ascending and descending in turn. A disk's partners then lie within about two strips of
    // it in the numbering, those across either periodic boundary included; in plain order those
    // of the first strip would lie in the last, a whole bed ahead, and with the strips folded
    // but x in plain order those across the x boundary a strip further (the reach of the
    // wavefront windows, simulation_wavefront.cpp).
    struct Key {
        long strip = 0, cell = 0;  // places in the visit
        bool descending = false;   // x within the cell
    };
    const auto key = [&](std::size_t i) -> Key {
        const long strip = strip_of(i);
        if (!box.periodic_y) return {strip, 0, strip % 2 != 0};
        const long cell =
            folded(static_cast<long>(std::floor((positions[i].x + 0.5 * box.length_x) / strip_width)), n_cells);
        return {folded(strip, n_strips), cell, cell % 2 != 0};
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const Key ka = key(a), kb = key(b);
        if (ka.strip != kb.strip) return ka.strip < kb.strip;
        if (ka.cell != kb.cell) return ka.cell < kb.cell;
        return ka.descending ? positions[a].x > positions[b].x : positions[a].x < positions[b].x;
    });
    return order;
}

State build_loaded_state(const geometry::Box& box, const std::vector<LoadedGrain>& grains,
                         const IntruderParams& intruder, std::uint64_t seed, bool renumber,
                         std::vector<long long>* input_id) {
    State state;
    state.box = box;
    state.intruder = make_intruder(intruder, seed);
    bool any_fixed = false;
    std::vector<std::size_t> mobile;  // indices into grains, in the order they become disks
    for (std::size_t k = 0; k < grains.size(); ++k) {
        if (grains[k].fixed) { any_fixed = true; continue; }
        if (!(grains[k].diameter > 0.0))
            throw ConfigError(fmt::format("grain diameter {} in the input file: must be > 0", grains[k].diameter));
        mobile.push_back(k);
    }
    if (renumber) {
        std::vector<Vec2> wrapped(mobile.size());  // positions in the primary cell, the sort's key
        for (std::size_t k = 0; k < mobile.size(); ++k) {
            wrapped[k] = grains[mobile[k]].position;
            box.wrap(wrapped[k]);
        }
        const std::vector<std::size_t> order = space_filling_order(box, wrapped);
        std::vector<std::size_t> sorted(mobile.size());
        for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = mobile[order[k]];
        mobile.swap(sorted);
    }
    if (input_id) input_id->clear();
    for (const std::size_t k : mobile) {
        const LoadedGrain& g = grains[k];
        state.disks.add(g.position, g.diameter, false, g.velocity, g.angular_velocity);
        state.disks.image_x.back() = box.wrap(state.disks.position.back());
        if (input_id) input_id->push_back(g.id);
    }
    for (const auto& g : grains)
        if (g.fixed) {
            state.disks.add(g.position, g.diameter, true);
            if (input_id) input_id->push_back(g.id);
        }
    if (!box.periodic_y && !any_fixed) add_wall_grains(box, state.disks);
    if (input_id) input_id->resize(state.disks.size(), 0);  // added wall grains: no input id
    if (state.disks.n_mobile == 0) throw ConfigError("the input file holds no mobile grains");
    return state;
}

}  // namespace graindrag::engine
