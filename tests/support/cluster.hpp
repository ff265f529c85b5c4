// SPDX-License-Identifier: MIT
// A dense random cluster of grains around a tilted ellipse, for the force-pass tests.
#pragma once

#include <cstdint>

#include "graindrag/core/rng.hpp"
#include "graindrag/geometry/disk_ellipse_contact.hpp"
#include "two_body.hpp"

namespace graindrag::support {

/// A dense random cluster around an ellipse, with random velocities and spins, and two fixed
/// grains; far from the periodic seam so that r × F is well defined.
inline engine::State cluster_around_ellipse(std::uint64_t seed) {
    engine::State s = empty_state(400.0);
    s.intruder = fixed_intruder(7.5, 3.75, 0.4);
    s.intruder.mass = 112.5;
    s.intruder.inertia = 1977.54;
    s.intruder.velocity = {0.01, -0.02};
    s.intruder.angular_velocity = 0.003;
    Rng rng(seed);
    while (s.disks.size() < 260) {
        const Vec2 p{rng.uniform(-14, 14), rng.uniform(-12, 12)};
        const double diameter = rng.uniform() < 0.5 ? 1.0 : 1.4;
        bool ok = true;  // accept overlaps up to 0.15 d but no centre inside the intruder
        for (std::size_t j = 0; j < s.disks.size() && ok; ++j)
            ok = norm(p - s.disks.position[j]) > 0.5 * (diameter + 2 * s.disks.radius[j]) - 0.15;
        const auto g = geometry::disk_ellipse_contact(s.intruder.pose(), p, 0.5 * diameter);
        ok = ok && g.status != geometry::DiskEllipseStatus::centre_inside && g.overlap < 0.15;
        if (ok) s.disks.add(p, diameter, false, {rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)}, rng.uniform(-0.1, 0.1));
    }
    s.disks.add({-20.0, 0.0}, 1.0, true);
    s.disks.add({-20.0, 0.95}, 1.0, false, {0.0, -0.05}, 0.2);  // touches the fixed grain
    // Wall grains must come last: rebuild the arrays in that order.
    engine::Disks ordered;
    for (std::size_t i = 0; i < s.disks.size(); ++i)
        if (s.disks.inv_mass[i] > 0.0)
            ordered.add(s.disks.position[i], 2 * s.disks.radius[i], false, s.disks.velocity[i], s.disks.angular_velocity[i]);
    ordered.add({-20.0, 0.0}, 1.0, true);
    s.disks = ordered;
    return s;
}

}  // namespace graindrag::support
