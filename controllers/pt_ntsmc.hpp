#pragma once
// PT-NTSMC, section 4.1: the manifold (25), (27) with a and chi from (41), and the law
//   tau = tau_eq + tau_sw                                                       (30)
//   tau_eq = R^T { M_n [ X_ddot_eq + Gamma_ddot + eta_d_ddot ] + C_n eta_dot + D_n eta_dot }   (31)
//   tau_sw = -R^T M_n (D_1 + rho) sw(s),  D_1 = ||M_n^{-1}|| l H,  H = 1 + ||eta_dot|| + ||eta_dot||^2   (32), (11)
// with sw = sat of eq. (53) (or sign). Earth-frame matrices of eq. (6) are applied in the
// body frame: R^T Cbar_n eta_dot = C_n nu - M_n S(r) nu.
#include "usvtrack/controllers/inertia_norm.hpp"
#include "usvtrack/controllers/manifold_provider.hpp"
#include "usvtrack/controllers/predefined_time_manifold.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/notation.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct SwitchingParameters {
  double rho = 0.01;      // rho of eq. (32)
  double boundary_layer = 0.01;  // h of eq. (53)
  Switching kind = Switching::sat;
};

class PtNtsmc final : public Controller, public ManifoldProvider {
 public:
  PtNtsmc(const ControllerSetup& setup, const ManifoldParameters& manifold, double disturbance_bound_l,
          const SwitchingParameters& switching);

  void compute(const ControlInput& in, ControlOutput& out) const override;
  std::vector<std::string> signal_names() const override;
  std::vector<TimeEvent> time_events() const override;
  ParameterReport parameters() const override;

  const PredefinedTimeManifold& manifold() const override { return manifold_; }

 private:
  const VesselModel& nominal_;
  PredefinedTimeManifold manifold_;
  double l_;
  SwitchingParameters switching_;
  InverseInertiaNorm inverse_inertia_norm_;
};

// Parameter declarations shared by the PT-NTSMC family.
std::vector<ParameterSpec> manifold_parameter_specs(const std::string& default_T);
ManifoldParameters read_manifold_parameters(const ParameterView& p);
std::vector<ParameterSpec> switching_parameter_specs();
SwitchingParameters read_switching_parameters(const ParameterView& p);
// Initial tracking errors eta_e(0), omega_e(0) from the setup.
void initial_errors(const ControllerSetup& setup, Vec3& e0, Vec3& w0);
// The manifold with a and chi solved by eq. (41) from the setup's initial state.
PredefinedTimeManifold manifold_from_setup(const ControllerSetup& setup, const ManifoldParameters& params);
// Report entries rho, boundary_layer and switching.
ParameterReport switching_report(const SwitchingParameters& s);
// Time-series channels shared by the PT-NTSMC family: X, X_dot, Gamma per DOF and the
// switching gain (D_1 or D1_hat).
std::vector<std::string> manifold_signal_names(const std::string& gain_name);
void write_manifold_signals(const ManifoldSample& m, double switching_gain, double* signals);
// Report entries of the manifold (T, T_c, a, chi, ...).
ParameterReport manifold_report(const PredefinedTimeManifold& manifold);
// H = 1 + ||eta_dot|| + ||eta_dot||^2 of eq. (11): the growth of the disturbance bound.
double disturbance_bound_growth(const Vec3& eta_dot);
// tau_eq of eq. (31) (and of eq. 44) in the body frame for the earth-frame acceleration
// X_ddot_eq + Gamma_ddot + eta_d_ddot; rot_t = R^T(psi).
Vec3 equivalent_control(const RigidBodyTerms& nominal, const Vec3& nu, const Mat3& rot_t, const Vec3& desired_accel);

}  // namespace usv
USVTRACK_API_END
