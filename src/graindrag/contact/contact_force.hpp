// SPDX-License-Identifier: MIT
// The linear spring-dashpot contact law with Coulomb-capped tangential spring, as a pure
// function of the contact kinematics (contact layer). Shapes never reach this file.
#pragma once

#include <algorithm>
#include <cmath>

#include "graindrag/contact/contact_params.hpp"

namespace graindrag::contact {

/// Per-pair constants, computed once per pair type outside the force loop.
struct PairCoefficients {
    double k_n = 1.0;    ///< [k_n]
    double k_t = 1.0;    ///< [k_n]
    double eta_n = 0.0;  ///< normal dashpot for this pair (model already applied) [m/τ]
    double eta_t = 0.0;  ///< tangential dashpot for this pair                      [m/τ]
    double mu = 0.2;     ///< [-]
};

/// Coefficients for a pair of reduced mass m_r under the chosen damping model.
/// constant: η as given (paper). reduced_mass: η·m_r/m_r,ss with m_r,ss = 1/2, i.e. LAMMPS
/// gran/hooke's η = γ_n m_eff with γ_n = 2η_n; the small–small pair keeps its e_n, other
/// pairs get a different one (e depends on m_r through ω = √(k_n/m_r − γ²)).
inline PairCoefficients pair_coefficients(const ContactParams& p, double m_r) {
    const double scale = p.damping == DampingModel::reduced_mass ? m_r / 0.5 : 1.0;
    return {p.k_n, p.k_t, p.eta_n * scale, p.eta_t * scale, p.mu};
}

/// What the force law needs to know of one contact, in the contact frame (n, t = ẑ × n).
struct ContactKinematics {
    double overlap = 0.0;              ///< δ > 0                                        [d]
    double normal_velocity = 0.0;      ///< v_n = v_rel · n (negative when approaching)    [d/τ]
    double tangential_velocity = 0.0;  ///< v_t = v_rel · t at the contact point           [d/τ]
};

/// Normal and tangential force on body i (the body n points to), and the updated spring.
struct ContactForce {
    double normal = 0.0;      ///< F_n, along +n                                      [k_n d]
    double tangential = 0.0;  ///< F_t, along +t                                      [k_n d]
    double spring = 0.0;      ///< tangential spring ξ after this step, along t        [d]
    bool sliding = false;     ///< Coulomb cap reached: |F_t| = μ F_n
};

/// Paper Eq. (2) with the ERRATA reading: Θ(d_ij − r_ij) multiplies spring and dashpot,
/// F_n = k_n δ − η_n v_n. Not clamped at zero, so the closed forms e_n = exp(−πγ/ω) and
/// t_c = π/ω hold exactly (the contact ends when δ returns to 0).
inline double normal_force(const PairCoefficients& c, double overlap, double normal_velocity) {
    return c.k_n * overlap - c.eta_n * normal_velocity;
}

/// Paper Eq. (3), Cundall–Strack spring with Coulomb cap (Luding 2008, Eqs. 15–18), in 2D.
/// In 2D the tangent plane is the line along t, so "rotate the old spring into the current
/// tangent plane and keep its length" (Luding Eq. 17) is exactly "keep the scalar ξ along t":
/// the spring is stored as one number. Steps: ξ ← ξ + v_t dt; trial f = −k_t ξ − η_t v_t;
/// if |f| > μ max(F_n, 0) the force is capped and ξ is reset to −(f_cap + η_t v_t)/k_t, so
/// the spring never stores energy that sliding has dissipated.
/// `UnitStiffness` = true where the caller knows k_t = 1 (the paper's units): the reset spring's
/// division by k_t, x/1 = x exactly, is then left out, a slow instruction less. The value is
/// the same where the compiler contracts the rest alike; with -ffp-contract=fast it may fuse
/// differently once the division is gone (the AVX2 build's last bits, docs/performance.md).
template <bool UnitStiffness = false>
inline ContactForce contact_force(const PairCoefficients& c, const ContactKinematics& k,
                                  double old_spring, double dt) {
    // Written as selects, not branches: whether a contact slides is unpredictable, and the
    // force loop runs this for every contact of every step.
    const double normal = normal_force(c, k.overlap, k.normal_velocity);
    const double spring = old_spring + k.tangential_velocity * dt;
    const double trial = -c.k_t * spring - c.eta_t * k.tangential_velocity;
    const double cap = c.mu * std::max(normal, 0.0);
    const bool sliding = std::abs(trial) > cap;
    const double tangential = sliding ? std::copysign(cap, trial) : trial;
    const double slid_back = -(tangential + c.eta_t * k.tangential_velocity);
    const double slid_spring = UnitStiffness ? slid_back : c.k_t > 0.0 ? slid_back / c.k_t : 0.0;
    return {normal, tangential, sliding ? slid_spring : spring, sliding};
}

}  // namespace graindrag::contact
