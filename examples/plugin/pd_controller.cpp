// A PD tracking controller with model feedforward, as a usvtrack plugin.
//
// In the earth frame the tracking errors are eta_e = eta - eta_d and
// omega_e = eta_dot - eta_d_dot (section 2.1). The law asks for the acceleration
//   a = eta_d_ddot - Kp eta_e - Kd omega_e,
// so that the nominal closed loop is eta_e_ddot + Kd omega_e + Kp eta_e = 0 per axis. With
// eta_dot = R(psi) nu (eq. 2) and dR/dt = R S(r), eta_ddot = R (nu_dot + S(r) nu); solving the
// nominal model of eq. (1) for tau gives
//   tau = M_n (R^T a - S(r) nu) + C_n nu + D_n nu.
#include <memory>

#include "core/controller.hpp"
#include "core/controller_registry.hpp"
#include "core/notation.hpp"

namespace {

class PdController final : public usv::Controller {
 public:
  PdController(const usv::ControllerSetup& setup, const usv::Vec3& kp, const usv::Vec3& kd)
      : nominal_(setup.nominal), kp_(kp), kd_(kd) {}

  void compute(const usv::ControlInput& in, usv::ControlOutput& out) const override {
    const usv::Vec3 eta_e = in.eta - in.ref.position;
    const usv::Vec3 omega_e = in.eta_dot - in.ref.velocity;
    const usv::Vec3 accel = in.ref.acceleration - kp_.cwiseProduct(eta_e) - kd_.cwiseProduct(omega_e);
    usv::RigidBodyTerms n;
    nominal_.evaluate(in.t, in.nu, n);
    const usv::Mat3 rot_t = usv::rotation(in.eta[2]).transpose();
    out.tau = n.inertia * (rot_t * accel - usv::skew_yaw(in.nu[2]) * in.nu) + n.coriolis * in.nu +
              n.damping * in.nu;
    out.sliding.setZero();  // no sliding variable in a PD law
  }

  usv::ParameterReport parameters() const override {
    return {{"kp", {kp_[0], kp_[1], kp_[2]}, "", "proportional gains, 1/s^2"},
            {"kd", {kd_[0], kd_[1], kd_[2]}, "", "derivative gains, 1/s"}};
  }

 private:
  const usv::VesselModel& nominal_;
  usv::Vec3 kp_, kd_;
};

usv::ControllerFactory pd_factory() {
  usv::ControllerFactory f;
  f.name = "pd";
  f.summary = "PD tracking with nominal-model feedforward (example plugin)";
  auto kp = usv::vec3_param("kp", "25, 25, 25", "proportional gains Kp per axis x, y, psi", "1/s^2");
  auto kd = usv::vec3_param("kd", "10, 10, 10", "derivative gains Kd per axis x, y, psi", "1/s");
  f.parameters = {usv::above(kp, 0.0), usv::above(kd, 0.0)};
  f.create = [](const usv::ControllerSetup& setup, const usv::ParameterView& p) -> std::unique_ptr<usv::Controller> {
    return std::make_unique<PdController>(setup, p.vec3("kp"), p.vec3("kd"));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(pd_factory)
