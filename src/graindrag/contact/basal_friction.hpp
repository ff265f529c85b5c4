// SPDX-License-Identifier: MIT
// Basal (bottom-plate) Coulomb friction −μ_b g m v̂ as an implicit velocity update (contact layer).
#pragma once

#include <cmath>

#include "graindrag/core/vec2.hpp"

namespace graindrag::contact {

/// Apply basal friction −μ_b g m_i v̂_i (paper Eq. 1) over a kick of length `dt` to the trial
/// velocity `v` (which already contains the contact forces of this kick) and return the result.
///
/// Regularisation of v̂ at v → 0: the friction is treated as a Coulomb friction with stick
/// (an implicit, maximal-dissipation update): if the friction impulse per mass μ_b g dt can
/// stop the grain within this kick, the velocity becomes exactly zero; otherwise it is reduced
/// by μ_b g dt along v̂. Consequences, each pinned by a test:
///  - a grain at rest with no other force stays exactly at rest (no jitter, no sign flips);
///  - a sliding grain decelerates at exactly μ_b g and stops after v0/(μ_b g) (to one step),
///    having travelled v0²/(2 μ_b g) (to O(v0 dt));
///  - friction never reverses a velocity, unlike an explicit −μ_b g v̂ term.
inline Vec2 apply_basal_friction(Vec2 v, double mu_b_g, double dt) {
    // Selects, not branches, so that the kick loops vectorise.
    const double speed = norm(v);
    const double dv = mu_b_g * dt;
    const double keep = speed > dv ? 1.0 - dv / speed : 0.0;
    return keep * v;
}

}  // namespace graindrag::contact
