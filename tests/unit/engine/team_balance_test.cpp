// SPDX-License-Identifier: MIT
// TeamBalance: the split of the force blocks between threads follows their measured speed,
// without flip-flopping and without reacting to one interrupted step.
#include "graindrag/engine/team_balance.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "graindrag/core/error.hpp"

namespace graindrag::engine {
namespace {

/// Feed `steps` records of a team whose thread t needs `slowness[t]` ticks per unit of work, for
/// blocks of equal work (rows 100, work 1000) and a kick-drift of 100 ticks per 100 rows at
/// that slowness; `spike_at` ≥ 0: that step's thread 0 took 50× longer. Returns the number of
/// times the split changed.
int feed(TeamBalance& balance, std::size_t n_blocks, const std::vector<double>& slowness,
         int steps, int spike_at = -1, double intruder_ticks = 0.0) {
    const std::size_t n_threads = slowness.size();
    std::vector<std::size_t> last = balance.partition(n_threads, n_blocks);
    int moves = 0;
    for (int s = 0; s < steps; ++s) {
        const std::vector<std::size_t> split = balance.partition(n_threads, n_blocks);
        if (split != last) ++moves;
        last = split;
        std::vector<BlockLoad> loads(n_blocks);
        std::vector<double> kick_drift(n_threads, 0.0);
        for (std::size_t t = 0; t < n_threads; ++t)
            for (std::size_t b = split[t]; b < split[t + 1]; ++b) {
                const double spike = (s == spike_at && t == 0) ? 50.0 : 1.0;
                loads[b] = BlockLoad{.ticks = 900.0 * slowness[t] * spike, .work = 1000.0, .rows = 100};
                kick_drift[t] += 100.0 * slowness[t] * spike;
            }
        balance.record(loads, kick_drift, intruder_ticks);
    }
    if (balance.partition(n_threads, n_blocks) != last) ++moves;
    return moves;
}

TEST(TeamBalance, StartsEvenAndResetsWhenTheShapeChanges) {
    TeamBalance balance;
    EXPECT_EQ(balance.partition(2, 4), (std::vector<std::size_t>{0, 2, 4}));
    EXPECT_EQ(balance.partition(3, 8), (std::vector<std::size_t>{0, 2, 5, 8}));
    EXPECT_EQ(balance.partition(2, 1), (std::vector<std::size_t>{0, 0, 1}));
}

TEST(TeamBalance, GivesTheFasterThreadMoreBlocksOnceAndStays) {
    TeamBalance balance;
    // Thread 1 twice as slow: the best split of 12 equal blocks is 8 + 4 (makespan 8 against 12
    // for 6 + 6).
    const int moves = feed(balance, 12, {1.0, 2.0}, 400);
    EXPECT_EQ(balance.partition(2, 12), (std::vector<std::size_t>{0, 8, 12}));
    EXPECT_EQ(moves, 1) << "one move, then no flip-flop";
    // The speeds swap: the split follows.
    feed(balance, 12, {2.0, 1.0}, 400);
    EXPECT_EQ(balance.partition(2, 12), (std::vector<std::size_t>{0, 4, 12}));
}

TEST(TeamBalance, IgnoresSmallDifferencesAndSingleInterruptedSteps) {
    TeamBalance balance;
    EXPECT_EQ(feed(balance, 8, {1.0, 1.02}, 200), 0) << "2% apart: below min_gain";
    EXPECT_EQ(feed(balance, 8, {1.0, 1.0}, 200, /*spike_at=*/50), 0) << "one step 50× slower";
    EXPECT_EQ(balance.partition(2, 8), (std::vector<std::size_t>{0, 4, 8}));
}

TEST(TeamBalance, FourBlocksOnTwoThreadsMoveOnlyForALargeDifference) {
    TeamBalance balance;
    EXPECT_EQ(feed(balance, 4, {1.0, 1.45}, 200), 0) << "3 + 1 would be slower than 2 + 2";
    feed(balance, 4, {1.0, 3.5}, 200);
    EXPECT_EQ(balance.partition(2, 4), (std::vector<std::size_t>{0, 3, 4}));
}

TEST(TeamBalance, CountsTheIntruderOnTheThreadThatFinishesFirst) {
    TeamBalance balance;
    // Equal threads, 10 blocks of 1000 ticks, the intruder 4000 ticks: 7 + 3 with the intruder
    // on the thread of 3 blocks (makespan 7000) beats 5 + 5 (9000).
    feed(balance, 10, {1.0, 1.0}, 400, -1, 4000.0);
    const auto split = balance.partition(2, 10);
    EXPECT_TRUE(split == (std::vector<std::size_t>{0, 7, 10}) || split == (std::vector<std::size_t>{0, 3, 10}))
        << split[1];
}

TEST(TeamBalance, EveryThreadKeepsABlockAndThreeThreadsBalance) {
    TeamBalance balance;
    feed(balance, 6, {1.0, 100.0}, 200);
    EXPECT_EQ(balance.partition(2, 6), (std::vector<std::size_t>{0, 5, 6})) << "the slow thread keeps one";
    TeamBalance three;
    feed(three, 12, {1.0, 1.0, 2.0}, 400);  // 5 + 5 + 2: makespan 5 against 8 for 4 + 4 + 4
    EXPECT_EQ(three.partition(3, 12), (std::vector<std::size_t>{0, 5, 10, 12}));
}

TEST(TeamBalance, PinnedSplitStaysAndBadPinsAreRefused) {
    TeamBalance balance;
    balance.partition(2, 8);
    balance.pin({0, 1, 8});
    EXPECT_EQ(feed(balance, 8, {1.0, 3.0}, 200), 0);
    EXPECT_EQ(balance.partition(2, 8), (std::vector<std::size_t>{0, 1, 8}));
    EXPECT_THROW(balance.pin({1, 8}), ConfigError);
    EXPECT_THROW(balance.pin({0, 5, 3}), ConfigError);
    EXPECT_THROW(balance.pin({0}), ConfigError);
}

}  // namespace
}  // namespace graindrag::engine
