#include "usvtrack/models/waves/wave_loads.hpp"

#include <cmath>
#include <string>

#include "usvtrack/core/errors.hpp"

namespace usv::waves {

void check_dimensions(const VesselDimensions& d) {
  for (auto [name, v] : {std::pair{"length", d.length}, std::pair{"breadth", d.breadth}, std::pair{"draft", d.draft},
                         std::pair{"water_density", d.water_density}, std::pair{"gravity", d.gravity}})
    if (!(v > 0.0) || !std::isfinite(v))
      throw ConfigError(std::string("waves: ") + name + " must be a finite value > 0, got " + std::to_string(v));
}

double sinc(double x) { return x == 0.0 ? 1.0 : std::sin(x) / x; }

double yaw_factor(double e) {
  if (std::abs(e) < 0.5) {
    // sum_n (-1)^(n+1) 2n e^(2n-1) / (2n+1)!; the direct form loses digits to cancellation here.
    const double z = e * e;
    return e * (1.0 / 3.0 +
                z * (-1.0 / 30.0 + z * (1.0 / 840.0 + z * (-1.0 / 45360.0 + z * (1.0 / 3991680.0 +
                                                                                 z * (-1.0 / 518918400.0))))));
  }
  return (std::sin(e) / e - std::cos(e)) / e;
}

double depth_factor_over_k(double k, double draft) { return k > 0.0 ? -std::expm1(-k * draft) / k : draft; }

DriftCoefficients drift_coefficients(double r) {
  return {0.05 - 0.2 * r + 0.75 * r * r - 0.51 * r * r * r,     // eq. (21)
          0.46 + 6.83 * r - 15.65 * r * r + 8.44 * r * r * r,   // eq. (22)
          -0.11 + 0.68 * r - 0.79 * r * r + 0.21 * r * r * r};  // eq. (23)
}

Vec3 first_order_component(double k, double amplitude, double chi, double phase_angle, const VesselDimensions& d) {
  const double rho_g = d.water_density * d.gravity;
  const double e = k * d.length * std::cos(chi) / 2.0;   // E_ij
  const double f = k * d.breadth * std::sin(chi) / 2.0;  // F_ij
  const double c_over_k = depth_factor_over_k(k, d.draft);
  const double c = k * c_over_k;  // C_i = 1 - exp(-k d_s)
  const double s = std::sin(phase_angle);
  return {-2.0 * rho_g * d.breadth * amplitude * c_over_k * std::sin(e) * sinc(f) * s,            // eq. (15)
          2.0 * rho_g * d.length * amplitude * c_over_k * sinc(e) * std::sin(f) * s,              // eq. (16)
          -rho_g * d.length * d.length * d.breadth * amplitude * c * sinc(f) * yaw_factor(e) *    // eq. (17)
              std::cos(phase_angle)};
}

Vec3 first_order_component_raw(double k, double amplitude, double chi, double phase_angle, const VesselDimensions& d) {
  const double rho_g = d.water_density * d.gravity;
  const double e = k * d.length * std::cos(chi) / 2.0;
  const double f = k * d.breadth * std::sin(chi) / 2.0;
  const double c = 1.0 - std::exp(-k * d.draft);
  return {-2.0 * rho_g * d.breadth * amplitude / (k * f) * std::sin(e) * c * std::sin(f) * std::sin(phase_angle),
          2.0 * rho_g * d.length * amplitude / (k * e) * c * std::sin(e) * std::sin(f) * std::sin(phase_angle),
          -rho_g * d.length * d.length * d.breadth * amplitude / (e * f) * c * std::sin(f) * std::cos(phase_angle) *
              (std::sin(e) / e - std::cos(e))};
}

Vec3 drift_component(double k, double amplitude, double chi, const VesselDimensions& d) {
  if (!(k > 0.0) || !(amplitude > 0.0)) return Vec3::Zero();
  const double ratio = 2.0 * pi / k / d.length;  // lambda_i / L
  const DriftCoefficients cw = drift_coefficients(ratio);
  const double q = 0.5 * d.water_density * d.gravity * d.length * amplitude * amplitude;
  return {q * std::cos(chi) * cw.x,              // eq. (18)
          q * std::sin(chi) * cw.y,              // eq. (19)
          q * d.length * std::sin(chi) * cw.n};  // eq. (20)
}

double phase_argument(WavePhase phase, double omega, double theta, double eps, double t, const Vec3& eta,
                      const Vec3& nu, double gravity) {
  const double k = omega * omega / gravity;
  if (phase == WavePhase::spatial)
    return omega * t - k * (eta.x() * std::cos(theta) + eta.y() * std::sin(theta)) - eps;  // PAPER-NOTES note 7
  const double speed = std::hypot(nu.x(), nu.y());  // V: speed over ground in the body frame
  const double chi = eta.z() - theta;
  const double omega_e = omega - omega * omega * speed * std::cos(chi) / gravity;  // encounter frequency
  return omega_e * t - eps;
}

WaveLoads reference_wave_loads(const WaveRealization& r, const VesselDimensions& d, WavePhase phase, double t,
                               const Vec3& eta, const Vec3& nu) {
  WaveLoads loads;
  for (std::size_t c = 0; c < r.size(); ++c) {
    const double k = r.omega[c] * r.omega[c] / d.gravity;  // k_i = omega_i^2 / g
    const double chi = eta.z() - r.theta[c];               // chi_j = psi - theta_j
    const double arg = phase_argument(phase, r.omega[c], r.theta[c], r.phase[c], t, eta, nu, d.gravity);
    loads.first_order += first_order_component(k, r.amplitude[c], chi, arg, d);
    loads.drift += drift_component(k, r.amplitude[c], chi, d);
  }
  return loads;
}

}  // namespace usv::waves
