// SPDX-License-Identifier: MIT
// Velocity-Verlet kicks and drifts for disks and the intruder (engine layer).
#pragma once

#include <vector>

#include "graindrag/engine/disks.hpp"
#include "graindrag/engine/intruder.hpp"
#include "graindrag/geometry/box.hpp"

namespace graindrag::engine {

/// Half kick of the mobile disks: v ← v + (F/m) h, ω ← ω + (T/I) h, with basal friction
/// μ_b g applied implicitly over the same h (contact/basal_friction.hpp). h = dt/2.
void kick_disks(Disks& disks, double h, double mu_b_g);

/// Drift of the mobile disks: r ← r + v dt (wrapped into the box), φ_i ← φ_i + ω dt.
/// Returns max_i |r_i − reference_i|² over the mobile disks (the neighbour list's rebuild
/// criterion, computed in the same pass), or 0 when `reference` is empty.
double drift_disks(const geometry::Box& box, Disks& disks, double dt,
                   const std::vector<Vec2>& reference = {});

/// The first half kick and the drift of a step in one pass over the disks (the same
/// arithmetic as kick_disks then drift_disks, one trip through memory instead of two). With
/// `closing_kick_first` the previous step's closing half kick comes first, in the same pass:
/// kick_disks twice then drift_disks, bit for bit. The mobile disks' forces and torques are
/// used up and left at zero, for compute_forces(..., mobile_forces_cleared = true).
double kick_drift_disks(const geometry::Box& box, Disks& disks, double h, double mu_b_g,
                        double dt, const std::vector<Vec2>& reference,
                        bool closing_kick_first = false);

/// The part of kick_drift_disks for the calling thread of a running team (the disks
/// [n·t/T, n·(t+1)/T) of thread t of T; all of them outside a parallel region): the same
/// arithmetic, returning that range's max |Δr|². Only where kick_drift_has_team_path holds.
double kick_drift_disks_of_thread(const geometry::Box& box, Disks& disks, double h, double mu_b_g,
                                  double dt, const std::vector<Vec2>& reference,
                                  bool closing_kick_first);
/// The same for the disks [first, last) (clamped to the mobile ones), which the caller's thread
/// owns for this step (Simulation::run: the rows of its force blocks).
double kick_drift_disk_range(const geometry::Box& box, Disks& disks, std::size_t first,
                             std::size_t last, double h, double mu_b_g, double dt,
                             const std::vector<Vec2>& reference, bool closing_kick_first);
/// The same pass returning max |v|² over the disks after the kicks instead of the
/// displacement (no reference read): the time loop's bound on the displacement grows by
/// dt·max|v| per step (Simulation::run), and the exact displacement (max_displacement2) is
/// needed only when that bound comes near the skin.
double kick_drift_disk_range_speed(const geometry::Box& box, Disks& disks, std::size_t first,
                                   std::size_t last, double h, double mu_b_g, double dt,
                                   bool closing_kick_first);
/// max over the disks [first, last) of |r − reference|² under the minimum image, rounded as the
/// kick-drift rounds it.
double max_displacement2(const geometry::Box& box, const Disks& disks,
                         const std::vector<Vec2>& reference, std::size_t first, std::size_t last);
/// False on the rare paths (external loads, no rebuild reference), which kick_drift_disks
/// handles with separate passes.
bool kick_drift_has_team_path(const Disks& disks, const std::vector<Vec2>& reference);

/// Half kick of the intruder with its contact force plus the constant pull (no basal friction).
void kick_intruder(Intruder& intruder, double h);

/// Drift of the intruder (position kept unwrapped).
void drift_intruder(Intruder& intruder, double dt);

}  // namespace graindrag::engine
