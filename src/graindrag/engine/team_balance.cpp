// SPDX-License-Identifier: MIT
// Which force blocks each thread of a team takes, by measured speed (engine layer).
#include "graindrag/engine/team_balance.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "graindrag/core/error.hpp"

namespace graindrag::engine {

namespace {

std::vector<std::size_t> even_split(std::size_t n_threads, std::size_t n_blocks) {
    std::vector<std::size_t> split(n_threads + 1);
    for (std::size_t t = 0; t <= n_threads; ++t) split[t] = n_blocks * t / n_threads;
    return split;
}

}  // namespace

const std::vector<std::size_t>& TeamBalance::partition(std::size_t n_threads, std::size_t n_blocks) {
    if (first_block_.size() != n_threads + 1 || first_block_.back() != n_blocks) {
        first_block_ = even_split(n_threads, n_blocks);
        ticks_per_work_.assign(n_threads, 0.0);
        block_cost_.assign(n_blocks, 0.0);
        intruder_ticks_ = 0.0;
        records_since_move_ = 0;
        n_samples_ = 0;
        pinned_ = false;
    }
    return first_block_;
}

void TeamBalance::pin(std::vector<std::size_t> first_block) {
    const bool ok = first_block.size() >= 2 && first_block.front() == 0 &&
                    std::is_sorted(first_block.begin(), first_block.end());
    if (!ok)
        throw ConfigError(fmt::format("TeamBalance::pin: {} boundaries must start at 0 and not decrease",
                                      first_block.size()));
    first_block_ = std::move(first_block);
    ticks_per_work_.assign(first_block_.size() - 1, 0.0);
    block_cost_.assign(first_block_.back(), 0.0);
    pinned_ = true;
}

void TeamBalance::record(const std::vector<BlockLoad>& blocks,
                         const std::vector<double>& kick_drift_ticks, double intruder_ticks) {
    const std::size_t n_threads = first_block_.size() - 1, n_blocks = first_block_.back();
    if (pinned_ || n_threads < 2 || blocks.size() != n_blocks || kick_drift_ticks.size() < n_threads)
        return;
    // After a move the moved disks' cache lines are still on the other core: the first steps
    // run slow and are not measured.
    if (++records_since_move_ <= warm_up_steps) return;
    // One sample per thread (its slowness: busy time per unit of work) and per block (its time
    // plus its rows' share of its thread's kick-drift, in units of work at that slowness).
    slowness_samples_.resize(n_threads * settle_steps);
    cost_samples_.resize(n_blocks * settle_steps);
    intruder_samples_.resize(settle_steps);
    const std::size_t k = n_samples_++;
    for (std::size_t t = 0; t < n_threads; ++t) {
        double busy = kick_drift_ticks[t], work = 0.0;
        std::size_t rows = 0;
        for (std::size_t b = first_block_[t]; b < first_block_[t + 1]; ++b) {
            busy += blocks[b].ticks;
            work += blocks[b].work;
            rows += blocks[b].rows;
        }
        const double slowness = work > 0.0 ? busy / work : 0.0;  // 0: a thread without blocks
        slowness_samples_[t * settle_steps + k] = slowness;
        for (std::size_t b = first_block_[t]; b < first_block_[t + 1]; ++b) {
            const double share = rows > 0 ? kick_drift_ticks[t] * static_cast<double>(blocks[b].rows) /
                                                static_cast<double>(rows)
                                          : 0.0;
            cost_samples_[b * settle_steps + k] = slowness > 0.0 ? (blocks[b].ticks + share) / slowness : 0.0;
        }
    }
    intruder_samples_[k] = intruder_ticks;
    if (n_samples_ < static_cast<std::size_t>(settle_steps)) return;
    // Medians of the window: a step that the machine interrupted (a millisecond is common on a
    // VM) must not move the split.
    n_samples_ = 0;
    const auto median = [](double* first) {
        std::nth_element(first, first + settle_steps / 2, first + settle_steps);
        return first[settle_steps / 2];
    };
    for (std::size_t t = 0; t < n_threads; ++t)
        ticks_per_work_[t] = median(slowness_samples_.data() + t * settle_steps);
    for (std::size_t b = 0; b < n_blocks; ++b) block_cost_[b] = median(cost_samples_.data() + b * settle_steps);
    intruder_ticks_ = median(intruder_samples_.data());
    for (double s : ticks_per_work_)
        if (!(s > 0.0)) return;  // a thread without work: its speed is unknown, keep the split
    std::vector<std::size_t> split;
    const double best = best_split(split);
    double current = makespan(first_block_, 0);
    for (std::size_t e = 1; e < n_threads; ++e) current = std::min(current, makespan(first_block_, e));
    if (best < (1.0 - min_gain) * current) {
        first_block_ = std::move(split);
        records_since_move_ = 0;
    }
}

double TeamBalance::makespan(const std::vector<std::size_t>& split, std::size_t extra_on) const {
    double slowest = 0.0;
    for (std::size_t t = 0; t + 1 < split.size(); ++t) {
        double cost = 0.0;
        for (std::size_t b = split[t]; b < split[t + 1]; ++b) cost += block_cost_[b];
        double time = ticks_per_work_[t] * cost;
        if (t == extra_on) time += intruder_ticks_;
        slowest = std::max(slowest, time);
    }
    return slowest;
}

double TeamBalance::best_split(std::vector<std::size_t>& split) const {
    const std::size_t n_threads = first_block_.size() - 1, n_blocks = block_cost_.size();
    double total = 0.0;
    for (double c : block_cost_) total += c;
    double slowest_thread = 0.0;
    for (double s : ticks_per_work_) slowest_thread = std::max(slowest_thread, s);
    // Greedy fill under a bound on the makespan: each thread takes blocks in order while it stays
    // within the bound, at least one while enough remain for the threads after it (a thread
    // without work would tell nothing of its speed).
    const auto fill = [&](double bound, std::size_t extra_on, std::vector<std::size_t>& out) {
        out.assign(n_threads + 1, n_blocks);
        out[0] = 0;
        std::size_t b = 0;
        for (std::size_t t = 0; t < n_threads; ++t) {
            out[t] = b;
            const std::size_t must_leave = n_blocks >= n_threads ? n_threads - 1 - t : 0;
            double time = t == extra_on ? intruder_ticks_ : 0.0;
            bool first = n_blocks >= n_threads;
            if (t + 1 == n_threads) {
                b = n_blocks;
                for (std::size_t k = out[t]; k < n_blocks; ++k) time += ticks_per_work_[t] * block_cost_[k];
                if (time > bound) return false;
                break;
            }
            while (b + must_leave < n_blocks &&
                   (first || time + ticks_per_work_[t] * block_cost_[b] <= bound)) {
                time += ticks_per_work_[t] * block_cost_[b];
                ++b;
                first = false;
            }
        }
        out[n_threads] = n_blocks;
        return true;
    };
    double best = -1.0;
    std::vector<std::size_t> trial;
    for (std::size_t e = 0; e < n_threads; ++e) {
        double lo = 0.0, hi = slowest_thread * total + intruder_ticks_;
        if (!fill(hi, e, trial)) continue;
        for (int it = 0; it < 40; ++it) {
            const double mid = 0.5 * (lo + hi);
            (fill(mid, e, trial) ? hi : lo) = mid;
        }
        fill(hi, e, trial);
        const double span = makespan(trial, e);
        if (best < 0.0 || span < best) {
            best = span;
            split = trial;
        }
    }
    if (best < 0.0) {  // cannot happen with a finite bound; keep the current split
        split = first_block_;
        best = makespan(split, 0);
    }
    return best;
}

}  // namespace graindrag::engine
