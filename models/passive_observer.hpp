#pragma once
// The nonlinear passive observer of Fossen and Strand (1999), "Passive nonlinear observer design for
// ships using Lyapunov methods", Automatica 35(1), in the form without the wave filter (Fossen,
// Handbook of Marine Craft Hydrodynamics and Motion Control, 2011, section 11.4): from the measured
// position and heading y = eta + noise alone it estimates eta, nu and a slowly varying bias b (the
// unmodelled loads, earth frame):
//   y~ = y - eta_hat (the heading's difference wrapped to (-pi, pi])
//   eta_hat' = R(psi_y) nu_hat + K2 y~
//   b_hat'   = -b_hat / T_b + K3 y~
//   nu_hat'  = M^-1 (tau - C(nu_hat) nu_hat - D(nu_hat) nu_hat) + R(psi_y)^T (b_hat + K4 y~)
// on the nominal model the law is designed on. The bias and the injections are accelerations here
// (Fossen's b and K4 premultiplied by M^-1), so that per DOF the linear error dynamics, without
// damping and with T_b large, have s^3 + K2 s^2 + K4 s + K3: the defaults put a triple pole at
// omega = 2 rad/s (K2 = 3 omega, K4 = 3 omega^2, K3 = omega^3), above the epicycle's and the
// sinusoid's frequencies and below the noise's band.
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/state_estimator.hpp"
#include "usvtrack/core/vessel.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct PassiveObserverParameters {
  Vec3 K2{6.0, 6.0, 6.0};
  Vec3 K3{8.0, 8.0, 8.0};
  Vec3 K4{12.0, 12.0, 12.0};
  double bias_time_constant = 1000.0;
  Vec3 nu_hat0 = Vec3::Zero();

  template <class Archive>
  void serialize(Archive& a) {
    a.vec3("K2", K2, "6,6,6", "position injection of the passive observer, eta_hat' = R nu_hat + K2 y~", "1/s")
        .above(0);
    a.vec3("K3", K3, "8,8,8", "bias injection, b_hat' = -b_hat / T_b + K3 y~ (b_hat an acceleration)", "1/s^3")
        .at_least(0);
    a.vec3("K4", K4, "12,12,12", "velocity injection, nu_hat' = ... + R^T (b_hat + K4 y~)", "1/s^2").at_least(0);
    a.real("bias_time_constant", bias_time_constant, "1000", "T_b of the bias model b' = -b / T_b + w", "s").above(0);
    a.vec3("nu_hat0", nu_hat0, "0,0,0", "nu_hat(t0); eta_hat(t0) is the first measurement and b_hat(t0) = 0",
           "m/s, m/s, rad/s")
        .components({"u", "v", "r"});
  }
};

class PassiveObserver final : public StateEstimator {
 public:
  PassiveObserver(const VesselModel& nominal, PassiveObserverParameters p) : nominal_(nominal), p_(p) {}

  std::size_t state_size() const override { return 9; }
  std::vector<std::string> state_names() const override;
  void initial_state(const Vec3& eta_measured, const Vec3& nu_measured, double* x) const override;
  void derivative(double t, const Vec3& eta_measured, const Vec3& nu_measured, const Vec3& tau_applied,
                  const double* x, double* x_dot) const override;
  void estimate(const double* x, Vec3& eta, Vec3& nu) const override;
  ParameterReport parameters() const override { return parameter_report(p_); }

 private:
  const VesselModel& nominal_;
  PassiveObserverParameters p_;
};

}  // namespace usv
USVTRACK_API_END
