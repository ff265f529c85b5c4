// SPDX-License-Identifier: MIT
// Builds the initial state: box from N and φ, bumpy walls, intruder, grains (engine layer).
#pragma once

#include <cstdint>
#include <numbers>
#include <vector>

#include "graindrag/engine/state.hpp"

namespace graindrag::engine {

/// The granular bed (paper Sec. 2). Choices the paper leaves open are documented here and in
/// docs/NOTATION.md: number ratio 1:1, square box, φ counts the intruder.
struct SystemParams {
    std::size_t n_grains = 10000;     ///< N mobile grains                                   [-]
    double packing_fraction = 0.80;   ///< φ = solid area / available area (see box_for)     [-]
    double large_fraction = 0.5;      ///< number fraction of large grains (paper silent)     [-]
    double diameter_ratio = 1.4;      ///< d_large / d                                       [-]
    double aspect_ratio = 1.0;        ///< L_x / L_y (paper silent)                          [-]
    bool periodic_y = false;          ///< false: bumpy walls at y = ±L_y/2                  [-]
    bool phi_counts_intruder = true;  ///< include the intruder's area in φ                 [-]
    double box_length_x = 0.0;        ///< explicit L_x (with box_length_y); 0 = from φ      [d]
    double box_length_y = 0.0;        ///< explicit L_y; 0 = from φ                          [d]
    void validate() const;
};

/// The intruder (paper Sec. 2): M/m = 4 R1 R2/d², I0 = M (R1² + R2²)/4 unless overridden.
struct IntruderParams {
    bool present = true;
    double semi_major = 7.5;    ///< R1                                            [d]
    double semi_minor = 3.75;   ///< R2 (= R1 for a circle)                        [d]
    double angle = std::numbers::pi / 2;  ///< θ0 (production runs π/2; instability study 0) [rad]
    double angle_noise = 0.0;   ///< θ0 += uniform(−noise, noise) from the seed    [rad]
    double drag_force = 0.1;    ///< F_drag along +x                               [k_n d]
    double mass = 0.0;          ///< M; 0 = paper value 4 R1 R2                    [m]
    double inertia = 0.0;       ///< I0; 0 = paper value M (R1² + R2²)/4           [m d²]
    void validate() const;
};

/// Preparation of an overlap-free packing (docs/ARCHITECTURE.md, "Initial state").
struct PackingParams {
    std::uint64_t seed = 1;
    double max_overlap = 1.0e-4;    ///< accept when every overlap is below this   [d]
    double initial_scale = 0.6;     ///< grains start at this fraction of their radius [-]
    int growth_stages = 8;          ///< radius growth stages to full size          [-]
    std::size_t max_iterations = 400000;  ///< FIRE iterations over all stages      [-]
    double velocity_spread = 0.0;   ///< std of each velocity component after packing [d/τ]
};

/// Box dimensions for the bed: with walls, φ = A_solid / (L_x (L_y − d)) (the wall grains'
/// centres are at ±L_y/2, their inner surfaces at ±(L_y − d)/2); periodic: A_solid/(L_x L_y).
geometry::Box box_for(const SystemParams& system, const IntruderParams& intruder);

/// Bumpy walls: fixed small grains (diameter d) on the lines y = ±L_y/2, spaced L_x/⌊L_x/d⌋.
void add_wall_grains(const geometry::Box& box, Disks& disks);

/// The intruder at the origin from its parameters (θ0 plus the seeded perturbation).
Intruder make_intruder(const IntruderParams& p, std::uint64_t seed);

/// A fresh packed state: random placement at reduced radii, then growth with FIRE
/// minimisation of the harmonic overlap energy until max overlap < packing.max_overlap.
/// Deterministic for a given seed (and independent of the thread count).
State build_packed_state(const SystemParams& system, const IntruderParams& intruder,
                         const PackingParams& packing);

/// The order in which the packer numbers grains: strips of 2 d in y from the bottom, each
/// strip along x, alternating direction (a space-filling path), ties kept in input order. In a
/// box periodic in y the strips are visited folded (0, S−1, 1, S−2, …) and, within each strip,
/// the cells of 2 d along x too (0, C−1, 1, …), every strip the same way, so that no pair of
/// neighbours, across either periodic boundary, lies more than about two strips apart in the
/// numbering (the wavefront's reach).
/// Neighbours get nearby indices, so a force block's pairs and disks share cache lines and a
/// thread's disks lie together in space.
std::vector<std::size_t> space_filling_order(const geometry::Box& box, const std::vector<Vec2>& positions);

/// Grains read from a file (positions, diameters, velocities, ω; `fixed` marks wall grains).
struct LoadedGrain {
    Vec2 position{};
    double diameter = 1.0;
    Vec2 velocity{};
    double angular_velocity = 0.0;
    bool fixed = false;
    long long id = 0;  ///< in the input file: the LAMMPS atom id, the CSV row (from 1); 0 if none
};

/// A state from loaded grains: mobile grains first, then fixed ones; bumpy walls are added
/// when the box has walls and the file brought no fixed grains. `renumber`: the mobile grains
/// in space_filling_order (as a packed bed is numbered) instead of the file's order. A file in
/// another order (random, say, or written by another program) otherwise runs slower: for a
/// randomly ordered one 1.13× on 1 thread and 1.31× on 2 at N = 10⁴, 1.3× on 1 at 1.6·10⁵
/// (paired runs). `input_id`, if given, receives each disk's LoadedGrain::id (0 for added wall
/// grains).
State build_loaded_state(const geometry::Box& box, const std::vector<LoadedGrain>& grains,
                         const IntruderParams& intruder, std::uint64_t seed, bool renumber = false,
                         std::vector<long long>* input_id = nullptr);

}  // namespace graindrag::engine
