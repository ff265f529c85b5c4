// SPDX-License-Identifier: MIT
// Time loop of the engine (engine layer).
#include "graindrag/engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "graindrag/core/error.hpp"
#include "graindrag/engine/integrator.hpp"
#include "graindrag/engine/team_balance.hpp"

namespace graindrag::engine {

Simulation::Simulation(const EngineParams& params, State state)
    : params_(params), state_(std::move(state)) {
    params_.contact.validate();
    state_.disks.shrink_to_fit();
    if (!(params_.dt > 0.0) || !std::isfinite(params_.dt))
        throw ConfigError(fmt::format("time.dt = {}: must be > 0", params_.dt));
    rebuild_list();
    list_.set_springs(state_.springs);
    state_.springs.clear();  // the list owns the live history from here on
    if (!state_.forces_valid) {
        evaluate_forces();
        state_.forces_valid = true;
    } else {
        // Diagnostics of the restored forces, without touching the springs.
        stats_ = {};
    }
}

void Simulation::evaluate_forces(bool mobile_forces_cleared) {
    stats_ = compute_forces(params_, state_.box, state_.disks, state_.intruder, list_, scratch_,
                            mobile_forces_cleared);
    check_force_stats();
}

void Simulation::check_force_stats() const {
    if (stats_.inside_intruder >= 0)
        throw SimulationError(fmt::format(
            "step {}: the centre of grain {} is inside the intruder (overlap beyond a radius); "
            "reduce time.dt or the drag force",
            state_.step, stats_.inside_intruder));
    if (stats_.max_overlap > params_.max_overlap)
        throw SimulationError(fmt::format(
            "step {}: overlap {:.4g} d at grain {} exceeds the blow-up bound {} d; reduce time.dt",
            state_.step, stats_.max_overlap, stats_.max_overlap_disk, params_.max_overlap));
}

void Simulation::step() { run(1); }

void Simulation::run(std::uint64_t n_steps) {
    // Velocity Verlet, with the closing half kick of each step but the last fused into the
    // next step's opening kick and drift (one pass over the disks instead of two; the same
    // arithmetic, so run(n) and n × step() agree bit for bit).
    const double dt = params_.dt, h = 0.5 * dt;
    const double mu_b_g = params_.basal_mu * params_.gravity;
    Disks& d = state_.disks;
    // The springs a checkpoint_state() call copied out go stale now: state() never shows them.
    if (!state_.springs.empty()) std::vector<SpringRecord>().swap(state_.springs);
    for (std::uint64_t s = 0; s < n_steps;) {
        const bool fused = s > 0;
        const bool team_path = kick_drift_has_team_path(d, list_.reference_positions());
        const bool windows = team_path && wavefront_depth() > 1;
        if (windows && wavefront_cooldown_ == 0) {
            std::uint64_t done = 0;
            const std::uint64_t step_before = state_.step;
            try {
                done = run_wavefront_steps(n_steps - s, fused);
            } catch (...) {
                // Thrown inside the window's steps (an allocation), the window is undone
                // (simulation_wavefront.cpp): close the step before it as below, so that the
                // state is the one run(s) leaves. (A blow-up found after the window's steps
                // leaves the state at that step's forces, as on the ordinary path.)
                if (fused && state_.step == step_before) {
                    kick_disks(d, h, mu_b_g);
                    kick_intruder(state_.intruder, h);
                }
                throw;
            }
            if (done > 0) {
                s += done;
                continue;
            }
        }
        if (team_path && team_size_for(d.size()) > 1) {
            // As many steps as one team can take; between windows those of the cooldown, or one,
            // so that the next window can start.
            const std::uint64_t most =
                windows ? std::clamp<std::uint64_t>(wavefront_cooldown_, 1, n_steps - s) : n_steps - s;
            const std::uint64_t done = run_team_steps(most, fused);
            s += done;
            wavefront_cooldown_ -= std::min<std::size_t>(wavefront_cooldown_, done);
            continue;
        }
        if (wavefront_cooldown_ > 0) --wavefront_cooldown_;
        ++s;
        if (fused) kick_intruder(state_.intruder, h);  // the closing kick of step s − 1
        kick_intruder(state_.intruder, h);
        drift_intruder(state_.intruder, dt);  // independent of the disks' kick-drift
        state_.step += 1;
        state_.time += dt;
        if (!team_path) {  // rare paths
            const double max_displacement2 =
                kick_drift_disks(state_.box, d, h, mu_b_g, dt, list_.reference_positions(), fused);
            displacement_bound_ = std::sqrt(max_displacement2);  // exact on this path
            last_max_speed2_ = std::numeric_limits<double>::infinity();  // not measured here
            if (list_.stale(max_displacement2, d, state_.intruder)) rebuild_list();
            // kick_drift_disks left the mobile forces at zero. Throws with the state at the
            // end of this step's force evaluation.
            evaluate_forces(/*mobile_forces_cleared=*/true);
            continue;
        }
        // One thread: the kick-drift and the disk–disk forces of the team path without any
        // OpenMP region (run_in_team calls them directly; even a one-thread region cost
        // microseconds per step).
        prepare_forces(d, list_, scratch_);
        clear_fixed_forces(d);
        scratch_.first_block.clear();
        const double max_speed2 =
            kick_drift_disk_range_speed(state_.box, d, 0, d.n_mobile, h, mu_b_g, dt, fused);
        last_max_speed2_ = max_speed2;
        double bound = grown_displacement_bound(displacement_bound_, max_speed2);
        bool stale = list_.stale(bound * bound, d, state_.intruder);
        if (stale) {  // near the skin: the exact displacement decides, as without the bound
            const double exact2 = max_displacement2(state_.box, d, list_.reference_positions(), 0, d.n_mobile);
            stale = list_.stale(exact2, d, state_.intruder);
            bound = std::sqrt(exact2);
            exact_bound_step_ = state_.step;
        }
        if (stale) {
            rebuild_list();
            evaluate_forces(/*mobile_forces_cleared=*/true);  // throws as above
        } else {
            displacement_bound_ = bound;
            run_in_team(0, [&] { disk_forces_of_team(params_, state_.box, d, state_.intruder, list_, scratch_); });
            stats_ = finish_forces(d, state_.intruder, list_, scratch_);
            check_force_stats();
        }
    }
    if (n_steps > 0) {
        kick_disks(d, h, mu_b_g);
        kick_intruder(state_.intruder, h);
    }
}

std::uint64_t Simulation::run_team_steps(std::uint64_t max_steps, bool fused_first) {
    // One parallel region for up to max_steps steps, with two barriers per step: after the
    // kick-drift (the max displacement is combined and the neighbour positions are current)
    // and after the forces. Thread t owns the disks of its run of force blocks (TeamBalance's
    // split, fixed for the region): at the start of each step it adds to them the previous
    // step's spills and intruder forces (finish_forces_of_rows: the same additions in the same
    // order as finish_forces, so every bit of the result is the same), then kicks and drifts
    // them, so neither the spills nor a fork-join run serially between steps. The region ends
    // at max_steps, at a step whose list went stale (its rebuild and forces follow here), or at
    // a blow-up (finish_forces and the check follow here, and throw).
    const double dt = params_.dt, h = 0.5 * dt;
    const double mu_b_g = params_.basal_mu * params_.gravity;
    Disks& d = state_.disks;
    prepare_forces(d, list_, scratch_);
    clear_fixed_forces(d);  // no spills reach the fixed grains before the region's end
    const std::size_t n_blocks = scratch_.blocks.size();
    const std::size_t n_team = team_size_for(d.size());
    scratch_.first_block = balance_.partition(n_team, n_blocks);
    const std::vector<std::size_t>& split = scratch_.first_block;
    if (thread_max_.size() < static_cast<std::size_t>(max_team_size()))
        thread_max_.resize(static_cast<std::size_t>(max_team_size()));
    ThreadMax* thread_max = thread_max_.data();
    std::uint64_t done = 0;
    bool stale = false;
#ifdef GRAINDRAG_OPENMP
#pragma omp parallel
#endif
    {
        const auto tid = static_cast<std::size_t>(thread_index());
        const auto n_threads = static_cast<std::size_t>(team_size());
        const bool own_split = split.size() == n_threads + 1;
        const std::uint32_t first = own_split ? force_block_first_row(d.n_mobile, n_blocks, split[tid])
                                              : static_cast<std::uint32_t>(d.n_mobile * tid / n_threads);
        const std::uint32_t last = own_split ? force_block_first_row(d.n_mobile, n_blocks, split[tid + 1])
                                             : static_cast<std::uint32_t>(d.n_mobile * (tid + 1) / n_threads);
        // The displacement bound, one copy per thread: every thread updates it from the same
        // numbers in the same way, so that all take the same branches.
        double bound = displacement_bound_;
        for (std::uint64_t s = 0; s < max_steps; ++s) {
            const bool fused = s > 0 || fused_first;
            if (s > 0) finish_forces_of_rows(d, state_.intruder, list_, scratch_, first, last);
#ifdef GRAINDRAG_OPENMP
#pragma omp master
#endif
            {
                if (fused) kick_intruder(state_.intruder, h);
                kick_intruder(state_.intruder, h);
                drift_intruder(state_.intruder, dt);
                state_.step += 1;
                state_.time += dt;
            }
            const std::uint64_t start = team_ticks();
            thread_max[tid].value = kick_drift_disk_range_speed(state_.box, d, first, last, h, mu_b_g, dt, fused);
            thread_max[tid].kick_drift_ticks[s & 1] = team_ticks() - start;
#ifdef GRAINDRAG_OPENMP
#pragma omp barrier
#endif
            // Every thread takes the same max (order-free) and so the same branches below.
            double max_speed2 = 0.0;
            for (std::size_t t = 0; t < n_threads; ++t) max_speed2 = std::max(max_speed2, thread_max[t].value);
#ifdef GRAINDRAG_OPENMP
#pragma omp master
#endif
            last_max_speed2_ = max_speed2;
            double grown = grown_displacement_bound(bound, max_speed2);
            bool stale_now = list_.stale(grown * grown, d, state_.intruder);
            if (stale_now) {  // near the skin: the exact displacement decides (one more barrier)
                thread_max[tid].exact = max_displacement2(state_.box, d, list_.reference_positions(), first, last);
#ifdef GRAINDRAG_OPENMP
#pragma omp barrier
#endif
                double exact2 = 0.0;
                for (std::size_t t = 0; t < n_threads; ++t) exact2 = std::max(exact2, thread_max[t].exact);
                stale_now = list_.stale(exact2, d, state_.intruder);
                grown = std::sqrt(exact2);
#ifdef GRAINDRAG_OPENMP
#pragma omp master
#endif
                exact_bound_step_ = state_.step;  // (a window at this step need not read it again)
            }
            if (stale_now) {
#ifdef GRAINDRAG_OPENMP
#pragma omp master
#endif
                {
                    stale = true;
                    done = s + 1;
                }
                break;
            }
            bound = grown;
            disk_forces_of_team(params_, state_.box, d, state_.intruder, list_, scratch_);
#ifdef GRAINDRAG_OPENMP
#pragma omp barrier
#endif
            bool blow_up = scratch_.inside_intruder >= 0 || scratch_.intruder_max_overlap > params_.max_overlap;
            for (const ForceBlock& blk : scratch_.blocks) blow_up |= blk.max_overlap > params_.max_overlap;
#ifdef GRAINDRAG_OPENMP
#pragma omp master
#endif
            {
                done = s + 1;
                scratch_.find_spring_pairs = false;  // the list is the same until the region ends
                if (!blow_up && balance_.partition(n_threads, n_blocks) == split)
                    record_team_loads(n_threads, s & 1);
            }
            if (blow_up) break;
        }
#ifdef GRAINDRAG_OPENMP
#pragma omp master
#endif
        displacement_bound_ = bound;  // (a stale step rebuilds below, which resets it)
    }
    if (stale) {
        rebuild_list();
        evaluate_forces(/*mobile_forces_cleared=*/true);  // throws with the state of this step
    } else {
        stats_ = finish_forces(d, state_.intruder, list_, scratch_);
        check_force_stats();
    }
    return done;
}

void Simulation::rebuild_list() {
    list_.build(state_.box, state_.disks, state_.intruder, params_.skin);
    displacement_bound_ = 0.0;  // the reference positions are the current ones
    exact_bound_step_ = state_.step;
}

double Simulation::grown_displacement_bound(double bound, double max_speed2) const {
    // |r_i − r_i,build| grows by at most |r_i(t + dt) − r_i(t)| = dt |v_i| per step (triangle
    // inequality on the torus), so bound + dt max|v| bounds the max displacement; the factor
    // and the constant cover the rounding of the drift and of the exact check it replaces
    // (relative 10⁻¹⁶, absolute 10⁻¹⁶ box lengths per step).
    return bound + params_.dt * std::sqrt(max_speed2) * (1.0 + 1e-12) +
           1e-12 * (state_.box.length_x + state_.box.length_y);
}

void Simulation::record_team_loads(std::size_t n_team, std::size_t parity) {
    const std::size_t n_blocks = scratch_.blocks.size();
    block_loads_.resize(n_blocks);
    for (std::size_t b = 0; b < n_blocks; ++b) {
        const ForceBlock& blk = scratch_.blocks[b];
        const BlockRange& r = scratch_.ranges[b];
        BlockLoad& load = block_loads_[b];
        load.rows = r.row_end - r.row_begin;
        // Work in units of a screened pair; a disk's kick-drift costs about as much as a pair's
        // screening, a contact's law and scatter about six (perf, disk-only bed at N = 10⁴).
        load.work = static_cast<double>(load.rows + blk.n_pairs + 6 * blk.n_contacts);
        load.ticks = static_cast<double>(blk.ticks);
    }
    kick_drift_ticks_.resize(n_team);
    for (std::size_t t = 0; t < n_team; ++t)
        kick_drift_ticks_[t] = static_cast<double>(thread_max_[t].kick_drift_ticks[parity]);
    balance_.record(block_loads_, kick_drift_ticks_,
                    state_.intruder.present ? static_cast<double>(scratch_.intruder_ticks) : 0.0);
}

void Simulation::pin_team_split(std::vector<std::size_t> first_block) {
    const std::size_t n_blocks = force_block_count(state_.disks.n_mobile);
    if (first_block.size() < 2 || first_block.back() != n_blocks)
        throw ConfigError(fmt::format("pin_team_split: the split must end at the {} force blocks", n_blocks));
    balance_.partition(first_block.size() - 1, n_blocks);
    balance_.pin(std::move(first_block));
}

void Simulation::check_finite() const {
    const Disks& d = state_.disks;
    for (std::size_t i = 0; i < d.n_mobile; ++i) {
        const bool ok = std::isfinite(d.position[i].x) && std::isfinite(d.position[i].y) &&
                        std::isfinite(d.velocity[i].x) && std::isfinite(d.velocity[i].y) &&
                        std::isfinite(d.angular_velocity[i]);
        if (!ok)
            throw SimulationError(fmt::format("step {}: grain {} has a non-finite position, "
                                              "velocity or angular velocity",
                                              state_.step, i));
        if (!state_.box.periodic_y && std::abs(d.position[i].y) > 0.5 * state_.box.length_y + 2.0)
            throw SimulationError(fmt::format("step {}: grain {} escaped through a wall (y = {})",
                                              state_.step, i, d.position[i].y));
    }
    const Intruder& b = state_.intruder;
    if (b.present && !(std::isfinite(b.position.x) && std::isfinite(b.position.y) &&
                       std::isfinite(b.angle) && std::isfinite(b.velocity.x)))
        throw SimulationError(fmt::format("step {}: the intruder state is not finite", state_.step));
}

const State& Simulation::checkpoint_state() {
    state_.springs = list_.springs();
    return state_;
}

Observables Simulation::observe() const {
    Observables o;
    const Disks& d = state_.disks;
    for (std::size_t i = 0; i < d.n_mobile; ++i) {
        o.kinetic_energy += 0.5 * norm2(d.velocity[i]) / d.inv_mass[i];
        o.rotational_energy += 0.5 * d.angular_velocity[i] * d.angular_velocity[i] / d.inv_inertia[i];
    }
    const Intruder& b = state_.intruder;
    if (b.present) {
        o.kinetic_energy += 0.5 * b.mass * norm2(b.velocity);
        o.rotational_energy += 0.5 * b.inertia * b.angular_velocity * b.angular_velocity;
    }
    o.kinetic_energy += o.rotational_energy;
    o.max_overlap = stats_.max_overlap;
    o.n_contacts = stats_.n_contacts;
    return o;
}

}  // namespace graindrag::engine
