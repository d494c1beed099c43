#pragma once
// The fast evaluation of a realization's wave loads, the cost of every right-hand side.
//
// Data-oriented: the per-component constants (k_i cos/sin theta_j, omega_i, eps_ij, the
// amplitude factors of eqs. 15-17) are precomputed once in a structure of arrays padded to
// blocks of 8; E, F and the phase's distance term follow from cos/sin psi by the angle-sum
// identity, two multiply-adds each. The drift loads (18)-(20) depend on the state only through
// psi and factor into 2 constants per DOF.
// The first-order sum runs on 8-wide vectors (GCC/Clang vector extensions, compiled for
// AVX-512, AVX2 and baseline x86-64 with runtime dispatch) with a branch-free sin/cos
// (Cody-Waite reduction, Chebyshev-economized polynomials; sin F alone by a reduction by pi),
// and optionally skips the components whose largest possible contribution is negligible
// (skip_tolerance, below).
// A single-precision variant (KernelPrecision::single_precision, waves.kernel_precision =
// single) runs 16 components per vector: the phase argument (up to 1.6e6 rad) is formed and
// reduced by pi/2 in double, the reduced argument and its quadrant go to float, and E, F (|E|,
// |F| < 3000 rad), their sines, the sinc and yaw factors and the products are float; the terms
// of 128 components are summed in float, the rest in double. Its first-order loads are within
// rounding_bound() of exact arithmetic (so within that plus 1e-12 of the sum of |terms| of the
// double kernel), a bound per DOF that holds at every state, built from per-component bounds
// like the skipping bound (see the .cpp; on the paper's sea 4e-6, 3e-6, 2e-5 of largest_load()).
#include <cstddef>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/models/waves/wave_loads.hpp"

USVTRACK_API_BEGIN
namespace usv::waves {

struct KernelInput;  // the inputs of one evaluation (wave_kernel.cpp)

enum class KernelPrecision { double_precision, single_precision };

class WaveKernel {
 public:
  // skip_tolerance = tau >= 0: components are left out, smallest bound first, as long as the
  // sum of the left-out bounds stays <= tau * (sum of all bounds), per DOF. A component's bound
  // is the most it can contribute at any state: |X| <= |a_X| min(1, k L / 2), |Y| <= |a_Y| min(1, k B / 2),
  // |N| <= |a_N| max over chi of |sinc F| |sin E / E - cos E| / |E| (bounded piecewise, see the .cpp).
  // skip_bound() is the resulting absolute error bound. tau = 0 keeps every component.
  // single_precision needs k L / 2 and k B / 2 below 3000 rad on every kept component (the range
  // of its float reduction of E and F); a sea beyond that is refused with a ConfigError.
  WaveKernel(const WaveRealization& realization, const VesselDimensions& dims, double skip_tolerance = 0.0,
             KernelPrecision precision = KernelPrecision::double_precision);

  // Loads at (t, eta, nu). Phase arguments must stay below 1.6e6 rad (omega t: t < 3.6e4 s
  // at 14 pi rad/s), the range of the argument reduction. Does not allocate.
  WaveLoads evaluate(WavePhase phase, double t, const Vec3& eta, const Vec3& nu) const;

  std::size_t components() const { return components_; }
  std::size_t active_components() const { return active_; }
  Vec3 skip_bound() const { return skip_bound_; }    // absolute, N, N, N m
  Vec3 largest_load() const { return bound_total_; }  // sum of the bounds: the most the first-order loads can reach
  // The most the single-precision kernel's first-order loads can differ from exact arithmetic on
  // the kept components (absolute, N, N, N m; zero for the double kernel, whose error is below
  // 1e-12 of the sum of |terms|). The drift part is the same in both.
  Vec3 rounding_bound() const { return rounding_bound_; }
  KernelPrecision precision() const { return precision_; }
  // The variants of the kernel ("avx512f", "avx2", "x86-64": one compilation of it per instruction
  // set), whether this machine runs one, the best it runs, and the one a kernel built now uses:
  // the best, or the one the environment variable USVTRACK_WAVE_KERNEL names ("auto": the best;
  // for the tests, which check each against the reference loads). Throws ConfigError for a name
  // this machine does not run.
  static std::vector<std::string> variants();
  static bool variant_supported(const std::string& name);
  static const char* instruction_set();
  static std::string variant_in_use();
  const std::string& variant() const { return variant_; }

 private:
  std::size_t components_ = 0, active_ = 0, padded_ = 0;
  // Structure of arrays over the active components, padded with zeros to a multiple of 8 (16 in
  // single precision, which keeps float copies of k cos/sin theta and the amplitude factors).
  std::vector<double> k_cos_theta_, k_sin_theta_, omega_, eps_, a_x_, a_y_, a_n_;
  std::vector<float> k_cos_theta_f_, k_sin_theta_f_, a_x_f_, a_y_f_, a_n_f_;
  KernelPrecision precision_ = KernelPrecision::double_precision;
  double half_length_ = 0.0, half_breadth_ = 0.0, gravity_ = 9.8;
  // X_D = cos(psi) dx_c + sin(psi) dx_s, Y_D = sin(psi) dy_c - cos(psi) dy_s, N_D likewise.
  double dx_c_ = 0.0, dx_s_ = 0.0, dy_c_ = 0.0, dy_s_ = 0.0, dn_c_ = 0.0, dn_s_ = 0.0;
  Vec3 skip_bound_ = Vec3::Zero(), bound_total_ = Vec3::Zero(), rounding_bound_ = Vec3::Zero();
  std::string variant_;
  void (*sums_)(const KernelInput&, double*) = nullptr;  // the variant in use
};

}  // namespace usv::waves
USVTRACK_API_END
