// SPDX-License-Identifier: MIT
// The simulation box: periodic in x, walls or periodic in y (geometry layer).
#pragma once

#include <cmath>

#include "graindrag/core/vec2.hpp"

namespace graindrag::geometry {

/// Rectangle [−L_x/2, L_x/2) × [−L_y/2, L_y/2), always periodic in x.
/// With `periodic_y == false` the y boundaries are the bumpy walls (fixed grains at y = ±L_y/2).
struct Box {
    double length_x = 0.0;    ///< L_x [d]
    double length_y = 0.0;    ///< L_y [d]
    bool periodic_y = false;  ///< true: periodic in y as well; false: bumpy walls

    /// Minimum-image separation a − b under the periodic directions.
    [[nodiscard]] Vec2 minimum_image(Vec2 a, Vec2 b) const {
        Vec2 r = a - b;
        r.x -= length_x * std::nearbyint(r.x / length_x);
        if (periodic_y) r.y -= length_y * std::nearbyint(r.y / length_y);
        return r;
    }
    /// Minimum-image separation for two points already in the primary cell (|Δx| < L_x):
    /// one compare-and-subtract instead of a division and a rounding; the same result as
    /// minimum_image there, bit for bit. The hot loops use it; the intruder, whose position is
    /// not wrapped, must use minimum_image.
    [[nodiscard]] Vec2 minimum_image_wrapped(Vec2 a, Vec2 b) const {
        // Written as arithmetic on the comparisons so that it compiles to selects, not to
        // branches that mispredict for the pairs across the seam.
        Vec2 r = a - b;
        const double hx = 0.5 * length_x;
        r.x -= length_x * (static_cast<double>(r.x > hx) - static_cast<double>(r.x < -hx));
        if (periodic_y) {
            const double hy = 0.5 * length_y;
            r.y -= length_y * (static_cast<double>(r.y > hy) - static_cast<double>(r.y < -hy));
        }
        return r;
    }
    /// Map x (and y when periodic) into the primary cell; returns the image shift in x (−1, 0, +1, …).
    int wrap(Vec2& p) const {
        const double shift = std::floor((p.x + 0.5 * length_x) / length_x);
        p.x -= shift * length_x;
        if (periodic_y) p.y -= length_y * std::floor((p.y + 0.5 * length_y) / length_y);
        return static_cast<int>(shift);
    }
    /// `wrap` for a point that left the primary cell by less than one box length (the drift of
    /// one step): compare-and-subtract, no division. Returns the image shift in x (−1, 0, +1).
    int wrap_once(Vec2& p) const {
        const double hx = 0.5 * length_x;
        const int shift = (p.x >= hx ? 1 : 0) - (p.x < -hx ? 1 : 0);
        p.x -= shift * length_x;
        if (periodic_y) {
            const double hy = 0.5 * length_y;
            p.y -= length_y * ((p.y >= hy ? 1.0 : 0.0) - (p.y < -hy ? 1.0 : 0.0));
        }
        return shift;
    }
    [[nodiscard]] double area() const { return length_x * length_y; }
};

}  // namespace graindrag::geometry
