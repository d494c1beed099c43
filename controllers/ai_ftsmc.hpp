#pragma once
// AI-FTSMC, the second section 5.1 baseline (the paper's ref. [57]): the manifold (57) and
//   tau = M_n J^T(eta) ( -K1 s - K2 sig^mu(s) - b_hat G s / (||s|| + gamma) )   (59), mass-scaled (default)
//   b_hat_dot = -zeta1 b_hat + zeta2 ||s||^2 G / (||s|| + gamma)                (59)
//   gamma = phi / (1 + G),  G = 1 + ||eta_dot|| + ||eta_dot||^2 + ||eta_dot||^3 + ||eta_dot||^alpha2
// (G read with norms, PAPER-NOTES note 5; the "g" of eq. (59) is this G). The literal form drops M_n.
// The vector s / (||s|| + gamma) is the law's own smooth switching; it can be replaced by
// sw(s) = sign(s) or sat(s) of eq. (53) to compare switching functions.
// States: the integral of eq. (57) (three entries) and b_hat; under input saturation the integral
// can be integrated with an anti-windup scheme and b_hat frozen (controllers/anti_windup.hpp).
#include <string>
#include <vector>

#include "usvtrack/controllers/ftsmc.hpp"
#include "usvtrack/controllers/sliding_integral_manifold.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class AdaptiveSwitching { smooth, sign, sat };  // smooth: s / (||s|| + gamma) of eq. (59)

// The words of AI-FTSMC's key switching.
const Choices<AdaptiveSwitching>& adaptive_switching_choices();

struct AdaptiveGainParameters {
  double zeta1 = 2.0;
  double zeta2 = 0.01;
  double phi = 0.1;     // phi of gamma = phi / (1 + G) (not given by the paper)
  double b_hat0 = 0.0;  // b_hat(0) (not given by the paper)
  AdaptiveSwitching kind = AdaptiveSwitching::smooth;
  double boundary_layer = 0.01;  // h of eq. (53) when kind = sat

  template <class Archive>
  void serialize(Archive& a) {
    a.real("zeta1", zeta1, "2", "zeta_1 of the b_hat law under eq. (59), section 5.1").above(0.0);
    a.real("zeta2", zeta2, "0.01", "zeta_2 of the b_hat law under eq. (59), section 5.1").above(0.0);
    a.real("phi", phi, "0.1", "phi of gamma = phi / (1 + G) under eq. (59) (not given by the paper)").above(0.0);
    a.real("b_hat0", b_hat0, "0", "b_hat(0) (not given by the paper)").at_least(0.0);
    a.choice("switching", kind, "smooth", adaptive_switching_choices(),
             "switching of eq. (59): smooth s / (||s|| + gamma) as printed, or sign, or sat of eq. (53)");
    a.real("boundary_layer", boundary_layer, "0.01", "h of the sat function, eq. (53), used with switching = sat")
        .above(0.0)
        .used_when("switching", {"sat"});
  }
};

// AI-FTSMC's section [ai-ftsmc].
struct AiFtsmcParameters {
  IntegralManifoldParameters manifold;
  FastTerminalGains gains;
  AdaptiveGainParameters adaptive;
  AntiWindupParameters anti_windup;  // for the integral of eq. (57) and the estimate b_hat

  template <class Archive>
  void serialize(Archive& a) {
    manifold.serialize(a);
    gains.serialize(a);
    adaptive.serialize(a);
    anti_windup.serialize(a, {.integral = true, .estimate = true});
  }
  void check(const std::string& prefix) const { anti_windup.check(prefix); }
};

// G of eq. (59) for alpha2 of eq. (57).
double adaptive_gain_growth(const Vec3& eta_dot, double alpha2);

class AiFtsmc final : public Controller {
 public:
  AiFtsmc(const ControllerSetup& setup, const AiFtsmcParameters& parameters);

  std::size_t state_size() const override { return 4; }
  std::vector<std::string> state_names() const override {
    return {"integral_x", "integral_y", "integral_psi", "b_hat"};
  }
  void initial_state(double* state) const override;

  void compute(const ControlInput& in, ControlOutput& out) const override;
  std::vector<std::string> signal_names() const override { return {"G", "gamma"}; }
  ParameterReport parameters() const override;

  const SlidingIntegralManifold& manifold() const { return manifold_; }

 private:
  const VesselModel& nominal_;
  AiFtsmcParameters p_;
  SlidingIntegralManifold manifold_;
};

}  // namespace usv
USVTRACK_API_END
