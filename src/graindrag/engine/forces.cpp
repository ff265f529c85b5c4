// SPDX-License-Identifier: MIT
// Contact force passes over the neighbour list and the intruder candidates (engine layer).
#include "graindrag/engine/forces.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <limits>

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__FMA__)
// Screening, contact law and scatter input in AVX-512 kernels (screen_pairs, contact_kernel);
// the portable build runs the scalar contact law, which the compiler vectorises as it can.
// FMA too (every AVX-512 CPU has it): the kernels' |r_ij|² = fma(x, x, y²) must round as the
// scalar screening's distance2 does.
#define GRAINDRAG_AVX512_CONTACTS 1
#endif
#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif
// GCC 12 warns "may be used uninitialized" inside its own AVX-512 headers (the undefined
// pass-through operands of some intrinsics): a known false positive.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <fmt/format.h>

#include "graindrag/contact/contact_force.hpp"
#include "graindrag/core/error.hpp"
#include "graindrag/engine/team_balance.hpp"
#include "graindrag/geometry/disk_ellipse_contact.hpp"

namespace graindrag::engine {
namespace {

using contact::ContactKinematics;
using contact::PairCoefficients;

/// Order-independent (value, index) maximum, so the reported disk does not depend on threads.
struct MaxOverlap {
    double value = 0.0;
    std::int64_t index = -1;
    void offer(double v, std::int64_t i) {
        if (v > value || (v == value && i >= 0 && (index < 0 || i < index))) {
            value = v;
            index = i;
        }
    }
};

BlockRange block_range(const NeighborList& list, std::size_t n_mobile, std::size_t n_blocks,
                       std::size_t b) {
    BlockRange r;
    r.row_begin = force_block_first_row(n_mobile, n_blocks, b);
    r.row_end = force_block_first_row(n_mobile, n_blocks, b + 1);
    const auto first_row = [&](std::uint32_t row) {
        return static_cast<std::size_t>(
            std::partition_point(list.pairs.begin(), list.pairs.end(),
                                 [row](const Pair& p) { return p.i < row; }) -
            list.pairs.begin());
    };
    r.pair_begin = first_row(r.row_begin);
    r.pair_end = b + 1 == n_blocks ? list.pairs.size() : first_row(r.row_end);
    return r;
}

/// The contact law runs over whole groups of this many contacts, the last one padded with
/// harmless copies (pad_contacts): a fixed-length inner loop that the compiler turns into
/// vector code without a scalar remainder. With ~20 contacts per chunk, GCC's own remainder
/// loop ran about half of them one at a time.
constexpr std::size_t law_lanes = 16;

/// Contact law for the touching pairs [0, m) of one chunk: paper Eqs. (2)–(3). Lever arms end
/// at the middle of the overlap, a_i = r_i − δ/2, a_j = r_j − δ/2 (a_i + a_j = |r_ij|), so
/// Σ r×F + τ_i + τ_j = 0 exactly. With n = r_ij/|r_ij| (pointing to i) and t = ẑ × n:
/// v_t = v_ij·t − (a_i ω_i + a_j ω_j); τ_i = −a_i F_t, τ_j = −a_j F_t.
/// `ReducedMass`: LAMMPS damping η = γ m_eff (contact_params.hpp); otherwise one set of
/// coefficients for every pair and no division for the reduced mass. `UnitStiffness`: k_t = 1,
/// no division by it (contact_force). A plain function of restrict pointers without branches:
/// the compiler turns it into one vector loop.
#if !defined(GRAINDRAG_AVX512_CONTACTS)
template <bool ReducedMass, bool UnitStiffness>
void contact_law(std::size_t m, const contact::ContactParams& law, double dt,
                 const std::uint32_t* __restrict disk_i, const std::uint32_t* __restrict disk_j,
                 const double* __restrict dx, const double* __restrict dy,
                 const double* __restrict dist2, double* __restrict spring,
                 const double* __restrict dvx, const double* __restrict dvy,
                 const double* __restrict omega,
                 const double* __restrict radius, const double* __restrict inv_mass,
                 double* __restrict fx, double* __restrict fy, double* __restrict torque_i,
                 double* __restrict torque_j, double* __restrict overlap_out) {
    const PairCoefficients same_for_all = contact::pair_coefficients(law, 0.5);
    for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t i = disk_i[k], j = disk_j[k];
        const double dist = std::sqrt(dist2[k]);
        const double inv_dist = 1.0 / dist;
        const Vec2 n{dx[k] * inv_dist, dy[k] * inv_dist};
        const Vec2 t = perp(n);
        const double r_i = radius[i], r_j = radius[j];
        const double overlap = r_i + r_j - dist;
        const double a_i = r_i - 0.5 * overlap, a_j = r_j - 0.5 * overlap;
        const Vec2 v_ij{dvx[k], dvy[k]};
        const ContactKinematics kin{overlap, dot(v_ij, n),
                                    dot(v_ij, t) - (a_i * omega[i] + a_j * omega[j])};
        const PairCoefficients c =
            ReducedMass ? contact::pair_coefficients(
                              law, contact::reduced_mass_from_inverse(inv_mass[i], inv_mass[j]))
                        : same_for_all;
        const auto f = contact::contact_force<UnitStiffness>(c, kin, spring[k], dt);
        spring[k] = f.spring;
        fx[k] = f.normal * n.x + f.tangential * t.x;
        fy[k] = f.normal * n.y + f.tangential * t.y;
        torque_i[k] = -a_i * f.tangential;
        torque_j[k] = -a_j * f.tangential;
        overlap_out[k] = overlap;
    }
}
#endif

#if defined(__AVX512F__) && defined(__AVX512VL__)
/// Eight differences of (x, y) records, xy[a(k)] − xy[b(k)] for k = 0…7, as an x vector and a
/// y vector: sixteen 128-bit loads and a transposition. On this machine an AVX-512 gather costs
/// more than the loads it replaces; the arithmetic is the scalar x_a − x_b, bit for bit.
template <class IndexA, class IndexB>
inline void xy_differences8(const double* xy, IndexA a, IndexB b, __m512d& dx, __m512d& dy) {
    const auto diff = [&](std::size_t k) {
        return _mm_sub_pd(_mm_loadu_pd(xy + 2 * std::size_t{a(k)}), _mm_loadu_pd(xy + 2 * std::size_t{b(k)}));
    };
    const __m256d d01 = _mm256_insertf128_pd(_mm256_castpd128_pd256(diff(0)), diff(1), 1);
    const __m256d d23 = _mm256_insertf128_pd(_mm256_castpd128_pd256(diff(2)), diff(3), 1);
    const __m256d d45 = _mm256_insertf128_pd(_mm256_castpd128_pd256(diff(4)), diff(5), 1);
    const __m256d d67 = _mm256_insertf128_pd(_mm256_castpd128_pd256(diff(6)), diff(7), 1);
    const __m512d lo = _mm512_insertf64x4(_mm512_castpd256_pd512(d01), d23, 1);
    const __m512d hi = _mm512_insertf64x4(_mm512_castpd256_pd512(d45), d67, 1);
    dx = _mm512_permutex2var_pd(lo, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), hi);
    dy = _mm512_permutex2var_pd(lo, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), hi);
}

/// base[index(k)] for k = 0…7 from eight scalar loads (pairs of them into a 128-bit lane, then
/// three inserts): the same values as an AVX-512 gather, which costs more on this CPU (the
/// contact kernel's four gathers of r and ω were a quarter of its samples, session 12).
template <class Index>
inline __m512d load8(const double* base, Index index) {
    const auto two = [&](std::size_t k) {
        return _mm_loadh_pd(_mm_load_sd(base + index(k)), base + index(k + 1));
    };
    const __m256d lo = _mm256_insertf128_pd(_mm256_castpd128_pd256(two(0)), two(2), 1);
    const __m256d hi = _mm256_insertf128_pd(_mm256_castpd128_pd256(two(4)), two(6), 1);
    return _mm512_insertf64x4(_mm512_castpd256_pd512(lo), hi, 1);
}

/// The same for 64-bit (i, j) records, loaded as integers (no double access to a Pair).
template <class Index>
inline __m512i load8(const Pair* base, Index index) {
    static_assert(sizeof(Pair) == 8);
    const auto two = [&](std::size_t k) {
        const __m128i lo = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(base + index(k)));
        return _mm_unpacklo_epi64(lo, _mm_loadl_epi64(reinterpret_cast<const __m128i*>(base + index(k + 1))));
    };
    const __m256i lo = _mm256_inserti128_si256(_mm256_castsi128_si256(two(0)), two(2), 1);
    const __m256i hi = _mm256_inserti128_si256(_mm256_castsi128_si256(two(4)), two(6), 1);
    return _mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1);
}

/// r_ij = r_i − r_j for eight pairs (xy_differences8), to the minimum image by masked adds,
/// and |r_ij|² = fma(x, x, y²): the arithmetic of the scalar screening, bit for bit, shared by
/// the screening and the contact kernel so that both find the same numbers.
class Separation8 {
public:
    explicit Separation8(const geometry::Box& box)
        : lx_(_mm512_set1_pd(box.length_x)), ly_(_mm512_set1_pd(box.length_y)),
          hx_(_mm512_set1_pd(0.5 * box.length_x)), hy_(_mm512_set1_pd(0.5 * box.length_y)),
          mhx_(_mm512_set1_pd(-0.5 * box.length_x)), mhy_(_mm512_set1_pd(-0.5 * box.length_y)),
          periodic_y_(box.periodic_y) {}
    template <class IndexI, class IndexJ>
    void operator()(const double* xy, IndexI i, IndexJ j, __m512d& dx, __m512d& dy,
                    __m512d& d2) const {
        xy_differences8(xy, i, j, dx, dy);
        dx = _mm512_mask_sub_pd(dx, _mm512_cmp_pd_mask(dx, hx_, _CMP_GT_OQ), dx, lx_);
        dx = _mm512_mask_add_pd(dx, _mm512_cmp_pd_mask(dx, mhx_, _CMP_LT_OQ), dx, lx_);
        if (periodic_y_) {
            dy = _mm512_mask_sub_pd(dy, _mm512_cmp_pd_mask(dy, hy_, _CMP_GT_OQ), dy, ly_);
            dy = _mm512_mask_add_pd(dy, _mm512_cmp_pd_mask(dy, mhy_, _CMP_LT_OQ), dy, ly_);
        }
        d2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));
    }

private:
    __m512d lx_, ly_, hx_, hy_, mhx_, mhy_;
    bool periodic_y_;
};

#endif

#if !defined(GRAINDRAG_AVX512_CONTACTS)
/// v_i − v_j for the m contacts of a chunk, into contiguous arrays for the contact law.
void relative_velocities(std::size_t m, const std::uint32_t* __restrict disk_i,
                         const std::uint32_t* __restrict disk_j, const Vec2* __restrict velocity,
                         double* __restrict dvx, double* __restrict dvy) {
    for (std::size_t k = 0; k < m; ++k) {
        dvx[k] = velocity[disk_i[k]].x - velocity[disk_j[k]].x;
        dvy[k] = velocity[disk_i[k]].y - velocity[disk_j[k]].y;
    }
}
#endif

/// |r_ij|² rounded the same way in the vector and the scalar screening: which pairs each of them
/// handles depends on where the chunks start, i.e. on the list, and a restart must not see the
/// difference. With FMA hardware both use fma(x, x, y²); without it (the portable build) there
/// is only the scalar loop.
inline double distance2(Vec2 r) {
#if defined(__FMA__)
    return std::fma(r.x, r.x, r.y * r.y);
#else
    return r.x * r.x + r.y * r.y;
#endif
}

/// Screen the candidate pairs [c0, c1): find the touching ones (branch-free) and write the
/// offsets q = p − c0 of those into `touching`. Returns the number of touching pairs. Two ways to hand the contact law its data, the same numbers bit
/// for bit, chosen per block by how many of its pairs touched at the last evaluation:
///  - `Compact` = true (dense contacts, e.g. the paper's bed at rest, ~45% of pairs): the
///    disks, r_ij, |r_ij|² and spring of each touching pair are compress-stored into the
///    contiguous contact arrays here, eight pairs at a time, and the springs of the open
///    pairs are cleared (a load and a store per pair, cheaper here than disk_block's list);
///  - `Compact` = false (sparse contacts, e.g. a cooling gas, ~7%): only q is compress-stored,
///    and gather_contacts recomputes r_ij and |r_ij|² and copies the rest for the touching pairs
///    alone. Seven compress-stores per eight pairs cost more than that (1.1× the whole step
///    there with the memory form of the compress; 1.036× in registers, session 6), and so did
///    three plain stores per pair of r_ij and |r_ij|² (1.03×). The springs are left alone:
///    disk_block clears those of the contacts that opened.
/// With AVX-512: eight pairs per iteration without gathers, each "compress-store" a compress in
/// registers and a full-width store (the arrays have law_lanes of slack; the memory form of
/// vpcompress was the slowest instruction of the loop on this CPU); |r_ij|² is not stored
/// there, since the contact kernel recomputes it from r_ij with the same fma, and the pair is
/// compressed whole (one compress instead of two and a permute; session 12). The scalar loop
/// remains for the tail and for other CPUs.
template <bool Compact>
std::size_t screen_pairs(std::size_t c0, std::size_t c1, const geometry::Box box,
                         const Pair* __restrict pairs, const Vec2* __restrict position,
                         const double* __restrict contact_distance, double* __restrict spring_of,
                         ContactChunk& out) {
    std::uint32_t* __restrict touching = out.touching.data();
    [[maybe_unused]] std::uint32_t* __restrict disk_i = out.disk_i.data();  // portable build
    [[maybe_unused]] std::uint32_t* __restrict disk_j = out.disk_j.data();
    [[maybe_unused]] double* __restrict dist2_out = out.contact_dist2.data();
    [[maybe_unused]] Pair* __restrict pair_out = out.contact_pair.data();    // AVX-512
    double* __restrict dx_out = out.contact_dx.data();
    double* __restrict dy_out = out.contact_dy.data();
    double* __restrict spring = out.spring.data();
    std::size_t m = 0;
    std::size_t p = c0;
#if defined(GRAINDRAG_AVX512_CONTACTS)
    {
        // Eight pairs at a time: r_i − r_j from plain loads (xy_differences8), r_i + r_j from
        // the list, the minimum image by masked adds, and a compress-store of the touching
        // offsets; bit for bit the arithmetic of the scalar loop.
        static_assert(sizeof(Pair) == 8 && sizeof(Vec2) == 16);
        const double* xy = &position[0].x;
        const Separation8 separation(box);
        const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        for (; p + 8 <= c1; p += 8) {
            __m512d dx, dy, d2;
            separation(xy, [&](std::size_t k) { return pairs[p + k].i; },
                       [&](std::size_t k) { return pairs[p + k].j; }, dx, dy, d2);
            const __m512d sum_r = _mm512_loadu_pd(contact_distance + p);
            const __mmask8 touch = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(sum_r, sum_r), _CMP_LT_OQ);
            const std::size_t q = p - c0;
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(touching + m),
                                _mm256_maskz_compress_epi32(
                                    touch, _mm256_add_epi32(lane, _mm256_set1_epi32(static_cast<int>(q)))));
            if constexpr (Compact) {
                // The touching pairs (i, j) as 64-bit records: one compress, not one per index.
                _mm512_storeu_si512(reinterpret_cast<void*>(pair_out + m),
                                    _mm512_maskz_compress_epi64(touch, _mm512_loadu_si512(reinterpret_cast<const void*>(pairs + p))));
                _mm512_storeu_pd(dx_out + m, _mm512_maskz_compress_pd(touch, dx));
                _mm512_storeu_pd(dy_out + m, _mm512_maskz_compress_pd(touch, dy));
                const __m512d xi = _mm512_loadu_pd(spring_of + p);
                _mm512_storeu_pd(spring_of + p, _mm512_maskz_mov_pd(touch, xi));
                _mm512_storeu_pd(spring + m, _mm512_maskz_compress_pd(touch, xi));
            }
            m += static_cast<std::size_t>(__builtin_popcount(touch));
        }
    }
#elif defined(__AVX2__) && defined(__FMA__)
    if constexpr (!Compact) {
        // The sparse screening on CPUs with AVX2 and no AVX-512, four pairs at a time: r_i − r_j
        // from plain loads, the minimum image as Box::minimum_image_wrapped's arithmetic
        // (r − L·(gt − lt)), |r|² = fma(x, x, y²) as distance2, and the touching offsets
        // compacted through a table of lane indices per 4-bit mask (AVX2 has no compress).
        static constexpr auto lanes_of = [] {
            std::array<std::array<std::uint32_t, 4>, 16> table{};
            for (unsigned mask = 0; mask < 16; ++mask) {
                unsigned n = 0;
                for (unsigned lane = 0; lane < 4; ++lane)
                    if ((mask >> lane) & 1u) table[mask][n++] = lane;
            }
            return table;
        }();
        const double* xy = &position[0].x;
        const double inf = std::numeric_limits<double>::infinity();
        const __m256d lx = _mm256_set1_pd(box.length_x), hx = _mm256_set1_pd(0.5 * box.length_x);
        const __m256d ly = _mm256_set1_pd(box.length_y);
        const __m256d hy = _mm256_set1_pd(box.periodic_y ? 0.5 * box.length_y : inf);
        const __m256d zero = _mm256_setzero_pd();
        const auto image = [&](__m256d r, __m256d length, __m256d half) {  // r − L·(gt − lt)
            const __m256d gt = _mm256_cmp_pd(r, half, _CMP_GT_OQ);
            const __m256d lt = _mm256_cmp_pd(r, _mm256_sub_pd(zero, half), _CMP_LT_OQ);
            return _mm256_sub_pd(r, _mm256_or_pd(_mm256_and_pd(gt, length),
                                                  _mm256_and_pd(lt, _mm256_sub_pd(zero, length))));
        };
        const auto diff = [&](std::size_t k) {
            const Pair pr = pairs[k];
            return _mm_sub_pd(_mm_loadu_pd(xy + 2 * std::size_t{pr.i}), _mm_loadu_pd(xy + 2 * std::size_t{pr.j}));
        };
        for (; p + 4 <= c1; p += 4) {
            const __m256d d01 = _mm256_insertf128_pd(_mm256_castpd128_pd256(diff(p)), diff(p + 1), 1);
            const __m256d d23 = _mm256_insertf128_pd(_mm256_castpd128_pd256(diff(p + 2)), diff(p + 3), 1);
            // (x0, x2, x1, x3) → (x0, x1, x2, x3), and the same for y
            const __m256d dx = image(_mm256_permute4x64_pd(_mm256_unpacklo_pd(d01, d23), 0b11011000), lx, hx);
            const __m256d dy = image(_mm256_permute4x64_pd(_mm256_unpackhi_pd(d01, d23), 0b11011000), ly, hy);
            const __m256d d2 = _mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy));
            const __m256d sum_r = _mm256_loadu_pd(contact_distance + p);
            const int touch = _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(sum_r, sum_r), _CMP_LT_OQ));
            const __m128i offsets = _mm_add_epi32(
                _mm_loadu_si128(reinterpret_cast<const __m128i*>(lanes_of[static_cast<unsigned>(touch)].data())),
                _mm_set1_epi32(static_cast<int>(p - c0)));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(touching + m), offsets);
            m += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(touch)));
        }
    }
#endif
    for (; p < c1; ++p) {
        const Pair pr = pairs[p];
        const Vec2 r_ij = box.minimum_image_wrapped(position[pr.i], position[pr.j]);
        const double sum_r = contact_distance[p];
        const double d2 = distance2(r_ij);
        const bool touch = d2 < sum_r * sum_r;
        const std::size_t q = p - c0;
        if constexpr (Compact) {
#if defined(GRAINDRAG_AVX512_CONTACTS)
            pair_out[m] = pr;  // (contact_kernel recomputes |r_ij|²)
#else
            disk_i[m] = pr.i;
            disk_j[m] = pr.j;
            dist2_out[m] = d2;
#endif
            dx_out[m] = r_ij.x;
            dy_out[m] = r_ij.y;
            const double xi = spring_of[p];
            spring[m] = xi;
            // Keep or clear the spring with a bit mask: GCC compiles `touch ? xi : 0.0` into a
            // conditional store whose branch mispredicts on every third pair or so.
            const std::uint64_t keep = std::uint64_t{0} - static_cast<std::uint64_t>(touch);
            spring_of[p] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(xi) & keep);
        }
        touching[m] = static_cast<std::uint32_t>(q);
        m += touch ? 1 : 0;
    }
    return m;
}

#if !defined(GRAINDRAG_AVX512_CONTACTS)
/// Copy what the contact law needs of the m touching pairs of the chunk starting at pair c0
/// into contiguous arrays: disks, r_ij and |r_ij|² (recomputed with the screening's
/// arithmetic), spring. One scalar pass over the contacts only; after screen_pairs<false>
/// (whose springs disk_block clears where a contact opened).
void gather_contacts(std::size_t m, std::size_t c0, const geometry::Box box,
                     const Pair* __restrict pairs, const Vec2* __restrict position,
                     const double* __restrict spring_of, ContactChunk& work) {
    const std::uint32_t* __restrict touching = work.touching.data();
    std::uint32_t* __restrict disk_i = work.disk_i.data();
    std::uint32_t* __restrict disk_j = work.disk_j.data();
    double* __restrict dx = work.contact_dx.data();
    double* __restrict dy = work.contact_dy.data();
    double* __restrict dist2 = work.contact_dist2.data();
    double* __restrict spring = work.spring.data();
    for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t q = touching[k];
        const Pair pr = pairs[c0 + q];
        disk_i[k] = pr.i;
        disk_j[k] = pr.j;
        const Vec2 r_ij = box.minimum_image_wrapped(position[pr.i], position[pr.j]);
        dx[k] = r_ij.x;
        dy[k] = r_ij.y;
        dist2[k] = distance2(r_ij);  // as screen_pairs found it, bit for bit
        spring[k] = spring_of[c0 + q];
    }
}
#endif

#if defined(GRAINDRAG_AVX512_CONTACTS)
/// The contact law of paper Eqs. (2)–(3) for the m touching pairs of one chunk, eight at a
/// time in registers: r_ij, |r_ij|², v_i − v_j, ω, r and 1/m of both disks, the law, and its
/// results (F on i, the torques, the overlap, the new spring) stored for the scatter. One
/// kernel instead of a gather pass, a relative-velocity pass and the contact law's loop, which
/// wrote and re-read seven per-contact arrays and kept its pointers on the stack.
///  - `Compact` = true: screen_pairs<true> has stored the pair, r_ij and spring of each
///    contact; read them, and recompute |r_ij|² from r_ij with the screening's fma;
///  - `Compact` = false: only the offsets q; a first pass gathers the pairs and stores their
///    disks (for the main loop and the scatter), the main loop gathers the springs and
///    recomputes r_ij and |r_ij|² with the screening's arithmetic (so both give the same bits).
/// The arithmetic is contact_law's, in a fixed order of its own (each rounding written out,
/// FMAs where marked); the tail runs in the same vector code under a mask, so every contact
/// rounds the same way wherever it falls in a chunk.
template <bool ReducedMass, bool Compact>
void contact_kernel(std::size_t m, std::size_t c0, const geometry::Box box,
                    const Pair* __restrict pairs, const Disks& d,
                    const double* __restrict spring_of, const contact::ContactParams& law,
                    double dt, ContactChunk& work) {
    // The last group's lanes past m read the disks of pair c0, the chunk's first: set here,
    // long before they are read, since a load right after a store to the same place waits for
    // it. (Disks this block's forces read anyway: in a wavefront on a team another thread may be
    // kicking disk 0 at that moment, which padding with disk 0 raced with; ThreadSanitizer.)
    for (std::size_t l = m; m > 0 && l < m + 8; ++l) {
        if constexpr (Compact) {
            work.contact_pair[l] = pairs[c0];
        } else {
            work.touching[l] = 0;
        }
    }
    Pair* __restrict contact_pair = work.contact_pair.data();
    const std::uint32_t* __restrict touching = work.touching.data();
    const double* __restrict dx_in = work.contact_dx.data();
    const double* __restrict dy_in = work.contact_dy.data();
    double* __restrict spring = work.spring.data();
    double* __restrict contact_load = work.contact_load.data();
    // Four vectors of eight contacts (F_x, F_y, τ_i, τ_j) into eight records: (F_x, F_y) and
    // (τ_i, τ_j) interleaved for contacts 0–3 or 4–7 (pairs_*), then the two interleavings
    // merged into two records per zmm (records_*).
    const __m512i pairs_first = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11);
    const __m512i pairs_second = _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15);
    const __m512i records_first = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11);
    const __m512i records_second = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
    const double* xy = &d.position[0].x;
    const double* v = &d.velocity[0].x;
    const double* __restrict omega = d.angular_velocity.data();
    const double* __restrict radius = d.radius.data();
    const double* __restrict inv_mass = d.inv_mass.data();

    if constexpr (!Compact) {
        // The disks of the touching pairs first, in a pass of their own: the main loop then
        // reads them as the compact path does, from memory written long before, instead of
        // through the chain touching → pair → disk (three dependent loads per lane, twice).
        for (std::size_t k = 0; k < m; k += 8) {
            _mm512_storeu_si512(reinterpret_cast<void*>(contact_pair + k),  // also for the scatter
                                load8(pairs + c0, [&](std::size_t s) { return touching[k + s]; }));
        }
    }
    const PairCoefficients same_for_all = contact::pair_coefficients(law, 0.5);
    const __m512d k_n = _mm512_set1_pd(law.k_n), k_t = _mm512_set1_pd(law.k_t);
    const __m512d mu = _mm512_set1_pd(law.mu), step = _mm512_set1_pd(dt);
    const __m512d eta_n_base = _mm512_set1_pd(ReducedMass ? law.eta_n : same_for_all.eta_n);
    const __m512d eta_t_base = _mm512_set1_pd(ReducedMass ? law.eta_t : same_for_all.eta_t);
    const __m512d one = _mm512_set1_pd(1.0), two = _mm512_set1_pd(2.0), half = _mm512_set1_pd(0.5);
    const __m512d zero = _mm512_setzero_pd(), sign = _mm512_set1_pd(-0.0);
    const bool slides_back = law.k_t > 0.0;  // else a sliding spring is 0 (contact_force)
    // x/k_t is x itself where k_t = 1 (the paper's units, k_t = k_n = 1): the division, one of
    // the kernel's slowest instructions, is then skipped (a branch that never changes).
    const bool unit_k_t = law.k_t == 1.0;
    const Separation8 separation(box);
    // The chunk's largest overlap and its first contact, per lane (a strict > keeps the first
    // of equal values, as the scalar running max does; overlaps ≤ 0 never count).
    __m512d best_overlap = zero;
    __m512i best_contact = _mm512_set1_epi64(-1);
    const __m512i lane = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7);

    for (std::size_t k = 0; k < m; k += 8) {
        const __mmask8 live = m - k >= 8 ? __mmask8{0xff} : static_cast<__mmask8>((1u << (m - k)) - 1u);
        const auto of_i = [&](std::size_t s) { return contact_pair[k + s].i; };
        const auto of_j = [&](std::size_t s) { return contact_pair[k + s].j; };
        __m512d dx, dy, d2, old_spring;
        if constexpr (Compact) {
            dx = _mm512_maskz_loadu_pd(live, dx_in + k);
            dy = _mm512_maskz_loadu_pd(live, dy_in + k);
            d2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));  // as Separation8: no need to store it
            old_spring = _mm512_maskz_loadu_pd(live, spring + k);
        } else {
            // (the lanes past m read pair c0's spring, then cleared as a masked gather would)
            old_spring = _mm512_maskz_mov_pd(
                live, load8(spring_of + c0, [&](std::size_t s) { return touching[k + s]; }));
            // r_ij and |r_ij|² exactly as screen_pairs computed them.
            separation(xy, of_i, of_j, dx, dy, d2);
        }
        // Lanes past m: a harmless contact (unit distance) so that no lane divides by zero.
        dx = _mm512_mask_blend_pd(live, one, dx);
        d2 = _mm512_mask_blend_pd(live, one, d2);
        __m512d dvx, dvy;
        xy_differences8(v, of_i, of_j, dvx, dvy);
        const __m512d r_i = load8(radius, of_i), r_j = load8(radius, of_j);
        const __m512d omega_i = load8(omega, of_i), omega_j = load8(omega, of_j);
        __m512d eta_n = eta_n_base, eta_t = eta_t_base;
        if constexpr (ReducedMass) {  // η = η_base m_r/(1/2), m_r = 1/(1/m_i + 1/m_j)
            const __m512d reduced_mass =
                _mm512_div_pd(one, _mm512_add_pd(load8(inv_mass, of_i), load8(inv_mass, of_j)));
            const __m512d scale = _mm512_mul_pd(reduced_mass, two);
            eta_n = _mm512_mul_pd(eta_n_base, scale);
            eta_t = _mm512_mul_pd(eta_t_base, scale);
        }
        // Geometry: n = r_ij/|r_ij| (towards i), t = ẑ × n = (−n_y, n_x), δ = r_i + r_j − |r_ij|,
        // lever arms to the middle of the overlap a = r − δ/2.
        const __m512d dist = _mm512_sqrt_pd(d2);
        const __m512d inv_dist = _mm512_div_pd(one, dist);
        const __m512d nx = _mm512_mul_pd(dx, inv_dist), ny = _mm512_mul_pd(dy, inv_dist);
        const __m512d overlap = _mm512_sub_pd(_mm512_add_pd(r_i, r_j), dist);
        const __m512d a_i = _mm512_fnmadd_pd(half, overlap, r_i);  // r_i − δ/2
        const __m512d a_j = _mm512_fnmadd_pd(half, overlap, r_j);
        // Kinematics: v_n = v_ij·n, v_t = v_ij·t − (a_i ω_i + a_j ω_j).
        const __m512d v_n = _mm512_fmadd_pd(dvx, nx, _mm512_mul_pd(dvy, ny));
        const __m512d v_t = _mm512_sub_pd(_mm512_fmsub_pd(dvy, nx, _mm512_mul_pd(dvx, ny)),
                                          _mm512_fmadd_pd(a_i, omega_i, _mm512_mul_pd(a_j, omega_j)));
        // contact_force: F_n = k_n δ − η_n v_n; ξ' = ξ + v_t dt; trial −k_t ξ' − η_t v_t, capped
        // at μ max(F_n, 0), the spring then reset to −(F_t + η_t v_t)/k_t.
        const __m512d normal = _mm512_fmsub_pd(k_n, overlap, _mm512_mul_pd(eta_n, v_n));
        const __m512d stretched = _mm512_fmadd_pd(v_t, step, old_spring);
        const __m512d damping_t = _mm512_mul_pd(eta_t, v_t);
        const __m512d trial = _mm512_xor_pd(_mm512_fmadd_pd(k_t, stretched, damping_t), sign);
        const __m512d cap = _mm512_mul_pd(mu, _mm512_max_pd(normal, zero));
        const __mmask8 sliding =
            _mm512_cmp_pd_mask(_mm512_andnot_pd(sign, trial), cap, _CMP_GT_OQ);
        const __m512d tangential =
            _mm512_mask_blend_pd(sliding, trial, _mm512_or_pd(cap, _mm512_and_pd(trial, sign)));
        const __m512d slid_back = _mm512_xor_pd(_mm512_add_pd(tangential, damping_t), sign);
        const __m512d slid_spring =
            unit_k_t ? slid_back : slides_back ? _mm512_div_pd(slid_back, k_t) : zero;
        _mm512_storeu_pd(spring + k, _mm512_mask_blend_pd(sliding, stretched, slid_spring));
        // F = F_n n + F_t t on i; τ_i = −a_i F_t, τ_j = −a_j F_t; stored per contact as the
        // record (F_x, F_y, τ_i, τ_j), for the scatter's one 256-bit load per contact.
        const __m512d f_x = _mm512_fmsub_pd(normal, nx, _mm512_mul_pd(tangential, ny));
        const __m512d f_y = _mm512_fmadd_pd(normal, ny, _mm512_mul_pd(tangential, nx));
        const __m512d t_i = _mm512_xor_pd(_mm512_mul_pd(a_i, tangential), sign);
        const __m512d t_j = _mm512_xor_pd(_mm512_mul_pd(a_j, tangential), sign);
        const __m512d f03 = _mm512_permutex2var_pd(f_x, pairs_first, f_y);   // (F_x, F_y) of 0–3
        const __m512d f47 = _mm512_permutex2var_pd(f_x, pairs_second, f_y);
        const __m512d t03 = _mm512_permutex2var_pd(t_i, pairs_first, t_j);   // (τ_i, τ_j) of 0–3
        const __m512d t47 = _mm512_permutex2var_pd(t_i, pairs_second, t_j);
        double* out = contact_load + 4 * k;
        _mm512_storeu_pd(out, _mm512_permutex2var_pd(f03, records_first, t03));
        _mm512_storeu_pd(out + 8, _mm512_permutex2var_pd(f03, records_second, t03));
        _mm512_storeu_pd(out + 16, _mm512_permutex2var_pd(f47, records_first, t47));
        _mm512_storeu_pd(out + 24, _mm512_permutex2var_pd(f47, records_second, t47));
        const __mmask8 larger = _mm512_mask_cmp_pd_mask(live, overlap, best_overlap, _CMP_GT_OQ);
        best_overlap = _mm512_mask_mov_pd(best_overlap, larger, overlap);
        best_contact = _mm512_mask_mov_epi64(
            best_contact, larger, _mm512_add_epi64(lane, _mm512_set1_epi64(static_cast<long long>(k))));
    }
    // The largest over the lanes, and of the lanes holding it the first contact (once per chunk).
    alignas(64) double lane_overlap[8];
    alignas(64) std::int64_t lane_contact[8];
    _mm512_store_pd(lane_overlap, best_overlap);
    _mm512_store_si512(lane_contact, best_contact);
    work.max_overlap = 0.0;
    work.max_overlap_contact = -1;
    for (int l = 0; l < 8; ++l)
        if (lane_overlap[l] > work.max_overlap ||
            (lane_overlap[l] == work.max_overlap && lane_contact[l] >= 0 && lane_contact[l] < work.max_overlap_contact)) {
            work.max_overlap = lane_overlap[l];
            work.max_overlap_contact = lane_contact[l];
        }
}
#endif

#if !defined(GRAINDRAG_AVX512_CONTACTS)
/// Fill the contacts [m, m rounded up to law_lanes) with a harmless one (the first contact's
/// disk i against itself at unit distance, no spring): the contact law computes them with the
/// real ones, and the scatter, which stops at m, ignores them. (A disk of this block, which its
/// forces read anyway: padding with disk 0 raced with another thread's kick of disk 0 in a
/// wavefront on a team; ThreadSanitizer.)
std::size_t pad_contacts(std::size_t m, ContactChunk& work) {
    const std::size_t end = (m + law_lanes - 1) / law_lanes * law_lanes;
    const std::uint32_t own = m > 0 ? work.disk_i[0] : 0;  // (m = 0: nothing to pad)
    for (std::size_t k = m; k < end; ++k) {
        work.disk_i[k] = own;
        work.disk_j[k] = own;
        work.contact_dx[k] = 1.0;
        work.contact_dy[k] = 0.0;
        work.contact_dist2[k] = 1.0;
        work.spring[k] = 0.0;
    }
    return end;
}
#endif

/// Scatter the m contacts of a chunk in contact order (rows ascending): F to disk i, −F to
/// disk j when j < row_end, else onto the block's spill list; the new springs back into the
/// list; the block's largest overlap. Disk i gets its row's forces by plain read-modify-write:
/// a register accumulator per row needs a branch on "new row" that mispredicts, rows holding
/// about one contact each. With AVX-512 each disk's (F, T) is one 256-bit read-modify-write of
/// its Load (the fourth lane adds +0 and stays 0), the same additions as the scalar ones.
/// Restrict pointers so that the chunk arrays' addresses stay in registers across the stores
/// to the loads.
void scatter_contacts(std::size_t m, std::uint32_t row_end, double* __restrict chunk_springs,
                      Load* __restrict load, ContactChunk& work, ForceBlock& blk) {
    const std::uint32_t* __restrict touching = work.touching.data();
    const double* __restrict spring = work.spring.data();
#if defined(GRAINDRAG_AVX512_CONTACTS)
    const Pair* __restrict contact_pair = work.contact_pair.data();
    const double* __restrict contact_load = work.contact_load.data();  // (F_x, F_y, τ_i, τ_j)
    const __m256d negate_force = _mm256_setr_pd(-0.0, -0.0, 0.0, 0.0);
    const __m256d first_three = _mm256_castsi256_pd(_mm256_setr_epi64x(-1, -1, -1, 0));
#else
    const std::uint32_t* __restrict disk_i = work.disk_i.data();
    const std::uint32_t* __restrict disk_j = work.disk_j.data();
    const double* __restrict fx = work.fx.data();
    const double* __restrict fy = work.fy.data();
    const double* __restrict torque_i = work.torque_i.data();
    const double* __restrict torque_j = work.torque_j.data();
    const double* __restrict overlap = work.overlap.data();
#endif
    // Spills go to a chunk-sized buffer first: a push_back in the loop is a call, around which
    // GCC kept every pointer above on the stack and reloaded it per contact.
    SpilledForce* __restrict spill = work.chunk_spills.data();
    std::size_t n_spilled = 0;
    double max_overlap = blk.max_overlap;
    std::int64_t max_overlap_disk = blk.max_overlap_disk;
    for (std::size_t k = 0; k < m; ++k) {
#if defined(GRAINDRAG_AVX512_CONTACTS)
        const std::uint32_t i = contact_pair[k].i, j = contact_pair[k].j;
#else
        const std::uint32_t i = disk_i[k], j = disk_j[k];
#endif
        chunk_springs[touching[k]] = spring[k];
#if defined(GRAINDRAG_AVX512_CONTACTS)
        // (F_x, F_y, τ_i, 0) and (−F_x, −F_y, τ_j, 0): x − F is x + (−F), bit for bit. The
        // fourth lane is cleared in registers, not by a masked add: the compiler makes that a
        // masked store, which a later load of the same disk cannot take its data from (on
        // this CPU), and the scatter ran 1.6× slower.
        const __m256d contact = _mm256_loadu_pd(contact_load + 4 * k);
        const __m256d on_i = _mm256_and_pd(contact, first_three);
        const __m256d on_j =
            _mm256_and_pd(_mm256_xor_pd(_mm256_permute_pd(contact, 0b1110), negate_force), first_three);
        double* at_i = &load[i].force.x;
        _mm256_store_pd(at_i, _mm256_add_pd(_mm256_load_pd(at_i), on_i));
        if (j < row_end) {
            double* at_j = &load[j].force.x;
            _mm256_store_pd(at_j, _mm256_add_pd(_mm256_load_pd(at_j), on_j));
        } else {  // another block's disk, or a wall grain: (F_x, F_y, T) and then the disk
            static_assert(sizeof(SpilledForce) == 32 && offsetof(SpilledForce, force_x) == 0);
            _mm256_storeu_pd(&spill[n_spilled].force_x, on_j);  // its fourth lane is `disk`'s
            spill[n_spilled++].disk = j;
        }
#else
        load[i].force.x += fx[k];
        load[i].force.y += fy[k];
        load[i].torque += torque_i[k];
        if (j < row_end) {
            load[j].force.x -= fx[k];
            load[j].force.y -= fy[k];
            load[j].torque += torque_j[k];
        } else {  // another block's disk, or a wall grain
            spill[n_spilled++] = {-fx[k], -fy[k], torque_j[k], j};
        }
        if (overlap[k] > max_overlap) {  // rows ascend: the first maximum has the least i
            max_overlap = overlap[k];
            max_overlap_disk = i;
        }
#endif
    }
#if defined(GRAINDRAG_AVX512_CONTACTS)
    if (work.max_overlap > max_overlap) {  // contact_kernel's chunk maximum, the same choice
        max_overlap = work.max_overlap;
        max_overlap_disk = contact_pair[work.max_overlap_contact].i;
    }
#endif
    blk.spilled.insert(blk.spilled.end(), spill, spill + n_spilled);
    blk.max_overlap = max_overlap;
    blk.max_overlap_disk = max_overlap_disk;
}

/// Disk–disk contacts of one block, chunk by chunk: screen the pairs (branch-free compaction
/// of the touching ones), the contact law over the touching ones (a vector loop), the springs
/// of the contacts that opened forgotten, then add F to disk i and −F to disk j, or to the
/// spill list when j lies beyond the block. `find_spring_pairs`: the list was rebuilt or its
/// springs set since the last evaluation, so the pairs that may hold a spring are found anew.
template <bool ReducedMass>
void disk_block(const contact::ContactParams& law, double dt, const geometry::Box& box,
                Disks& d, NeighborList& list, const BlockRange& range, bool find_spring_pairs,
                ForceBlock& blk, ContactChunk& work, BlockPrefetch prefetch = BlockPrefetch::by_bed_size) {
    constexpr std::size_t chunk = ContactChunk::chunk;
    // Compact in the screening where more than 30% of this block's pairs touched last time
    // (the break-even measured between the two screen_pairs variants). Speed only: both give
    // the same contact arrays.
    const bool compact = 10 * blk.n_contacts > 3 * blk.n_pairs;
    blk.n_pairs = range.pair_end - range.pair_begin;
    blk.spilled.clear();
    blk.max_overlap = 0.0;
    blk.max_overlap_disk = -1;
    blk.n_contacts = 0;
    work.size_for(chunk + law_lanes);
    const Pair* pairs = list.pairs.data();
    double* spring_of = list.pair_spring.data();
    const Vec2* position = d.position.data();
    const double* radius = d.radius.data();
    Load* load = d.load.data();
    // Springs of contacts that opened: the dense screening clears them itself (it reads and
    // writes every pair's spring); the sparse one leaves them, and the block clears those of
    // spring_pairs, the last evaluation's contacts, that do not touch now.
    if (compact) {
        blk.spring_pairs_valid = false;
    } else if (find_spring_pairs || !blk.spring_pairs_valid) {
        blk.spring_pairs.clear();
        for (std::size_t p = range.pair_begin; p < range.pair_end; ++p)
            if (spring_of[p] != 0.0) blk.spring_pairs.push_back(static_cast<std::uint32_t>(p));
        blk.spring_pairs_valid = true;
    }
    blk.next_spring_pairs.clear();
    std::size_t next_to_forget = 0;  // in blk.spring_pairs
    std::size_t next_to_prefetch = 0;

    // Software prefetch of the disks ahead of the rows in work. The partners j of row i lie up
    // to a strip of the space-filling numbering ahead of i, so they are first touched by a
    // gather, which the hardware prefetchers do not anticipate; in large beds (beyond the
    // caches) every such gather waited on memory. In a bed whose disks fit in the core's L2
    // cache the prefetches only cost instructions (4% of the step at N = 10⁴): skipped there.
    // The lookahead is the block's partner reach (about two strips: 1350 disks at N = 1.6·10⁵,
    // 3350 at 10⁶); a fixed 1024 left the partners beyond it to wait on memory at 10⁶.
    constexpr std::size_t min_disks_to_prefetch = 16384;
    const auto n_disks = static_cast<std::uint32_t>(d.size());
    const bool large_bed = d.size() >= min_disks_to_prefetch;
    const bool prefetch_disks = large_bed && prefetch == BlockPrefetch::by_bed_size;
    const bool prefetch_springs = d.size() >= 4 * min_disks_to_prefetch && prefetch == BlockPrefetch::by_bed_size;
    if (large_bed && find_spring_pairs) {
        const auto n_mobile = static_cast<std::uint32_t>(d.n_mobile);
        std::uint32_t reach = 0;
        for (std::size_t p = range.pair_begin; p < range.pair_end; ++p)
            if (pairs[p].j < n_mobile) reach = std::max(reach, pairs[p].j - pairs[p].i);
        blk.partner_reach = reach;
    }
    const std::uint32_t lookahead = std::clamp<std::uint32_t>(blk.partner_reach, 1024, 8192);
    std::uint32_t prefetched = prefetch_disks ? range.row_begin : n_disks;
    for (std::size_t c0 = range.pair_begin; c0 < range.pair_end; c0 += chunk) {
        const std::size_t c1 = std::min(c0 + chunk, range.pair_end);
        const std::uint32_t ahead = std::min(pairs[c1 - 1].i + lookahead, n_disks);
        for (; prefetched < ahead; prefetched += 8) {  // 8 disks: 1 line of double, 2 of Vec2
            __builtin_prefetch(position + prefetched, 0, 3);
            __builtin_prefetch(position + prefetched + 4, 0, 3);
            __builtin_prefetch(d.velocity.data() + prefetched, 0, 3);
            __builtin_prefetch(d.velocity.data() + prefetched + 4, 0, 3);
            __builtin_prefetch(radius + prefetched, 0, 3);
            __builtin_prefetch(d.angular_velocity.data() + prefetched, 0, 3);
            __builtin_prefetch(d.inv_mass.data() + prefetched, 0, 3);
            // Loads are prefetched for writing only inside the block: a write prefetch of the
            // next block's lines would pull them away from the thread that owns them.
            if (prefetched < range.row_end)
                for (std::uint32_t l = 0; l < 8; l += 2) __builtin_prefetch(load + prefetched + l, 1, 3);
        }
        // The springs of the last evaluation's contacts in this chunk, which the contact kernel
        // gathers: in a bed beyond the last-level cache each was a wait on memory (about 6% of
        // the pairs touch, so the hardware prefetchers do not follow them). At N = 4·10⁴ (in
        // the cache) the prefetches gained nothing: skipped there.
        if (!compact && prefetch_springs) {
            const std::uint32_t* forget = blk.spring_pairs.data();
            const std::size_t n_forget = blk.spring_pairs.size();
            for (; next_to_prefetch < n_forget && forget[next_to_prefetch] < c1; ++next_to_prefetch)
                __builtin_prefetch(spring_of + forget[next_to_prefetch], 1, 3);
        }
        const double* contact_distance = list.pair_contact_distance.data();
        std::size_t m = 0;
#if defined(GRAINDRAG_AVX512_CONTACTS)
        if (compact) {
            m = screen_pairs<true>(c0, c1, box, pairs, position, contact_distance, spring_of, work);
            contact_kernel<ReducedMass, true>(m, c0, box, pairs, d, spring_of, law, dt, work);
        } else {
            m = screen_pairs<false>(c0, c1, box, pairs, position, contact_distance, nullptr, work);
            contact_kernel<ReducedMass, false>(m, c0, box, pairs, d, spring_of, law, dt, work);
        }
#else
        if (compact) {
            m = screen_pairs<true>(c0, c1, box, pairs, position, contact_distance, spring_of, work);
        } else {
            m = screen_pairs<false>(c0, c1, box, pairs, position, contact_distance, nullptr, work);
            gather_contacts(m, c0, box, pairs, position, spring_of, work);
        }
        const std::size_t padded = pad_contacts(m, work);
        relative_velocities(padded, work.disk_i.data(), work.disk_j.data(), d.velocity.data(),
                            work.dvx.data(), work.dvy.data());
        const auto law_of_chunk = law.k_t == 1.0 ? contact_law<ReducedMass, true> : contact_law<ReducedMass, false>;
        law_of_chunk(padded, law, dt, work.disk_i.data(), work.disk_j.data(), work.contact_dx.data(),
                     work.contact_dy.data(), work.contact_dist2.data(), work.spring.data(),
                     work.dvx.data(), work.dvy.data(), d.angular_velocity.data(), radius,
                     d.inv_mass.data(), work.fx.data(), work.fy.data(), work.torque_i.data(),
                     work.torque_j.data(), work.overlap.data());
#endif
        if (!compact) {
            // Forget the springs of the last evaluation's contacts in this chunk (the scatter
            // stores those of the contacts that go on), and note this evaluation's contacts.
            const std::uint32_t* forget = blk.spring_pairs.data();
            const std::size_t n_forget = blk.spring_pairs.size();
            for (; next_to_forget < n_forget && forget[next_to_forget] < c1; ++next_to_forget)
                spring_of[forget[next_to_forget]] = 0.0;
            const std::size_t noted = blk.next_spring_pairs.size();
            blk.next_spring_pairs.resize(noted + m);
            for (std::size_t k = 0; k < m; ++k)
                blk.next_spring_pairs[noted + k] = static_cast<std::uint32_t>(c0 + work.touching[k]);
        }
        scatter_contacts(m, range.row_end, spring_of + c0, load, work, blk);
        blk.n_contacts += m;
    }
    if (!compact) std::swap(blk.spring_pairs, blk.next_spring_pairs);
}

/// Disk–intruder contact for candidate k (paper App. A; exact closest point, ERRATA). The
/// contact point c is the middle of the overlap; forces act there on both bodies, so the
/// intruder torque c × (−F) carries the off-centre lever that drives the rotation instability.
inline void intruder_contact(const EngineParams& prm, const geometry::Box& box, const Disks& d,
                             const geometry::EllipseFrame& frame, Intruder& body,
                             NeighborList& list, std::size_t k, ForceScratch& out,
                             MaxOverlap& max_overlap, std::int64_t& inside) {
    const std::uint32_t i = list.intruder_candidates[k];
    const Vec2 rel = box.minimum_image(d.position[i], body.position);
    const auto g = geometry::disk_ellipse_contact(frame, rel, d.radius[i]);
    out.intruder_force[k] = {};
    out.intruder_torque[k] = 0.0;
    if (g.status != geometry::DiskEllipseStatus::touching) {
        list.intruder_spring[k] = 0.0;
        if (g.status == geometry::DiskEllipseStatus::centre_inside && inside < 0) inside = i;
        return;
    }
    const Vec2 lever_disk = g.contact_point - rel;  // from disk centre to c
    const Vec2 lever_body = g.contact_point;        // from intruder centre to c
    const Vec2 v_rel = (d.velocity[i] + d.angular_velocity[i] * perp(lever_disk)) -
                       (body.velocity + body.angular_velocity * perp(lever_body));
    const Vec2 t = perp(g.normal);
    const ContactKinematics kin{g.overlap, dot(v_rel, g.normal), dot(v_rel, t)};
    const double m_r = contact::reduced_mass_from_inverse(d.inv_mass[i], 1.0 / body.mass);
    const auto f = contact::contact_force(contact::pair_coefficients(prm.contact, m_r), kin,
                                          list.intruder_spring[k], prm.dt);
    list.intruder_spring[k] = f.spring;
    const Vec2 force = f.normal * g.normal + f.tangential * t;
    out.intruder_force[k] = force;
    out.intruder_torque[k] = cross(lever_disk, force);
    body.contact_force -= force;
    body.contact_torque += cross(lever_body, -force);
    ++body.n_contacts;
    max_overlap.offer(g.overlap, i);
}

}  // namespace

void ContactChunk::size_for(std::size_t n) {
    touching.resize(n);
    chunk_spills.resize(n);
    for (auto* v : {&contact_dx, &contact_dy, &spring}) v->resize(n);
#if defined(GRAINDRAG_AVX512_CONTACTS)
    contact_pair.resize(n);
    contact_load.resize(4 * n);
#else
    for (auto* v : {&disk_i, &disk_j}) v->resize(n);
    contact_dist2.resize(n);
    for (auto* v : {&dvx, &dvy, &fx, &fy, &torque_i, &torque_j, &overlap}) v->resize(n);  // contact_kernel needs none
#endif
}

std::size_t ContactChunk::memory_bytes() const {
    return heap_bytes(touching) + heap_bytes(disk_i) + heap_bytes(disk_j) + heap_bytes(contact_pair) + heap_bytes(contact_dx) +
           heap_bytes(contact_dy) + heap_bytes(contact_dist2) + heap_bytes(spring) + heap_bytes(dvx) +
           heap_bytes(dvy) + heap_bytes(fx) + heap_bytes(fy) + heap_bytes(contact_load) + heap_bytes(torque_i) +
           heap_bytes(torque_j) + heap_bytes(overlap) + heap_bytes(chunk_spills);
}

std::size_t ForceScratch::memory_bytes() const {
    std::size_t bytes = heap_bytes(blocks) + heap_bytes(chunk_work) + heap_bytes(intruder_force) +
                        heap_bytes(intruder_torque) + heap_bytes(ranges) + heap_bytes(first_block);
    for (const ContactChunk& w : chunk_work) bytes += w.memory_bytes();
    for (const ForceBlock& b : blocks)
        bytes += heap_bytes(b.spring_pairs) + heap_bytes(b.next_spring_pairs) + heap_bytes(b.spilled);
    return bytes;
}

std::size_t force_block_count(std::size_t n_mobile) {
    // A power of two (so 2 and 4 threads split it evenly) with at least 2048 rows per block
    // (so few contacts cross blocks), at most 256 blocks.
    std::size_t blocks = 1;
    while (blocks < 256 && n_mobile / (2 * blocks) >= 2048) blocks *= 2;
    return blocks;
}

std::uint32_t force_block_first_row(std::size_t n_mobile, std::size_t n_blocks, std::size_t b) {
    if (b >= n_blocks) return static_cast<std::uint32_t>(n_mobile);
    return static_cast<std::uint32_t>((n_mobile * b / n_blocks) & ~std::size_t{7});
}

void prepare_forces(const Disks& disks, const NeighborList& list, ForceScratch& scratch) {
    // The list's per-pair arrays are public for the kernels; one edited by hand must stay whole.
    if (list.pair_spring.size() != list.pairs.size() ||
        list.pair_contact_distance.size() != list.pairs.size())
        throw SimulationError(fmt::format(
            "neighbour list out of step: {} pairs, {} springs, {} contact distances",
            list.pairs.size(), list.pair_spring.size(), list.pair_contact_distance.size()));
    const std::size_t n_blocks = force_block_count(disks.n_mobile);
    scratch.find_spring_pairs = forces_need_spring_search(disks, list, scratch);
    const bool new_ranges = scratch.find_spring_pairs || scratch.ranges.size() != n_blocks ||
                            scratch.ranges.back().pair_end != list.pairs.size();
    scratch.springs_list = &list;
    scratch.springs_generation = list.spring_generation;
    scratch.blocks.resize(n_blocks);
    scratch.chunk_work.resize(static_cast<std::size_t>(max_team_size()));
    if (new_ranges) {  // two binary searches per block, once per rebuild
        scratch.ranges.resize(n_blocks);
        for (std::size_t b = 0; b < n_blocks; ++b)
            scratch.ranges[b] = block_range(list, disks.n_mobile, n_blocks, b);
    }
}

void clear_fixed_forces(Disks& disks) {
    std::fill(disks.load.begin() + static_cast<std::ptrdiff_t>(disks.n_mobile), disks.load.end(), Load{});
}

namespace {

/// The disk–intruder contacts, serially in candidate order: their forces on the candidates go
/// to the scratch (added to the disks by finish_forces, after the spills), their sum to the
/// intruder. Reads only what the disk–disk pass does not write, so one thread runs it while
/// the others are still in their blocks.
void intruder_contacts(const EngineParams& params, const geometry::Box& box, const Disks& disks,
                       Intruder& intruder, NeighborList& list, ForceScratch& scratch) {
    intruder.contact_force = {};
    intruder.contact_torque = 0.0;
    intruder.n_contacts = 0;
    MaxOverlap max_overlap;
    std::int64_t inside = -1;
    if (intruder.present) {
        const std::size_t nc = list.intruder_candidates.size();
        scratch.intruder_force.resize(nc);
        scratch.intruder_torque.resize(nc);
        const geometry::EllipseFrame frame = intruder.pose().frame();
        for (std::size_t k = 0; k < nc; ++k)
            intruder_contact(params, box, disks, frame, intruder, list, k, scratch, max_overlap, inside);
    }
    scratch.intruder_max_overlap = max_overlap.value;
    scratch.intruder_max_overlap_disk = max_overlap.index;
    scratch.inside_intruder = inside;
}

}  // namespace

bool forces_need_spring_search(const Disks& disks, const NeighborList& list, const ForceScratch& scratch) {
    return scratch.springs_list != &list || scratch.springs_generation != list.spring_generation ||
           scratch.blocks.size() != force_block_count(disks.n_mobile);
}

void disk_forces_of_block(const EngineParams& params, const geometry::Box& box, Disks& disks,
                          NeighborList& list, ForceScratch& scratch, std::size_t block,
                          BlockPrefetch prefetch) {
    ContactChunk& work = scratch.chunk_work[static_cast<std::size_t>(thread_index())];
    if (params.contact.damping == contact::DampingModel::reduced_mass)
        disk_block<true>(params.contact, params.dt, box, disks, list, scratch.ranges[block],
                         scratch.find_spring_pairs, scratch.blocks[block], work, prefetch);
    else
        disk_block<false>(params.contact, params.dt, box, disks, list, scratch.ranges[block],
                          scratch.find_spring_pairs, scratch.blocks[block], work, prefetch);
}

void intruder_forces(const EngineParams& params, const geometry::Box& box, const Disks& disks,
                     Intruder& intruder, NeighborList& list, ForceScratch& scratch) {
    intruder_contacts(params, box, disks, intruder, list, scratch);
}

void disk_forces_of_team(const EngineParams& params, const geometry::Box& box, Disks& disks,
                         Intruder& intruder, NeighborList& list, ForceScratch& scratch) {
    const std::size_t n_blocks = scratch.blocks.size();
    const bool reduced_mass = params.contact.damping == contact::DampingModel::reduced_mass;
    // This thread's run of blocks: the time loop's split (TeamBalance) where it describes this
    // team, else an even cut (what `omp for schedule(static)` would give).
    const auto n_threads = static_cast<std::size_t>(team_size());
    const auto tid = static_cast<std::size_t>(thread_index());
    const std::vector<std::size_t>& split = scratch.first_block;
    const bool use_split = split.size() == n_threads + 1 && split.back() == n_blocks;
    const std::size_t first = use_split ? split[tid] : n_blocks * tid / n_threads;
    const std::size_t last = use_split ? split[tid + 1] : n_blocks * (tid + 1) / n_threads;
    ContactChunk& work = scratch.chunk_work[tid];
    for (std::size_t b = first; b < last; ++b) {
        const std::uint64_t start = team_ticks();
        if (reduced_mass)
            disk_block<true>(params.contact, params.dt, box, disks, list, scratch.ranges[b],
                             scratch.find_spring_pairs, scratch.blocks[b], work);
        else
            disk_block<false>(params.contact, params.dt, box, disks, list, scratch.ranges[b],
                              scratch.find_spring_pairs, scratch.blocks[b], work);
        scratch.blocks[b].ticks = team_ticks() - start;
    }
    // The first thread done with its blocks takes the intruder; the caller's region ends with
    // the barrier that finish_forces needs.
#pragma omp single nowait
    {
        const std::uint64_t start = team_ticks();
        intruder_contacts(params, box, disks, intruder, list, scratch);
        scratch.intruder_ticks = team_ticks() - start;
    }
}

ForceStats compute_forces(const EngineParams& params, const geometry::Box& box, Disks& disks,
                          Intruder& intruder, NeighborList& list, ForceScratch& scratch,
                          bool mobile_forces_cleared) {
    prepare_forces(disks, list, scratch);
    if (mobile_forces_cleared) {
        clear_fixed_forces(disks);  // a few hundred wall grains: no barrier for them
    } else {
        std::fill(disks.load.begin(), disks.load.end(), Load{});
    }
    run_in_team(disks.size(), [&] { disk_forces_of_team(params, box, disks, intruder, list, scratch); });
    return finish_forces(disks, intruder, list, scratch);
}

namespace {

/// A spilled force and torque added to its disk (the scatter's additions, in the same order).
inline void add_spill(Load& load, const SpilledForce& s) {
    load.force += Vec2{s.force_x, s.force_y};
    load.torque += s.torque;
}

}  // namespace

ForceStats finish_forces(Disks& disks, const Intruder& intruder, const NeighborList& list,
                         const ForceScratch& scratch) {
    ForceStats stats;
    MaxOverlap global_max;
    // The spills, in block order. Their targets are scattered over the whole bed and, beyond the
    // caches, each was a wait on memory: prefetch a few spills ahead.
    constexpr std::size_t prefetch_distance = 16;
    for (const ForceBlock& blk : scratch.blocks) {
        const std::size_t n_spilled = blk.spilled.size();
        for (std::size_t k = 0; k < n_spilled; ++k) {
            if (k + prefetch_distance < n_spilled) {
                const std::uint32_t ahead = blk.spilled[k + prefetch_distance].disk;
                __builtin_prefetch(disks.load.data() + ahead, 1, 3);
            }
            add_spill(disks.load[blk.spilled[k].disk], blk.spilled[k]);
        }
        global_max.offer(blk.max_overlap, blk.max_overlap_disk);
        stats.n_contacts += blk.n_contacts;
    }

    if (intruder.present) {  // after the spills, in candidate order
        for (std::size_t k = 0; k < list.intruder_candidates.size(); ++k) {
            Load& l = disks.load[list.intruder_candidates[k]];
            l.force += scratch.intruder_force[k];
            l.torque += scratch.intruder_torque[k];
        }
    }
    global_max.offer(scratch.intruder_max_overlap, scratch.intruder_max_overlap_disk);
    stats.inside_intruder = scratch.inside_intruder;
    stats.max_overlap = global_max.value;
    stats.max_overlap_disk = global_max.index;
    return stats;
}

void finish_forces_of_rows(Disks& disks, const Intruder& intruder, const NeighborList& list,
                           const ForceScratch& scratch, std::uint32_t first, std::uint32_t last) {
    // finish_forces's additions restricted to the disks [first, last): each disk receives the
    // same spills in the same order, then its intruder force.
    for (const ForceBlock& blk : scratch.blocks)
        for (const SpilledForce& s : blk.spilled)
            if (s.disk >= first && s.disk < last) add_spill(disks.load[s.disk], s);
    if (!intruder.present) return;
    const std::vector<std::uint32_t>& candidates = list.intruder_candidates;
    const auto k0 = static_cast<std::size_t>(
        std::lower_bound(candidates.begin(), candidates.end(), first) - candidates.begin());
    for (std::size_t k = k0; k < candidates.size() && candidates[k] < last; ++k) {
        Load& l = disks.load[candidates[k]];
        l.force += scratch.intruder_force[k];
        l.torque += scratch.intruder_torque[k];
    }
}

void add_block_spills(Disks& disks, const ForceScratch& scratch, std::size_t first_block,
                      std::size_t last_block, std::uint32_t first, std::uint32_t last) {
    for (std::size_t b = first_block; b < last_block; ++b)
        for (const SpilledForce& s : scratch.blocks[b].spilled)
            if (s.disk >= first && s.disk < last) add_spill(disks.load[s.disk], s);
}

double contact_potential_energy(const EngineParams& params, const geometry::Box& box,
                                const Disks& disks, const Intruder& intruder,
                                const NeighborList& list) {
    const double k_n = params.contact.k_n, k_t = params.contact.k_t;
    double energy = 0.0;
    for (std::size_t p = 0; p < list.pairs.size(); ++p) {
        const Pair pr = list.pairs[p];
        const double overlap = disks.radius[pr.i] + disks.radius[pr.j] -
                               norm(box.minimum_image(disks.position[pr.i], disks.position[pr.j]));
        if (overlap > 0.0)
            energy += 0.5 * k_n * overlap * overlap + 0.5 * k_t * list.pair_spring[p] * list.pair_spring[p];
    }
    if (!intruder.present) return energy;
    const geometry::EllipseFrame frame = intruder.pose().frame();
    for (std::size_t k = 0; k < list.intruder_candidates.size(); ++k) {
        const std::uint32_t i = list.intruder_candidates[k];
        const auto g = geometry::disk_ellipse_contact(
            frame, box.minimum_image(disks.position[i], intruder.position), disks.radius[i]);
        if (g.status == geometry::DiskEllipseStatus::touching)
            energy += 0.5 * k_n * g.overlap * g.overlap + 0.5 * k_t * list.intruder_spring[k] * list.intruder_spring[k];
    }
    return energy;
}

}  // namespace graindrag::engine
