#pragma once
// One realization of the short-crested sea: n x m components (frequency band i, direction j),
// each with its frequency omega_i, direction theta_j, amplitude zeta_A,ij = sqrt(2 S dw dtheta)
// and phase eps_ij (section 3, Remark 1). Made once from a seed; stored as arrays.
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/models/waves/spectrum.hpp"

USVTRACK_API_BEGIN
namespace usv::waves {

// How the representative value of each band is picked (Remark 1).
enum class BandSelection { random_in_band, band_edge, band_centre };

enum class CrestKind { short_crested, long_crested };

// The most components a realization may have, made or read from a wave file: the memory it
// takes (48 bytes each in the realization, more in the kernel), not a physical limit; the
// paper's sea has 2500.
inline constexpr std::size_t max_wave_components = 10'000'000;

struct RealizationSettings {
  SpectrumSettings spectrum;
  double frequency_max = 14.0 * 3.14159265358979323846;  // omega in [0, frequency_max], rad/s
  int frequency_bands = 50;
  double main_direction = 0.5 * 3.14159265358979323846;  // rad
  double direction_min = 25.0 / 180.0 * 3.14159265358979323846;   // rad
  double direction_max = 155.0 / 180.0 * 3.14159265358979323846;  // rad
  int directions = 50;
  BandSelection frequency_selection = BandSelection::random_in_band;
  BandSelection direction_selection = BandSelection::band_centre;
  CrestKind crest = CrestKind::short_crested;
  std::uint64_t seed = 1;
};

// Structure of arrays, component c = i * directions + j.
struct WaveRealization {
  std::vector<int> band;       // i
  std::vector<int> direction;  // j
  std::vector<double> omega, theta, amplitude, phase;
  std::size_t size() const { return omega.size(); }
  void reserve(std::size_t n);
  void push(int i, int j, double omega_i, double theta_j, double amplitude_ij, double phase_ij);
};

// The portable random source: std::mt19937_64 (its output sequence is fixed by the standard)
// mapped to [0, 1) as (x >> 11) * 2^-53, so a seed means the same sea with every library.
class UniformSource {
 public:
  explicit UniformSource(std::uint64_t seed);
  double next();  // in [0, 1)

 private:
  std::mt19937_64 engine_;
};

// Draw order: the n frequencies (band 0 first), then the m directions, then the n*m phases
// in component order. Throws ConfigError on bad settings (non-positive height, period,
// frequency range, empty bands, directions outside [0, 2 pi) or an empty direction range).
WaveRealization make_realization(const RealizationSettings& settings);

// sum zeta_A^2 / 2: the realized variance of the surface elevation.
double realized_variance(const WaveRealization& realization);

}  // namespace usv::waves
USVTRACK_API_END
