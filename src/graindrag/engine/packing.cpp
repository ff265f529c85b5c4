// SPDX-License-Identifier: MIT
// FIRE relaxation used to prepare overlap-free packings (engine layer).
#include "graindrag/engine/packing.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "graindrag/core/error.hpp"
#include "graindrag/engine/forces.hpp"
#include "graindrag/engine/integrator.hpp"

namespace graindrag::engine {

std::size_t relax_overlaps(const geometry::Box& box, Disks& disks, const Intruder& intruder,
                           double tolerance, std::size_t max_iterations) {
    // Frictionless, undamped harmonic repulsion: the energy landscape FIRE descends.
    EngineParams repulsion;
    repulsion.contact = {.k_n = 1.0, .k_t = 0.0, .eta_n = 0.0, .eta_t = 0.0, .mu = 0.0};
    repulsion.dt = 1.0;
    repulsion.skin = 0.3;
    Intruder obstacle = intruder;  // forces on it are computed and discarded: it never moves
    Disks work = disks;
    std::fill(work.inv_mass.begin(), work.inv_mass.begin() + static_cast<std::ptrdiff_t>(work.n_mobile), 1.0);
    std::fill(work.velocity.begin(), work.velocity.end(), Vec2{});
    NeighborList list;
    ForceScratch scratch;
    // FIRE constants (Bitzek 2006): N_min = 5, f_inc = 1.1, f_dec = 0.5, α0 = 0.1, f_α = 0.99.
    double dt = 0.05, alpha = 0.1;
    const double dt_max = 0.5;
    int n_positive = 0;
    for (std::size_t it = 0; it < max_iterations; ++it) {
        if (list.stale(box, work, obstacle)) list.build(box, work, obstacle, repulsion.skin);
        const ForceStats stats = compute_forces(repulsion, box, work, obstacle, list, scratch);
        if (stats.max_overlap < tolerance && stats.inside_intruder < 0) {
            for (std::size_t i = 0; i < work.n_mobile; ++i) disks.position[i] = work.position[i];
            std::fill(disks.velocity.begin(), disks.velocity.end(), Vec2{});
            return it;
        }
        // Serial sums in index order keep the preparation independent of the thread count.
        double power = 0.0, v2 = 0.0, f2 = 0.0;
        for (std::size_t i = 0; i < work.n_mobile; ++i) {
            power += dot(work.load[i].force, work.velocity[i]);
            v2 += norm2(work.velocity[i]);
            f2 += norm2(work.load[i].force);
        }
        if (power > 0.0) {
            const double mix = f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0;
            for (std::size_t i = 0; i < work.n_mobile; ++i)
                work.velocity[i] = (1.0 - alpha) * work.velocity[i] + mix * work.load[i].force;
            if (++n_positive > 5) {
                dt = std::min(1.1 * dt, dt_max);
                alpha *= 0.99;
            }
        } else {
            std::fill(work.velocity.begin(), work.velocity.end(), Vec2{});
            dt *= 0.5;
            alpha = 0.1;
            n_positive = 0;
        }
        for (std::size_t i = 0; i < work.n_mobile; ++i) {
            work.velocity[i] += dt * work.load[i].force;
            // Cap the step at 0.1 d so that no grain can tunnel into the intruder.
            const double step = dt * norm(work.velocity[i]);
            if (step > 0.1) work.velocity[i] *= 0.1 / step;
        }
        drift_disks(box, work, dt);
    }
    throw SimulationError(fmt::format(
        "packing did not reach max overlap < {} d in {} FIRE iterations; lower "
        "system.packing_fraction or raise the iteration limit",
        tolerance, max_iterations));
}

}  // namespace graindrag::engine
