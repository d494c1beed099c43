#include "usvtrack/models/waves/wave_realization.hpp"

#include <cmath>
#include <sstream>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/types.hpp"

namespace usv::waves {

void WaveRealization::reserve(std::size_t n) {
  band.reserve(n);
  direction.reserve(n);
  omega.reserve(n);
  theta.reserve(n);
  amplitude.reserve(n);
  phase.reserve(n);
}

void WaveRealization::push(int i, int j, double omega_i, double theta_j, double amplitude_ij, double phase_ij) {
  band.push_back(i);
  direction.push_back(j);
  omega.push_back(omega_i);
  theta.push_back(theta_j);
  amplitude.push_back(amplitude_ij);
  phase.push_back(phase_ij);
}

UniformSource::UniformSource(std::uint64_t seed) : engine_(seed) {}

double UniformSource::next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

namespace {

std::string text(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

void check(const RealizationSettings& s) {
  if (!(s.frequency_max > 0.0) || !std::isfinite(s.frequency_max))
    throw ConfigError("waves: frequency_max must be a finite value > 0 rad/s, got " + text(s.frequency_max));
  if (s.frequency_bands < 1)
    throw ConfigError("waves: frequency_bands must be >= 1 (an empty band list has no waves), got " +
                      std::to_string(s.frequency_bands));
  if (s.directions < 1)
    throw ConfigError("waves: directions must be >= 1, got " + std::to_string(s.directions));
  const double components =
      static_cast<double>(s.frequency_bands) * (s.crest == CrestKind::long_crested ? 1 : s.directions);
  if (components > static_cast<double>(max_wave_components))
    throw ConfigError("waves: frequency_bands x directions = " + text(components) +
                      " components; allowed: at most 1e7 (the paper's sea has 2500)");
  for (auto [name, v] : {std::pair{"main_direction", s.main_direction}, std::pair{"direction_min", s.direction_min},
                         std::pair{"direction_max", s.direction_max}})
    if (!(v >= 0.0 && v < 2.0 * pi))
      throw ConfigError(std::string("waves: ") + name + " must lie in [0, 360) degrees, got " + text(v * 180.0 / pi) +
                        " degrees");
  if (s.crest == CrestKind::short_crested && !(s.direction_max > s.direction_min))
    throw ConfigError("waves: the direction range is empty: direction_max (" + text(s.direction_max * 180.0 / pi) +
                      " deg) must exceed direction_min (" + text(s.direction_min * 180.0 / pi) + " deg)");
}

double pick(BandSelection how, double lower, double width, UniformSource& source) {
  switch (how) {
    case BandSelection::band_edge: return lower + width;  // the upper edge (Remark 1's "deterministic selection")
    case BandSelection::band_centre: return lower + 0.5 * width;
    default: return lower + source.next() * width;  // Remark 1: uniform within the band
  }
}

}  // namespace

WaveRealization make_realization(const RealizationSettings& settings) {
  check(settings);
  const WaveSpectrum spectrum(settings.spectrum);
  UniformSource source(settings.seed);

  const int n = settings.frequency_bands;
  const double d_omega = settings.frequency_max / n;  // 7 pi / 25 in the paper
  std::vector<double> omega(n);
  for (int i = 0; i < n; ++i) omega[i] = pick(settings.frequency_selection, i * d_omega, d_omega, source);

  const bool long_crested = settings.crest == CrestKind::long_crested;
  const int m = long_crested ? 1 : settings.directions;
  const double d_theta = (settings.direction_max - settings.direction_min) / m;  // 13 pi / 900 in the paper
  std::vector<double> theta(m), spread(m);
  for (int j = 0; j < m; ++j) {
    theta[j] = long_crested ? settings.main_direction
                            : pick(settings.direction_selection, settings.direction_min + j * d_theta, d_theta, source);
    // A long-crested sea puts all the energy in the main direction (no spreading).
    spread[j] = long_crested ? 1.0 : spreading(theta[j], settings.main_direction) * d_theta;
  }

  WaveRealization r;
  r.reserve(static_cast<std::size_t>(n) * m);
  for (int i = 0; i < n; ++i) {
    const double s = spectrum.density(omega[i]);
    for (int j = 0; j < m; ++j) {
      const double amplitude = std::sqrt(2.0 * s * d_omega * spread[j]);  // zeta_A = sqrt(2 S dw dtheta), eq. (14)
      double phase = 2.0 * pi * source.next();                            // uniform in [0, 2 pi)
      if (phase >= 2.0 * pi) phase = 0.0;                                 // rounding may reach 2 pi
      r.push(i, j, omega[i], theta[j], amplitude, phase);
    }
  }
  return r;
}

double realized_variance(const WaveRealization& realization) {
  double sum = 0.0;
  for (double a : realization.amplitude) sum += 0.5 * a * a;
  return sum;
}

}  // namespace usv::waves
