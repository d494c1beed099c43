#pragma once
// Adaptive PT-NTSMC, section 4.2: the manifold (25), (27), (41) of PT-NTSMC with the
// disturbance bound estimated online:
//   D1_hat = ||M_n^{-1}|| l_hat H                                                    (42)
//   l_hat_dot = varsigma ||M_n^{-1}|| sum_i |s_i| |X_dot_i|^(alpha-1) H              (43), PAPER-NOTES note 4
//   tau = tau_eq - R^T M_n [ L_0 s + (D1_hat + rho) sw(s) ]                           (44)
// with tau_eq of eq. (31), H of eq. (11) and sw = sat of eq. (53) (or sign).
// l_hat is the controller's one state, integrated with the loop; under input saturation it can be
// kept from growing while an axis is saturated (adaptation_when_saturated, controllers/anti_windup.hpp).
#include "usvtrack/controllers/anti_windup.hpp"
#include "usvtrack/controllers/manifold_provider.hpp"
#include "usvtrack/controllers/predefined_time_manifold.hpp"
#include "usvtrack/controllers/pt_ntsmc.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct AdaptationParameters {
  double l_hat0 = 0.0;    // l_hat(0), the initial estimate of l (not given by the paper)
  double L0 = 20.0;       // L_0 of eq. (44) (not given by the paper)
  double varsigma = 0.5;  // varsigma of eq. (43), section 5.1

  template <class Archive>
  void serialize(Archive& a) {
    a.real("l_hat0", l_hat0, "0", "l_hat(0): initial estimate of l in eq. (42)").at_least(0.0);
    // L_0 is not given by the paper; 20 matches PT-NTSMC's l of section 5.1 (the paper asks for
    // a value above the disturbance bound).
    a.real("L0", L0, "20", "L_0 of eq. (44): gain of the linear term L_0 s").at_least(0.0);
    a.real("varsigma", varsigma, "0.5", "varsigma of eq. (43): adaptation gain (0 freezes l_hat)").at_least(0.0);
  }
};

// Adaptive PT-NTSMC's section [adaptive-pt-ntsmc].
struct AdaptivePtNtsmcParameters {
  ManifoldParameters manifold;
  AdaptationParameters adaptation;
  SwitchingParameters switching;
  AntiWindupParameters anti_windup;  // for the estimate l_hat

  template <class Archive>
  void serialize(Archive& a) {
    manifold.serialize(a, "3");  // section 5.2 uses T = 3 s
    adaptation.serialize(a);
    switching.serialize(a);
    // varsigma = 0 holds l_hat at l_hat0: there is no adaptation to freeze.
    anti_windup.serialize(a, {.estimate = true, .estimate_acts_also_when = {unless("varsigma", {"0"})}});
  }
  void check(const std::string& prefix) const {
    manifold.check(prefix);
    anti_windup.check(prefix);
  }
};

class AdaptivePtNtsmc final : public Controller, public ManifoldProvider {
 public:
  AdaptivePtNtsmc(const ControllerSetup& setup, const AdaptivePtNtsmcParameters& parameters);

  std::size_t state_size() const override { return 1; }
  std::vector<std::string> state_names() const override { return {"l_hat"}; }
  void initial_state(double* state) const override { state[0] = p_.adaptation.l_hat0; }

  void compute(const ControlInput& in, ControlOutput& out) const override;
  std::vector<std::string> signal_names() const override;
  std::vector<TimeEvent> time_events() const override;
  ParameterReport parameters() const override;

  const PredefinedTimeManifold& manifold() const override { return manifold_; }

 private:
  const VesselModel& nominal_;
  AdaptivePtNtsmcParameters p_;
  PredefinedTimeManifold manifold_;
  InverseInertiaNorm inverse_inertia_norm_;
};

}  // namespace usv
USVTRACK_API_END
