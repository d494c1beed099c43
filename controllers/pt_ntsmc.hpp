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
#include "usvtrack/controllers/switching_choices.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/notation.hpp"

USVTRACK_API_BEGIN
namespace usv {

// The switching term of the PT-NTSMC family: rho of eq. (32) and sw(s) of eq. (53).
struct SwitchingParameters {
  double rho = 0.01;      // rho of eq. (32)
  double boundary_layer = 0.01;  // h of eq. (53)
  Switching kind = Switching::sat;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("rho", rho, "0.01", "rho of eq. (32): margin over the disturbance bound").above(0.0);
    a.real("boundary_layer", boundary_layer, "0.01", "h of the sat function, eq. (53)")
        .above(0.0)
        .used_when("switching", {"sat"});
    a.choice("switching", kind, "sat", switching_choices(), "switching function: sat of eq. (53) or sign");
  }
};

// PT-NTSMC's section [pt-ntsmc].
struct PtNtsmcParameters {
  ManifoldParameters manifold;
  double disturbance_bound_l = 20.0;  // l of eq. (11)
  SwitchingParameters switching;

  template <class Archive>
  void serialize(Archive& a) {
    manifold.serialize(a, "1");
    a.real("disturbance_bound_l", disturbance_bound_l, "20", "l of eq. (11): D_l = l H bounds the lumped disturbance")
        .at_least(0.0);
    switching.serialize(a);
  }
  void check(const std::string& prefix) const { manifold.check(prefix); }
};

class PtNtsmc final : public Controller, public ManifoldProvider {
 public:
  PtNtsmc(const ControllerSetup& setup, const PtNtsmcParameters& parameters);

  void compute(const ControlInput& in, ControlOutput& out) const override;
  std::vector<std::string> signal_names() const override;
  std::vector<TimeEvent> time_events() const override;
  ParameterReport parameters() const override;

  const PredefinedTimeManifold& manifold() const override { return manifold_; }

 private:
  const VesselModel& nominal_;
  PtNtsmcParameters p_;
  PredefinedTimeManifold manifold_;
  InverseInertiaNorm inverse_inertia_norm_;
};

// Initial tracking errors eta_e(0), omega_e(0) from the setup.
void initial_errors(const ControllerSetup& setup, Vec3& e0, Vec3& w0);
// The manifold with a and chi solved by eq. (41) from the setup's initial state.
PredefinedTimeManifold manifold_from_setup(const ControllerSetup& setup, const ManifoldParameters& params);
// Time-series channels shared by the PT-NTSMC family: X, X_dot, Gamma per DOF and the
// switching gain (D_1 or D1_hat).
std::vector<std::string> manifold_signal_names(const std::string& gain_name);
void write_manifold_signals(const ManifoldSample& m, double switching_gain, double* signals);
// The values the manifold derives from its keys and the initial state (gamma, and a, chi, X(0),
// X_dot(0), T_0 of eq. 41 and Theorem 2), for a law's report after parameter_report of its keys.
ParameterReport manifold_derived_report(const PredefinedTimeManifold& manifold);
// H = 1 + ||eta_dot|| + ||eta_dot||^2 of eq. (11): the growth of the disturbance bound.
double disturbance_bound_growth(const Vec3& eta_dot);
// tau_eq of eq. (31) (and of eq. 44) in the body frame for the earth-frame acceleration
// X_ddot_eq + Gamma_ddot + eta_d_ddot; rot_t = R^T(psi).
Vec3 equivalent_control(const RigidBodyTerms& nominal, const Vec3& nu, const Mat3& rot_t, const Vec3& desired_accel);

}  // namespace usv
USVTRACK_API_END
