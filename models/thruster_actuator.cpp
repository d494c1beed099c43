#include "usvtrack/models/thruster_actuator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "usvtrack/core/parameters.hpp"

namespace usv {

namespace {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * pi);  // [-pi, pi]
  return a == -pi ? pi : a;
}

// Below this fraction of its largest force an azimuth thruster's target has no direction to turn to.
constexpr double idle_fraction = 1e-9;

}  // namespace

ThrusterActuator::ThrusterActuator(ThrustAllocation allocation, double time_constant)
    : allocation_(std::move(allocation)), time_constant_(time_constant) {
  if (!(time_constant_ >= 0.0) || !std::isfinite(time_constant_))
    throw std::invalid_argument("the thruster time constant must be 0 or positive and finite");
  for (const Thruster& th : allocation_.layout()) {
    states_ += th.components();
    if (!lagged() && (std::isfinite(th.force_rate) || std::isfinite(th.angle_rate)))
      throw std::invalid_argument("thruster '" + th.name + "' has a rate limit, which acts on the thruster lag");
  }
}

std::vector<std::string> ThrusterActuator::state_names() const {
  std::vector<std::string> names;
  if (!lagged()) return names;
  for (const Thruster& th : allocation_.layout()) {
    names.push_back("thrust_" + th.name);
    if (th.type == ThrusterType::azimuth) names.push_back("angle_" + th.name);
  }
  return names;
}

void ThrusterActuator::initial_state(double* state) const {
  if (!lagged()) return;
  std::size_t k = 0;
  for (const Thruster& th : allocation_.layout()) {
    state[k++] = 0.0;
    if (th.type == ThrusterType::azimuth) state[k++] = th.angle;
  }
}

Vec3 ThrusterActuator::apply(const Vec3& tau_commanded, const double* state, double* state_derivative) const {
  if (!lagged()) return allocation_.allocate(tau_commanded).delivered;
  const auto& layout = allocation_.layout();
  if (state_derivative) {
    const AllocationResult target = allocation_.allocate(tau_commanded);
    std::size_t k = 0, c = 0;  // state, force component
    for (const Thruster& th : layout) {
      const auto ci = static_cast<Eigen::Index>(c);
      if (th.type == ThrusterType::fixed) {
        state_derivative[k] = std::clamp((target.forces[ci] - state[k]) / time_constant_, -th.force_rate, th.force_rate);
        k += 1;
        c += 1;
        continue;
      }
      const double fx = target.forces[ci], fy = target.forces[ci + 1];
      const double magnitude = std::hypot(fx, fy);
      const double angle = magnitude > idle_fraction * th.force_max ? std::atan2(fy, fx) : state[k + 1];
      state_derivative[k] = std::clamp((magnitude - state[k]) / time_constant_, -th.force_rate, th.force_rate);
      state_derivative[k + 1] =
          std::clamp(wrap_angle(angle - state[k + 1]) / time_constant_, -th.angle_rate, th.angle_rate);
      k += 2;
      c += 2;
    }
  }
  // What the thrusters deliver now: B(alpha) f.
  Vec3 delivered = Vec3::Zero();
  std::size_t k = 0;
  for (const Thruster& th : layout) {
    if (th.type == ThrusterType::fixed) {
      delivered += state[k] * fixed_thruster_column(th.x, th.y, th.angle);
      k += 1;
    } else {
      delivered += state[k] * fixed_thruster_column(th.x, th.y, state[k + 1]);
      k += 2;
    }
  }
  return delivered;
}

Vec3 ThrusterActuator::limits() const {
  return allocation_.most_positive().cwiseMin(-allocation_.most_negative());
}

void ThrusterActuator::thruster_outputs(const Vec3& tau_commanded, const double* state, double* force,
                                        double* angle) const {
  const auto& layout = allocation_.layout();
  if (lagged()) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < layout.size(); ++i) {
      force[i] = state[k];
      angle[i] = layout[i].type == ThrusterType::azimuth ? state[k + 1] : layout[i].angle;
      k += layout[i].components();
    }
    return;
  }
  const AllocationResult a = allocation_.allocate(tau_commanded);
  std::size_t c = 0;
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const auto ci = static_cast<Eigen::Index>(c);
    if (layout[i].type == ThrusterType::fixed) {
      force[i] = a.forces[ci];
      angle[i] = layout[i].angle;
    } else {
      force[i] = std::hypot(a.forces[ci], a.forces[ci + 1]);
      angle[i] = force[i] > idle_fraction * layout[i].force_max ? std::atan2(a.forces[ci + 1], a.forces[ci])
                                                                 : layout[i].angle;
    }
    c += layout[i].components();
  }
}

std::vector<std::string> ThrusterActuator::signal_names() const {
  std::vector<std::string> names;
  for (const Thruster& th : allocation_.layout()) {
    names.push_back("thrust_" + th.name);
    if (th.type == ThrusterType::azimuth) names.push_back("angle_" + th.name);
  }
  return names;
}

void ThrusterActuator::signals(const Vec3& tau_commanded, const double* state, double* out) const {
  double force[max_thrusters], angle[max_thrusters];
  thruster_outputs(tau_commanded, state, force, angle);
  std::size_t k = 0;
  const auto& layout = allocation_.layout();
  for (std::size_t i = 0; i < layout.size(); ++i) {
    out[k++] = force[i];
    if (layout[i].type == ThrusterType::azimuth) out[k++] = angle[i];
  }
}

ParameterReport ThrusterActuator::report() const {
  const auto& layout = allocation_.layout();
  ParameterReport r{{"model", {}, "thrusters",
                     lagged() ? "tau_applied = B(alpha) f, each thruster's f (and alpha) following the weighted "
                                "least-squares allocation through a lag of T at its rate limits"
                              : "tau_applied = B f, f the weighted least-squares allocation within the limits"},
                    {"thrusters", {static_cast<double>(layout.size())}, "", "count"}};
  const Vec3 q = allocation_.axis_weights();
  r.push_back({"axis_weights", {q[0], q[1], q[2]}, "", "Q of the shortfall r' Q r (X, Y, N)"});
  const Vec3 lim = limits();
  r.push_back({"limits", {lim[0], lim[1], lim[2]}, "", "the least of the most +axis and -axis force (N, N, N m)"});
  if (lagged()) r.push_back({"time_constant", {time_constant_}, "", "T (s)"});
  for (const Thruster& th : layout) {
    const bool azimuth = th.type == ThrusterType::azimuth;
    r.push_back({"thruster_" + th.name, {th.x, th.y, th.angle, th.force_min, th.force_max, th.weight},
                 "", std::string(azimuth ? "azimuth" : "fixed") +
                         ": x (m), y (m), angle (rad), force_min (N), force_max (N), weight"});
    if (std::isfinite(th.force_rate)) r.push_back({"force_rate_" + th.name, {th.force_rate}, "", "N/s"});
    if (std::isfinite(th.angle_rate)) r.push_back({"angle_rate_" + th.name, {th.angle_rate}, "", "rad/s"});
  }
  return r;
}

}  // namespace usv
