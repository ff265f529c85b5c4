// SPDX-License-Identifier: MIT
// The complete dynamical state of a run: what a checkpoint stores (engine layer).
#pragma once

#include <cstdint>
#include <vector>

#include "graindrag/engine/disks.hpp"
#include "graindrag/engine/intruder.hpp"
#include "graindrag/engine/neighbor_list.hpp"
#include "graindrag/geometry/box.hpp"

namespace graindrag::engine {

/// Everything needed to continue a run bit-identically: positions, velocities, the forces of
/// the last evaluation (the first half kick of the next step uses them), and the springs.
struct State {
    geometry::Box box{};
    Disks disks{};
    Intruder intruder{};
    std::uint64_t step = 0;
    double time = 0.0;                  ///< [τ]
    std::vector<SpringRecord> springs;  ///< contact history, sorted by (i, j)
    bool forces_valid = false;          ///< disks.load and the intruder forces are current
};

}  // namespace graindrag::engine
