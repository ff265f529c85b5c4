// SPDX-License-Identifier: MIT
// Cell-list construction of the Verlet list and merging of the contact history (engine layer).
#include "graindrag/engine/neighbor_list.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <tuple>

#ifdef GRAINDRAG_OPENMP
#include <omp.h>
#endif
#if defined(__AVX512F__)
#include <immintrin.h>
#endif
// GCC 12 false positive inside its AVX-512 headers (see forces.cpp).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace graindrag::engine {
namespace {
/// Generations are unique in the process, so a force scratch never mistakes one list for
/// another that happens to live at the same address.
std::uint64_t next_spring_generation() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

/// Two-pointer merge of the springs of an old sorted key list into a new sorted key list.
/// In parallel for long lists: each thread merges one range of the new keys, starting from the
/// first old key not below the range's first (a pure function of the two lists).
template <class Key, class Less>
void merge_springs(const std::vector<Key>& old_keys, const std::vector<double>& old_springs,
                   const std::vector<Key>& new_keys, std::vector<double>& new_springs, Less less) {
    new_springs.resize(new_keys.size());
    const auto n_new = static_cast<std::int64_t>(new_keys.size());
    // Large lists only (4× the disk threshold): a merge is a few ns per key.
    run_in_team(new_keys.size() / 4, [&] {
        std::int64_t begin = 0, end = n_new;
#ifdef GRAINDRAG_OPENMP
        const std::int64_t tid = omp_get_thread_num(), n_threads = omp_get_num_threads();
        begin = n_new * tid / n_threads;
        end = n_new * (tid + 1) / n_threads;
#endif
        if (begin < end) {
            auto a = static_cast<std::size_t>(
                std::lower_bound(old_keys.begin(), old_keys.end(), new_keys[static_cast<std::size_t>(begin)], less) -
                old_keys.begin());
            for (auto b = static_cast<std::size_t>(begin); b < static_cast<std::size_t>(end); ++b) {
                while (a < old_keys.size() && less(old_keys[a], new_keys[b])) ++a;
                new_springs[b] = a < old_keys.size() && !less(new_keys[b], old_keys[a]) ? old_springs[a] : 0.0;
            }
        }
    });
}
constexpr auto pair_less = [](const Pair& a, const Pair& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); };

/// (i, j) as one number in the list's order.
inline std::uint64_t pair_key(Pair p) { return std::uint64_t{p.i} << 32 | p.j; }

/// Room for at least `need` elements. When there is too little, room for `need` and 1/16 more:
/// the pair arrays of a cooling gas, whose pair count creeps up from one build to the next, are
/// then allocated (and page-faulted in) only when it has grown by 6%, not at every build (17–52
/// ms a build instead of 8.5 at N = 10⁶, session 17). An empty array is reserved without
/// copying (build() empties them first); one being filled grows by at least a quarter.
/// (An emptied list array keeps its capacity, so a build reallocates only when it outgrows it.)
template <class T>
void reserve_pair_room(std::vector<T>& v, std::size_t need) {
    if (v.capacity() >= need) return;
    const std::size_t room = need + need / 16;
    v.reserve(v.empty() ? room : std::max(room, v.capacity() + v.capacity() / 4));
}
/// The first half of merge_springs for a rebuild: only the old pairs with a spring (the last
/// evaluation's contacts, a few per cent of the pairs in a gas) need finding in the new list.
/// They are copied out (branch-free) into arrays of their own length, so that the new list is
/// built in the old one's arrays: a second set of them held 16 bytes per candidate pair more
/// (44 per grain in the settled gas).
void copy_old_contacts(const std::vector<Pair>& pairs, const std::vector<double>& springs,
                       std::vector<Pair>& contacts, std::vector<double>& contact_springs) {
    const std::size_t n_pairs = std::min(pairs.size(), springs.size());  // (equal: prepare_forces checks)
    const auto n_contacts = static_cast<std::size_t>(
        std::count_if(springs.begin(), springs.begin() + static_cast<std::ptrdiff_t>(n_pairs),
                      [](double xi) { return xi != 0.0; }));
    contacts.clear();
    contact_springs.clear();
    reserve_pair_room(contacts, n_contacts + 1);  // (+1: the slot that the stores of the other pairs go to)
    reserve_pair_room(contact_springs, n_contacts + 1);
    contacts.resize(n_contacts + 1);
    contact_springs.resize(n_contacts + 1);
    std::size_t k = 0;
    for (std::size_t a = 0; a < n_pairs; ++a) {
        contacts[k] = pairs[a];
        contact_springs[k] = springs[a];
        k += springs[a] != 0.0;
    }
    contacts.resize(n_contacts);
    contact_springs.resize(n_contacts);
}

/// The old contacts, sorted (copy_old_contacts).
struct OldContacts {
    const Pair* pairs = nullptr;
    const double* springs = nullptr;
    std::size_t count = 0;
    /// The first old contact not below `p` (where the scan for a range of new pairs starts).
    [[nodiscard]] std::size_t first_not_below(Pair p) const {
        return static_cast<std::size_t>(std::lower_bound(pairs, pairs + count, p, pair_less) - pairs);
    }
};

/// The per-pair data of the new pairs [0, count) (consecutive in the list, in its order):
/// r_i + r_j, summed as the screening would, and the spring of each pair that was an old
/// contact (0 for the others), continuing the forward scan of the old contacts at `a`; returns
/// where the next pairs' scan goes on. The loop skips old contacts whose pair left the list
/// (rare); the match is a select, not a branch (in a dense bed most pairs touch, and half of
/// them do not, which no predictor learns). Called for a thread's range of the new list.
std::size_t fill_pair_data(const Pair* __restrict new_pairs, std::size_t count, const double* __restrict radius,
                           const OldContacts& old, std::size_t a, double* __restrict contact_distance,
                           double* __restrict springs) {
    for (std::size_t k = 0; k < count; ++k) {
        const Pair p = new_pairs[k];
        contact_distance[k] = radius[p.i] + radius[p.j];
        const std::uint64_t key = pair_key(p);
        while (a < old.count && pair_key(old.pairs[a]) < key) ++a;
        const bool match = a < old.count && pair_key(old.pairs[a]) == key;
        springs[k] = match ? old.springs[a] : 0.0;
        a += match ? 1 : 0;
    }
    return a;
}

constexpr auto index_less = [](std::uint32_t a, std::uint32_t b) { return a < b; };

double max_radius(const Disks& disks) {
    double r = 0.0;
    for (double ri : disks.radius) r = std::max(r, ri);
    return r;
}

}  // namespace

namespace {

/// Append to row[m…] the members j > i of the cell-ordered range [k0, k1) within r_i + r_j +
/// skin of r_i (branch-free; with AVX-512 eight candidates per iteration from contiguous loads).
/// `r_i` comes shifted by the periodic image of the range's cells (the stencil's cells across
/// a periodic seam lie one box length away), so r_i − r_j is the minimum image with no wrap per
/// candidate. Returns the new m. Which pairs at exactly the reach enter the list does not matter
/// to the physics (only touching pairs contribute), so the two paths need not round alike.
std::size_t scan_cells(std::uint32_t k0, std::uint32_t k1, std::uint32_t i, Vec2 r_i,
                       double r_i_reach, const std::uint32_t* __restrict members,
                       const Vec2* __restrict position, const double* __restrict radius,
                       std::uint32_t* __restrict row, std::size_t m) {
    std::uint32_t k = k0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
    const double* xy = &position[0].x;
    const __m512i even = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);
    const __m512i odd = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
    const __m512d xi = _mm512_set1_pd(r_i.x), yi = _mm512_set1_pd(r_i.y);
    const __m512d ri_reach = _mm512_set1_pd(r_i_reach);
    const __m256i iv = _mm256_set1_epi32(static_cast<int>(i));
    for (; k < k1; k += 8) {
        const std::uint32_t left = k1 - k;
        const auto lanes = static_cast<__mmask8>(left >= 8 ? 0xffu : (1u << left) - 1u);
        const auto words = static_cast<std::uint32_t>(left >= 8 ? 0xffffu : (1u << (2 * left)) - 1u);
        const __m512d lo = _mm512_maskz_loadu_pd(static_cast<__mmask8>(words & 0xffu), xy + 2 * std::size_t{k});
        const __m512d hi = _mm512_maskz_loadu_pd(static_cast<__mmask8>(words >> 8), xy + 2 * std::size_t{k} + 8);
        const __m512d dx = _mm512_sub_pd(xi, _mm512_permutex2var_pd(lo, even, hi));
        const __m512d dy = _mm512_sub_pd(yi, _mm512_permutex2var_pd(lo, odd, hi));
        const __m512d reach = _mm512_add_pd(ri_reach, _mm512_maskz_loadu_pd(lanes, radius + k));
        const __m512d d2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));
        const __m256i j = _mm256_maskz_loadu_epi32(lanes, members + k);
        const __mmask8 keep = static_cast<__mmask8>(
            lanes & _mm512_cmp_pd_mask(d2, _mm512_mul_pd(reach, reach), _CMP_LT_OQ) &
            _mm256_cmpgt_epu32_mask(j, iv));
        // A compress in registers and a plain store (row has 8 entries of slack): the memory
        // form of the compress was the slowest instruction of this loop on this CPU.
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(row + m), _mm256_maskz_compress_epi32(keep, j));
        m += static_cast<std::size_t>(__builtin_popcount(keep));
    }
#endif
    for (; k < k1; ++k) {
        const std::uint32_t j = members[k];
        const double reach = r_i_reach + radius[k];
        const bool keep = (j > i) & (norm2(r_i - position[k]) < reach * reach);
        row[m] = j;
        m += keep ? 1 : 0;
    }
    return m;
}

}  // namespace

void NeighborList::build(const geometry::Box& box, const Disks& disks, const Intruder& intruder,
                         double skin) {
    // The old contacts kept to carry their springs into the new list; its arrays emptied (they
    // keep their room, at least the old count; build_pairs grows them, reserve_pair_room).
    copy_old_contacts(pairs, pair_spring, old_contacts_, old_contact_springs_);
    pairs.clear();
    pair_spring.clear();
    pair_contact_distance.clear();
    build_pairs(box, disks, skin);

    std::swap(intruder_candidates, old_candidates_);
    std::swap(intruder_spring, old_candidate_springs_);
    intruder_candidates.clear();
    if (intruder.present) {
        // The bounding circle R1 is rotation invariant, so rotation never makes the list stale.
        Vec2 centre = intruder.position;
        box.wrap(centre);
        for (std::uint32_t i = 0; i < disks.size(); ++i) {
            const double reach = intruder.semi_major + disks.radius[i] + skin;
            if (norm2(box.minimum_image_wrapped(disks.position[i], centre)) < reach * reach)
                intruder_candidates.push_back(i);
        }
    }
    merge_springs(old_candidates_, old_candidate_springs_, intruder_candidates, intruder_spring, index_less);

    reference_intruder_ = intruder.position;
    skin_ = skin;
    built_ = true;
    ++rebuild_count;
    spring_generation = next_spring_generation();
    // The work space of a build (old contacts and candidates, per-thread rows, cell arrays) is
    // kept for the next one: fresh memory would be page-faulted in again at every build, which
    // in a virtual machine cost more than the build itself.
}

std::size_t NeighborList::memory_bytes() const {
    std::size_t bytes = heap_bytes(pairs) + heap_bytes(pair_spring) + heap_bytes(pair_contact_distance) +
                        heap_bytes(intruder_candidates) +
                        heap_bytes(intruder_spring) + heap_bytes(reference_position_) +
                        heap_bytes(old_contacts_) + heap_bytes(old_contact_springs_) + heap_bytes(old_candidates_) +
                        heap_bytes(old_candidate_springs_) +
                        heap_bytes(cell_of_) + heap_bytes(cell_start_) + heap_bytes(cell_members_) +
                        heap_bytes(cell_position_) + heap_bytes(cell_radius_) + heap_bytes(thread_pairs_);
    for (const auto& rows : thread_pairs_) bytes += heap_bytes(rows.pairs) + heap_bytes(rows.cell_slot);
    return bytes;
}

void NeighborList::build_pairs(const geometry::Box& box, const Disks& disks, double skin) {
    const OldContacts old{old_contacts_.data(), old_contact_springs_.data(), old_contacts_.size()};
    const double cutoff = 2.0 * max_radius(disks) + skin;
    const double y_margin = max_radius(disks) + skin;
    const double y_range = box.periodic_y ? box.length_y : box.length_y + 2.0 * y_margin;
    const int ncx = static_cast<int>(box.length_x / cutoff);
    const int ncy = static_cast<int>(y_range / cutoff);
    if (ncx < 3 || ncy < 3) {  // stencil would alias periodic images: tiny boxes only
        build_pairs_brute_force(box, disks, skin);
        pair_spring.resize(pairs.size());
        pair_contact_distance.resize(pairs.size());
        fill_pair_data(pairs.data(), pairs.size(), disks.radius.data(), old, 0, pair_contact_distance.data(),
                       pair_spring.data());
        reference_position_ = disks.position;
        return;
    }
    const double cell_x = box.length_x / ncx, cell_y = y_range / ncy;
    const double y0 = box.periodic_y ? -0.5 * box.length_y : -0.5 * box.length_y - y_margin;
    const std::size_t n = disks.size();
    const double inv_cell_x = 1.0 / cell_x, inv_cell_y = 1.0 / cell_y;
    auto& cell_of = cell_of_;
    auto& cell_start = cell_start_;
    auto& cell_members = cell_members_;
    auto& cell_position = cell_position_;
    auto& cell_radius = cell_radius_;
    const auto n_cells = static_cast<std::size_t>(ncx) * static_cast<std::size_t>(ncy);
    cell_of.resize(n);
    cell_start.resize(n_cells + 1);
    cell_members.resize(n);
    cell_position.resize(n);
    cell_radius.resize(n);
    reference_position_.resize(n);
    if (thread_pairs_.size() < team_size_for(n)) thread_pairs_.resize(team_size_for(n));
    // Counting sort of the disks into cells, each thread over one contiguous range of disks:
    // its counts per cell, then (one thread) every thread's first slot in every cell, then each
    // thread places its disks. Members of a cell come in increasing index, as in a serial sort,
    // with their position and radius copied in cell order so that the stencil loops below read
    // contiguous memory; the positions are also the new reference (of the rebuild criterion)
    // on the way. (Serially on 2 threads the binning read the positions from the other
    // core's cache: 146 µs against 55 µs on 1 thread.)
    run_in_team(n, [&] {
        const auto tid = static_cast<std::size_t>(thread_index());
        const auto n_threads = static_cast<std::size_t>(team_size());
        const std::size_t begin = n * tid / n_threads, end = n * (tid + 1) / n_threads;
        auto& slot = thread_pairs_[tid].cell_slot;
        slot.assign(n_cells, 0);
        for (std::size_t i = begin; i < end; ++i) {
            const Vec2 p = disks.position[i];
            const int cx = std::clamp(static_cast<int>((p.x + 0.5 * box.length_x) * inv_cell_x), 0, ncx - 1);
            const int cy = std::clamp(static_cast<int>((p.y - y0) * inv_cell_y), 0, ncy - 1);
            cell_of[i] = cy * ncx + cx;
            ++slot[static_cast<std::size_t>(cell_of[i])];
        }
#ifdef GRAINDRAG_OPENMP
#pragma omp barrier
#pragma omp single
#endif
        {
            std::uint32_t next = 0;
            for (std::size_t c = 0; c < n_cells; ++c) {
                cell_start[c] = next;
                for (std::size_t t = 0; t < n_threads; ++t) {
                    const std::uint32_t count = thread_pairs_[t].cell_slot[c];
                    thread_pairs_[t].cell_slot[c] = next;
                    next += count;
                }
            }
            cell_start[n_cells] = next;
        }
        for (std::size_t i = begin; i < end; ++i) {
            const std::uint32_t k = slot[static_cast<std::size_t>(cell_of[i])]++;
            const Vec2 p = disks.position[i];
            cell_members[k] = static_cast<std::uint32_t>(i);
            cell_position[k] = p;
            cell_radius[k] = disks.radius[i];
            reference_position_[i] = p;
        }
    });
    // Rows i are independent: each thread builds the rows of one contiguous range of i, and the
    // ranges are concatenated in order, so the list is canonical for any thread count. One
    // thread writes the list in place (no buffer of its own, a third copy of the pairs).
    const auto n_rows = static_cast<std::int64_t>(n);
    const std::uint32_t n_mobile = static_cast<std::uint32_t>(disks.n_mobile);
    run_in_team(n, [&] {
        int tid = 0, n_threads = 1;
#ifdef GRAINDRAG_OPENMP
        tid = omp_get_thread_num();
        n_threads = omp_get_num_threads();
#endif
#pragma omp single
        thread_pairs_.resize(static_cast<std::size_t>(n_threads));
        const bool alone = n_threads == 1;
        auto& local = alone ? pairs : thread_pairs_[static_cast<std::size_t>(tid)].pairs;
        local.clear();
        std::vector<std::uint32_t> row;
        const std::int64_t begin = n_rows * tid / n_threads, end = n_rows * (tid + 1) / n_threads;
        // The stencil as ranges of the cell-ordered arrays: the three cells of a stencil row are
        // adjacent there unless the row wraps around the periodic seam. Consecutive disks of the
        // space-filling numbering often share a cell, and then its stencil.
        // Each range's periodic image: a cell across the seam in x (or in y, where periodic)
        // lies one box length from the disk's own, by range_shift. (Cells merged into a range
        // are adjacent in x without a seam between them: they share it.)
        std::uint32_t range_begin[9], range_end[9];
        Vec2 range_shift[9];
        std::size_t n_ranges = 0, n_candidates = 0;
        const auto set_stencil = [&](int cell) {
            const int cx = cell % ncx, cy = cell / ncx;
            n_ranges = 0;
            n_candidates = 0;
            for (int dy = -1; dy <= 1; ++dy) {
                int ny = cy + dy;
                double shift_y = 0.0;
                if (box.periodic_y) {
                    if (ny < 0) { ny += ncy; shift_y = -box.length_y; }
                    else if (ny >= ncy) { ny -= ncy; shift_y = box.length_y; }
                } else if (ny < 0 || ny >= ncy) {
                    continue;
                }
                std::size_t previous = cell_start.size();
                for (int dx = -1; dx <= 1; ++dx) {
                    int nx = cx + dx;
                    double shift_x = 0.0;
                    if (nx < 0) { nx += ncx; shift_x = -box.length_x; }
                    else if (nx >= ncx) { nx -= ncx; shift_x = box.length_x; }
                    const auto c = static_cast<std::size_t>(ny * ncx + nx);
                    if (c == previous + 1) {
                        range_end[n_ranges - 1] = cell_start[c + 1];
                    } else {
                        range_begin[n_ranges] = cell_start[c];
                        range_end[n_ranges] = cell_start[c + 1];
                        range_shift[n_ranges] = {shift_x, shift_y};
                        ++n_ranges;
                    }
                    previous = c;
                    n_candidates += cell_start[c + 1] - cell_start[c];
                }
            }
        };
        int stencil_cell = -1;
        for (auto i = static_cast<std::uint32_t>(begin); i < static_cast<std::uint32_t>(end); ++i) {
            if (i >= n_mobile) break;  // fixed grains come last and pair only with mobile ones (j > i)
            const Vec2 r_i = disks.position[i];
            const double r_i_radius = disks.radius[i];
            if (cell_of[i] != stencil_cell) {
                stencil_cell = cell_of[i];
                set_stencil(stencil_cell);
            }
            if (row.size() < n_candidates + 8) row.resize(n_candidates + 8);
            std::size_t m = 0;
            for (std::size_t a = 0; a < n_ranges; ++a)
                m = scan_cells(range_begin[a], range_end[a], i, r_i - range_shift[a], r_i_radius + skin,
                               cell_members.data(), cell_position.data(), cell_radius.data(),
                               row.data(), m);
            // Canonical order (see header). The j of a row are distinct (the stencil's cells
            // are), so each goes to its rank, the number of the row's j below it: branch-free
            // with AVX-512 for rows of up to 16 (an insertion sort's branches mispredicted, 13%
            // of a rebuild); an insertion sort for longer rows and other CPUs.
            const std::size_t first = local.size();
            // The list (one thread) and a thread's buffer keep the room of their last build;
            // both grow by a quarter at a time (resize alone would grow from the first row's
            // length: 1.5× the slack at N = 10⁴).
            if (first + m > local.capacity()) reserve_pair_room(local, first + m);
            local.resize(first + m);
            Pair* out = local.data() + first;
#if defined(__AVX512F__)
            if (m <= 16) {
                const auto live = static_cast<__mmask16>((1u << m) - 1u);
                const __m512i all = _mm512_mask_loadu_epi32(_mm512_set1_epi32(-1), live, row.data());
                for (std::size_t a = 0; a < m; ++a) {
                    const __mmask16 below =
                        _mm512_cmplt_epu32_mask(all, _mm512_set1_epi32(static_cast<int>(row[a])));
                    out[__builtin_popcount(below)] = {i, row[a]};
                }
                continue;
            }
#endif
            for (std::size_t a = 1; a < m; ++a)
                for (std::size_t b = a; b > 0 && row[b - 1] > row[b]; --b) std::swap(row[b - 1], row[b]);
            for (std::size_t a = 0; a < m; ++a) out[a] = {i, row[a]};
        }
    });
    // The per-pair data, in one pass over the list (it was two). One thread: its list is the
    // list. A team: the threads' rows concatenated in thread order, each thread copying its own
    // and then finding their data (the rows just copied are in its cache).
    const bool alone = thread_pairs_.size() == 1;
    std::vector<std::size_t> offset(thread_pairs_.size() + 1, 0);
    for (std::size_t t = 0; t < thread_pairs_.size(); ++t)
        offset[t + 1] = offset[t] + (alone ? pairs.size() : thread_pairs_[t].pairs.size());
    const std::size_t n_pairs = offset.back();
    for (auto* v : {&pair_spring, &pair_contact_distance}) {
        reserve_pair_room(*v, n_pairs);
        v->resize(n_pairs);
    }
    if (alone) {
        fill_pair_data(pairs.data(), n_pairs, disks.radius.data(), old, 0, pair_contact_distance.data(),
                       pair_spring.data());
        return;
    }
    reserve_pair_room(pairs, n_pairs);
    pairs.resize(n_pairs);
    const auto n_parts = static_cast<std::ptrdiff_t>(thread_pairs_.size());
    run_in_team(n, [&] {
#pragma omp for schedule(static)
        for (std::ptrdiff_t t = 0; t < n_parts; ++t) {
            const auto& local = thread_pairs_[static_cast<std::size_t>(t)].pairs;
            const std::size_t at = offset[static_cast<std::size_t>(t)];
            std::copy(local.begin(), local.end(), pairs.begin() + static_cast<std::ptrdiff_t>(at));
            if (local.empty()) continue;
            fill_pair_data(local.data(), local.size(), disks.radius.data(), old, old.first_not_below(local.front()),
                           pair_contact_distance.data() + at, pair_spring.data() + at);
        }
    });
}

void NeighborList::build_pairs_brute_force(const geometry::Box& box, const Disks& disks,
                                           double skin) {
    pairs.clear();
    const auto n = static_cast<std::uint32_t>(disks.size());
    for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j) {
            if (disks.is_fixed(i) && disks.is_fixed(j)) continue;
            const double reach = disks.radius[i] + disks.radius[j] + skin;
            if (norm2(box.minimum_image(disks.position[i], disks.position[j])) < reach * reach)
                pairs.push_back({i, j});
        }
}

bool NeighborList::stale(const geometry::Box& box, const Disks& disks,
                         const Intruder& intruder) const {
    if (!built_ || reference_position_.size() != disks.size()) return true;
    double max_d2 = 0.0;
    for (std::size_t i = 0; i < disks.n_mobile; ++i)
        max_d2 = std::max(max_d2, norm2(box.minimum_image_wrapped(disks.position[i], reference_position_[i])));
    return stale(max_d2, disks, intruder);
}

bool NeighborList::stale(double max_displacement2, const Disks& disks, const Intruder& intruder) const {
    if (!built_ || reference_position_.size() != disks.size()) return true;
    const double max_d = std::sqrt(max_displacement2);
    if (2.0 * max_d > skin_) return true;
    return intruder.present && max_d + norm(intruder.position - reference_intruder_) > skin_;
}

std::vector<SpringRecord> NeighborList::springs() const {
    std::vector<SpringRecord> out;
    for (std::size_t p = 0; p < pairs.size(); ++p)
        if (pair_spring[p] != 0.0) out.push_back({pairs[p].i, pairs[p].j, pair_spring[p]});
    for (std::size_t k = 0; k < intruder_candidates.size(); ++k)
        if (intruder_spring[k] != 0.0) out.push_back({intruder_candidates[k], intruder_key, intruder_spring[k]});
    return out;
}

void NeighborList::mark_springs_edited() { spring_generation = next_spring_generation(); }

void NeighborList::set_springs(const std::vector<SpringRecord>& unsorted) {
    auto records = unsorted;  // the merge needs key order; intruder records sort last (j = ~0)
    std::sort(records.begin(), records.end(), [](const SpringRecord& a, const SpringRecord& b) {
        return std::tuple(a.j == intruder_key, a.i, a.j) < std::tuple(b.j == intruder_key, b.i, b.j);
    });
    std::vector<Pair> keys;
    std::vector<double> values;
    std::vector<std::uint32_t> cand_keys;
    std::vector<double> cand_values;
    for (const auto& r : records) {
        if (r.j == intruder_key) {
            cand_keys.push_back(r.i);
            cand_values.push_back(r.spring);
        } else {
            keys.push_back({r.i, r.j});
            values.push_back(r.spring);
        }
    }
    merge_springs(keys, values, pairs, pair_spring, pair_less);
    merge_springs(cand_keys, cand_values, intruder_candidates, intruder_spring, index_less);
    spring_generation = next_spring_generation();
}

}  // namespace graindrag::engine
