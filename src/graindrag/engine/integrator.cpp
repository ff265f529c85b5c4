// SPDX-License-Identifier: MIT
// Velocity-Verlet steps (Swope et al. 1982), loops over plain arrays (engine layer).
#include "graindrag/engine/integrator.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif
// GCC 12 warns "(may be) used uninitialized" inside its own AVX-512 headers (the undefined
// pass-through operand of the reductions and permutes): a known false positive.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

#include "graindrag/contact/basal_friction.hpp"

#ifdef GRAINDRAG_OPENMP
#include <omp.h>
#endif

namespace graindrag::engine {

void kick_disks(Disks& disks, double h, double mu_b_g) {
    const auto n = static_cast<std::ptrdiff_t>(disks.n_mobile);
    if (!disks.external_force.empty()) {  // optional load: added before the friction update
#pragma omp parallel for schedule(static) if (disks.size() >= min_disks_for_threads)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            const Vec2 trial = disks.velocity[i] + (h * disks.inv_mass[i]) * (disks.load[i].force + disks.external_force[i]);
            disks.velocity[i] = contact::apply_basal_friction(trial, mu_b_g, h);
            disks.angular_velocity[i] += h * disks.inv_inertia[i] * (disks.load[i].torque + disks.external_torque[i]);
        }
        return;
    }
#pragma omp parallel for schedule(static) if (disks.size() >= min_disks_for_threads)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        const Vec2 trial = disks.velocity[i] + (h * disks.inv_mass[i]) * disks.load[i].force;
        disks.velocity[i] = contact::apply_basal_friction(trial, mu_b_g, h);
        disks.angular_velocity[i] += h * disks.inv_inertia[i] * disks.load[i].torque;
    }
}

double drift_disks(const geometry::Box& box, Disks& disks, double dt, const std::vector<Vec2>& reference) {
    const auto n = static_cast<std::ptrdiff_t>(disks.n_mobile);
    const bool track = reference.size() >= disks.n_mobile && n > 0;
    double max_d2 = 0.0;  // an exact max: the same for any thread count
#pragma omp parallel for schedule(static) reduction(max : max_d2) if (disks.size() >= min_disks_for_threads)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        disks.position[i] += dt * disks.velocity[i];
        disks.image_x[i] += box.wrap_once(disks.position[i]);
        disks.angle[i] += dt * disks.angular_velocity[i];
        if (track) max_d2 = std::max(max_d2, norm2(box.minimum_image_wrapped(disks.position[i], reference[i])));
    }
    return max_d2;
}

namespace {

/// The fused kick-drift over disks [begin, end): a plain function of restrict pointers, so that
/// the compiler knows the arrays do not overlap and vectorises without run-time alias checks.
/// Leaves F = 0 and T = 0 behind (the forces are used up), which saves the force pass its own
/// pass over the disks to clear them.
/// `Kicks` = 2 applies the closing half kick of the previous step first (the same forces).
/// `Friction` = false when μ_b g = 0: the friction update is then the identity and its square
/// root and division per kick are skipped (results unchanged).
template <int Kicks, bool Friction, bool Speed = false>
double kick_drift_range(std::ptrdiff_t begin, std::ptrdiff_t end, const geometry::Box box,
                        double h, double mu_b_g, double dt, Vec2* __restrict position,
                        Vec2* __restrict velocity, double* __restrict angle,
                        double* __restrict omega, int* __restrict image_x,
                        Load* __restrict load,
                        const double* __restrict inv_mass, const double* __restrict inv_inertia,
                        const Vec2* __restrict reference) {
    // max of |Δr|² ≥ 0 taken on the bit patterns: for non-negative doubles integer order is
    // numeric order, and an integer max vectorises where a floating-point one (NaN rules) does not.
    std::int64_t max_d2_bits = 0;
    for (std::ptrdiff_t i = begin; i < end; ++i) {
        Vec2 v = velocity[i];
        double w = omega[i];
        for (int kick = 0; kick < Kicks; ++kick) {
            v = v + (h * inv_mass[i]) * load[i].force;
            if constexpr (Friction) v = contact::apply_basal_friction(v, mu_b_g, h);
            w = w + h * inv_inertia[i] * load[i].torque;
        }
        load[i].force.x = 0.0;  // used up: the force pass adds this step's contacts to zero
        load[i].force.y = 0.0;
        load[i].torque = 0.0;
        velocity[i].x = v.x;  // component stores: GCC 12 does not vectorise struct stores
        velocity[i].y = v.y;
        omega[i] = w;
        Vec2 r = position[i] + dt * v;
        image_x[i] += box.wrap_once(r);
        position[i].x = r.x;
        position[i].y = r.y;
        angle[i] += dt * w;
        if constexpr (Speed)
            max_d2_bits = std::max(max_d2_bits, std::bit_cast<std::int64_t>(norm2(v)));
        else
            max_d2_bits = std::max(max_d2_bits, std::bit_cast<std::int64_t>(norm2(box.minimum_image_wrapped(r, reference[i]))));
    }
    return std::bit_cast<double>(max_d2_bits);
}

/// With basal friction the kicks of this many disks run before their drift (kick_drift_avx512).
constexpr std::ptrdiff_t friction_chunk = 64;

#if !(defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__BMI2__)) && !defined(__AVX2__)
/// The Kicks kicks with basal friction of disks [begin, end) alone (v and ω stored; the loads
/// left for the drift that follows): with kick_drift_range<0, …> over the same disks, the
/// operations of kick_drift_range<Kicks, true, …>, bit for bit (see kick_drift_rows).
template <int Kicks>
void kick_friction_range(std::ptrdiff_t begin, std::ptrdiff_t end, double h, double mu_b_g,
                         Vec2* __restrict velocity, double* __restrict omega,
                         const Load* __restrict load, const double* __restrict inv_mass,
                         const double* __restrict inv_inertia) {
    for (std::ptrdiff_t i = begin; i < end; ++i) {
        Vec2 v = velocity[i];
        double w = omega[i];
        // kick_drift_range's kick, written out again: a shared inline helper made GCC's vector
        // code of the portable build's kick-drift slower (0.92× in the gas and from rest, one
        // run of 5 pairs, session 15).
        for (int kick = 0; kick < Kicks; ++kick) {
            v = v + (h * inv_mass[i]) * load[i].force;
            v = contact::apply_basal_friction(v, mu_b_g, h);
            w = w + h * inv_inertia[i] * load[i].torque;
        }
        velocity[i].x = v.x;
        velocity[i].y = v.y;
        omega[i] = w;
    }
}
#endif

#if (defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__BMI2__)) || defined(__AVX2__)
/// The vector kernels' kicks with friction run ahead of their drift by friction_chunk disks
/// (kick_drift_avx512 says why): at the drift's vector step i, when i has caught up with the
/// kicked disks, the kicks of the next chunk's groups of Width disks, [i, kicked_end).
template <std::ptrdiff_t Width, class KickAndStore>
inline void kick_chunk_ahead(std::ptrdiff_t i, std::ptrdiff_t vector_end, std::ptrdiff_t& kicked_end,
                             KickAndStore kick_and_store) {
    if (i != kicked_end) return;
    kicked_end = std::min(i + friction_chunk, vector_end);
    for (std::ptrdiff_t k = i; k < kicked_end; k += Width) kick_and_store(k);
}
#endif

#if defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__BMI2__)
/// The same kick-drift as kick_drift_range, eight disks per iteration, written with AVX-512
/// intrinsics on the (x, y) arrays as they lie in memory: a Vec2 array is a flat array of
/// doubles, and one zmm holds four disks' (x, y). GCC's own vector loop spent most of its
/// instructions de-interleaving the five Vec2 arrays into x and y vectors and back. Per-disk
/// factors (h/m, |v|) are duplicated into both lanes of a disk; every lane then does the
/// scalar loop's operations in its order (multiplies and adds, never fused: this file is built
/// with -ffp-contract=off), so the result is the scalar one bit for bit, which the tail relies
/// on. Returns the bit pattern of max |Δr|²; writes F = 0 and T = 0 behind itself.
template <int Kicks, bool Friction, bool Speed = false>
std::int64_t kick_drift_avx512(std::ptrdiff_t begin, std::ptrdiff_t end, const geometry::Box box,
                               double h, double mu_b_g, double dt, double* __restrict position,
                               double* __restrict velocity, double* __restrict angle,
                               double* __restrict omega, int* __restrict image_x,
                               double* __restrict load,
                               const double* __restrict inv_mass,
                               const double* __restrict inv_inertia,
                               const double* __restrict reference, std::ptrdiff_t& done) {
    const __m512d vh = _mm512_set1_pd(h), vdt = _mm512_set1_pd(dt), zero = _mm512_setzero_pd();
    const __m512d dv = _mm512_set1_pd(mu_b_g * h), one = _mm512_set1_pd(1.0);
    // |v|² below this ⇒ |v| ≤ μ_b g h, so the grain sticks (keep = 0), the square root and the
    // division unneeded: (μ_b g h)² rounded, less 2⁻⁵⁰ of it, lies below the exact square, and
    // the correctly rounded sqrt of a smaller number cannot exceed the double μ_b g h.
    const __m512d sticks_below =
        _mm512_set1_pd((mu_b_g * h) * (mu_b_g * h) * (1.0 - 0x1p-50));
    // Per lane (x, y, x, y, ...): the box length and half length of that component. A wall
    // direction gets an infinite half length, so that nothing wraps there.
    const double inf = std::numeric_limits<double>::infinity();
    const double hy = box.periodic_y ? 0.5 * box.length_y : inf;
    const __m512d length = _mm512_setr_pd(box.length_x, box.length_y, box.length_x, box.length_y,
                                          box.length_x, box.length_y, box.length_x, box.length_y);
    const __m512d half = _mm512_setr_pd(0.5 * box.length_x, hy, 0.5 * box.length_x, hy,
                                        0.5 * box.length_x, hy, 0.5 * box.length_x, hy);
    const __m512d minus_half = _mm512_sub_pd(zero, half);
    const __m512i lo_of = _mm512_setr_epi64(0, 0, 1, 1, 2, 2, 3, 3);
    const __m512i hi_of = _mm512_setr_epi64(4, 4, 5, 5, 6, 6, 7, 7);
    const __m512i even_lanes = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);  // disk k's x lane
    // Lanes of two zmm of loads (disks 0, 1 and 2, 3, or 4, 5 and 6, 7): the four forces, and
    // the four torques (repeated, so that either half of the result may be kept).
    const __m512i force_lanes = _mm512_setr_epi64(0, 1, 4, 5, 8, 9, 12, 13);
    const __m512i torque_lanes = _mm512_setr_epi64(2, 6, 10, 14, 2, 6, 10, 14);
    // Sum of a disk's two lanes in both of them: x*x + y*y for the x lane, y*y + x*x (equal).
    const auto pair_sum = [](__m512d a) { return _mm512_add_pd(a, _mm512_permute_pd(a, 0x55)); };
    __m512i max_bits = _mm512_setzero_si512();
    // The Kicks kicks of disks i … i + 7 (their loads, h/m, friction), into v and ω.
    const auto kick8 = [&](std::ptrdiff_t i, __m512d& v_lo, __m512d& v_hi, __m512d& w) {
        const __m512d hm = _mm512_mul_pd(vh, _mm512_loadu_pd(inv_mass + i));  // h/m_i
        const __m512d hm_lo = _mm512_permutexvar_pd(lo_of, hm), hm_hi = _mm512_permutexvar_pd(hi_of, hm);
        // The eight disks' loads (F_x, F_y, T, 0), two per zmm, into (F_x, F_y) of disks 0–3
        // and 4–7 and the eight torques.
        const double* l_at = load + 4 * i;
        const __m512d l01 = _mm512_loadu_pd(l_at), l23 = _mm512_loadu_pd(l_at + 8);
        const __m512d l45 = _mm512_loadu_pd(l_at + 16), l67 = _mm512_loadu_pd(l_at + 24);
        const __m512d f_lo = _mm512_permutex2var_pd(l01, force_lanes, l23);
        const __m512d f_hi = _mm512_permutex2var_pd(l45, force_lanes, l67);
        const __m512d torque = _mm512_mask_blend_pd(0xf0, _mm512_permutex2var_pd(l01, torque_lanes, l23),
                                                    _mm512_permutex2var_pd(l45, torque_lanes, l67));
        const __m512d hi_torque = _mm512_mul_pd(_mm512_mul_pd(vh, _mm512_loadu_pd(inv_inertia + i)), torque);
        const double* v_at = velocity + 2 * i;
        v_lo = _mm512_loadu_pd(v_at);
        v_hi = _mm512_loadu_pd(v_at + 8);
        w = _mm512_loadu_pd(omega + i);
        for (int kick = 0; kick < Kicks; ++kick) {
            v_lo = _mm512_add_pd(v_lo, _mm512_mul_pd(hm_lo, f_lo));
            v_hi = _mm512_add_pd(v_hi, _mm512_mul_pd(hm_hi, f_hi));
            if constexpr (Friction) {  // contact::apply_basal_friction for the eight disks
                // |v|² of disks 0–3 and 4–7 gathered into one vector (the x lanes of both), so
                // that the square root and the division, the slowest instructions of the pass,
                // run once per eight disks rather than on both lanes of each disk.
                const __m512d speed2 = _mm512_permutex2var_pd(
                    pair_sum(_mm512_mul_pd(v_lo, v_lo)), even_lanes, pair_sum(_mm512_mul_pd(v_hi, v_hi)));
                // Eight grains that all stick (most of a bed at rest) skip both: keep = 0.
                __m512d keep = zero;
                if (_mm512_cmp_pd_mask(speed2, sticks_below, _CMP_LT_OQ) != 0xff) {
                    const __m512d speed = _mm512_sqrt_pd(speed2);
                    keep = _mm512_maskz_sub_pd(_mm512_cmp_pd_mask(speed, dv, _CMP_GT_OQ), one,
                                               _mm512_div_pd(dv, speed));
                }
                v_lo = _mm512_mul_pd(_mm512_permutexvar_pd(lo_of, keep), v_lo);
                v_hi = _mm512_mul_pd(_mm512_permutexvar_pd(hi_of, keep), v_hi);
            }
            w = _mm512_add_pd(w, hi_torque);
        }
    };
    // With basal friction a disk's kicks are a long chain (the kick, |v|², the square root, the
    // division, keep · v; twice) which its drift then waits on. In one loop the out-of-order
    // window held too few iterations to overlap those chains: the pass cost 1.25–1.7× the plain
    // one (kernels_bench, BM_KickDriftFused/1 against /0). So with friction the kicks of
    // `friction_chunk` disks run first, as their own short loop (kick_chunk_ahead; v and ω
    // stored, still in L1), then their drift: the same operations, bit for bit, and 1.03–1.06×
    // on the paper's bed in steady drag (session 15). Without friction the split bought
    // nothing, and the kicks stay in the drift's loop.
    const std::ptrdiff_t vector_end = begin + (end - begin) / 8 * 8;
    std::ptrdiff_t kicked_end = begin;
    std::ptrdiff_t i = begin;
    for (; i + 8 <= end; i += 8) {
        double* l_at = load + 4 * i;
        double* v_at = velocity + 2 * i;
        double* r_at = position + 2 * i;
        __m512d v_lo, v_hi, w;
        if constexpr (Friction) {
            kick_chunk_ahead<8>(i, vector_end, kicked_end, [&](std::ptrdiff_t k) {
                kick8(k, v_lo, v_hi, w);
                _mm512_storeu_pd(velocity + 2 * k, v_lo);
                _mm512_storeu_pd(velocity + 2 * k + 8, v_hi);
                _mm512_storeu_pd(omega + k, w);
            });
            v_lo = _mm512_loadu_pd(v_at);
            v_hi = _mm512_loadu_pd(v_at + 8);
            w = _mm512_loadu_pd(omega + i);
        } else {
            kick8(i, v_lo, v_hi, w);
            _mm512_storeu_pd(v_at, v_lo);
            _mm512_storeu_pd(v_at + 8, v_hi);
            _mm512_storeu_pd(omega + i, w);
        }
        _mm512_storeu_pd(l_at, zero);
        _mm512_storeu_pd(l_at + 8, zero);
        _mm512_storeu_pd(l_at + 16, zero);
        _mm512_storeu_pd(l_at + 24, zero);
        _mm512_storeu_pd(angle + i, _mm512_add_pd(_mm512_loadu_pd(angle + i), _mm512_mul_pd(vdt, w)));
        // Drift and wrap (Box::wrap_once: r ≥ L/2 → r − L, r < −L/2 → r + L).
        __mmask16 up = 0, down = 0;  // x lanes are the even bits
        const auto drift = [&](__m512d r, __m512d v, int shift) {
            r = _mm512_add_pd(r, _mm512_mul_pd(vdt, v));
            const __mmask8 ge = _mm512_cmp_pd_mask(r, half, _CMP_GE_OQ);
            const __mmask8 lt = _mm512_cmp_pd_mask(r, minus_half, _CMP_LT_OQ);
            up |= static_cast<__mmask16>(ge << shift);
            down |= static_cast<__mmask16>(lt << shift);
            r = _mm512_mask_sub_pd(r, ge, r, length);
            return _mm512_mask_add_pd(r, lt, r, length);
        };
        const __m512d r_lo = drift(_mm512_loadu_pd(r_at), v_lo, 0);
        const __m512d r_hi = drift(_mm512_loadu_pd(r_at + 8), v_hi, 8);
        _mm512_storeu_pd(r_at, r_lo);
        _mm512_storeu_pd(r_at + 8, r_hi);
        // image_x += shift of the x lanes (bits 0, 2, 4, ... of the masks). A disk crosses the
        // seam a few times per 10⁴ disk-steps, so this is a rarely taken branch, not a
        // read-modify-write of image_x on every iteration.
        if (((up | down) & 0x5555u) != 0) [[unlikely]] {
            const auto x_bits = [](__mmask16 m) { return static_cast<__mmask8>(_pext_u32(m, 0x5555u)); };
            __m256i image = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(image_x + i));
            image = _mm256_mask_add_epi32(image, x_bits(up), image, _mm256_set1_epi32(1));
            image = _mm256_mask_sub_epi32(image, x_bits(down), image, _mm256_set1_epi32(1));
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(image_x + i), image);
        }
        // |r − reference|² under the minimum image (Box::minimum_image_wrapped: strict >).
        const auto displacement2 = [&](__m512d r, const double* ref) {
            __m512d d = _mm512_sub_pd(r, _mm512_loadu_pd(ref));
            d = _mm512_mask_sub_pd(d, _mm512_cmp_pd_mask(d, half, _CMP_GT_OQ), d, length);
            d = _mm512_mask_add_pd(d, _mm512_cmp_pd_mask(d, minus_half, _CMP_LT_OQ), d, length);
            return _mm512_castpd_si512(pair_sum(_mm512_mul_pd(d, d)));
        };
        if constexpr (Speed) {  // |v|², for the time loop's bound on the displacement
            max_bits = _mm512_max_epi64(max_bits, _mm512_castpd_si512(pair_sum(_mm512_mul_pd(v_lo, v_lo))));
            max_bits = _mm512_max_epi64(max_bits, _mm512_castpd_si512(pair_sum(_mm512_mul_pd(v_hi, v_hi))));
        } else {
            max_bits = _mm512_max_epi64(max_bits, displacement2(r_lo, reference + 2 * i));
            max_bits = _mm512_max_epi64(max_bits, displacement2(r_hi, reference + 2 * i + 8));
        }
    }
    done = i;
    return _mm512_reduce_max_epi64(max_bits);
}
#elif defined(__AVX2__)
/// kick_drift_avx512 for CPUs with AVX2 but not AVX-512 (most of those without it), four disks
/// per iteration: a ymm holds two disks' (x, y). The same operations in the same order as the
/// scalar loop, never fused (this file is built with -ffp-contract=off), so the result is the
/// scalar one bit for bit; the selects are written as the scalar code's arithmetic (r − L·shift,
/// keep · v) so that no sign of zero differs. GCC vectorises the scalar loop only in part.
template <int Kicks, bool Friction, bool Speed = false>
std::int64_t kick_drift_avx2(std::ptrdiff_t begin, std::ptrdiff_t end, const geometry::Box box,
                             double h, double mu_b_g, double dt, double* __restrict position,
                             double* __restrict velocity, double* __restrict angle,
                             double* __restrict omega, int* __restrict image_x,
                             double* __restrict load, const double* __restrict inv_mass,
                             const double* __restrict inv_inertia,
                             const double* __restrict reference, std::ptrdiff_t& done) {
    const __m256d vh = _mm256_set1_pd(h), vdt = _mm256_set1_pd(dt), zero = _mm256_setzero_pd();
    const __m256d dv = _mm256_set1_pd(mu_b_g * h), one = _mm256_set1_pd(1.0);
    // As in kick_drift_avx512: |v|² below this ⇒ the grain sticks, no square root needed.
    const __m256d sticks_below = _mm256_set1_pd((mu_b_g * h) * (mu_b_g * h) * (1.0 - 0x1p-50));
    const double inf = std::numeric_limits<double>::infinity();
    const double hy = box.periodic_y ? 0.5 * box.length_y : inf;
    const __m256d length = _mm256_setr_pd(box.length_x, box.length_y, box.length_x, box.length_y);
    const __m256d minus_length = _mm256_sub_pd(zero, length);
    const __m256d half = _mm256_setr_pd(0.5 * box.length_x, hy, 0.5 * box.length_x, hy);
    const __m256d minus_half = _mm256_sub_pd(zero, half);
    // Sum of a disk's two lanes in both of them (x*x + y*y, and y*y + x*x: equal).
    const auto pair_sum = [](__m256d a) { return _mm256_add_pd(a, _mm256_permute_pd(a, 0b0101)); };
    // r − L·(shift): r − L, r − (−L) = r + L or r − 0, as Box::wrap_once and minimum_image do.
    const auto shifted = [&](__m256d r, __m256d up, __m256d down) {
        return _mm256_sub_pd(r, _mm256_or_pd(_mm256_and_pd(up, length), _mm256_and_pd(down, minus_length)));
    };
    const auto max_bits_of = [](__m256i a, __m256i b) {
        return _mm256_blendv_epi8(a, b, _mm256_cmpgt_epi64(b, a));
    };
    __m256i max_bits = _mm256_setzero_si256();
    // The Kicks kicks of disks i … i + 3 (their loads, h/m, friction), into v and ω.
    const auto kick4 = [&](std::ptrdiff_t i, __m256d& v_lo, __m256d& v_hi, __m256d& w) {
        const __m256d hm = _mm256_mul_pd(vh, _mm256_loadu_pd(inv_mass + i));  // h/m_i
        const __m256d hm_lo = _mm256_permute4x64_pd(hm, 0b01010000);          // disks 0, 0, 1, 1
        const __m256d hm_hi = _mm256_permute4x64_pd(hm, 0b11111010);          // disks 2, 2, 3, 3
        // The four loads (F_x, F_y, T, 0): the forces of disks 0–1 and 2–3, and the torques.
        const double* l_at = load + 4 * i;
        const __m256d l0 = _mm256_load_pd(l_at), l1 = _mm256_load_pd(l_at + 4);
        const __m256d l2 = _mm256_load_pd(l_at + 8), l3 = _mm256_load_pd(l_at + 12);
        const __m256d f_lo = _mm256_permute2f128_pd(l0, l1, 0x20);
        const __m256d f_hi = _mm256_permute2f128_pd(l2, l3, 0x20);
        const __m256d torque = _mm256_permute4x64_pd(  // (T0, T2, T1, T3) → (T0, T1, T2, T3)
            _mm256_unpacklo_pd(_mm256_permute2f128_pd(l0, l1, 0x31), _mm256_permute2f128_pd(l2, l3, 0x31)),
            0b11011000);
        const __m256d hi_torque = _mm256_mul_pd(_mm256_mul_pd(vh, _mm256_loadu_pd(inv_inertia + i)), torque);
        v_lo = _mm256_loadu_pd(velocity + 2 * i);
        v_hi = _mm256_loadu_pd(velocity + 2 * i + 4);
        w = _mm256_loadu_pd(omega + i);
        for (int kick = 0; kick < Kicks; ++kick) {
            v_lo = _mm256_add_pd(v_lo, _mm256_mul_pd(hm_lo, f_lo));
            v_hi = _mm256_add_pd(v_hi, _mm256_mul_pd(hm_hi, f_hi));
            if constexpr (Friction) {  // contact::apply_basal_friction for the four disks
                const __m256d speed2 = _mm256_permute4x64_pd(  // (s0, s2, s1, s3) → (s0 … s3)
                    _mm256_unpacklo_pd(pair_sum(_mm256_mul_pd(v_lo, v_lo)), pair_sum(_mm256_mul_pd(v_hi, v_hi))),
                    0b11011000);
                __m256d keep = zero;
                if (_mm256_movemask_pd(_mm256_cmp_pd(speed2, sticks_below, _CMP_LT_OQ)) != 0xf) {
                    const __m256d speed = _mm256_sqrt_pd(speed2);
                    keep = _mm256_and_pd(_mm256_cmp_pd(speed, dv, _CMP_GT_OQ),
                                         _mm256_sub_pd(one, _mm256_div_pd(dv, speed)));
                }
                v_lo = _mm256_mul_pd(_mm256_permute4x64_pd(keep, 0b01010000), v_lo);
                v_hi = _mm256_mul_pd(_mm256_permute4x64_pd(keep, 0b11111010), v_hi);
            }
            w = _mm256_add_pd(w, hi_torque);
        }
    };
    // With friction the kicks of friction_chunk disks first, then their drift, as in
    // kick_drift_avx512 (there the reason).
    const std::ptrdiff_t vector_end = begin + (end - begin) / 4 * 4;
    std::ptrdiff_t kicked_end = begin;
    std::ptrdiff_t i = begin;
    for (; i + 4 <= end; i += 4) {
        double* l_at = load + 4 * i;
        double* v_at = velocity + 2 * i;
        double* r_at = position + 2 * i;
        __m256d v_lo, v_hi, w;
        if constexpr (Friction) {
            kick_chunk_ahead<4>(i, vector_end, kicked_end, [&](std::ptrdiff_t k) {
                kick4(k, v_lo, v_hi, w);
                _mm256_storeu_pd(velocity + 2 * k, v_lo);
                _mm256_storeu_pd(velocity + 2 * k + 4, v_hi);
                _mm256_storeu_pd(omega + k, w);
            });
            v_lo = _mm256_loadu_pd(v_at);
            v_hi = _mm256_loadu_pd(v_at + 4);
            w = _mm256_loadu_pd(omega + i);
        } else {
            kick4(i, v_lo, v_hi, w);
            _mm256_storeu_pd(v_at, v_lo);
            _mm256_storeu_pd(v_at + 4, v_hi);
            _mm256_storeu_pd(omega + i, w);
        }
        for (int k = 0; k < 16; k += 4) _mm256_store_pd(l_at + k, zero);
        _mm256_storeu_pd(angle + i, _mm256_add_pd(_mm256_loadu_pd(angle + i), _mm256_mul_pd(vdt, w)));
        // Drift and wrap (Box::wrap_once: r ≥ L/2 → r − L, r < −L/2 → r + L).
        int up = 0, down = 0;  // bits 0, 2 (disks 0, 1) and 4, 6 (disks 2, 3): the x lanes
        const auto drift = [&](__m256d r, __m256d v, int shift) {
            r = _mm256_add_pd(r, _mm256_mul_pd(vdt, v));
            const __m256d ge = _mm256_cmp_pd(r, half, _CMP_GE_OQ);
            const __m256d lt = _mm256_cmp_pd(r, minus_half, _CMP_LT_OQ);
            up |= _mm256_movemask_pd(ge) << shift;
            down |= _mm256_movemask_pd(lt) << shift;
            return shifted(r, ge, lt);
        };
        const __m256d r_lo = drift(_mm256_loadu_pd(r_at), v_lo, 0);
        const __m256d r_hi = drift(_mm256_loadu_pd(r_at + 4), v_hi, 4);
        _mm256_storeu_pd(r_at, r_lo);
        _mm256_storeu_pd(r_at + 4, r_hi);
        if (((up | down) & 0x55) != 0) [[unlikely]] {
            for (int k = 0; k < 4; ++k)
                image_x[i + k] += ((up >> (2 * k)) & 1) - ((down >> (2 * k)) & 1);
        }
        // |r − reference|² under the minimum image (Box::minimum_image_wrapped: strict >).
        const auto displacement2 = [&](__m256d r, const double* ref) {
            const __m256d d = _mm256_sub_pd(r, _mm256_loadu_pd(ref));
            const __m256d image = shifted(d, _mm256_cmp_pd(d, half, _CMP_GT_OQ), _mm256_cmp_pd(d, minus_half, _CMP_LT_OQ));
            return _mm256_castpd_si256(pair_sum(_mm256_mul_pd(image, image)));
        };
        if constexpr (Speed) {  // |v|², for the time loop's bound on the displacement
            max_bits = max_bits_of(max_bits, _mm256_castpd_si256(pair_sum(_mm256_mul_pd(v_lo, v_lo))));
            max_bits = max_bits_of(max_bits, _mm256_castpd_si256(pair_sum(_mm256_mul_pd(v_hi, v_hi))));
        } else {
            max_bits = max_bits_of(max_bits, displacement2(r_lo, reference + 2 * i));
            max_bits = max_bits_of(max_bits, displacement2(r_hi, reference + 2 * i + 4));
        }
    }
    done = i;
    alignas(32) std::int64_t lanes[4];
    _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), max_bits);
    return std::max(std::max(lanes[0], lanes[1]), std::max(lanes[2], lanes[3]));
}
#endif

}  // namespace

bool kick_drift_has_team_path(const Disks& disks, const std::vector<Vec2>& reference) {
    return disks.external_force.empty() && reference.size() >= disks.n_mobile;
}

double kick_drift_disks_of_thread(const geometry::Box& box, Disks& disks, double h, double mu_b_g,
                                  double dt, const std::vector<Vec2>& reference,
                                  bool closing_kick_first) {
    const std::size_t n = disks.n_mobile;
    const auto tid = static_cast<std::size_t>(thread_index());
    const auto n_threads = static_cast<std::size_t>(team_size());
    return kick_drift_disk_range(box, disks, n * tid / n_threads, n * (tid + 1) / n_threads, h,
                                 mu_b_g, dt, reference, closing_kick_first);
}

namespace {

/// kick_drift_disk_range and kick_drift_disk_range_speed: the same pass, returning max |Δr|²
/// from the reference (Speed = false) or max |v|² after the kicks (Speed = true, no reference).
template <bool Speed>
double kick_drift_rows(const geometry::Box& box, Disks& disks, std::size_t first, std::size_t last,
                       double h, double mu_b_g, double dt, const Vec2* reference, bool closing_kick_first) {
    std::ptrdiff_t begin = static_cast<std::ptrdiff_t>(std::min(first, disks.n_mobile));
    std::ptrdiff_t end = static_cast<std::ptrdiff_t>(std::min(last, disks.n_mobile));
    if (end <= begin) return 0.0;
    const bool friction = mu_b_g != 0.0;
    std::int64_t max_bits = 0;
#if defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__BMI2__)
    {
        const auto vector_range =
            closing_kick_first
                ? (friction ? kick_drift_avx512<2, true, Speed> : kick_drift_avx512<2, false, Speed>)
                : (friction ? kick_drift_avx512<1, true, Speed> : kick_drift_avx512<1, false, Speed>);
        std::ptrdiff_t done = begin;
        max_bits = vector_range(begin, end, box, h, mu_b_g, dt, &disks.position.data()->x,
                                &disks.velocity.data()->x, disks.angle.data(),
                                disks.angular_velocity.data(), disks.image_x.data(),
                                &disks.load.data()->force.x, disks.inv_mass.data(),
                                disks.inv_inertia.data(), reference ? &reference->x : nullptr, done);
        begin = done;  // the scalar loop below takes the remaining < 8 disks
    }
#elif defined(__AVX2__)
    {
        const auto vector_range =
            closing_kick_first
                ? (friction ? kick_drift_avx2<2, true, Speed> : kick_drift_avx2<2, false, Speed>)
                : (friction ? kick_drift_avx2<1, true, Speed> : kick_drift_avx2<1, false, Speed>);
        std::ptrdiff_t done = begin;
        max_bits = vector_range(begin, end, box, h, mu_b_g, dt, &disks.position.data()->x,
                                &disks.velocity.data()->x, disks.angle.data(),
                                disks.angular_velocity.data(), disks.image_x.data(),
                                &disks.load.data()->force.x, disks.inv_mass.data(),
                                disks.inv_inertia.data(), reference ? &reference->x : nullptr, done);
        begin = done;  // the scalar loop below takes the remaining < 4 disks
    }
#else
    // No vector kernel (the portable build): with friction, the kicks of 64 disks first and then
    // their drift, as the vector kernels do (kick_drift_avx512 says why).
    if (friction) {
        const auto drift = kick_drift_range<0, false, Speed>;
        for (std::ptrdiff_t c = begin; c < end; c += friction_chunk) {
            const std::ptrdiff_t c_end = std::min(c + friction_chunk, end);
            if (closing_kick_first)
                kick_friction_range<2>(c, c_end, h, mu_b_g, disks.velocity.data(), disks.angular_velocity.data(),
                                       disks.load.data(), disks.inv_mass.data(), disks.inv_inertia.data());
            else
                kick_friction_range<1>(c, c_end, h, mu_b_g, disks.velocity.data(), disks.angular_velocity.data(),
                                       disks.load.data(), disks.inv_mass.data(), disks.inv_inertia.data());
            const double part = drift(c, c_end, box, h, mu_b_g, dt, disks.position.data(), disks.velocity.data(),
                                      disks.angle.data(), disks.angular_velocity.data(), disks.image_x.data(),
                                      disks.load.data(), disks.inv_mass.data(), disks.inv_inertia.data(), reference);
            max_bits = std::max(max_bits, std::bit_cast<std::int64_t>(part));
        }
        return std::bit_cast<double>(max_bits);
    }
#endif
    const auto range = closing_kick_first
                           ? (friction ? kick_drift_range<2, true, Speed> : kick_drift_range<2, false, Speed>)
                           : (friction ? kick_drift_range<1, true, Speed> : kick_drift_range<1, false, Speed>);
    const double tail = range(begin, end, box, h, mu_b_g, dt, disks.position.data(),
                              disks.velocity.data(), disks.angle.data(),
                              disks.angular_velocity.data(), disks.image_x.data(),
                              disks.load.data(), disks.inv_mass.data(),
                              disks.inv_inertia.data(), reference);
    return std::bit_cast<double>(std::max(max_bits, std::bit_cast<std::int64_t>(tail)));
}

}  // namespace

double kick_drift_disk_range(const geometry::Box& box, Disks& disks, std::size_t first,
                             std::size_t last, double h, double mu_b_g, double dt,
                             const std::vector<Vec2>& reference, bool closing_kick_first) {
    return kick_drift_rows<false>(box, disks, first, last, h, mu_b_g, dt, reference.data(), closing_kick_first);
}

double kick_drift_disk_range_speed(const geometry::Box& box, Disks& disks, std::size_t first,
                                   std::size_t last, double h, double mu_b_g, double dt,
                                   bool closing_kick_first) {
    return kick_drift_rows<true>(box, disks, first, last, h, mu_b_g, dt, nullptr, closing_kick_first);
}

double max_displacement2(const geometry::Box& box, const Disks& disks,
                         const std::vector<Vec2>& reference, std::size_t first, std::size_t last) {
    // The kick-drift's own |Δr|² (kick_drift_range; the AVX-512 kernel rounds the same). Not
    // NeighborList::stale(box, …), which takes the same max in a file where the compiler may
    // fuse x² + y²: the time loop's exact check must round as the kick-drift did before it.
    std::int64_t max_bits = 0;
    for (std::size_t i = first; i < std::min(last, disks.n_mobile); ++i)
        max_bits = std::max(max_bits, std::bit_cast<std::int64_t>(
                                          norm2(box.minimum_image_wrapped(disks.position[i], reference[i]))));
    return std::bit_cast<double>(max_bits);
}

double kick_drift_disks(const geometry::Box& box, Disks& disks, double h, double mu_b_g,
                        double dt, const std::vector<Vec2>& reference, bool closing_kick_first) {
    if (!kick_drift_has_team_path(disks, reference)) {  // rare paths
        if (closing_kick_first) kick_disks(disks, h, mu_b_g);
        kick_disks(disks, h, mu_b_g);
        std::fill_n(disks.load.begin(), disks.n_mobile, Load{});
        return drift_disks(box, disks, dt, reference);
    }
    double max_d2 = 0.0;  // an exact max: the same for any thread count
#pragma omp parallel reduction(max : max_d2) if (disks.size() >= min_disks_for_threads)
    max_d2 = kick_drift_disks_of_thread(box, disks, h, mu_b_g, dt, reference, closing_kick_first);
    return max_d2;
}

void kick_intruder(Intruder& intruder, double h) {
    if (!intruder.present) return;
    intruder.velocity += (h / intruder.mass) * (intruder.contact_force + intruder.drag_force);
    intruder.angular_velocity += (h / intruder.inertia) * intruder.contact_torque;
}

void drift_intruder(Intruder& intruder, double dt) {
    if (!intruder.present) return;
    intruder.position += dt * intruder.velocity;
    intruder.angle += dt * intruder.angular_velocity;
}

}  // namespace graindrag::engine
