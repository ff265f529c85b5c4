// SPDX-License-Identifier: MIT
// The contacts of the current state, one record each, for measurements (stress fields, force
// networks); outside the time loop (engine layer).
#pragma once

#include <cstdint>
#include <vector>

#include "graindrag/core/vec2.hpp"
#include "graindrag/engine/neighbor_list.hpp"
#include "graindrag/engine/params.hpp"
#include "graindrag/engine/state.hpp"

namespace graindrag::engine {

/// One touching contact. For a disk pair (i < j): `force` F_ij acts on i (−F_ij on j) and
/// `branch` = r_i − r_j (minimum image). For a disk–intruder contact (j = intruder_key):
/// `force` acts on disk i (its opposite on the intruder) and `branch` = r_i − c runs from the
/// contact point c (the middle of the overlap) to the disk's centre.
struct ContactRecord {
    std::uint32_t i = 0;
    std::uint32_t j = 0;
    Vec2 branch{};  ///< [d]
    Vec2 force{};   ///< [k_n d]
};

/// Every touching contact of `state` (disk pairs in list order, then the intruder's in
/// candidate order), with the force the contact law gives at this instant: the overlap at the
/// current positions, the dashpots at the current velocities, the stored tangential spring ξ
/// (not advanced: the law with dt = 0) capped at μF_n. After a step this is the force of the
/// step's evaluation except the dashpots, which there saw the half-step velocities (they
/// differ by η F dt/(2m)); with the velocities of that evaluation it is the same force.
/// `list` must be the list the state's last force evaluation used (Simulation::neighbor_list()).
std::vector<ContactRecord> contact_records(const EngineParams& params, const State& state,
                                           const NeighborList& list);

/// The mean contact stress of the contacts in `records` over the area `area` (Love–Weber):
/// σ = (1/A) Σ_c b_c ⊗ F_c, compressive-positive (a repulsive contact adds b·F > 0 to the trace),
/// the sign and the components of LAMMPS's `compute pressure NULL virial` in 2D: xy = Σ b_x F_y / A,
/// yx = Σ b_y F_x / A. Not symmetrised: with friction b ⊗ F has an antisymmetric part, the
/// contacts' torques, which vanishes on average in mechanical equilibrium.     [k_n]
struct MeanContactStress {
    double xx = 0.0, yy = 0.0, xy = 0.0, yx = 0.0;
};
MeanContactStress mean_contact_stress(const std::vector<ContactRecord>& records, double area);

}  // namespace graindrag::engine
