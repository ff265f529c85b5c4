// SPDX-License-Identifier: MIT
// Exact disk–ellipse contact (paper App. A with the ERRATA fix: conservative box pre-test, then
// the exact distance from Eberly's closest point instead of the approximate elliptic test).
#include "graindrag/geometry/disk_ellipse_contact.hpp"

#include <cmath>

#include "graindrag/geometry/ellipse_closest_point.hpp"

namespace graindrag::geometry {

DiskEllipseContact disk_ellipse_contact(const EllipseFrame& e, Vec2 rel, double radius) {
    DiskEllipseContact c;  // separated, all fields zero
    const double R1 = e.semi_major, R2 = e.semi_minor;
    const Vec2 p = e.to_body(rel);
    // Conservative: the offset curve at distance r lies inside the box |x'| ≤ R1 + r, |y'| ≤ R2 + r.
    if (std::fabs(p.x) > R1 + radius || std::fabs(p.y) > R2 + radius) return c;
    // Also conservative: E(R1, R2) ⊕ disk(r) ⊆ E(R1 + r R1/R2, R2 + r), because the disk lies
    // inside the ellipse (r/R2)·E(R1, R2) and the Minkowski sum of two homothetic ellipses is
    // their homothetic sum. It rejects the candidates off the ends of the minor axis' box.
    const double outer_x = p.x / (R1 * (1.0 + radius / R2)), outer_y = p.y / (R2 + radius);
    if (outer_x * outer_x + outer_y * outer_y > 1.0) return c;
    // A centre strictly inside the ellipse is an error for the caller; no distance needed.
    if ((p.x / R1) * (p.x / R1) + (p.y / R2) * (p.y / R2) < 1.0) {
        c.status = DiskEllipseStatus::centre_inside;
        return c;
    }

    const ClosestPoint cp = closest_point_on_ellipse(R1, R2, p);
    if (cp.inside) {
        c.status = DiskEllipseStatus::centre_inside;
        return c;
    }
    const double r_min = cp.distance;
    if (r_min >= radius) return c;

    // Normal: the outward gradient (x/R1², y/R2²) at q, normalised. For r_min > 0 it equals
    // (p − q)/r_min (orthogonality of the closest point) but, unlike that quotient, it keeps full
    // precision when r_min → 0 (centre on or within round-off of the boundary).
    const Vec2 grad{cp.point.x / (R1 * R1), cp.point.y / (R2 * R2)};
    const Vec2 n_body = (1.0 / norm(grad)) * grad;
    c.status = DiskEllipseStatus::touching;
    c.overlap = radius - r_min;
    c.normal = e.to_world_direction(n_body);
    c.surface_point = e.to_world_direction(cp.point);
    c.contact_point = c.surface_point - (0.5 * c.overlap) * c.normal;
    return c;
}

}  // namespace graindrag::geometry
