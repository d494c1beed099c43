#include "usvtrack/models/waves/spectrum.hpp"

#include <cmath>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/types.hpp"

namespace usv::waves {

std::string spectrum_kind_name(SpectrumKind kind) {
  switch (kind) {
    case SpectrumKind::jonswap: return "jonswap";
    case SpectrumKind::pierson_moskowitz: return "pierson-moskowitz";
    default: return "ittc";
  }
}

WaveSpectrum::WaveSpectrum(const SpectrumSettings& settings) : settings_(settings) {
  const double h = settings.significant_height, tp = settings.peak_period;
  if (!(h > 0.0) || !std::isfinite(h))
    throw ConfigError("wave spectrum: significant height must be a finite value > 0 m, got " + std::to_string(h));
  if (!(tp > 0.0) || !std::isfinite(tp))
    throw ConfigError("wave spectrum: peak period must be a finite value > 0 s, got " + std::to_string(tp));
  if (settings.kind == SpectrumKind::ittc) {
    const double tp4 = tp * tp * tp * tp;
    a_ = 173.0 * h * h / tp4;  // eq. (13)
    b_ = 691.0 / tp4;
    omega_peak_ = std::pow(0.8 * b_, 0.25);  // dS/domega = 0  <=>  omega^4 = 4 b / 5
    return;
  }
  // Pierson-Moskowitz in terms of H_s and omega_p: S = (5/16) H_s^2 omega_p^4 omega^-5
  // exp(-(5/4) (omega_p/omega)^4); its zeroth moment is H_s^2 / 16.
  omega_peak_ = 2.0 * pi / tp;
  const double wp4 = std::pow(omega_peak_, 4);
  a_ = 5.0 / 16.0 * h * h * wp4;
  b_ = 1.25 * wp4;
  if (settings.kind == SpectrumKind::jonswap) {
    const double gamma = settings.peak_enhancement;
    if (!(gamma >= 1.0) || !std::isfinite(gamma))
      throw ConfigError("JONSWAP spectrum: peak enhancement gamma must be >= 1, got " + std::to_string(gamma));
    jonswap_norm_ = 1.0 / jonswap_enhancement_mean(gamma);  // m0 = H_s^2 / 16 exactly, for any gamma
  }
}

double jonswap_enhancement_mean(double gamma) {
  // In x = omega / omega_p the Pierson-Moskowitz shape is p(x) = x^-5 exp(-5/4 x^-4), whose integral
  // is 1/5 with the primitive exp(-5/4 x^-4) / 5. The peak factor gamma^r(x) - 1 vanishes (below
  // 1e-300 of gamma - 1) outside [0.3, 2.5], where r = exp(-(x - 1)^2 / (2 sigma^2)), sigma <= 0.09:
  // the mean is 1 + 5 int_0.3^2.5 p(x) (gamma^r(x) - 1) dx, by composite Simpson on a grid much
  // finer than sigma. The 1 - 0.287 ln(gamma) of the literature drifts for large gamma.
  if (gamma == 1.0) return 1.0;
  const double lo = 0.3, hi = 2.5;
  const int n = 8800;  // even; h = 2.5e-4, sigma / 280 on the narrow side
  const double h = (hi - lo) / n;
  auto f = [&](double x) {
    const double sigma = x <= 1.0 ? 0.07 : 0.09;
    const double d = (x - 1.0) / sigma;
    const double x4 = x * x * x * x;
    return std::exp(-1.25 / x4) / (x4 * x) * std::expm1(std::exp(-0.5 * d * d) * std::log(gamma));
  };
  double sum = f(lo) + f(hi);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(lo + k * h);
  return 1.0 + 5.0 * sum * h / 3.0;
}

double WaveSpectrum::density(double omega) const {
  if (!(omega > 0.0)) return 0.0;
  const double w4 = omega * omega * omega * omega;
  const double exponent = b_ / w4;
  if (exponent > 745.0) return 0.0;  // exp underflows; also keeps omega^-5 from overflowing
  double s = a_ / (w4 * omega) * std::exp(-exponent);  // eq. (13) and its relatives
  if (settings_.kind == SpectrumKind::jonswap) {
    const double sigma = omega <= omega_peak_ ? 0.07 : 0.09;
    const double d = (omega - omega_peak_) / (sigma * omega_peak_);
    s *= jonswap_norm_ * std::pow(settings_.peak_enhancement, std::exp(-0.5 * d * d));
  }
  return s;
}

double WaveSpectrum::peak_frequency() const { return omega_peak_; }

double spreading(double theta, double theta_main) {
  const double d = std::remainder(theta - theta_main, 2.0 * pi);  // wrapped to [-pi, pi]
  if (std::abs(d) > 0.5 * pi) return 0.0;
  const double c = std::cos(d);
  return 2.0 / pi * c * c;  // eq. (14), centred on the main direction
}

}  // namespace usv::waves
