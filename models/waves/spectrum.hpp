#pragma once
// Wave energy spectra S_zeta(omega) and the directional spreading of eq. (14).
// The paper uses the ITTC two-parameter spectrum, eq. (13); Pierson-Moskowitz and JONSWAP
// are offered beside it with the same two parameters (significant height, peak period).
#include <string>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv::waves {

enum class SpectrumKind { ittc, jonswap, pierson_moskowitz };

std::string spectrum_kind_name(SpectrumKind kind);

struct SpectrumSettings {
  SpectrumKind kind = SpectrumKind::ittc;
  double significant_height = 0.02;  // H-bar of eq. (13), m
  // T of eq. (13), s: for ittc the mean period T1 of its 173/691 coefficients (the spectral peak
  // lies at 1.2958 T), for jonswap and pierson-moskowitz the peak period T_p.
  double peak_period = 0.55;
  double peak_enhancement = 3.3;     // JONSWAP gamma (only for jonswap)
};

// The mean of JONSWAP's peak factor gamma^r over the Pierson-Moskowitz spectrum (the integral of
// S_PM gamma^r over that of S_PM): dividing by it gives m0 = H_s^2 / 16 for every gamma >= 1.
double jonswap_enhancement_mean(double gamma);

class WaveSpectrum {
 public:
  explicit WaveSpectrum(const SpectrumSettings& settings);  // throws ConfigError on bad values

  // S_zeta(omega) in m^2 s / rad; 0 for omega <= 0 (no energy at or below zero frequency).
  double density(double omega) const;
  // The frequency of the maximum, in closed form: (4 B / 5)^(1/4) for eq. (13) written as
  // A omega^-5 exp(-B omega^-4); 2 pi / T_p for Pierson-Moskowitz and JONSWAP.
  double peak_frequency() const;
  const SpectrumSettings& settings() const { return settings_; }

 private:
  SpectrumSettings settings_;
  double a_ = 0.0, b_ = 0.0;  // S = a omega^-5 exp(-b omega^-4) (times the JONSWAP factor)
  double omega_peak_ = 0.0;
  double jonswap_norm_ = 1.0;
};

// The spreading function of eq. (14), centred on the main direction (PAPER-NOTES note 6):
// (2/pi) cos^2(theta - theta_main) for |theta - theta_main| <= pi/2, else 0. Radians.
double spreading(double theta, double theta_main);

}  // namespace usv::waves
USVTRACK_API_END
