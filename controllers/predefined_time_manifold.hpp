#pragma once
// The predefined-time sliding manifold of section 4.1, shared by PT-NTSMC and adaptive
// PT-NTSMC:
//   X = eta_e - Gamma(t),                                   (25)
//   s = a e^{-b|X|^gamma} o X + sig^alpha(X_dot),           (25)
//   Gamma(t) = (T - t)^delta e^{kappa/(t - T)} chi, t < T;  0 after T   (27)
// with a and chi solved from the initial state by eq. (41).
#include <array>
#include <string>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

// The keys of the manifold in a law's section. T's default differs per law (section 5.1 uses
// T = 1 s, section 5.2 T = 3 s), so it is an argument of serialize.
struct ManifoldParameters {
  double predefined_time = 1.0;  // T
  double settling_time = 1.0;    // T_c (the paper sets T_c = T)
  double alpha = 27.0 / 19.0;    // 1 < alpha < 2
  double b = 0.005;
  double kappa = 0.008;
  double delta = 4.1;            // > 4
  double gamma() const { return (alpha - 1.0) / alpha; }  // gamma = (alpha - 1) / alpha

  template <class Archive>
  void serialize(Archive& a, const char* default_T) {
    a.real("predefined_time", predefined_time, default_T, "T of eq. (27): Gamma(t) vanishes from T on", "s").above(0.0);
    a.real_or("settling_time", settling_time, predefined_time, "T_c of eq. (41); empty means T_c = T, as in section 5",
              "s")
        .above(0.0);
    a.real("alpha", alpha, "27/19", "alpha of eq. (25)").above(1.0).below(2.0);
    a.real("b", b, "0.005", "b of eq. (25): rate of the variable gain").above(0.0);
    a.real("kappa", kappa, "0.008", "kappa of eq. (27)").above(0.0);
    a.real("delta", delta, "4.1", "delta of eq. (27)").above(4.0);
  }
  // Theorem 2 needs T_c >= T; throws ConfigError naming prefix + "settling_time" otherwise.
  void check(const std::string& prefix) const;
};

struct ManifoldSolution {
  Vec3 a = Vec3::Ones();
  Vec3 chi = Vec3::Zero();
  Vec3 X0 = Vec3::Zero();      // X(0)
  Vec3 Xdot0 = Vec3::Zero();   // X_dot(0)
  Vec3 predicted_T0 = Vec3::Zero();  // Theorem 2's T_0i for the solved a
  std::array<int, 3> roots_found{0, 0, 0};  // how many solutions of (41) the scan saw per DOF
};

struct GammaSample {
  Vec3 value, rate, acceleration;  // Gamma, Gamma_dot, Gamma_ddot
};

struct ManifoldSample {
  Vec3 X, Xdot;          // X and X_dot
  Vec3 gain;             // a e^{-b|X|^gamma}
  Vec3 s;                // eq. (25)
  Vec3 Xddot_equivalent; // X_ddot that keeps s_dot = 0 (PAPER-NOTES note 1: factor 1 - b gamma |X|^gamma)
  Vec3 Xdot_pow_alpha_minus_1;  // |X_dot|^(alpha - 1), the weight of eqs. (29) and (43)
  GammaSample gamma;
};

class PredefinedTimeManifold {
 public:
  // Solves eq. (41) per DOF for the initial errors eta_e(0) = e0, omega_e(0) = w0.
  // Throws ConfigError, naming the DOF, when a DOF has no solution.
  PredefinedTimeManifold(const ManifoldParameters& params, const Vec3& e0, const Vec3& w0);

  const ManifoldParameters& parameters() const { return p_; }
  const ManifoldSolution& solution() const { return solution_; }

  GammaSample gamma(double t) const;                                   // eq. (27)
  ManifoldSample evaluate(double t, const Vec3& eta_e, const Vec3& omega_e) const;
  // s_dot of eq. (29) (corrected factor) for a given X_ddot.
  Vec3 s_dot(const ManifoldSample& m, const Vec3& Xddot) const;

  // Theorem 2: T_0 = alpha (e^{(b/alpha)|X0|^gamma} - 1) / (b gamma a^{1/alpha}).
  static double settling_time(const ManifoldParameters& p, double a, double X0);

 private:
  ManifoldParameters p_;
  ManifoldSolution solution_;
};

// The scalar problem of eq. (41) for one DOF, exposed for tests: residual of the second
// equation after the first is solved for a(chi). Returns {residual, a}.
std::array<double, 2> eq41_residual(const ManifoldParameters& p, double e0, double w0, double chi);

}  // namespace usv
USVTRACK_API_END
