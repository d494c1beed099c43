#pragma once
// The [waves] keys of the waves disturbance, as the config gives them (angles in degrees): one
// declaration each, from which its schema, reading and report come (core/parameter_struct.hpp).
// wave_settings() (wave_disturbance.hpp) turns them into the model's settings.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/waves/spectrum.hpp"
#include "usvtrack/models/waves/wave_kernel.hpp"
#include "usvtrack/models/waves/wave_loads.hpp"
#include "usvtrack/models/waves/wave_realization.hpp"

USVTRACK_API_BEGIN
namespace usv::waves {

struct WaveParameters {
  SpectrumKind spectrum = SpectrumKind::ittc;
  double significant_height = 0.02;
  double peak_period = 0.55;
  double peak_enhancement = 3.3;
  double main_direction = 90.0;  // degrees, as are the two below
  double direction_min = 25.0;
  double direction_max = 155.0;
  int frequency_bands = 50;
  int directions = 50;
  double frequency_max = 14.0 * pi;
  std::uint64_t seed = 1;
  std::optional<std::string> file;  // a wave file to read the realization from instead
  BandSelection frequency_selection = BandSelection::random_in_band;
  BandSelection direction_selection = BandSelection::band_centre;
  CrestKind crest = CrestKind::short_crested;
  WaveLoadParts loads = WaveLoadParts::both;
  WavePhase phase = WavePhase::encounter;
  double length = 1.225;
  double breadth = 0.29;
  double draft = 0.12;
  double water_density = 1025.0;
  double gravity = 9.8;
  double skip_tolerance = 0.0;
  KernelPrecision kernel_precision = KernelPrecision::double_precision;

  template <class Archive>
  void serialize(Archive& a) {
    // A realization read from a wave file takes none of the keys that generate one; a long-crested
    // sea none of the direction bands (its one direction is main_direction); the drift loads
    // (18)-(20) none of the keys of the first-order loads (15)-(17) alone.
    const std::vector<std::string> generated{""};
    const std::vector<std::string> short_crested{"short"};
    const std::vector<std::string> first_order{"both", "first-order"};
    const Choices<BandSelection> selections{{"random-in-band", BandSelection::random_in_band},
                                            {"band-edge", BandSelection::band_edge},
                                            {"band-centre", BandSelection::band_centre}};
    a.choice("spectrum", spectrum, "ittc",
             {{"ittc", SpectrumKind::ittc},
              {"jonswap", SpectrumKind::jonswap},
              {"pierson-moskowitz", SpectrumKind::pierson_moskowitz}},
             "wave spectrum (eq. 13: ittc)")
        .used_when("file", generated);
    a.real("significant_height", significant_height, "0.02", "H-bar of eq. (13)", "m").above(0).used_when("file", generated);
    a.real("peak_period", peak_period, "0.55",
           "the spectrum's period: with ittc the T of eq. (13), whose 173/691 coefficients make it the mean period T1 "
           "(the spectral peak lies at 1.2958 T: 0.713 s for 0.55 s); with jonswap and pierson-moskowitz the peak "
           "period T_p (the peak at 2 pi / T_p)",
           "s")
        .above(0)
        .used_when("file", generated);
    a.real("peak_enhancement", peak_enhancement, "3.3", "JONSWAP peak enhancement gamma (jonswap only)")
        .at_least(1)
        .used_when("spectrum", {"jonswap"});
    a.real("main_direction", main_direction, "90", "main wave direction, in DEGREES, earth frame", "deg")
        .at_least(0)
        .below(360)
        .used_when("file", generated);
    a.real("direction_min", direction_min, "25", "lower end of the direction range, in DEGREES", "deg")
        .at_least(0)
        .below(360)
        .used_when("crest", short_crested);
    a.real("direction_max", direction_max, "155", "upper end of the direction range, in DEGREES", "deg")
        .at_least(0)
        .below(360)
        .used_when("crest", short_crested);
    // bounded: a realization holds bands x directions components, counted in int
    a.integer("frequency_bands", frequency_bands, "50", "number of equal frequency bands n (Remark 1)")
        .at_least(1)
        .at_most(100000)
        .used_when("file", generated);
    a.integer("directions", directions, "50", "number of direction bands m (1 for a long-crested sea)")
        .at_least(1)
        .at_most(100000)
        .used_when("crest", short_crested);
    a.real("frequency_max", frequency_max, "14*pi", "upper end of the frequency range [0, frequency_max]", "rad/s")
        .above(0)
        .used_when("file", generated);
    a.integer("seed", seed, "1", "seed of the realization (std::mt19937_64, see docs/PERFORMANCE.md)")
        .at_least(0)
        .at_most(9007199254740992.0)
        .used_when("file", generated);
    a.optional_text("file", file,
                    "wave file to load the realization from (i,j,omega,theta,amplitude,phase); overrides the spectrum "
                    "and seed");
    a.choice("frequency_selection", frequency_selection, "random-in-band", selections,
             "representative frequency of each band (Remark 1: random-in-band)")
        .used_when("file", generated);
    a.choice("direction_selection", direction_selection, "band-centre", selections,
             "representative direction of each band")
        .used_when("crest", short_crested);
    a.choice("crest", crest, "short", {{"short", CrestKind::short_crested}, {"long", CrestKind::long_crested}},
             "short-crested (eq. 14) or long-crested (main direction only)")
        .used_when("file", generated);
    a.choice("loads", loads, "both",
             {{"both", WaveLoadParts::both}, {"first-order", WaveLoadParts::first_order}, {"drift", WaveLoadParts::drift}},
             "which loads act: eqs. (15)-(17), (18)-(20) or both");
    a.choice("phase", phase, "encounter", {{"encounter", WavePhase::encounter}, {"spatial", WavePhase::spatial}},
             "phase of eqs. (15)-(17): the paper's omega_e t - eps, or omega t - k (x cos theta + y sin theta) - eps "
             "(PAPER-NOTES note 7)")
        .used_when("loads", first_order);
    a.real("length", length, "1.225", "vessel length L of eqs. (15)-(20)", "m").above(0);
    a.real("breadth", breadth, "0.29", "vessel breadth B of eqs. (15)-(17)", "m").above(0).used_when("loads", first_order);
    a.real("draft", draft, "0.12", "vessel draft d_s of C_i = 1 - exp(-k d_s)", "m").above(0).used_when("loads", first_order);
    a.real("water_density", water_density, "1025", "water density rho of eqs. (15)-(20)", "kg/m^3").above(0);
    a.real("gravity", gravity, "9.8", "gravitational acceleration g", "m/s^2").above(0);
    a.real("skip_tolerance", skip_tolerance, "0",
           "leave out the weakest first-order components while their summed bound stays within this fraction of the "
           "largest possible load, per DOF (0: keep all)")
        .at_least(0)
        .below(1)
        .used_when("loads", first_order);
    a.choice("kernel_precision", kernel_precision, "double",
             {{"double", KernelPrecision::double_precision}, {"single", KernelPrecision::single_precision}},
             "arithmetic of the first-order loads (15)-(17): double, or single (float, 16 components per AVX-512 "
             "vector; the phase reduced in double, the sums in double), within a bound of the double loads that holds "
             "at every state: on the paper's sea 4e-6 (X), 3.1e-6 (Y), 1.8e-5 (N) of the largest possible load, "
             "measured below 1e-6 of the sum of |terms| (docs/PERFORMANCE.md)")
        .used_when("loads", first_order);
  }
};

}  // namespace usv::waves
USVTRACK_API_END
