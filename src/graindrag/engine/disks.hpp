// SPDX-License-Identifier: MIT
// Per-disk state as a structure of arrays (engine layer).
#pragma once

#include <cstddef>
#include <vector>

#ifdef GRAINDRAG_OPENMP
#include <omp.h>
#endif

#include "graindrag/core/vec2.hpp"

namespace graindrag::engine {

/// Below this many disks the engine's passes run on one thread: an OpenMP fork-join costs
/// microseconds (far more with more threads than free cores), more than the work of a small
/// bed. Results are the same either way (every sum has a fixed order).
inline constexpr std::size_t min_disks_for_threads = 2048;

/// Run `body` on a team of OpenMP threads when `n` reaches min_disks_for_threads and more than
/// one thread is allowed, else call it directly: even a one-thread region (`if` clause false,
/// or run.threads = 1) cost microseconds per call, 12% of a step at N = 10⁴. `body` may use
/// orphaned worksharing (`omp for`, `omp single`, barriers), which a lone caller runs alone.
template <class Body>
void run_in_team(std::size_t n, Body&& body) {
#ifdef GRAINDRAG_OPENMP
    if (n >= min_disks_for_threads && omp_get_max_threads() > 1) {
#pragma omp parallel
        body();
        return;
    }
#else
    (void)n;
#endif
    body();
}

/// The team size run_in_team(n, ...) starts (1 where it calls the body directly).
inline std::size_t team_size_for(std::size_t n) {
#ifdef GRAINDRAG_OPENMP
    if (n >= min_disks_for_threads && omp_get_max_threads() > 1)
        return static_cast<std::size_t>(omp_get_max_threads());
#else
    (void)n;
#endif
    return 1;
}

/// The calling thread's number in its team, the team's size, and the largest team run_in_team
/// may start (0, 1 and 1 without OpenMP).
inline int thread_index() {
#ifdef GRAINDRAG_OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}
inline int team_size() {
#ifdef GRAINDRAG_OPENMP
    return omp_get_num_threads();
#else
    return 1;
#endif
}
inline int max_team_size() {
#ifdef GRAINDRAG_OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

/// Heap bytes held by a vector (its capacity, not its size).
template <class T>
std::size_t heap_bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

/// The contact load on one disk in a step: F and T in one 32-byte record, so that the force
/// pass adds a contact to each of its disks with one 256-bit read-modify-write (two of them per
/// cache line), and the kick-drift reads one stream instead of two. `unused` pads the record
/// to 32 bytes and stays 0.
struct alignas(32) Load {
    Vec2 force;           ///< contact force summed this step          [k_n d]
    double torque = 0.0;  ///< contact torque about +z                 [k_n d²]
    double unused = 0.0;
};
static_assert(sizeof(Load) == 32);

/// All disks of the bed. Index i names the same disk in every array. The first `n_mobile`
/// disks move; the rest are fixed grains (the bumpy walls) with inv_mass = inv_inertia = 0.
struct Disks {
    std::vector<Vec2> position;            ///< centre, wrapped into the box            [d]
    std::vector<int> image_x;              ///< periodic images crossed in x            [-]
    std::vector<Vec2> velocity;            ///<                                         [d/τ]
    std::vector<double> angle;             ///< rotation angle about +z (for output)    [rad]
    std::vector<double> angular_velocity;  ///< ω about +z                              [1/τ]
    std::vector<Load> load;                ///< contact force and torque this step      [k_n d, k_n d²]
    std::vector<double> radius;            ///< d_i/2                                   [d]
    std::vector<double> inv_mass;          ///< 1/m_i, m_i = (d_i/d)² m; 0 if fixed     [1/m]
    std::vector<double> inv_inertia;       ///< 1/I_i, I_i = m_i d_i²/8; 0 if fixed     [1/(m d²)]
    std::size_t n_mobile = 0;              ///< disks [0, n_mobile) move
    /// Optional external load per disk (tests, researcher-defined fields); empty = none.
    /// Not part of the paper's model; checkpointed with the state.
    std::vector<Vec2> external_force;      ///<                                         [k_n d]
    std::vector<double> external_torque;   ///<                                         [k_n d²]

    [[nodiscard]] std::size_t size() const { return position.size(); }
    /// Release the spare capacity left by `add` (push_back doubles).
    void shrink_to_fit() {
        position.shrink_to_fit(); image_x.shrink_to_fit(); velocity.shrink_to_fit();
        angle.shrink_to_fit(); angular_velocity.shrink_to_fit(); load.shrink_to_fit();
        radius.shrink_to_fit(); inv_mass.shrink_to_fit();
        inv_inertia.shrink_to_fit(); external_force.shrink_to_fit(); external_torque.shrink_to_fit();
    }
    [[nodiscard]] std::size_t memory_bytes() const {
        return heap_bytes(position) + heap_bytes(image_x) + heap_bytes(velocity) +
               heap_bytes(angle) + heap_bytes(angular_velocity) + heap_bytes(load) +
               heap_bytes(radius) + heap_bytes(inv_mass) +
               heap_bytes(inv_inertia) + heap_bytes(external_force) + heap_bytes(external_torque);
    }
    [[nodiscard]] bool is_fixed(std::size_t i) const { return i >= n_mobile; }

    /// Append a disk of diameter `diameter` [d]; mass ∝ area (same material), I = m d²/8.
    void add(Vec2 r, double diameter, bool fixed, Vec2 v = {}, double omega = 0.0) {
        const double mass = diameter * diameter;  // m_i/m = (d_i/d)²
        position.push_back(r);
        image_x.push_back(0);
        velocity.push_back(fixed ? Vec2{} : v);
        angle.push_back(0.0);
        angular_velocity.push_back(fixed ? 0.0 : omega);
        load.push_back({});
        radius.push_back(0.5 * diameter);
        inv_mass.push_back(fixed ? 0.0 : 1.0 / mass);
        inv_inertia.push_back(fixed ? 0.0 : 8.0 / (mass * diameter * diameter));
        if (!fixed) ++n_mobile;
    }
};

}  // namespace graindrag::engine
