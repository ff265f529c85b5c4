// SPDX-License-Identifier: MIT
// Pose and shape of the elliptic intruder (geometry layer).
#pragma once

#include <cmath>

#include "graindrag/core/vec2.hpp"

namespace graindrag::geometry {

/// The rotation of an ellipse with its cosine and sine evaluated once: what the contact
/// loops use, so that a step costs one sincos however many grains touch the intruder.
struct EllipseFrame {
    double semi_major = 7.5;  ///< R1 [d]
    double semi_minor = 3.75; ///< R2 [d]
    double cos_angle = 1.0;   ///< cos θ
    double sin_angle = 0.0;   ///< sin θ

    /// World → body frame (rotation by −θ); `rel` = r − r_0.
    [[nodiscard]] Vec2 to_body(Vec2 rel) const {
        return {cos_angle * rel.x + sin_angle * rel.y, -sin_angle * rel.x + cos_angle * rel.y};
    }
    /// Body → world direction (rotation by +θ).
    [[nodiscard]] Vec2 to_world_direction(Vec2 body) const {
        return {cos_angle * body.x - sin_angle * body.y, sin_angle * body.x + cos_angle * body.y};
    }
};

/// An ellipse x'²/R1² + y'²/R2² = 1 in its body frame, placed at `centre` and rotated by `angle`
/// (θ, the angle of the major axis from +x, counter-clockwise). R1 ≥ R2 > 0; R1 = R2 is a circle.
struct EllipsePose {
    double semi_major = 7.5;  ///< R1 [d]
    double semi_minor = 3.75; ///< R2 [d]
    Vec2 centre{};            ///< r_0 [d]
    double angle = 0.0;       ///< θ [rad]

    [[nodiscard]] EllipseFrame frame() const {
        return {semi_major, semi_minor, std::cos(angle), std::sin(angle)};
    }
    /// World → body frame (paper App. A: translate by −r_0, rotate by −θ). `rel` = r − r_0.
    [[nodiscard]] Vec2 to_body(Vec2 rel) const { return frame().to_body(rel); }
    /// Body → world direction (rotation by +θ only, no translation).
    [[nodiscard]] Vec2 to_world_direction(Vec2 body) const {
        return frame().to_world_direction(body);
    }
};

}  // namespace graindrag::geometry
