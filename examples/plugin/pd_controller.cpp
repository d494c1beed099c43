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
#include <memory>

#include "usvtrack/controllers/anti_windup.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/notation.hpp"

namespace {

class PdController final : public usv::Controller {
 public:
  PdController(const usv::ControllerSetup& setup, const usv::Vec3& kp, const usv::Vec3& kd, const usv::Vec3& ki,
               const usv::AntiWindupParameters& anti_windup)
      : nominal_(setup.nominal), kp_(kp), kd_(kd), ki_(ki), anti_windup_(anti_windup) {}

  std::size_t state_size() const override { return 3; }
  std::vector<std::string> state_names() const override { return {"z_x", "z_y", "z_psi"}; }
  void initial_state(double* z) const override { z[0] = z[1] = z[2] = 0.0; }
  std::vector<std::string> signal_names() const override { return {"applied_X", "applied_Y", "applied_N"}; }

  void compute(const usv::ControlInput& in, usv::ControlOutput& out) const override {
    const usv::Vec3 eta_e = in.eta - in.ref.position;
    const usv::Vec3 omega_e = in.eta_dot - in.ref.velocity;
    const usv::Vec3 state(in.state[0], in.state[1], in.state[2]);
    const usv::Vec3 z = usv::effective_integral(anti_windup_, state);
    const usv::Vec3 accel =
        in.ref.acceleration - kp_.cwiseProduct(eta_e) - kd_.cwiseProduct(omega_e) - ki_.cwiseProduct(z);
    usv::RigidBodyTerms n;
    nominal_.evaluate(in.t, in.nu, n);
    const usv::Mat3 rot = usv::rotation(in.eta[2]);
    out.tau = n.inertia * (rot.transpose() * accel - usv::skew_yaw(in.nu[2]) * in.nu) + n.coriolis * in.nu +
              n.damping * in.nu;
    out.sliding.setZero();  // no sliding variable in a PD law

    // What the actuators deliver for this command (the command itself with ideal actuators).
    const usv::ActuatorView& actuator = usv::actuator_of(in);
    const usv::Vec3 applied = actuator.applied(out.tau);
    usv::Vec3 rate = eta_e;  // z_dot as written
    if (anti_windup_.scheme != usv::AntiWindupScheme::none && ki_.minCoeff() > 0.0) {
      // The change of z that moves the command by the deficit: d tau = -M_n R^T Ki dz.
      const usv::Vec3 depth = usv::saturation_depth(anti_windup_, actuator, out.tau);
      auto correction_for = [&](const usv::Vec3& deficit) -> usv::Vec3 {
        return -(rot * n.inertia.partialPivLu().solve(deficit)).cwiseQuotient(ki_);
      };
      const usv::Vec3 deficit = applied - out.tau;
      rate = usv::integral_rate(anti_windup_, state, eta_e, correction_for(deficit),
                                correction_for(depth.cwiseProduct(deficit)), depth.maxCoeff());
    }
    for (int i = 0; i < 3; ++i) out.state_derivative[i] = rate[i];
    if (out.signals)
      for (int i = 0; i < 3; ++i) out.signals[i] = applied[i];
  }

  usv::ParameterReport parameters() const override {
    usv::ParameterReport r{{"kp", {kp_[0], kp_[1], kp_[2]}, "", "proportional gains, 1/s^2"},
                           {"kd", {kd_[0], kd_[1], kd_[2]}, "", "derivative gains, 1/s"},
                           {"ki", {ki_[0], ki_[1], ki_[2]}, "", "integral gains, 1/s^3"}};
    for (auto& entry : usv::anti_windup_report(anti_windup_, true, false)) r.push_back(std::move(entry));
    return r;
  }

 private:
  const usv::VesselModel& nominal_;
  usv::Vec3 kp_, kd_, ki_;
  usv::AntiWindupParameters anti_windup_;
};

usv::ControllerFactory pd_factory() {
  usv::ControllerFactory f;
  f.name = "pd";
  f.summary = "PD tracking with nominal-model feedforward and optional integral action (example plugin)";
  auto kp = usv::vec3_param("kp", "25, 25, 25", "proportional gains Kp per axis x, y, psi", "1/s^2");
  auto kd = usv::vec3_param("kd", "10, 10, 10", "derivative gains Kd per axis x, y, psi", "1/s");
  auto ki = usv::vec3_param("ki", "0, 0, 0", "integral gains Ki per axis x, y, psi (0: a PD law)", "1/s^3");
  f.parameters = {usv::above(kp, 0.0), usv::above(kd, 0.0), usv::above(ki, 0.0, false)};
  for (auto& spec : usv::anti_windup_parameter_specs(true, false)) f.parameters.push_back(spec);
  f.create = [](const usv::ControllerSetup& setup, const usv::ParameterView& p) -> std::unique_ptr<usv::Controller> {
    return std::make_unique<PdController>(setup, p.vec3("kp"), p.vec3("kd"), p.vec3("ki"),
                                          usv::read_anti_windup_parameters(p, true, false));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(pd_factory)
