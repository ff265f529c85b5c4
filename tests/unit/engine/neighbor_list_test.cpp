// SPDX-License-Identifier: MIT
// The Verlet list finds exactly the brute-force pairs and carries springs across rebuilds.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "graindrag/core/rng.hpp"
#include "graindrag/engine/neighbor_list.hpp"
#include "graindrag/engine/system_builder.hpp"

using namespace graindrag;
using namespace graindrag::engine;

namespace {
Disks random_disks(const geometry::Box& box, std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    Disks d;
    for (std::size_t i = 0; i < n; ++i)
        d.add({rng.uniform(-0.5, 0.5) * box.length_x, rng.uniform(-0.5, 0.5) * box.length_y},
              rng.uniform() < 0.5 ? 1.0 : 1.4, false);
    if (!box.periodic_y) add_wall_grains(box, d);
    return d;
}

/// Every mobile disk moved by up to ±`amplitude` in x and y (uniform), wrapped into the box.
void move_disks(const geometry::Box& box, Disks& d, double amplitude, Rng& rng) {
    for (std::size_t i = 0; i < d.n_mobile; ++i) {
        d.position[i] += Vec2{rng.uniform(-amplitude, amplitude), rng.uniform(-amplitude, amplitude)};
        box.wrap(d.position[i]);
    }
}

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force(const geometry::Box& box, const Disks& d, double skin) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> out;
    for (std::uint32_t i = 0; i < d.size(); ++i)
        for (std::uint32_t j = i + 1; j < d.size(); ++j) {
            if (d.is_fixed(i) && d.is_fixed(j)) continue;
            const double reach = d.radius[i] + d.radius[j] + skin;
            if (norm2(box.minimum_image(d.position[i], d.position[j])) < reach * reach) out.insert({i, j});
        }
    return out;
}
}  // namespace

// OpenMM's verifyNeighborList idea: the cell-list build equals the O(N²) search, pair for
// pair, for walls and for fully periodic boxes, including pairs across the periodic seam.
TEST(NeighborList, MatchesBruteForceSearch) {
    for (bool periodic_y : {false, true}) {
        const geometry::Box box{31.7, 23.3, periodic_y};
        const Disks d = random_disks(box, 700, periodic_y ? 7 : 8);
        NeighborList list;
        list.build(box, d, Intruder{}, 0.3);
        std::set<std::pair<std::uint32_t, std::uint32_t>> found;
        for (const auto& p : list.pairs) {
            EXPECT_LT(p.i, p.j);
            found.insert({p.i, p.j});
        }
        EXPECT_EQ(found.size(), list.pairs.size()) << "duplicate pairs";
        EXPECT_EQ(found, brute_force(box, d, 0.3)) << "periodic_y = " << periodic_y;
        bool across_seam = false;
        for (const auto& p : list.pairs) across_seam |= std::abs(d.position[p.i].x - d.position[p.j].x) > 10.0;
        EXPECT_TRUE(across_seam) << "the test should exercise periodic images";
    }
}

// The smallest cell grids the cell search takes (3 cells across, here in x and in both
// directions): the stencil's three cells of a row then wrap around the periodic seam onto
// every column, and each must still be scanned once (a disk listed twice would also give two
// equal ranks to the vector placement of its row).
TEST(NeighborList, SmallestPeriodicGridsMatchBruteForce) {
    for (const geometry::Box box : {geometry::Box{5.4, 5.4, true}, geometry::Box{5.4, 11.7, true}}) {
        const Disks d = random_disks(box, 18, 21);
        NeighborList list;
        list.build(box, d, Intruder{}, 0.3);
        std::set<std::pair<std::uint32_t, std::uint32_t>> found;
        for (const auto& p : list.pairs) found.insert({p.i, p.j});
        EXPECT_EQ(found.size(), list.pairs.size()) << "duplicate pairs";
        EXPECT_EQ(found, brute_force(box, d, 0.3)) << "box " << box.length_x << " x " << box.length_y;
        EXPECT_GT(list.pairs.size(), 10u);
    }
}

#ifdef _OPENMP
// Above min_disks_for_threads the binning and the rows are built by a team: the list must be
// the same, pair for pair and in the same order, on any thread count, and still the brute-force
// set.
TEST(NeighborList, SameListOnAnyThreadCount) {
    const geometry::Box box{61.3, 52.9, false};
    const Disks d = random_disks(box, 3000, 11);
    ASSERT_GE(d.size(), min_disks_for_threads);
    const int saved = omp_get_max_threads();
    std::vector<std::vector<Pair>> lists;
    for (int threads : {1, 2, 3}) {
        omp_set_num_threads(threads);
        NeighborList list;
        list.build(box, d, Intruder{}, 0.3);
        list.build(box, d, Intruder{}, 0.3);  // a second build reuses the work space
        lists.push_back(list.pairs);
    }
    omp_set_num_threads(saved);
    std::set<std::pair<std::uint32_t, std::uint32_t>> found;
    for (const auto& p : lists[0]) found.insert({p.i, p.j});
    EXPECT_EQ(found, brute_force(box, d, 0.3));
    for (std::size_t t = 1; t < lists.size(); ++t) {
        ASSERT_EQ(lists[t].size(), lists[0].size()) << "threads " << t + 1;
        for (std::size_t p = 0; p < lists[0].size(); ++p) {
            ASSERT_EQ(lists[t][p].i, lists[0][p].i) << "pair " << p;
            ASSERT_EQ(lists[t][p].j, lists[0][p].j) << "pair " << p;
        }
    }
}

// One list rebuilt on 3, 1, 2 and 1 threads in turn (its buffers left from a team build when it
// builds alone, and the other way round), the disks moved and half of the contacts given a
// spring between builds: after every build the same pairs, springs and contact distances as a
// list always built on one thread.
TEST(NeighborList, RebuildsOnChangingThreadCountsMatchOneThread) {
    const geometry::Box box{61.3, 52.9, false};
    Disks d = random_disks(box, 3000, 23);
    const int saved = omp_get_max_threads();
    NeighborList changing, alone;
    Rng rng(4);
    for (int threads : {3, 1, 2, 1}) {
        omp_set_num_threads(threads);
        changing.build(box, d, Intruder{}, 0.3);
        omp_set_num_threads(1);
        alone.build(box, d, Intruder{}, 0.3);
        omp_set_num_threads(saved);
        ASSERT_EQ(changing.pairs.size(), alone.pairs.size()) << threads << " threads";
        for (std::size_t p = 0; p < alone.pairs.size(); ++p) {
            ASSERT_EQ(changing.pairs[p].i, alone.pairs[p].i) << "pair " << p;
            ASSERT_EQ(changing.pairs[p].j, alone.pairs[p].j) << "pair " << p;
        }
        EXPECT_EQ(changing.pair_spring, alone.pair_spring) << threads << " threads";
        EXPECT_EQ(changing.pair_contact_distance, alone.pair_contact_distance) << threads << " threads";
        for (NeighborList* list : {&changing, &alone})
            for (std::size_t p = 0; p < list->pairs.size(); ++p)
                if ((list->pairs[p].i + list->pairs[p].j) % 2 == 0 && list->pair_spring[p] == 0.0)
                    list->pair_spring[p] = 1e-4 * (list->pairs[p].j + 1);
        move_disks(box, d, 0.05, rng);
    }
    const auto carried = std::count_if(alone.pair_spring.begin(), alone.pair_spring.end(), [](double xi) { return xi != 0.0; });
    EXPECT_GT(static_cast<std::size_t>(carried), alone.pairs.size() / 4) << "springs should have been carried";
}
#endif

// The per-pair data of a build made by a team (each thread finds those of its rows after the
// concatenation) and by one thread (one pass over the list it wrote in place): every pair's
// contact distance is r_i + r_j, and a rebuild after the disks moved carries the spring of
// every old pair with one (some of them, as in a gas) to the same pair, on any thread count.
TEST(NeighborList, SpringsAndContactDistancesOnAnyThreadCount) {
    const geometry::Box box{61.3, 52.9, true};
    const Disks start = random_disks(box, 3000, 17);
    ASSERT_GE(start.size(), min_disks_for_threads);
    const auto spring_of = [](Pair p) { return 1e-3 * (p.i + 0.5) + 1e-7 * p.j; };
    const auto has_spring = [](Pair p) { return (p.i + 3 * p.j) % 4 == 0; };
    std::vector<NeighborList> lists;
    for (int threads : {1, 2, 3}) {
#ifdef _OPENMP
        const int saved = omp_get_max_threads();
        omp_set_num_threads(threads);
#else
        if (threads > 1) continue;
#endif
        Disks d = start;
        NeighborList list;
        list.build(box, d, Intruder{}, 0.3);
        for (std::size_t p = 0; p < list.pairs.size(); ++p)
            list.pair_spring[p] = has_spring(list.pairs[p]) ? spring_of(list.pairs[p]) : 0.0;
        const auto before = list.pairs;
        Rng rng(9);
        move_disks(box, d, 0.15, rng);
        list.build(box, d, Intruder{}, 0.3);
        ASSERT_EQ(list.pair_spring.size(), list.pairs.size());
        ASSERT_EQ(list.pair_contact_distance.size(), list.pairs.size());
        std::set<std::pair<std::uint32_t, std::uint32_t>> had;
        for (const Pair& p : before) had.insert({p.i, p.j});
        std::size_t carried = 0, dropped = 0;
        for (std::size_t p = 0; p < list.pairs.size(); ++p) {
            const Pair pr = list.pairs[p];
            ASSERT_EQ(list.pair_contact_distance[p], d.radius[pr.i] + d.radius[pr.j]) << "pair " << p;
            const bool kept = had.count({pr.i, pr.j}) > 0 && has_spring(pr);
            ASSERT_EQ(list.pair_spring[p], kept ? spring_of(pr) : 0.0) << "pair " << p << ", threads " << threads;
            carried += kept;
        }
        for (const Pair& p : before) dropped += has_spring(p);
        EXPECT_GT(carried, 100u);
        EXPECT_LT(carried, dropped) << "some old contacts should have left the list";
        lists.push_back(std::move(list));
#ifdef _OPENMP
        omp_set_num_threads(saved);
#endif
    }
    for (std::size_t t = 1; t < lists.size(); ++t) {
        EXPECT_EQ(lists[t].pair_spring, lists[0].pair_spring) << "threads " << t + 1;
        EXPECT_EQ(lists[t].pair_contact_distance, lists[0].pair_contact_distance) << "threads " << t + 1;
    }
}

// Also with a skin of 2.5 d, whose rows are longer than the 16 that the vector placement of
// a row takes (the insertion sort then orders them), and again the brute-force set.
TEST(NeighborList, PairsAreInCanonicalOrder) {
    const geometry::Box box{30.0, 30.0, true};
    const Disks d = random_disks(box, 500, 3);
    for (const double skin : {0.3, 2.5}) {
        SCOPED_TRACE(::testing::Message() << "skin = " << skin);
        NeighborList list;
        list.build(box, d, Intruder{}, skin);
        std::map<std::uint32_t, std::size_t> row_length;
        for (std::size_t p = 1; p < list.pairs.size(); ++p) {
            const auto a = list.pairs[p - 1], b = list.pairs[p];
            EXPECT_TRUE(a.i < b.i || (a.i == b.i && a.j < b.j));
        }
        std::set<std::pair<std::uint32_t, std::uint32_t>> found;
        for (const auto& pr : list.pairs) {
            EXPECT_LT(pr.i, pr.j);
            found.insert({pr.i, pr.j});
            ++row_length[pr.i];
        }
        EXPECT_EQ(found, brute_force(box, d, skin));
        EXPECT_GT(list.pairs.size(), 500u);
        std::size_t longest = 0;
        for (const auto& [i, n] : row_length) longest = std::max(longest, n);
        if (skin > 1.0) EXPECT_GT(longest, 16u) << "rows longer than the vector placement's 16";
        else EXPECT_LE(longest, 16u);
    }
}

// A spring belongs to its pair (LAMMPS fix neigh/history semantics): a rebuild after the
// disks moved keeps the value of every pair still in range and keys it by (i, j).
TEST(NeighborList, TangentialHistorySurvivesRebuild) {
    const geometry::Box box{30.0, 30.0, true};
    Disks d = random_disks(box, 500, 11);
    NeighborList list;
    list.build(box, d, Intruder{}, 0.3);
    for (std::size_t p = 0; p < list.pairs.size(); ++p)
        list.pair_spring[p] = 1e-3 * (list.pairs[p].i + 0.5) + 1e-7 * list.pairs[p].j;
    Rng rng(5);
    move_disks(box, d, 0.1, rng);
    const auto before = list.pairs;
    list.build(box, d, Intruder{}, 0.3);
    std::size_t kept = 0;
    for (std::size_t p = 0; p < list.pairs.size(); ++p) {
        const auto pr = list.pairs[p];
        const bool existed = std::find_if(before.begin(), before.end(), [&](const Pair& q) {
                                 return q.i == pr.i && q.j == pr.j;
                             }) != before.end();
        if (existed) {
            EXPECT_EQ(list.pair_spring[p], 1e-3 * (pr.i + 0.5) + 1e-7 * pr.j);
            ++kept;
        } else {
            EXPECT_EQ(list.pair_spring[p], 0.0);
        }
    }
    EXPECT_GT(kept, list.pairs.size() / 2);
    // Round trip through the checkpoint format.
    const auto records = list.springs();
    NeighborList other;
    other.build(box, d, Intruder{}, 0.3);
    other.set_springs(records);
    EXPECT_EQ(other.pair_spring, list.pair_spring);
}

// A cooling gas's pair count creeps up from one build to the next: the list's arrays must not
// be allocated anew at every build (fresh memory is page-faulted in, which in a VM cost more
// than the build), only when the count has outgrown their room. Twelve builds with a skin
// growing by 0.4% each: the pair count rises at nearly every build.
TEST(NeighborList, CreepingPairCountReallocatesRarely) {
    const geometry::Box box{30.0, 30.0, true};
    const Disks d = random_disks(box, 500, 13);
    NeighborList list;
    list.build(box, d, Intruder{}, 0.3);
    std::size_t grew = 0, reallocated = 0, previous = list.pairs.size();
    const Pair* pairs_at = list.pairs.data();
    const double* springs_at = list.pair_spring.data();
    const double* distances_at = list.pair_contact_distance.data();
    for (int build = 1; build <= 12; ++build) {
        list.build(box, d, Intruder{}, 0.3 * (1.0 + 0.004 * build));
        grew += list.pairs.size() > previous;
        previous = list.pairs.size();
        reallocated += list.pairs.data() != pairs_at || list.pair_spring.data() != springs_at ||
                       list.pair_contact_distance.data() != distances_at;
        pairs_at = list.pairs.data();
        springs_at = list.pair_spring.data();
        distances_at = list.pair_contact_distance.data();
    }
    EXPECT_GE(grew, 8u) << "the test should grow the list at most builds";
    EXPECT_LE(reallocated, 3u);
}

// Boxes too small for the cell search take the O(N²) build: it too carries the springs, sets
// the contact distances and the reference positions.
TEST(NeighborList, BruteForceBuildCarriesSpringsAndReference) {
    const geometry::Box box{4.4, 4.4, true};
    Disks d = random_disks(box, 12, 5);
    NeighborList list;
    list.build(box, d, Intruder{}, 0.3);
    ASSERT_GT(list.pairs.size(), 5u);
    for (std::size_t p = 0; p < list.pairs.size(); ++p) list.pair_spring[p] = p % 2 == 0 ? 1e-3 * (p + 1) : 0.0;
    std::map<std::pair<std::uint32_t, std::uint32_t>, double> before;
    for (std::size_t p = 0; p < list.pairs.size(); ++p) before[{list.pairs[p].i, list.pairs[p].j}] = list.pair_spring[p];
    d.position[0] += Vec2{0.05, -0.04};
    box.wrap(d.position[0]);
    EXPECT_FALSE(list.stale(box, d, Intruder{}));  // 0.064 d moved, below skin/2
    list.build(box, d, Intruder{}, 0.3);
    EXPECT_FALSE(list.stale(box, d, Intruder{}));
    ASSERT_EQ(list.pair_spring.size(), list.pairs.size());
    ASSERT_EQ(list.pair_contact_distance.size(), list.pairs.size());
    std::size_t kept = 0;
    for (std::size_t p = 0; p < list.pairs.size(); ++p) {
        const Pair pr = list.pairs[p];
        EXPECT_EQ(list.pair_contact_distance[p], d.radius[pr.i] + d.radius[pr.j]);
        const auto old = before.find({pr.i, pr.j});
        EXPECT_EQ(list.pair_spring[p], old == before.end() ? 0.0 : old->second);
        kept += old != before.end() && old->second != 0.0;
    }
    EXPECT_GT(kept, 2u);
}

TEST(NeighborList, StaleAfterHalfSkinDisplacement) {
    const geometry::Box box{30.0, 30.0, true};
    Disks d = random_disks(box, 100, 2);
    NeighborList list;
    list.build(box, d, Intruder{}, 0.3);
    EXPECT_FALSE(list.stale(box, d, Intruder{}));
    d.position[7].x += 0.149;
    EXPECT_FALSE(list.stale(box, d, Intruder{}));
    d.position[7].x += 0.002;
    EXPECT_TRUE(list.stale(box, d, Intruder{}));
}
