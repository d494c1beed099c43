// A PD tracking controller with model feedforward and optional integral action, as a usvtrack
// plugin.
//
// In the earth frame the tracking errors are eta_e = eta - eta_d and
// omega_e = eta_dot - eta_d_dot (section 2.1). The law asks for the acceleration
//   a = eta_d_ddot - Kp eta_e - Kd omega_e - Ki z,   z_dot = eta_e,
// so that the nominal closed loop is eta_e_ddot + Kd omega_e + Kp eta_e + Ki z = 0 per axis. With
// eta_dot = R(psi) nu (eq. 2) and dR/dt = R S(r), eta_ddot = R (nu_dot + S(r) nu); solving the
// nominal model of eq. (1) for tau gives
//   tau = M_n (R^T a - S(r) nu) + C_n nu + D_n nu.
// With Ki = 0 (the default) it is a PD law. Under input saturation the integral z can wind up;
// the framework's anti-windup schemes (controllers/anti_windup.hpp) keep it in check. They need
// what the actuators deliver for the command, which every ControlInput carries (in.actuator,
// plugin ABI 2): the law asks for it and records it as the signals applied_X, applied_Y, applied_N.
// It declares its settling bound as a time event with that role (plugin ABI 8), so that the run's
// "settled within T" flag and after-T metrics are measured against it.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/controllers/anti_windup.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/notation.hpp"

namespace {

// What the law compensates of the nominal model: all of it, or the inertia alone.
enum class Feedforward { model, inertia };

// The section [pd]: each field is declared once, in serialize, and its key, default, description,
// unit and bounds (usvtrack keys), its reading, its report in summary.json and its typed value in
// Python all come from that line.
struct PdParameters {
  usv::Vec3 kp, kd, ki;
  Feedforward feedforward = Feedforward::model;
  double settling_bound = 3.0;
  usv::AntiWindupParameters anti_windup;  // the framework's keys for an integral state

  template <class Archive>
  void serialize(Archive& a) {
    a.vec3("kp", kp, "25, 25, 25", "proportional gains Kp per axis x, y, psi", "1/s^2").above(0.0);
    a.vec3("kd", kd, "10, 10, 10", "derivative gains Kd per axis x, y, psi", "1/s").above(0.0);
    a.vec3("ki", ki, "0, 0, 0", "integral gains Ki per axis x, y, psi (0: a PD law)", "1/s^3").at_least(0.0);
    a.choice("feedforward", feedforward, "model", {{"model", Feedforward::model}, {"inertia", Feedforward::inertia}},
             "model: tau = M_n (R^T a - S(r) nu) + C_n nu + D_n nu; inertia: tau = M_n R^T a");
    a.real("settling_bound", settling_bound, "3",
           "T: the law's settling bound from t0, its time event of the role settling_bound (within-T, after-T metrics)",
           "s")
        .above(0.0);
    anti_windup.serialize(a, {.integral = true});
  }
  // Conditions between fields: anti_windup = clamp needs integral_limit.
  void check(const std::string& prefix) const { anti_windup.check(prefix); }
};

class PdController final : public usv::Controller {
 public:
  PdController(const usv::ControllerSetup& setup, const PdParameters& p)
      : nominal_(setup.nominal), t0_(setup.t0), p_(p) {}

  std::size_t state_size() const override { return 3; }
  std::vector<std::string> state_names() const override { return {"z_x", "z_y", "z_psi"}; }
  void initial_state(double* z) const override { z[0] = z[1] = z[2] = 0.0; }
  // What the actuators deliver, then what the anti-windup did (usv::windup_signal::integral, when a
  // scheme is in use): with it the run's summary reports how often and how hard the scheme acted.
  std::vector<std::string> signal_names() const override {
    std::vector<std::string> names{"applied_X", "applied_Y", "applied_N"};
    for (auto& n : usv::windup_signal_names(p_.anti_windup, {.integral = true})) names.push_back(n);
    return names;
  }

  void compute(const usv::ControlInput& in, usv::ControlOutput& out) const override {
    const usv::Vec3 eta_e = in.eta - in.ref.position;
    const usv::Vec3 omega_e = in.eta_dot - in.ref.velocity;
    const usv::Vec3 state(in.state[0], in.state[1], in.state[2]);
    const usv::Vec3 z = usv::effective_integral(p_.anti_windup, state);
    const usv::Vec3 accel =
        in.ref.acceleration - p_.kp.cwiseProduct(eta_e) - p_.kd.cwiseProduct(omega_e) - p_.ki.cwiseProduct(z);
    usv::RigidBodyTerms n;
    nominal_.evaluate(in.t, in.nu, n);
    const usv::Mat3 rot = usv::rotation(in.eta[2]);
    if (p_.feedforward == Feedforward::model)
      out.tau = n.inertia * (rot.transpose() * accel - usv::skew_yaw(in.nu[2]) * in.nu) + n.coriolis * in.nu +
                n.damping * in.nu;
    else
      out.tau = n.inertia * (rot.transpose() * accel);
    out.sliding.setZero();  // no sliding variable in a PD law

    // What the actuators deliver for this command (the command itself with ideal actuators).
    const usv::ActuatorView& actuator = usv::actuator_of(in);
    const usv::Vec3 applied = actuator.applied(out.tau);
    usv::Vec3 rate = eta_e;  // z_dot as written
    if (p_.anti_windup.scheme != usv::AntiWindupScheme::none && p_.ki.minCoeff() > 0.0) {
      // The change of z that moves the command by the deficit: d tau = -M_n R^T Ki dz.
      const usv::Vec3 depth = usv::saturation_depth(p_.anti_windup, actuator, out.tau);
      auto correction_for = [&](const usv::Vec3& deficit) -> usv::Vec3 {
        return -(rot * n.inertia.partialPivLu().solve(deficit)).cwiseQuotient(p_.ki);
      };
      const usv::Vec3 deficit = applied - out.tau;
      rate = usv::integral_rate(p_.anti_windup, state, eta_e, correction_for(deficit),
                                correction_for(depth.cwiseProduct(deficit)), depth.maxCoeff());
    }
    for (int i = 0; i < 3; ++i) out.state_derivative[i] = rate[i];
    if (out.signals) {
      for (int i = 0; i < 3; ++i) out.signals[i] = applied[i];
      if (p_.anti_windup.scheme != usv::AntiWindupScheme::none) out.signals[3] = usv::windup_correction(rate, eta_e);
    }
  }

  // The settling bound, by its role: the name is the law's own (plugin ABI 8).
  std::vector<usv::TimeEvent> time_events() const override {
    return {{"pd_settling_bound", t0_ + p_.settling_bound, usv::EventRole::settling_bound}};
  }

  // Every resolved key of [pd] (summary.json's controller_parameters).
  usv::ParameterReport parameters() const override { return usv::parameter_report(p_); }

  // What the law claims of its runs, in verify's claim language (plugin ABI 7): the applied force
  // never exceeds what it commands (the actuators only withhold), and the error, once inside the
  // convergence band, stays there. `usvtrack verify --plugin ... --controller pd` judges them.
  std::vector<std::pair<std::string, std::string>> claims() const override {
    return {{"pd_actuators_withhold", "always (abs(tau_X) <= abs(tau_cmd_X) + 1e-9 and abs(tau_Y) <= abs(tau_cmd_Y) + 1e-9)"},
            {"pd_settles", "eventually always (abs(e_x) <= tol_x and abs(e_y) <= tol_y)"}};
  }

 private:
  const usv::VesselModel& nominal_;
  double t0_;
  PdParameters p_;
};

usv::ControllerFactory pd_factory() {
  // The factory's keys come from PdParameters; create reads them once and hands them over.
  return usv::controller_factory<PdParameters>(
      "pd", "PD tracking with nominal-model feedforward and optional integral action (example plugin)",
      [](const usv::ControllerSetup& setup, const PdParameters& p) { return std::make_unique<PdController>(setup, p); });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(pd_factory)
