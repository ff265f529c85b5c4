// SPDX-License-Identifier: MIT
// Loaded states: grains from a file in any order are numbered as a packed bed is, and each
// disk keeps its id in the file.
#include "graindrag/engine/system_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <numeric>
#include <vector>

#include "graindrag/core/rng.hpp"

using namespace graindrag;
using namespace graindrag::engine;

namespace {

/// The packed bed's grains as a file would list them: in `order`, ids from 1 in that order.
std::vector<LoadedGrain> as_file(const State& s, const std::vector<std::size_t>& order) {
    std::vector<LoadedGrain> grains;
    for (const std::size_t i : order) {
        LoadedGrain g;
        g.position = s.disks.position[i];
        g.diameter = 2.0 * s.disks.radius[i];
        g.velocity = s.disks.velocity[i];
        g.angular_velocity = s.disks.angular_velocity[i];
        g.fixed = s.disks.is_fixed(i);
        g.id = static_cast<long long>(grains.size()) + 1;
        grains.push_back(g);
    }
    return grains;
}

}  // namespace

TEST(LoadedState, ShuffledGrainsAreRenumberedAsThePackerNumbersThem) {
    for (const bool walls : {false, true}) {
        SystemParams sys{.n_grains = 600, .periodic_y = !walls};
        const State packed = build_packed_state(sys, IntruderParams{.present = false},
                                                PackingParams{.seed = 3, .velocity_spread = 0.01});
        const std::size_t n = packed.disks.size();
        std::vector<std::size_t> shuffled(n);
        std::iota(shuffled.begin(), shuffled.end(), std::size_t{0});
        Rng rng(11);
        for (std::size_t k = n - 1; k > 0; --k)
            std::swap(shuffled[k], shuffled[static_cast<std::size_t>(rng.uniform() * static_cast<double>(k + 1)) % (k + 1)]);
        const std::vector<LoadedGrain> file = as_file(packed, shuffled);

        std::vector<long long> input_id;
        const State renumbered =
            build_loaded_state(packed.box, file, IntruderParams{.present = false}, 1, true, &input_id);
        ASSERT_EQ(renumbered.disks.size(), n);
        ASSERT_EQ(renumbered.disks.n_mobile, packed.disks.n_mobile);
        ASSERT_EQ(input_id.size(), n);
        long long previous_fixed = 0;
        for (std::size_t i = 0; i < n; ++i) {
            // The mobile grains in the packer's numbering, grain for grain; the fixed wall
            // grains after them in the file's order.
            if (i < packed.disks.n_mobile) {
                EXPECT_EQ(renumbered.disks.position[i], packed.disks.position[i]) << i;
                EXPECT_EQ(renumbered.disks.radius[i], packed.disks.radius[i]) << i;
                EXPECT_EQ(renumbered.disks.velocity[i], packed.disks.velocity[i]) << i;
            } else {
                EXPECT_GT(input_id[i], previous_fixed) << i;
                previous_fixed = input_id[i];
            }
            // And each disk names its line in the file.
            const LoadedGrain& line = file[static_cast<std::size_t>(input_id[i] - 1)];
            EXPECT_EQ(line.position, renumbered.disks.position[i]) << i;
            EXPECT_EQ(line.diameter, 2.0 * renumbered.disks.radius[i]) << i;
            EXPECT_EQ(line.fixed, renumbered.disks.is_fixed(i)) << i;
        }
        if (walls) {
            EXPECT_GT(n, packed.disks.n_mobile) << "the bed has wall grains";
        }
        // Without renumbering the mobile grains keep the file's order.
        const State kept = build_loaded_state(packed.box, file, IntruderParams{.present = false}, 1, false, &input_id);
        long long previous = 0;
        for (std::size_t i = 0; i < kept.disks.n_mobile; ++i) {
            EXPECT_GT(input_id[i], previous);
            previous = input_id[i];
        }
    }
}

TEST(LoadedState, SpaceFillingOrderWalksStripsInAlternatingDirections) {
    const geometry::Box box{20.0, 8.0, false};
    // Two strips of 2 d: y in [-4, -2) and [-2, 0); x ascending in the first, descending in
    // the second; equal positions keep their input order.
    const std::vector<Vec2> positions{{3.0, -1.0}, {-5.0, -3.5}, {1.0, -3.0}, {-2.0, -1.5}, {1.0, -3.0}, {7.0, -1.9}};
    EXPECT_EQ(space_filling_order(box, positions), (std::vector<std::size_t>{1, 2, 4, 5, 0, 3}));
}

// Periodic in y the strips are visited folded, 0, S−1, 1, S−2, …, and so are the cells of 2 d
// along x within each strip, all strips walked the same way: the bottom strip's neighbour
// across the y boundary comes next, no two neighbouring strips lie more than two places apart,
// and a strip's two ends (neighbours across the x boundary) come first.
TEST(LoadedState, SpaceFillingOrderFoldsTheStripsOfAPeriodicBox) {
    const geometry::Box box{20.0, 10.0, true};  // five strips of 2 d from y = -5, ten cells from x = -10
    // Three grains per strip s = 0…4, at x = -1, 9 and -9 (cells 4, 9 and 0: places 8, 1 and 0).
    std::vector<Vec2> positions;
    for (int s = 0; s < 5; ++s)
        for (const double x : {-1.0, 9.0, -9.0}) positions.push_back({x, -5.0 + 2.0 * s + 1.0});
    // Strips visited 0, 4, 1, 3, 2; within each, x = -9, 9, -1.
    const auto order = space_filling_order(box, positions);
    EXPECT_EQ(order, (std::vector<std::size_t>{2, 1, 0, 14, 13, 12, 5, 4, 3, 11, 10, 9, 8, 7, 6}));
    std::vector<double> place_of_strip(5);
    for (std::size_t k = 0; k < order.size(); ++k) place_of_strip[order[k] / 3] = static_cast<double>(k / 3);
    for (int s = 0; s < 5; ++s)
        EXPECT_LE(std::abs(place_of_strip[s] - place_of_strip[(s + 1) % 5]), 2.0) << "strips " << s << ", " << s + 1;
    // Within a cell: x ascending at even places (cell 0, place 0), descending at odd ones
    // (cell 9, place 1); in a box of 7 × 5 d (4 cells, 3 strips, the last ones short)
    // the folded places of cells 0…3 are 0, 2, 3, 1.
    EXPECT_EQ(space_filling_order(box, {{8.5, -4.0}, {-9.5, -4.0}, {9.5, -4.0}, {-8.5, -4.0}}),
              (std::vector<std::size_t>{1, 3, 2, 0}));
    const geometry::Box odd{7.0, 5.0, true};
    EXPECT_EQ(space_filling_order(odd, {{3.0, 2.0}, {-0.5, -2.0}, {1.0, -2.0}, {2.5, -2.0}, {-3.0, -2.0}}),
              (std::vector<std::size_t>{4, 3, 1, 2, 0}));
}

// The reach of the folded numbering in a periodic box of random grains at a bed's density: the
// partners of every grain (centres within 1.7 d, the largest pair and the skin), across both
// boundaries included, lie within about two strips' worth of grains of it in the numbering,
// the bound the wavefront's reach rests on (with x in plain order the pairs across the x
// boundary lie three strips apart).
TEST(LoadedState, FoldedNumberingKeepsPartnersWithinTwoStrips) {
    const geometry::Box box{80.0, 60.0, true};
    Rng rng(5);
    std::vector<Vec2> positions(4000);  // 0.83 grains per d², 133 per strip of 2 d
    for (Vec2& p : positions) p = {box.length_x * (rng.uniform() - 0.5), box.length_y * (rng.uniform() - 0.5)};
    const auto order = space_filling_order(box, positions);
    std::vector<long> rank(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<long>(k);
    long reach = 0;
    for (std::size_t i = 0; i < positions.size(); ++i)
        for (std::size_t j = i + 1; j < positions.size(); ++j) {
            const Vec2 r = box.minimum_image(positions[i], positions[j]);
            if (r.x * r.x + r.y * r.y < 1.7 * 1.7) reach = std::max(reach, std::abs(rank[i] - rank[j]));
        }
    const double per_strip = static_cast<double>(positions.size()) / (box.length_y / 2.0);
    EXPECT_LT(static_cast<double>(reach), 2.5 * per_strip);  // 2.34 here
    EXPECT_GT(static_cast<double>(reach), 1.7 * per_strip);  // the neighbouring strip two places on
}
