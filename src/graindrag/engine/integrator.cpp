// SPDX-License-Identifier: MIT
// Velocity-Verlet steps (Swope et al. 1982), loops over plain arrays (engine layer).
#include "graindrag/engine/integrator.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "graindrag/contact/basal_friction.hpp"

#ifdef GRAINDRAG_OPENMP
#include <omp.h>
#endif

namespace graindrag::engine {

void kick_disks(Disks& disks, double h, double mu_b_g) {
    const auto n = static_cast<std::ptrdiff_t>(disks.n_mobile);
    if (!disks.external_force.empty()) {  // optional load: added before the friction update
#pragma omp parallel for schedule(static) if (disks.size() >= min_disks_for_threads)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const Vec2 trial = disks.velocity[i] + (h * disks.inv_mass[i]) * (disks.force[i] + disks.external_force[i]);
            disks.velocity[i] = contact::apply_basal_friction(trial, mu_b_g, h);
            disks.angular_velocity[i] += h * disks.inv_inertia[i] * (disks.torque[i] + disks.external_torque[i]);
        }
        return;
    }
#pragma omp parallel for schedule(static) if (disks.size() >= min_disks_for_threads)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Vec2 trial = disks.velocity[i] + (h * disks.inv_mass[i]) * disks.force[i];
        disks.velocity[i] = contact::apply_basal_friction(trial, mu_b_g, h);
        disks.angular_velocity[i] += h * disks.inv_inertia[i] * disks.torque[i];
    }
}

double drift_disks(const geometry::Box& box, Disks& disks, double dt, const std::vector<Vec2>& reference) {
    const auto n = static_cast<std::ptrdiff_t>(disks.n_mobile);
    const bool track = reference.size() >= disks.n_mobile && n > 0;
    double max_d2 = 0.0;  // an exact max: the same for any thread count
#pragma omp parallel for schedule(static) reduction(max : max_d2) if (disks.size() >= min_disks_for_threads)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        disks.position[i] += dt * disks.velocity[i];
        disks.image_x[i] += box.wrap_once(disks.position[i]);
        disks.angle[i] += dt * disks.angular_velocity[i];
        if (track) max_d2 = std::max(max_d2, norm2(box.minimum_image_wrapped(disks.position[i], reference[i])));
    }
    return max_d2;
}

namespace {

/// The fused kick-drift over disks [begin, end): a plain function of restrict pointers, so that
/// the compiler knows the arrays do not overlap and vectorises without run-time alias checks.
/// `Kicks` = 2 applies the closing half kick of the previous step first (the same forces).
/// `Friction` = false when μ_b g = 0: the friction update is then the identity and its square
/// root and division per kick are skipped (results unchanged).
template <int Kicks, bool Friction>
double kick_drift_range(std::ptrdiff_t begin, std::ptrdiff_t end, const geometry::Box box,
                        double h, double mu_b_g, double dt, Vec2* __restrict position,
                        Vec2* __restrict velocity, double* __restrict angle,
                        double* __restrict omega, int* __restrict image_x,
                        const Vec2* __restrict force, const double* __restrict torque,
                        const double* __restrict inv_mass, const double* __restrict inv_inertia,
                        const Vec2* __restrict reference) {
    // max of |Δr|² ≥ 0 taken on the bit patterns: for non-negative doubles integer order is
    // numeric order, and an integer max vectorises where a floating-point one (NaN rules) does not.
    std::int64_t max_d2_bits = 0;
    for (std::ptrdiff_t i = begin; i < end; ++i) {
        Vec2 v = velocity[i];
        double w = omega[i];
        for (int kick = 0; kick < Kicks; ++kick) {
            v = v + (h * inv_mass[i]) * force[i];
            if constexpr (Friction) v = contact::apply_basal_friction(v, mu_b_g, h);
            w = w + h * inv_inertia[i] * torque[i];
        }
        velocity[i].x = v.x;  // component stores: GCC 12 does not vectorise struct stores
        velocity[i].y = v.y;
        omega[i] = w;
        Vec2 r = position[i] + dt * v;
        image_x[i] += box.wrap_once(r);
        position[i].x = r.x;
        position[i].y = r.y;
        angle[i] += dt * w;
        max_d2_bits = std::max(max_d2_bits, std::bit_cast<std::int64_t>(norm2(box.minimum_image_wrapped(r, reference[i]))));
    }
    return std::bit_cast<double>(max_d2_bits);
}

}  // namespace

double kick_drift_disks(const geometry::Box& box, Disks& disks, double h, double mu_b_g,
                        double dt, const std::vector<Vec2>& reference, bool closing_kick_first) {
    if (!disks.external_force.empty() || reference.size() < disks.n_mobile) {  // rare paths
        if (closing_kick_first) kick_disks(disks, h, mu_b_g);
        kick_disks(disks, h, mu_b_g);
        return drift_disks(box, disks, dt, reference);
    }
    const auto n = static_cast<std::ptrdiff_t>(disks.n_mobile);
    double max_d2 = 0.0;  // an exact max: the same for any thread count
#pragma omp parallel reduction(max : max_d2) if (disks.size() >= min_disks_for_threads)
    {
        std::ptrdiff_t begin = 0, end = n;
#ifdef GRAINDRAG_OPENMP
        const auto tid = static_cast<std::ptrdiff_t>(omp_get_thread_num());
        const auto n_threads = static_cast<std::ptrdiff_t>(omp_get_num_threads());
        begin = n * tid / n_threads;
        end = n * (tid + 1) / n_threads;
#endif
        const bool friction = mu_b_g != 0.0;
        const auto range = closing_kick_first ? (friction ? kick_drift_range<2, true> : kick_drift_range<2, false>)
                                              : (friction ? kick_drift_range<1, true> : kick_drift_range<1, false>);
        max_d2 = range(begin, end, box, h, mu_b_g, dt, disks.position.data(),
                                  disks.velocity.data(), disks.angle.data(),
                                  disks.angular_velocity.data(), disks.image_x.data(),
                                  disks.force.data(), disks.torque.data(), disks.inv_mass.data(),
                                  disks.inv_inertia.data(), reference.data());
    }
    return max_d2;
}

void kick_intruder(Intruder& intruder, double h) {
    if (!intruder.present) return;
    intruder.velocity += (h / intruder.mass) * (intruder.contact_force + intruder.drag_force);
    intruder.angular_velocity += (h / intruder.inertia) * intruder.contact_torque;
}

void drift_intruder(Intruder& intruder, double dt) {
    if (!intruder.present) return;
    intruder.position += dt * intruder.velocity;
    intruder.angle += dt * intruder.angular_velocity;
}

}  // namespace graindrag::engine
