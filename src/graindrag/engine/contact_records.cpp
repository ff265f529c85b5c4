// SPDX-License-Identifier: MIT
// The contacts of the current state with their forces, from the contact law (engine layer).
#include "graindrag/engine/contact_records.hpp"

#include <cmath>

#include "graindrag/contact/contact_force.hpp"
#include "graindrag/geometry/disk_ellipse_contact.hpp"

namespace graindrag::engine {

std::vector<ContactRecord> contact_records(const EngineParams& params, const State& state,
                                           const NeighborList& list) {
    const Disks& d = state.disks;
    const geometry::Box& box = state.box;
    std::vector<ContactRecord> out;
    // Disk pairs: the kernels' geometry (forces.cpp contact_law): n = r_ij/|r_ij| points to i,
    // t = ẑ × n, lever arms to the middle of the overlap.
    for (std::size_t p = 0; p < list.pairs.size(); ++p) {
        const Pair pr = list.pairs[p];
        const Vec2 r_ij = box.minimum_image(d.position[pr.i], d.position[pr.j]);
        const double dist = norm(r_ij);
        const double r_i = d.radius[pr.i], r_j = d.radius[pr.j];
        const double overlap = r_i + r_j - dist;
        if (!(overlap > 0.0)) continue;
        const Vec2 n = (1.0 / dist) * r_ij;
        const Vec2 t = perp(n);
        const double a_i = r_i - 0.5 * overlap, a_j = r_j - 0.5 * overlap;
        const Vec2 v_ij = d.velocity[pr.i] - d.velocity[pr.j];
        const contact::ContactKinematics kin{
            overlap, dot(v_ij, n),
            dot(v_ij, t) - (a_i * d.angular_velocity[pr.i] + a_j * d.angular_velocity[pr.j])};
        const auto c = contact::pair_coefficients(
            params.contact, contact::reduced_mass_from_inverse(d.inv_mass[pr.i], d.inv_mass[pr.j]));
        const auto f = contact::contact_force(c, kin, list.pair_spring[p], 0.0);
        out.push_back({pr.i, pr.j, r_ij, f.normal * n + f.tangential * t});
    }
    // Disk–intruder contacts: forces.cpp intruder_contact, with dt = 0.
    const Intruder& body = state.intruder;
    if (!body.present) return out;
    const geometry::EllipseFrame frame = body.pose().frame();
    for (std::size_t k = 0; k < list.intruder_candidates.size(); ++k) {
        const std::uint32_t i = list.intruder_candidates[k];
        const Vec2 rel = box.minimum_image(d.position[i], body.position);
        const auto g = geometry::disk_ellipse_contact(frame, rel, d.radius[i]);
        if (g.status != geometry::DiskEllipseStatus::touching) continue;
        const Vec2 lever_disk = g.contact_point - rel;
        const Vec2 v_rel = (d.velocity[i] + d.angular_velocity[i] * perp(lever_disk)) -
                           (body.velocity + body.angular_velocity * perp(g.contact_point));
        const Vec2 t = perp(g.normal);
        const contact::ContactKinematics kin{g.overlap, dot(v_rel, g.normal), dot(v_rel, t)};
        const double m_r = contact::reduced_mass_from_inverse(d.inv_mass[i], 1.0 / body.mass);
        const auto f = contact::contact_force(contact::pair_coefficients(params.contact, m_r), kin,
                                              list.intruder_spring[k], 0.0);
        out.push_back({i, intruder_key, rel - g.contact_point, f.normal * g.normal + f.tangential * t});
    }
    return out;
}

MeanContactStress mean_contact_stress(const std::vector<ContactRecord>& records, double area) {
    MeanContactStress s;
    for (const ContactRecord& c : records) {
        s.xx += c.branch.x * c.force.x;
        s.yy += c.branch.y * c.force.y;
        s.xy += c.branch.x * c.force.y;
        s.yx += c.branch.y * c.force.x;
    }
    const double inv_area = 1.0 / area;
    return {s.xx * inv_area, s.yy * inv_area, s.xy * inv_area, s.yx * inv_area};
}

}  // namespace graindrag::engine
