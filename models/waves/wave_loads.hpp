#pragma once
// First-order wave loads, eqs. (15)-(17), and second-order drift loads, eqs. (18)-(23), of
// one wave component, and their straightforward sum over a realization (the reference the
// fast kernel is checked against). Body frame [X, Y, N].
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/waves/wave_realization.hpp"

USVTRACK_API_BEGIN
namespace usv::waves {

struct VesselDimensions {
  double length = 1.225;   // L, m
  double breadth = 0.29;   // B, m
  double draft = 0.12;     // d_s, m
  double water_density = 1025.0;  // rho of eqs. (15)-(20), kg/m^3 (NOTES: not the controller's rho)
  double gravity = 9.8;    // g, m/s^2 (the paper's value)
};
void check_dimensions(const VesselDimensions& dims);  // throws ConfigError on non-positive values

// encounter: the paper's phase omega_e t - eps with omega_e = omega - omega^2 V cos(chi) / g.
// spatial: omega t - k (x cos theta + y sin theta) - eps, whose rate is the encounter
// frequency (PAPER-NOTES note 7).
enum class WavePhase { encounter, spatial };
enum class WaveLoadParts { both, first_order, drift };

struct WaveLoads {
  Vec3 first_order = Vec3::Zero();
  Vec3 drift = Vec3::Zero();
  Vec3 total() const { return first_order + drift; }
};

// sin(x) / x, 1 at x = 0.
double sinc(double x);
// (sin E / E - cos E) / E of eq. (17), finite at E = 0 (series E/3 - E^3/30 + ... for |E| < 1/2).
double yaw_factor(double e);
// (1 - exp(-k d_s)) / k: C_i / k_i of eqs. (15)-(16), d_s at k = 0.
double depth_factor_over_k(double k, double draft);

struct DriftCoefficients {
  double x, y, n;
};
// Eqs. (21)-(23) at lambda / L.
DriftCoefficients drift_coefficients(double wavelength_ratio);

// One component's first-order load in the finite (sinc) form; chi = psi - theta_j,
// phase_angle = the argument of sin / cos in eqs. (15)-(17).
Vec3 first_order_component(double k, double amplitude, double chi, double phase_angle, const VesselDimensions& dims);
// The same, written exactly as eqs. (15)-(17) print it (divides by E and F: singular at head,
// beam and following seas). For tests only.
Vec3 first_order_component_raw(double k, double amplitude, double chi, double phase_angle,
                               const VesselDimensions& dims);
// One component's drift load, eqs. (18)-(20); zero for a component without amplitude or
// frequency (its wavelength is unbounded).
Vec3 drift_component(double k, double amplitude, double chi, const VesselDimensions& dims);

// The argument of sin / cos in eqs. (15)-(17) for one component.
double phase_argument(WavePhase phase, double omega, double theta, double eps, double t, const Vec3& eta,
                      const Vec3& nu, double gravity);

// The straightforward scalar loop over every component (libm sin / cos).
WaveLoads reference_wave_loads(const WaveRealization& realization, const VesselDimensions& dims, WavePhase phase,
                               double t, const Vec3& eta, const Vec3& nu);

}  // namespace usv::waves
USVTRACK_API_END
