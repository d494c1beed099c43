#include "usvtrack/models/environment/wind.hpp"

#include <cmath>
#include <random>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/types.hpp"

namespace usv {

namespace {
constexpr double degree = pi / 180.0;
}

void WindParameters::check(const std::string& prefix) const {
  if (speed == 0.0 || gust != GustSpectrum::norsok) return;
  if (!(gust_frequency_min < gust_frequency_max))
    throw ConfigError("key '" + prefix + "gust_frequency_min' = " + format_real(gust_frequency_min) +
                      " Hz is not below " + prefix + "gust_frequency_max = " + format_real(gust_frequency_max) +
                      " Hz; allowed: gust_frequency_min < gust_frequency_max");
}

Vec3 blendermann_coefficients(const WindageParameters& w, double gamma) {
  // The coefficients are even (C_X) and odd (C_Y, C_N) in gamma: evaluated at |gamma|, the sign put back.
  const double g = std::abs(gamma), side = gamma < 0.0 ? -1.0 : 1.0;
  const double cd_l_af = g <= pi / 2.0 ? w.longitudinal_drag_bow : w.longitudinal_drag_stern;
  const double cd_l = cd_l_af * w.frontal_area / w.lateral_area;
  const double s2g = std::sin(2.0 * g);
  const double den = 1.0 - 0.5 * w.cross_force * (1.0 - cd_l / w.transverse_drag) * s2g * s2g;
  const double c_x = -cd_l_af * std::cos(g) / den;
  const double c_y = w.transverse_drag * std::sin(g) / den;
  const double c_n = (w.centroid / w.length - 0.18 * (g - pi / 2.0)) * c_y;
  return {c_x, side * c_y, side * c_n};
}

double norsok_spectrum(double mean_speed, double frequency) {
  constexpr double n = 0.468;
  const double u = mean_speed / 10.0;  // z = 10 m: the height factors are 1
  const double f_tilde = 172.0 * frequency * std::pow(u, -0.75);
  return 320.0 * u * u / std::pow(1.0 + std::pow(f_tilde, n), 5.0 / (3.0 * n));
}

std::vector<GustComponent> gust_components(const WindParameters& p) {
  std::vector<GustComponent> out;
  if (p.speed == 0.0 || p.gust != GustSpectrum::norsok) return out;
  std::mt19937_64 engine(p.gust_seed);
  const auto uniform = [&engine] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  const double root = std::sqrt(p.scale);
  const double full_scale_speed = root * p.speed;
  const double log_low = std::log(p.gust_frequency_min), log_high = std::log(p.gust_frequency_max);
  const double step = (log_high - log_low) / p.gust_components;
  out.reserve(static_cast<std::size_t>(p.gust_components));
  for (int i = 0; i < p.gust_components; ++i) {
    const double low = std::exp(log_low + i * step), high = std::exp(log_low + (i + 1) * step);
    const double f = low + uniform() * (high - low);
    const double s = norsok_spectrum(full_scale_speed, f / root) / (p.scale * root);  // Froude-scaled
    out.push_back({f, std::sqrt(2.0 * s * (high - low)), 2.0 * pi * uniform()});
  }
  return out;
}

WindDisturbance::WindDisturbance(const WindParameters& p)
    : p_(p), direction_rad_(p.direction * degree), gusts_(gust_components(p)) {}

double WindDisturbance::speed_at(double t) const {
  double v = p_.speed;
  for (const auto& g : gusts_) v += g.amplitude * std::cos(2.0 * pi * g.frequency * t + g.phase);
  return v;
}

WindDisturbance::Relative WindDisturbance::relative(double t, const Vec3& eta, const Vec3& nu) const {
  const double v_w = speed_at(t), angle = direction_rad_ - eta[2];
  const double u_rw = nu[0] - v_w * std::cos(angle), v_rw = nu[1] - v_w * std::sin(angle);
  return {u_rw * u_rw + v_rw * v_rw, -std::atan2(v_rw, u_rw)};
}

Vec3 WindDisturbance::force(double t, const Vec3& eta, const Vec3& nu) const {
  const Relative r = relative(t, eta, nu);
  const Vec3 c = blendermann_coefficients(p_.windage, r.angle);
  const double q = 0.5 * p_.air_density * r.speed_squared;
  const auto& w = p_.windage;
  return {q * c[0] * w.frontal_area, q * c[1] * w.lateral_area, q * c[2] * w.lateral_area * w.length};
}

std::vector<std::string> WindDisturbance::signal_names() const {
  return {"wind_x", "wind_y", "wind_n", "wind_speed", "wind_angle"};
}

void WindDisturbance::signals(double t, const Vec3& eta, const Vec3& nu, double* out) const {
  const Vec3 f = force(t, eta, nu);
  for (int i = 0; i < 3; ++i) out[i] = f[i];
  out[3] = speed_at(t);
  out[4] = relative(t, eta, nu).angle;
}

Diagnostics WindDisturbance::diagnostics() const {
  double variance = 0.0;
  for (const auto& g : gusts_) variance += 0.5 * g.amplitude * g.amplitude;
  return {{Diagnostic::About::realisation, "wind_gust_components", static_cast<double>(gusts_.size())},
          {Diagnostic::About::realisation, "wind_gust_variance", variance}};
}

}  // namespace usv
