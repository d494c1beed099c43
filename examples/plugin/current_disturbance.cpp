// An ocean current as a usvtrack disturbance plugin: a uniform current, constant or slowly
// varying, that drags the hull along.
//
// The hull's damping of eq. (1) acts on its velocity relative to the water, nu_r = nu - nu_c. For
// the linear part of the damping, D_L, that is the vessel's own damping D_L nu (which the plant
// already has) plus the load of the current,
//   d = D_L nu_c,   nu_c = [u_c, v_c, 0] = R(psi)^T V(t) [cos(beta), sin(beta), 0]^T,
// where V(t) = V (1 + a sin(2 pi t / T)) is the current's speed (a = 0: constant), beta the
// earth-frame direction it flows toward and R(psi) the rotation of eq. (2). Of D_L only the
// columns of u and v act (a current does not turn with the vessel), so the load is
//   d = [d_u u_c, d_v v_c, d_N v_c],
// with d_u = -X_u, d_v = -Y_v, d_N = -N_v for Cybership II (the defaults).
// A tracking law without integral action answers a constant current with a steady error in the
// direction the current pushes; the signals current_u and current_v give nu_c.
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/notation.hpp"

namespace {

// The section [current], one declaration per field.
struct CurrentParameters {
  double speed = 0.2, direction = 0.0, variation = 0.0, period = 600.0;
  usv::Vec3 drag;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("speed", speed, "0.2", "V: the current's mean speed", "m/s").at_least(0.0);
    a.real("direction", direction, "0", "beta: the earth-frame direction it flows toward", "deg")
        .at_least(-360.0)
        .at_most(360.0);
    a.real("variation", variation, "0", "a: relative amplitude of V's slow variation (0: constant)")
        .at_least(0.0)
        .at_most(1.0);
    a.real("period", period, "600", "T: the period of V's variation", "s").above(0.0);
    a.vec3("drag", drag, "0.72253, 0.88965, -0.03130",
           "d_u, d_v, d_N: the linear damping the current acts through (-X_u, -Y_v, -N_v)", "N s/m, N s/m, N s")
        .components({"u", "v", "N"});
  }
};

class CurrentDisturbance final : public usv::Disturbance {
 public:
  explicit CurrentDisturbance(const CurrentParameters& p)
      : speed_(p.speed),
        direction_(p.direction * std::numbers::pi / 180.0),
        variation_(p.variation),
        period_(p.period),
        drag_(p.drag) {}

  // Called from the ODE right-hand side: no allocation here.
  usv::Vec3 force(double t, const usv::Vec3& eta, const usv::Vec3&) const override {
    const usv::Vec3 c = current_in_body(t, eta[2]);
    return {drag_[0] * c[0], drag_[1] * c[1], drag_[2] * c[1]};
  }

  std::vector<std::string> signal_names() const override { return {"current_u", "current_v"}; }
  void signals(double t, const usv::Vec3& eta, const usv::Vec3&, double* out) const override {
    const usv::Vec3 c = current_in_body(t, eta[2]);
    out[0] = c[0];
    out[1] = c[1];
  }

 private:
  // nu_c = R(psi)^T V(t) [cos(beta), sin(beta), 0]
  usv::Vec3 current_in_body(double t, double psi) const {
    const double v = speed_ * (1.0 + variation_ * std::sin(2.0 * std::numbers::pi * t / period_));
    const usv::Vec3 earth(v * std::cos(direction_), v * std::sin(direction_), 0.0);
    return usv::rotation(psi).transpose() * earth;
  }

  double speed_, direction_, variation_, period_;
  usv::Vec3 drag_;
};

usv::DisturbanceFactory current_factory() {
  // "current": the value of disturbance.type and the config section [current].
  return usv::disturbance_factory<CurrentParameters>(
      "current", "a uniform ocean current, constant or slowly varying, on the linear damping",
      [](const CurrentParameters& p) { return std::make_unique<CurrentDisturbance>(p); });
}

}  // namespace

USVTRACK_REGISTER_DISTURBANCE(current_factory)
