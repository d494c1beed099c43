#include "usvtrack/models/waves/wave_kernel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>
#include <limits>
#include <numeric>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv::waves {

namespace {

constexpr std::size_t lanes = 8;

// Every operation below is an IEEE +, -, *, / or an integer or bit operation on the bit patterns,
// in a fixed order; the compiler may fuse multiply-adds where the instruction set has FMA, so the
// AVX-512 clone and the others can differ in the last bits (each stays within the tested 1e-12
// bound).
typedef double v8d __attribute__((vector_size(64)));
typedef long long v8l __attribute__((vector_size(64)));
typedef unsigned long long v8u __attribute__((vector_size(64)));

// Masks and selects by integer arithmetic and bit operations: GCC 12 turns a comparison or a ?:
// of these 64-byte vectors into a loop over the lanes where the instruction set has no 64-byte
// registers (the avx2 and x86-64 variants); these stay vector code on every variant.
// below(a, c): all ones where the non-negative a < c (non-negative doubles, NaN included, order as
// their bits, so this is a < c exactly). The sign bit of the difference is shifted down and
// negated: SSE2 and AVX2 have no 64-bit arithmetic shift.
inline __attribute__((always_inline)) v8l below(v8d a, double c) {
  return reinterpret_cast<v8l>(-((reinterpret_cast<v8u>(a) - __builtin_bit_cast(unsigned long long, c)) >> 63));
}
inline __attribute__((always_inline)) v8d select(v8l mask, v8d a, v8d b) {
  return reinterpret_cast<v8d>((mask & reinterpret_cast<v8l>(a)) | (~mask & reinterpret_cast<v8l>(b)));
}
inline __attribute__((always_inline)) v8d abs8(v8d x) {
  return reinterpret_cast<v8d>(reinterpret_cast<v8l>(x) & 0x7fffffffffffffffLL);
}

// The masks and selects of the double kernel, in either form. AVX-512 compares into its mask
// registers and blends with one instruction each, and there the integer form measured 3% slower,
// so its clone keeps the comparisons; the others use the integer form. Both give the same bits:
// the masks agree on every input (NaN included), and a select is exact.
enum class Masks { compare, integer };

template <Masks form>
struct Lanes {
  static inline __attribute__((always_inline)) v8l odd(v8l q) {
    if constexpr (form == Masks::compare) return (q & 1) != 0;
    else return -(q & 1);
  }
  static inline __attribute__((always_inline)) v8l zero(v8d x) {  // x == 0, either sign
    if constexpr (form == Masks::compare) return x == 0.0;
    else return below(abs8(x), std::numeric_limits<double>::denorm_min());  // |x| below the least subnormal
  }
  static inline __attribute__((always_inline)) v8l less(v8d a, double c) {  // a < c, for a with its sign bit clear
    if constexpr (form == Masks::compare) return a < c;
    else return below(a, c);
  }
  static inline __attribute__((always_inline)) v8d select(v8l mask, v8d a, v8d b) {
    if constexpr (form == Masks::compare) return mask ? a : b;
    else return waves::select(mask, a, b);
  }
};

// The reduction by pi/2 of the double sin/cos and of the single kernel's phase: 2/pi, and pi/2 in
// three parts, the first two of 33 bits (so n * part is exact for |n| < 2^20); adding the shifter
// rounds to an integer, held in the low mantissa bits.
constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
constexpr double half_pi_1 = 0x1.921fb54400000p+0, half_pi_2 = 0x1.0b4611a600000p-34, half_pi_3 = 0x1.3198a2e037073p-69;
constexpr double round_shifter = 0x1.8p52;

struct SinCos {
  v8d s, c;
  v8d sin_poly, cos_poly;  // the polynomials at r, for the yaw factor of small E (where r = E)
};

// sin and cos of x, |x| < 1.6e6: x = n pi/2 + r with pi/2 split into three parts (the first
// two of 33 bits, so n * part is exact for |n| < 2^20), then polynomials on |r| <= pi/4 and
// the quadrant n mod 4.
template <bool wide_range, Masks form>
inline __attribute__((always_inline)) SinCos sincos8(v8d x) {
  const double p1 = half_pi_1, p2 = half_pi_2, p3 = half_pi_3;
  const v8d shifted = x * two_over_pi + round_shifter;
  const v8d n = shifted - round_shifter;
  const v8l quadrant = reinterpret_cast<v8l>(shifted) & 3;
  // E and F stay below 200 rad (|n| < 128): two parts of pi/2 leave an error below 1e-24 there.
  const v8d r = wide_range ? ((x - n * p1) - n * p2) - n * p3 : (x - n * p1) - n * (p2 + p3);
  // Horner's scheme: the kernel is bound by the number of multiplies and FMAs, not by latency
  // (the blocks are independent and overlap), so no extra powers of z are formed (Estrin's
  // scheme measured 14% slower).
  const v8d z = r * r;
  // sin r = r + r z S(z), cos r = 1 + z C(z), with S of degree 4 and C of degree 5: the Taylor
  // series to z^15, economized by Chebyshev polynomials on z in [0, 0.6169] (|r| <= pi/4 +
  // 3e-5). Dropping the Chebyshev terms moves sin by at most 1.35e-14 and cos by at most
  // 1.9e-16 (the sum of the dropped coefficients times r^3, r^2); |S - S_exact| <= 2.8e-14.
  const v8d sin_poly =
      -0x1.555555555516cp-3 +
      z * (0x1.1111110fd3e03p-7 + z * (-0x1.a019fd9b43b58p-13 + z * (0x1.71d9a9f62d1c1p-19 + z * -0x1.aa2855967a97ep-26)));
  const v8d sin_r = r + (r * z) * sin_poly;
  const v8d cos_poly =
      -0x1.ffffffffffffap-2 +
      z * (0x1.5555555554137p-5 +
           z * (-0x1.6c16c1691d879p-10 +
                z * (0x1.a019fc7b3df0ep-16 + z * (-0x1.27e0f56d92181p-22 + z * 0x1.1c0642e626177p-29))));
  const v8d cos_r = 1.0 + z * cos_poly;
  const v8l odd = Lanes<form>::odd(quadrant);
  const v8d s = Lanes<form>::select(odd, cos_r, sin_r);
  const v8d c = Lanes<form>::select(odd, sin_r, cos_r);
  const v8l sin_sign = (quadrant & 2) << 62;        // negative in quadrants 2, 3
  const v8l cos_sign = ((quadrant + 1) & 2) << 62;  // negative in quadrants 1, 2
  return {reinterpret_cast<v8d>(reinterpret_cast<v8l>(s) ^ sin_sign),
          reinterpret_cast<v8d>(reinterpret_cast<v8l>(c) ^ cos_sign), sin_poly, cos_poly};
}

// sin x alone, |x| < 200 (F): x = n pi + r, |r| <= pi/2, sin x = (-1)^n sin r. One polynomial
// and one sign flip, no quadrant selects. pi in two parts (33 bits, then the rest to 1e-24
// relative), n * part exact for |n| < 2^20. sin r = r + r z S(z), S of degree 6: the Taylor
// series economized by Chebyshev polynomials on z in [0, 2.4675] (|r| <= pi/2 + 3e-5),
// within 7.3e-16 of sin r.
inline __attribute__((always_inline)) v8d sin8(v8d x) {
  const double inv_pi = 0x1.45f306dc9c883p-2;
  const double p1 = 0x1.921fb54400000p+1, p23 = 0x1.0b4611a600000p-33 + 0x1.3198a2e037073p-68;
  const v8d shifted = x * inv_pi + round_shifter;
  const v8d n = shifted - round_shifter;
  const v8d r = (x - n * p1) - n * p23;
  const v8d z = r * r;
  const v8d poly =
      -0x1.555555555554fp-3 +
      z * (0x1.111111111006cp-7 +
           z * (-0x1.a01a019e69eb2p-13 +
                z * (0x1.71de394e7bfedp-19 +
                     z * (-0x1.ae63be07e8bffp-26 + z * (0x1.60f6f32a44d83p-33 + z * -0x1.a109a01b366aep-41)))));
  const v8d s = r + (r * z) * poly;
  return reinterpret_cast<v8d>(reinterpret_cast<v8l>(s) ^ (reinterpret_cast<v8l>(shifted) << 63));
}

inline __attribute__((always_inline)) v8d load(const double* p) {
  v8d v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

// Single precision: 16 floats per vector (one AVX-512 register), the phase half in 8-double
// vectors. Float unit roundoff u = 2^-24; the error bounds of these functions are used by
// single_rounding_bound() below.
typedef float v16f __attribute__((vector_size(64)));
typedef int v16i __attribute__((vector_size(64)));
typedef float v8f __attribute__((vector_size(32)));

inline __attribute__((always_inline)) v16f loadf(const float* p) {
  v16f v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline __attribute__((always_inline)) v16f join(v8f lo, v8f hi) {
  return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}
inline __attribute__((always_inline)) v8d low_to_double(v16f x) {
  return __builtin_convertvector(__builtin_shufflevector(x, x, 0, 1, 2, 3, 4, 5, 6, 7), v8d);
}
inline __attribute__((always_inline)) v8d high_to_double(v16f x) {
  return __builtin_convertvector(__builtin_shufflevector(x, x, 8, 9, 10, 11, 12, 13, 14, 15), v8d);
}

// The masks and selects of the double kernel (see below(v8d, double)) for floats, whose 32-bit
// lanes have an arithmetic shift on every variant.
inline __attribute__((always_inline)) v16i below(v16f a, float c) {
  return (reinterpret_cast<v16i>(a) - __builtin_bit_cast(int, c)) >> 31;
}
inline __attribute__((always_inline)) v16f select(v16i mask, v16f a, v16f b) {
  return reinterpret_cast<v16f>((mask & reinterpret_cast<v16i>(a)) | (~mask & reinterpret_cast<v16i>(b)));
}
inline __attribute__((always_inline)) v16f abs16(v16f x) {
  return reinterpret_cast<v16f>(reinterpret_cast<v16i>(x) & 0x7fffffff);
}

struct SinCos16 {
  v16f s, c, sin_poly, cos_poly;
};

// sin and cos of the reduced argument r, |r| <= pi/4 (+ rounding), in the quadrant q. sin r =
// r + r z S(z), S of degree 2, cos r = 1 + z C(z), C of degree 3 (z = r^2): least-squares fits on
// Chebyshev nodes of z in [0, 0.6170], each coefficient rounded to float before the next is fitted.
// With exact arithmetic they are within 1.9e-9 (0.03 u) of sin r and 1.1e-10 of cos r; evaluated
// in float, within 1.4 u of sin and cos at the float r.
inline __attribute__((always_inline)) SinCos16 sincos16_reduced(v16f r, v16i q) {
  const v16f z = r * r;
  const v16f sin_poly = -0x1.55554p-3f + z * (0x1.1105bcp-7f + z * -0x1.98dc3p-13f);
  const v16f cos_poly = -0.5f + z * (0x1.55554ap-5f + z * (-0x1.6c0c2ep-10f + z * 0x1.99eaccp-16f));
  const v16f sin_r = r + (r * z) * sin_poly;
  const v16f cos_r = 1.0f + z * cos_poly;
  const v16i odd = -(q & 1);
  const v16f s = select(odd, cos_r, sin_r);
  const v16f c = select(odd, sin_r, cos_r);
  const v16i sin_sign = (q & 2) << 30;        // negative in quadrants 2, 3
  const v16i cos_sign = ((q + 1) & 2) << 30;  // negative in quadrants 1, 2
  return {reinterpret_cast<v16f>(reinterpret_cast<v16i>(s) ^ sin_sign),
          reinterpret_cast<v16f>(reinterpret_cast<v16i>(c) ^ cos_sign), sin_poly, cos_poly};
}

// Float Cody-Waite with pi/2 (or pi) in two parts, the first of 13 significant bits: n * part is
// exact for |n| < 2^11, x - n * part is then exact (a multiple of the smaller of the two last
// bits, below 1 in size), and the rest of pi/2 leaves an error below 2^-42 |n|. Valid for
// |x| < 3000 (the constructor checks k L / 2 and k B / 2 against this).
constexpr float single_reduction_limit = 3000.0f;
constexpr float float_shifter = 0x1.8p23f;  // adding it rounds to an integer, held in the low mantissa bits

inline __attribute__((always_inline)) SinCos16 sincos16(v16f x) {
  const float two_over_pi = 0x1.45f306p-1f, p1 = 0x1.922p+0f, p2 = -0x1.2aeef4p-18f;  // p1 + p2 = pi/2 to 2^-42
  const v16f shifted = x * two_over_pi + float_shifter;
  const v16f n = shifted - float_shifter;
  const v16f r = (x - n * p1) - n * p2;
  return sincos16_reduced(r, reinterpret_cast<v16i>(shifted) & 3);
}

// sin x alone (F): x = n pi + r, |r| <= pi/2, sin x = (-1)^n sin r, S of degree 3 fitted as above
// on z in [0, 2.4677]: within 4.9e-9 (0.08 u) of sin r, evaluated in float within 1.7 u.
inline __attribute__((always_inline)) v16f sin16(v16f x) {
  const float inv_pi = 0x1.45f306p-2f, p1 = 0x1.922p+1f, p2 = -0x1.2aeef4p-17f;
  const v16f shifted = x * inv_pi + float_shifter;
  const v16f n = shifted - float_shifter;
  const v16f r = (x - n * p1) - n * p2;
  const v16f z = r * r;
  const v16f poly = -0x1.55548p-3f + z * (0x1.110e5cp-7f + z * (-0x1.9f5dep-13f + z * 0x1.5ce096p-19f));
  const v16f s = r + (r * z) * poly;
  return reinterpret_cast<v16f>(reinterpret_cast<v16i>(s) ^ (reinterpret_cast<v16i>(shifted) << 31));
}

}  // namespace

// The inputs of one evaluation of eqs. (15)-(17) (declared in the header for the kernel's pointer
// to its variant).
struct KernelInput {
  const double *k_cos_theta, *k_sin_theta, *omega, *eps, *a_x, *a_y, *a_n;
  std::size_t padded;
  // E = e_c k cos(theta) + e_s k sin(theta) and F = f_c k cos(theta) + f_s k sin(theta): the
  // angle sums for cos / sin (psi - theta), scaled by L/2 and B/2.
  double e_c, e_s, f_c, f_s, t, q_cos, q_sin;
  // Single precision: float copies of k cos/sin theta and of the amplitude factors, and of e_c..f_s.
  const float *k_cos_theta_f, *k_sin_theta_f, *a_x_f, *a_y_f, *a_n_f;
  float e_cf, e_sf, f_cf, f_sf;
};

namespace {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(USVTRACK_NO_CLONES)
#define USVTRACK_WAVE_VARIANTS 1
#else
#define USVTRACK_WAVE_VARIANTS 0
#endif

struct Sums {
  v8d x, y, n;
};

// The phase argument of eqs. (15)-(17) of the 8 components at c, omega t - k q - eps, from their
// k cos theta and k sin theta.
inline __attribute__((always_inline)) v8d phase_argument8(const KernelInput& in, std::size_t c, v8d kc, v8d ks) {
  const v8d kq = in.q_cos * kc + in.q_sin * ks;  // k q
  return (load(in.omega + c) * in.t - kq) - load(in.eps + c);
}

// Adds the 8 components at c to sums.
template <Masks form>
inline __attribute__((always_inline)) void add_block(const KernelInput& in, std::size_t c, Sums& sums) {
  using L = Lanes<form>;
  const v8d kc = load(in.k_cos_theta + c), ks = load(in.k_sin_theta + c);
  // An exact zero (E at beam seas, F at head and following seas) becomes 2^-500: its sin is then
  // exactly 2^-500 and sin(x) * (1/x) the sinc limit 1, with no further selects. Otherwise
  // |E|, |F| exceed about 1e-93 (k L >= 1e-60, and a non-zero sum of two products is at least
  // about 2^-106 of the larger one), so E F cannot underflow.
  const v8d tiny = v8d{} + 0x1p-500;
  const v8d e_raw = in.e_c * kc + in.e_s * ks;  // E_ij = k L/2 cos(psi - theta_j)
  const v8d f_raw = in.f_c * kc + in.f_s * ks;  // F_ij = k B/2 sin(psi - theta_j)
  const v8d e = L::select(L::zero(e_raw), tiny, e_raw), f = L::select(L::zero(f_raw), tiny, f_raw);
  const v8d arg = phase_argument8(in, c, kc, ks);
  const SinCos se = sincos8<false, form>(e), sp = sincos8<true, form>(arg);
  const v8d sin_f = sin8(f);
  // One division for 1/E and 1/F (divisions dominate the cost otherwise).
  const v8d inv_ef = 1.0 / (e * f);
  const v8d inv_e = f * inv_ef, inv_f = e * inv_ef;
  const v8d sinc_e = se.s * inv_e, sinc_f = sin_f * inv_f;
  // (sin E / E - cos E) / E. For |E| < 1/2 the quadrant is 0 and r = E exactly, and with
  // sin r = r + r z S, cos r = 1 + z C: sin r - r cos r = r z (S - C), free of the
  // cancellation of the direct form (S - C = 1/3 - z/30 + ...). The factor is then E (S - C).
  const v8d yaw = L::select(L::less(abs8(e), 0.5), e * (se.sin_poly - se.cos_poly), (sinc_e - se.c) * inv_e);
  sums.x += load(in.a_x + c) * se.s * sinc_f * sp.s;  // eq. (15)
  sums.y += load(in.a_y + c) * sinc_e * sin_f * sp.s;  // eq. (16)
  sums.n += load(in.a_n + c) * sinc_f * yaw * sp.c;   // eq. (17)
}

// Sum of eqs. (15)-(17) over the active components, lane by lane, then across lanes in a fixed
// order. k q = q_cos k cos(theta) + q_sin k sin(theta) is the distance term of the phase:
// k V t cos(chi) for the encounter phase, k (x cos(theta) + y sin(theta)) for the spatial one.
// Two blocks per step, each with its own sums (measured 2% faster than one), and a last single
// block when the number of blocks is odd.
template <Masks form>
inline __attribute__((always_inline)) void first_order_sums_body(const KernelInput& in, double* out) {
  Sums a = {}, b = {};
  std::size_t c = 0;
  for (; c + 2 * lanes <= in.padded; c += 2 * lanes) {
    add_block<form>(in, c, a);
    add_block<form>(in, c + lanes, b);
  }
  if (c < in.padded) add_block<form>(in, c, a);
  const v8d x = a.x + b.x, y = a.y + b.y, n = a.n + b.n;
  out[0] = out[1] = out[2] = 0.0;
  for (std::size_t l = 0; l < lanes; ++l) {
    out[0] += x[l];
    out[1] += y[l];
    out[2] += n[l];
  }
}

// Single precision. The phase argument of 8 components in double (it reaches 1.6e6 rad, where a
// float's spacing is 0.125 rad), reduced by pi/2 as in sincos8: r and n are then small and go to
// float exactly enough (r to 2^-24 relative, n exactly, |n| < 2^22).
inline __attribute__((always_inline)) void reduced_phase8(const KernelInput& in, std::size_t c, v8f& r_f, v8f& n_f) {
  const v8d arg = phase_argument8(in, c, load(in.k_cos_theta + c), load(in.k_sin_theta + c));
  const v8d n = (arg * two_over_pi + round_shifter) - round_shifter;
  // Two parts suffice here: the rest of pi/2 leaves |n| 2^-86 < 1e-19 rad, far below the float
  // rounding of r.
  const v8d r = (arg - n * half_pi_1) - n * (half_pi_2 + half_pi_3);
  r_f = __builtin_convertvector(r, v8f);
  n_f = __builtin_convertvector(n, v8f);
}

struct Terms16 {
  v16f x, y, n;
};

// The terms of eqs. (15)-(17) of the 16 components at c, in float: as add_block, with E and F
// formed in float from float k cos/sin theta (|E|, |F| < 3000) and reduced in float.
inline __attribute__((always_inline)) Terms16 block_terms16(const KernelInput& in, std::size_t c) {
  v8f r_lo, n_lo, r_hi, n_hi;
  reduced_phase8(in, c, r_lo, n_lo);
  reduced_phase8(in, c + 8, r_hi, n_hi);
  const v16f n_phase = join(n_lo, n_hi) + float_shifter;  // the quadrant in the low bits
  const SinCos16 sp = sincos16_reduced(join(r_lo, r_hi), reinterpret_cast<v16i>(n_phase) & 3);

  const v16f kc = loadf(in.k_cos_theta_f + c), ks = loadf(in.k_sin_theta_f + c);
  const v16f e_raw = in.e_cf * kc + in.e_sf * ks;  // E_ij = k L/2 cos(psi - theta_j)
  const v16f f_raw = in.f_cf * kc + in.f_sf * ks;  // F_ij = k B/2 sin(psi - theta_j)
  // |E|, |F| below 2^-60 (zero at beam, head and following seas, and the padding) become 2^-60,
  // whose sin the polynomial returns exactly: sin(x) / x is the sinc limit 1, and E F >= 2^-120
  // stays a normal float (1 / (E F) <= 2^120 does not overflow).
  const float tiny = 0x1p-60f;
  const v16f abs_e = abs16(e_raw);
  const v16f e = select(below(abs_e, tiny), v16f{} + tiny, e_raw);
  const v16f f = select(below(abs16(f_raw), tiny), v16f{} + tiny, f_raw);
  const SinCos16 se = sincos16(e);
  const v16f sin_f = sin16(f);
  const v16f inv_ef = 1.0f / (e * f);
  const v16f inv_e = f * inv_ef, inv_f = e * inv_ef;
  const v16f sinc_e = se.s * inv_e, sinc_f = sin_f * inv_f;
  // (sin E / E - cos E) / E, for |E| < 1/2 as E (S - C) (see add_block).
  const v16f yaw = select(below(abs_e, 0.5f), e * (se.sin_poly - se.cos_poly), (sinc_e - se.c) * inv_e);
  return {loadf(in.a_x_f + c) * se.s * sinc_f * sp.s,   // eq. (15)
          loadf(in.a_y_f + c) * sinc_e * sin_f * sp.s,  // eq. (16)
          loadf(in.a_n_f + c) * sinc_f * yaw * sp.c};   // eq. (17)
}

inline __attribute__((always_inline)) void add_to(Sums& sums, const Terms16& t) {
  sums.x += low_to_double(t.x) + high_to_double(t.x);
  sums.y += low_to_double(t.y) + high_to_double(t.y);
  sums.n += low_to_double(t.n) + high_to_double(t.n);
}


// Blocks of 16. The terms of 8 consecutive blocks are summed in float (at most 7 u of their
// absolute sum), then added to double sums, so the long sums lose nothing to float. Converting
// every block's terms to double measured 3.8 us per evaluation of the paper's sea, every 2nd
// block's 3.0 us, every 8th 2.5 us, every 16th 2.4 us (AVX-512).
inline __attribute__((always_inline)) void first_order_sums_single_body(const KernelInput& in, double* out) {
  constexpr std::size_t block = 16, chunk = 8;
  Sums a = {};
  std::size_t c = 0;
  for (; c + chunk * block <= in.padded;) {
    Terms16 t = block_terms16(in, c);
    c += block;
    for (std::size_t b = 1; b < chunk; ++b, c += block) {
      const Terms16 next = block_terms16(in, c);
      t.x += next.x;
      t.y += next.y;
      t.n += next.n;
    }
    add_to(a, t);
  }
  for (; c < in.padded; c += block) add_to(a, block_terms16(in, c));
  out[0] = out[1] = out[2] = 0.0;
  for (std::size_t l = 0; l < lanes; ++l) {
    out[0] += a.x[l];
    out[1] += a.y[l];
    out[2] += a.n[l];
  }
}

// The same sums compiled for each instruction set (the vector type is 8 doubles wide in each: one
// AVX-512 register, two AVX2 ones, four SSE2 ones). The kernel picks one when it is built
// (WaveKernel::variant_in_use): the best the machine has, or the one USVTRACK_WAVE_KERNEL names.
#if USVTRACK_WAVE_VARIANTS
__attribute__((target("avx512f"))) void first_order_sums_avx512f(const KernelInput& in, double* out) {
  first_order_sums_body<Masks::compare>(in, out);
}
__attribute__((target("avx2"))) void first_order_sums_avx2(const KernelInput& in, double* out) {
  first_order_sums_body<Masks::integer>(in, out);
}
__attribute__((target("avx512f"))) void first_order_sums_single_avx512f(const KernelInput& in, double* out) {
  first_order_sums_single_body(in, out);
}
__attribute__((target("avx2"))) void first_order_sums_single_avx2(const KernelInput& in, double* out) {
  first_order_sums_single_body(in, out);
}
#endif
void first_order_sums_x86_64(const KernelInput& in, double* out) { first_order_sums_body<Masks::integer>(in, out); }
void first_order_sums_single_x86_64(const KernelInput& in, double* out) { first_order_sums_single_body(in, out); }

// The most |sinc(F) (sin E / E - cos E) / E| reaches over all chi, with E = a cos(chi) and
// F = b sin(chi) (a = k L / 2, b = k B / 2). On each of 512 pieces of [0, pi/2] (the other
// quarters mirror it) |sinc F| <= min(1, 1 / |F|) at the piece's start, and the yaw factor is
// bounded by min(1/2, |E|/3, (1 + |E|) / E^2), each term at its worst end of the piece:
// |sin E - E cos E| = |int_0^E x sin x dx| <= min(E^2/2, |E|^3/3, 1 + |E|).
constexpr int yaw_bound_pieces = 512;

// sin and cos at the ends of the pieces, the same for every component: computed once, so that
// building the kernel of a 2500-component sea costs multiplies, not 4 million sin/cos calls.
struct PieceEnds {
  std::array<double, yaw_bound_pieces + 1> sin_chi, cos_chi;
};

const PieceEnds& piece_ends() {
  static const PieceEnds ends = [] {
    PieceEnds e;
    for (int p = 0; p <= yaw_bound_pieces; ++p) {
      const double chi = 0.5 * pi * p / yaw_bound_pieces;
      e.sin_chi[static_cast<std::size_t>(p)] = std::sin(chi);
      e.cos_chi[static_cast<std::size_t>(p)] = std::cos(chi);
    }
    return e;
  }();
  return ends;
}

double yaw_product_bound(double a, double b) {
  const PieceEnds& ends = piece_ends();
  double worst = 0.0;
  for (std::size_t p = 0; p < static_cast<std::size_t>(yaw_bound_pieces); ++p) {
    const double f_lo = b * ends.sin_chi[p];
    const double sinc_bound = f_lo > 1.0 ? 1.0 / f_lo : 1.0;
    const double e_hi = a * ends.cos_chi[p], e_lo = a * ends.cos_chi[p + 1];
    double yaw_bound = std::min(0.5, e_hi / 3.0);
    if (e_lo > 0.0) yaw_bound = std::min(yaw_bound, (1.0 + e_lo) / (e_lo * e_lo));
    worst = std::max(worst, sinc_bound * yaw_bound);
  }
  return worst * (1.0 + 1e-12);  // covers the rounding of sin / cos above
}

// The most the single-precision terms of one component can differ from exact arithmetic, per
// DOF, at any state (u = 2^-24; a = k L / 2 and b = k B / 2 bound |E| and |F|):
// - E and F are formed from four float roundings of inputs and products: |dE| <= 4.1 u a,
//   |dF| <= 4.1 u b (|cos psi cos theta| + |sin psi sin theta| <= 1).
// - Reduction and polynomials (see sincos16, sin16): sin and cos of E and of the phase within
//   2.5 u, sin F within 3 u; sinc E and sinc F (with the three roundings of 1 / E and 1 / F and
//   one of the product) within 7.5 u, plus 0.437 |dE| (|sinc'| <= 0.437); the yaw factor
//   g(E) = (sin E - E cos E) / E^2 within 22.5 u (its worst case, at |E| = 1/2:
//   (7.5 u + 2.5 u) / |E| + 2.5 u), plus |dE| / 3 (|g'| <= 1/3).
// - The amplitude factor's rounding, three products and the float sum of 8 blocks: 10.5 u of
//   the term's bound.
// Each term is a product of three factors bounded by 1 or by min(1, a), min(1, b),
// min(1/2, a/3); the error of the product is at most the sum of each factor's error times the
// others' bounds (first order; the 1% covers the products of errors).
Vec3 single_rounding_bound(double a, double b, double ax, double ay, double an) {
  const double u = 0x1p-24;
  const double m_e = std::min(1.0, a), m_f = std::min(1.0, b), m_yaw = std::min(0.5, a / 3.0);
  const double d_sin_e = 4.1 * a + 2.5, d_sin_f = 4.1 * b + 3.0, d_phase = 2.5;
  const double d_sinc_e = 1.8 * a + 7.5, d_sinc_f = 1.8 * b + 7.5, d_yaw = 1.37 * a + 22.5, d_product = 10.5;
  const double x = d_sin_e + m_e * (d_sinc_f + d_phase + d_product);             // eq. (15)
  const double y = d_sin_f + m_f * (d_sinc_e + d_phase + d_product);             // eq. (16)
  const double n = d_yaw + m_yaw * (d_sinc_f + d_phase + d_product);             // eq. (17)
  return 1.01 * u * Vec3(std::abs(ax) * x, std::abs(ay) * y, std::abs(an) * n);
}

}  // namespace

WaveKernel::WaveKernel(const WaveRealization& r, const VesselDimensions& d, double skip_tolerance,
                       KernelPrecision precision)
    : precision_(precision) {
  check_dimensions(d);
  variant_ = variant_in_use();
  const bool single = precision == KernelPrecision::single_precision;
#if USVTRACK_WAVE_VARIANTS
  if (single)
    sums_ = variant_ == "avx512f" ? first_order_sums_single_avx512f
            : variant_ == "avx2"  ? first_order_sums_single_avx2
                                  : first_order_sums_single_x86_64;
  else
    sums_ = variant_ == "avx512f" ? first_order_sums_avx512f : variant_ == "avx2" ? first_order_sums_avx2 : first_order_sums_x86_64;
#else
  sums_ = single ? first_order_sums_single_x86_64 : first_order_sums_x86_64;
#endif
  if (!(skip_tolerance >= 0.0 && skip_tolerance < 1.0))
    throw ConfigError("waves: skip_tolerance must lie in [0, 1), got " + std::to_string(skip_tolerance));
  components_ = r.size();
  half_length_ = 0.5 * d.length;
  half_breadth_ = 0.5 * d.breadth;
  gravity_ = d.gravity;
  const double rho_g = d.water_density * d.gravity;

  // Per-component constants and bounds.
  const std::size_t n = r.size();
  std::vector<double> k(n), ax(n), ay(n), an(n);
  std::vector<Vec3> bound(n);
  // The yaw bound depends on k alone, and the components of one frequency band are consecutive
  // and share it: one evaluation per band (50) instead of per component (2500).
  double yaw_bound_k = std::numeric_limits<double>::quiet_NaN(), yaw_bound = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    k[c] = r.omega[c] * r.omega[c] / d.gravity;
    const double c_over_k = depth_factor_over_k(k[c], d.draft);
    ax[c] = -2.0 * rho_g * d.breadth * r.amplitude[c] * c_over_k;                    // eq. (15)
    ay[c] = 2.0 * rho_g * d.length * r.amplitude[c] * c_over_k;                      // eq. (16)
    an[c] = -rho_g * d.length * d.length * d.breadth * r.amplitude[c] * k[c] * c_over_k;  // eq. (17)
    if (!(k[c] == yaw_bound_k)) {
      yaw_bound_k = k[c];
      yaw_bound = yaw_product_bound(k[c] * half_length_, k[c] * half_breadth_);
    }
    bound[c] = {std::abs(ax[c]) * std::min(1.0, k[c] * half_length_), std::abs(ay[c]) * std::min(1.0, k[c] * half_breadth_),
                std::abs(an[c]) * yaw_bound};
    bound_total_ += bound[c];

    // Drift: sum over i first, per direction, then the angle-sum identity for chi.
    const Vec3 along = drift_component(k[c], r.amplitude[c], 0.0, d);        // cos(chi) = 1 part of X_D
    const Vec3 across = drift_component(k[c], r.amplitude[c], 0.5 * pi, d);  // sin(chi) = 1 part of Y_D, N_D
    if (!along.allFinite() || !across.allFinite())
      throw ConfigError("waves: the drift load of component " + std::to_string(c) + " (omega = " +
                        std::to_string(r.omega[c]) + " rad/s) overflows");
    const double ct = std::cos(r.theta[c]), st = std::sin(r.theta[c]);
    dx_c_ += ct * along.x();
    dx_s_ += st * along.x();
    dy_c_ += ct * across.y();
    dy_s_ += st * across.y();
    dn_c_ += ct * across.z();
    dn_s_ += st * across.z();
  }

  // Components to keep: drop the smallest (relative to each DOF's total) while the dropped
  // bounds stay within the tolerance on every DOF.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<bool> keep(n, true);
  if (skip_tolerance > 0.0) {
    auto weight = [&](std::size_t c) {
      double w = 0.0;
      for (int a = 0; a < 3; ++a)
        if (bound_total_[a] > 0.0) w = std::max(w, bound[c][a] / bound_total_[a]);
      return w;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return weight(a) < weight(b); });
    for (std::size_t c : order) {
      const Vec3 next = skip_bound_ + bound[c];
      if ((next.array() > skip_tolerance * bound_total_.array()).any()) break;
      skip_bound_ = next;
      keep[c] = false;
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (!keep[c]) continue;
    if ((bound[c].array() == 0.0).all()) keep[c] = false;  // exact zeros cost nothing
    // Waves longer than 1e60 L load the hull by less than 1e-60 of their amplitude factor; left
    // out (and counted in the bound) so that E F cannot underflow in the kernel.
    if (k[c] * d.length < 1e-60) {
      keep[c] = false;
      skip_bound_ += bound[c];
    }
  }

  for (std::size_t c = 0; c < n; ++c) {
    if (!keep[c]) continue;
    ++active_;
    if (!single) continue;
    const double a = k[c] * half_length_, b = k[c] * half_breadth_;
    if (!(a < single_reduction_limit && b < single_reduction_limit))
      throw ConfigError("waves: kernel_precision = single needs k L/2 and k B/2 below " +
                        std::to_string(static_cast<int>(single_reduction_limit)) + " rad (the range of its float "
                        "reduction); component " + std::to_string(c) + " (omega = " + std::to_string(r.omega[c]) +
                        " rad/s) has k L/2 = " + std::to_string(a) + ", k B/2 = " + std::to_string(b) +
                        "; use kernel_precision = double");
    rounding_bound_ += single_rounding_bound(a, b, ax[c], ay[c], an[c]);
  }
  const std::size_t block = single ? 16 : lanes;
  padded_ = (active_ + block - 1) / block * block;
  for (auto* v : {&k_cos_theta_, &k_sin_theta_, &omega_, &eps_, &a_x_, &a_y_, &a_n_}) v->assign(padded_, 0.0);
  if (single)
    for (auto* v : {&k_cos_theta_f_, &k_sin_theta_f_, &a_x_f_, &a_y_f_, &a_n_f_}) v->assign(padded_, 0.0f);
  std::size_t slot = 0;
  for (std::size_t c = 0; c < n; ++c) {
    if (!keep[c]) continue;
    k_cos_theta_[slot] = k[c] * std::cos(r.theta[c]);
    k_sin_theta_[slot] = k[c] * std::sin(r.theta[c]);
    omega_[slot] = r.omega[c];
    eps_[slot] = r.phase[c];
    a_x_[slot] = ax[c];
    a_y_[slot] = ay[c];
    a_n_[slot] = an[c];
    if (single) {
      k_cos_theta_f_[slot] = static_cast<float>(k_cos_theta_[slot]);
      k_sin_theta_f_[slot] = static_cast<float>(k_sin_theta_[slot]);
      a_x_f_[slot] = static_cast<float>(ax[c]);
      a_y_f_[slot] = static_cast<float>(ay[c]);
      a_n_f_[slot] = static_cast<float>(an[c]);
    }
    ++slot;
  }
}

WaveLoads WaveKernel::evaluate(WavePhase phase, double t, const Vec3& eta, const Vec3& nu) const {
  const double cos_psi = std::cos(eta.z()), sin_psi = std::sin(eta.z());
  // cos(psi - theta) = cos psi cos theta + sin psi sin theta, sin(psi - theta) = sin psi cos theta - cos psi sin theta.
  KernelInput in{k_cos_theta_.data(), k_sin_theta_.data(), omega_.data(), eps_.data(), a_x_.data(), a_y_.data(),
                 a_n_.data(), padded_, half_length_ * cos_psi, half_length_ * sin_psi, half_breadth_ * sin_psi,
                 -half_breadth_ * cos_psi, t, 0.0, 0.0, k_cos_theta_f_.data(), k_sin_theta_f_.data(),
                 a_x_f_.data(), a_y_f_.data(), a_n_f_.data(), 0.0f, 0.0f, 0.0f, 0.0f};
  in.e_cf = static_cast<float>(in.e_c);
  in.e_sf = static_cast<float>(in.e_s);
  in.f_cf = static_cast<float>(in.f_c);
  in.f_sf = static_cast<float>(in.f_s);
  if (phase == WavePhase::spatial) {
    in.q_cos = eta.x();
    in.q_sin = eta.y();
  } else {
    const double vt = std::hypot(nu.x(), nu.y()) * t;  // V t cos(chi) = V t (cos psi cos theta + sin psi sin theta)
    in.q_cos = vt * cos_psi;
    in.q_sin = vt * sin_psi;
  }
  double sums[3];
  sums_(in, sums);
  WaveLoads loads;
  loads.first_order = {sums[0], sums[1], sums[2]};
  loads.drift = {cos_psi * dx_c_ + sin_psi * dx_s_,   // eq. (18)
                 sin_psi * dy_c_ - cos_psi * dy_s_,   // eq. (19)
                 sin_psi * dn_c_ - cos_psi * dn_s_};  // eq. (20)
  return loads;
}

const char* WaveKernel::instruction_set() {
#if USVTRACK_WAVE_VARIANTS
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return "avx512f";
  if (__builtin_cpu_supports("avx2")) return "avx2";
#endif
  return "x86-64";
}

std::vector<std::string> WaveKernel::variants() {
#if USVTRACK_WAVE_VARIANTS
  return {"avx512f", "avx2", "x86-64"};
#else
  return {"x86-64"};
#endif
}

bool WaveKernel::variant_supported(const std::string& name) {
  const std::vector<std::string> all = variants();
  if (std::find(all.begin(), all.end(), name) == all.end()) return false;
#if USVTRACK_WAVE_VARIANTS
  __builtin_cpu_init();
  if (name == "avx512f") return __builtin_cpu_supports("avx512f");
  if (name == "avx2") return __builtin_cpu_supports("avx2");
#endif
  return true;
}

std::string WaveKernel::variant_in_use() {
  const char* forced = std::getenv("USVTRACK_WAVE_KERNEL");
  if (!forced || !*forced || std::string(forced) == "auto") return instruction_set();
  const std::string name = forced;
  if (!variant_supported(name)) {
    std::string allowed = "auto";
    for (const auto& v : variants())
      if (variant_supported(v)) allowed += ", " + v;
    throw ConfigError("the environment variable USVTRACK_WAVE_KERNEL = '" + printable(name) +
                      "' is not a wave kernel this machine runs; allowed: " + allowed);
  }
  return name;
}

}  // namespace usv::waves
