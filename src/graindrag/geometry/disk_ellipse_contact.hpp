// SPDX-License-Identifier: MIT
// Exact contact geometry between a disk and the elliptic intruder (geometry layer).
#pragma once

#include "graindrag/core/vec2.hpp"
#include "graindrag/geometry/ellipse.hpp"

namespace graindrag::geometry {

/// Outcome class of a disk–ellipse query.
enum class DiskEllipseStatus { separated, touching, centre_inside };

/// Geometry of one disk–ellipse contact, in the world frame. Force laws see only this.
struct DiskEllipseContact {
    DiskEllipseStatus status = DiskEllipseStatus::separated;
    Vec2 normal{};         ///< unit normal at the closest ellipse point, pointing to the disk centre
    double overlap = 0.0;  ///< δ = r_i − r_min > 0 when touching                         [d]
    Vec2 surface_point{};  ///< closest point on the ellipse boundary (world frame)        [d]
    Vec2 contact_point{};  ///< mid-point of the overlap: surface_point − (δ/2) n (world)  [d]
};

/// Contact of a disk of radius `radius` whose centre is at `rel` = r_i − r_0 (minimum image,
/// world frame) with the ellipse `e` (only its semi-axes and angle are used; the contact and
/// surface points are returned relative to r_0, i.e. as lever arms from the intruder centre).
/// Conservative pre-test (|x'| ≤ R1 + r and |y'| ≤ R2 + r) then the exact distance from
/// `closest_point_on_ellipse` (paper App. A; ERRATA: the offset curve is not an ellipse, so the
/// paper's elliptic pre-test would miss overlaps up to 0.035 d). A centre strictly inside the
/// ellipse gives `centre_inside`: the caller must treat it as an error.
DiskEllipseContact disk_ellipse_contact(const EllipseFrame& e, Vec2 rel, double radius);
inline DiskEllipseContact disk_ellipse_contact(const EllipsePose& e, Vec2 rel, double radius) {
    return disk_ellipse_contact(e.frame(), rel, radius);
}

}  // namespace graindrag::geometry
