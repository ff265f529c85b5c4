// SPDX-License-Identifier: MIT
// Small builders shared by the physics tests: two-body and few-body states in a large box.
#pragma once

#include <cmath>

#include "graindrag/contact/contact_params.hpp"
#include "graindrag/engine/simulation.hpp"

namespace graindrag::support {

/// A periodic box large enough that nothing interacts through the boundaries.
inline engine::State empty_state(double size = 200.0) {
    engine::State s;
    s.box = {size, size, true};
    return s;
}

/// The bed spread out about the box centre by `factor` (> 1: room between the grains, so that
/// fewer pairs touch and contacts open), box included.
inline void dilate(engine::State& s, double factor) {
    for (Vec2& r : s.disks.position) r = factor * r;
    s.box.length_x *= factor;
    s.box.length_y *= factor;
}

/// Paper contact law with small–small restitution e_n (η_n from the ERRATA closed form).
inline engine::EngineParams paper_params(double e_n = 0.9, double mu = 0.2) {
    engine::EngineParams p;
    p.contact.eta_n = contact::normal_damping_from_restitution(e_n, 1.0, 0.5);
    p.contact.eta_t = p.contact.eta_n;
    p.contact.mu = mu;
    p.basal_mu = 0.0;
    p.gravity = 0.0;
    p.dt = 0.02 * contact::contact_time(p.contact.eta_n, 1.0, 0.5);
    return p;
}

/// paper_params with basal friction (μ_b = 0.2, g = 10⁻⁴ k_n d/m, the engine default g):
/// the full model of the determinism tests.
inline engine::EngineParams paper_params_with_basal_friction() {
    engine::EngineParams p = paper_params();
    p.basal_mu = 0.2;
    p.gravity = 1e-4;
    return p;
}

/// An intruder that cannot move (mass and inertia effectively infinite) at the origin.
inline engine::Intruder fixed_intruder(double r1, double r2, double angle) {
    engine::Intruder b;
    b.present = true;
    b.semi_major = r1;
    b.semi_minor = r2;
    b.mass = 1e30;
    b.inertia = 1e30;
    b.drag_force = {};
    b.angle = angle;
    return b;
}

}  // namespace graindrag::support
