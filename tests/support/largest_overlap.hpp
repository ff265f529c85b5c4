// SPDX-License-Identifier: MIT
// Test support: the largest overlap of a run and its step (to set a blow-up bound that a run
// crosses midway).
#pragma once

#include <cstdint>

#include "graindrag/engine/simulation.hpp"

namespace graindrag::support {

struct LargestOverlap {
    double value = 0.0;      ///< [d]
    std::uint64_t step = 0;  ///< the first step that reached it
};

/// `steps` single steps of the ordinary time loop (no wavefront windows) from `start`.
inline LargestOverlap largest_overlap(const engine::EngineParams& params, const engine::State& start,
                                      std::uint64_t steps) {
    engine::Simulation probe(params, start);
    probe.set_wavefront_depth(1);
    LargestOverlap largest;
    for (std::uint64_t s = 1; s <= steps; ++s) {
        probe.step();
        if (probe.last_force_stats().max_overlap > largest.value) largest = {probe.last_force_stats().max_overlap, s};
    }
    return largest;
}

}  // namespace graindrag::support
