#include "usvtrack/models/environment/ocean_current.hpp"

#include <algorithm>
#include <cmath>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/types.hpp"

namespace usv {

namespace {
constexpr double degree = pi / 180.0;
}

void CurrentParameters::check(const std::string& prefix) const {
  if (model != CurrentModel::gauss_markov) return;
  if (!(speed_min <= speed && speed <= speed_max))
    throw ConfigError("key '" + prefix + "speed' = " + format_real(speed) + " lies outside [" + prefix +
                      "speed_min, " + prefix + "speed_max] = [" + format_real(speed_min) + ", " +
                      format_real(speed_max) + "] m/s; allowed: speed_min <= speed <= speed_max");
  const double shortest = std::min(speed_time_constant, direction_time_constant);
  if (interval > shortest)
    throw ConfigError("key '" + prefix + "interval' = " + format_real(interval) +
                      " s is longer than the shortest time constant of the current (" + format_real(shortest) +
                      " s), which its knots would not resolve; allowed: an interval at most " + format_real(shortest) +
                      " s");
}

ConstantCurrent::ConstantCurrent(double speed, double direction_rad) {
  sample_.velocity = Vec3{speed * std::cos(direction_rad), speed * std::sin(direction_rad), 0.0};
}

Diagnostics ConstantCurrent::diagnostics() const { return {{Diagnostic::About::realisation, "current_model", "constant"}}; }

GaussMarkovKnots::GaussMarkovKnots(double time_constant, double intensity, double interval, double low, double high)
    : phi_(std::exp(-interval / time_constant)), sd_(std::sqrt(0.5 * intensity * time_constant)),
      step_sd_(sd_ * std::sqrt(-std::expm1(-2.0 * interval / time_constant))), h_(interval), low_(low), high_(high) {
  x_.push_back(0.0);  // the process starts at its mean
}

void GaussMarkovKnots::push(double normal_draw) {
  x_.push_back(std::clamp(phi_ * x_.back() + step_sd_ * normal_draw, low_, high_));
}

double GaussMarkovKnots::slope(std::size_t k) const {
  const double right = (x_[k + 1] - x_[k]) / h_;
  if (k == 0) return right;
  const double left = (x_[k] - x_[k - 1]) / h_;
  if (left * right <= 0.0) return 0.0;  // an extremum at the knot: flat, so the interpolant stays between its knots
  return 2.0 * left * right / (left + right);
}

void GaussMarkovKnots::value(double t, double& x, double& x_dot) const {
  const double tau = std::max(t, 0.0) / h_;
  const auto k = static_cast<std::size_t>(std::floor(tau));
  const double s = tau - static_cast<double>(k);
  const double m0 = h_ * slope(k), m1 = h_ * slope(k + 1);
  const double s2 = s * s, s3 = s2 * s;
  x = (2 * s3 - 3 * s2 + 1) * x_[k] + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * x_[k + 1] + (s3 - s2) * m1;
  x_dot = ((6 * s2 - 6 * s) * x_[k] + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * x_[k + 1] + (3 * s2 - 2 * s) * m1) / h_;
}

GaussMarkovCurrent::GaussMarkovCurrent(const CurrentParameters& p)
    : p_(p), direction_rad_(p.direction * degree), engine_(p.seed),
      speed_(p.speed_time_constant, p.speed_noise, p.interval, p.speed_min - p.speed, p.speed_max - p.speed),
      direction_(p.direction_time_constant, p.direction_noise * degree * degree, p.interval,
                 -p.direction_range * degree, p.direction_range * degree) {}

double GaussMarkovCurrent::normal() const {
  // Box-Muller on two uniforms of (x >> 11) 2^-53, the same on every machine (no distribution object
  // of the standard library, whose algorithm is the implementation's).
  const double u1 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(2.0 * pi * u2);
}

void GaussMarkovCurrent::extend_to(double t) const {
  const double needed = std::floor(std::max(t, 0.0) / p_.interval) + 3.0;  // knots k, k+1, k+2
  while (static_cast<double>(speed_.size()) < needed) {
    speed_.push(normal());
    direction_.push(normal());
  }
}

CurrentSample GaussMarkovCurrent::at(double t) const {
  extend_to(t);
  double dv = 0.0, dv_dot = 0.0, db = 0.0, db_dot = 0.0;
  speed_.value(t, dv, dv_dot);
  direction_.value(t, db, db_dot);
  const double v = p_.speed + dv, beta = direction_rad_ + db;
  const double c = std::cos(beta), s = std::sin(beta);
  CurrentSample out;
  out.velocity = Vec3{v * c, v * s, 0.0};
  out.acceleration = Vec3{dv_dot * c - v * db_dot * s, dv_dot * s + v * db_dot * c, 0.0};
  return out;
}

Diagnostics GaussMarkovCurrent::diagnostics() const {
  return {{Diagnostic::About::realisation, "current_model", "gauss-markov"},
          {Diagnostic::About::realisation, "current_speed_stationary_sd", speed_.stationary_sd()},
          {Diagnostic::About::realisation, "current_direction_stationary_sd_deg", direction_.stationary_sd() / degree}};
}

std::unique_ptr<OceanCurrent> make_current(const CurrentParameters& p) {
  switch (p.model) {
    case CurrentModel::constant: return std::make_unique<ConstantCurrent>(p.speed, p.direction * degree);
    case CurrentModel::gauss_markov: return std::make_unique<GaussMarkovCurrent>(p);
    case CurrentModel::none: break;
  }
  return nullptr;
}

}  // namespace usv
