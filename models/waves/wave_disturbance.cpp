#include "usvtrack/models/waves/wave_disturbance.hpp"

#include <cmath>
#include <sstream>

#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/models/waves/wave_file.hpp"

namespace usv::waves {

namespace {

constexpr double degree = pi / 180.0;

const char* selection_name(BandSelection s) {
  switch (s) {
    case BandSelection::band_edge: return "band-edge";
    case BandSelection::band_centre: return "band-centre";
    default: return "random-in-band";
  }
}

}  // namespace

std::vector<ParameterSpec> wave_parameter_specs() {
  auto height = real_param("significant_height", "0.02", "H-bar of eq. (13)", "m");
  auto period = real_param("peak_period", "0.55", "T_p of eq. (13)", "s");
  auto gamma = real_param("peak_enhancement", "3.3", "JONSWAP peak enhancement gamma (jonswap only)");
  auto main = real_param("main_direction", "90", "main wave direction, in DEGREES, earth frame", "deg");
  auto dmin = real_param("direction_min", "25", "lower end of the direction range, in DEGREES", "deg");
  auto dmax = real_param("direction_max", "155", "upper end of the direction range, in DEGREES", "deg");
  auto bands = int_param("frequency_bands", "50", "number of equal frequency bands n (Remark 1)");
  auto dirs = int_param("directions", "50", "number of direction bands m (1 for a long-crested sea)");
  auto wmax = real_param("frequency_max", "14*pi", "upper end of the frequency range [0, frequency_max]", "rad/s");
  auto seed = int_param("seed", "1", "seed of the realization (std::mt19937_64, see docs/PERFORMANCE.md)");
  auto file = text_param("file", "", "wave file to load the realization from (i,j,omega,theta,amplitude,phase); "
                                     "overrides the spectrum and seed");
  file.optional = true;
  auto length = real_param("length", "1.225", "vessel length L of eqs. (15)-(20)", "m");
  auto breadth = real_param("breadth", "0.29", "vessel breadth B of eqs. (15)-(17)", "m");
  auto draft = real_param("draft", "0.12", "vessel draft d_s of C_i = 1 - exp(-k d_s)", "m");
  auto density = real_param("water_density", "1025", "water density rho of eqs. (15)-(20)", "kg/m^3");
  auto gravity = real_param("gravity", "9.8", "gravitational acceleration g", "m/s^2");
  auto skip = real_param("skip_tolerance", "0",
                         "leave out the weakest first-order components while their summed bound stays within this "
                         "fraction of the largest possible load, per DOF (0: keep all)");
  auto spectrum = choice_param("spectrum", "ittc", {"ittc", "jonswap", "pierson-moskowitz"}, "wave spectrum (eq. 13: ittc)");
  auto frequency_selection = choice_param("frequency_selection", "random-in-band",
                                          {"random-in-band", "band-edge", "band-centre"},
                                          "representative frequency of each band (Remark 1: random-in-band)");
  auto direction_selection = choice_param("direction_selection", "band-centre",
                                          {"random-in-band", "band-edge", "band-centre"},
                                          "representative direction of each band");
  auto crest = choice_param("crest", "short", {"short", "long"},
                            "short-crested (eq. 14) or long-crested (main direction only)");
  // A realization read from a wave file takes none of the keys that generate one; a long-crested
  // sea none of the direction bands (its one direction is main_direction); the drift loads
  // (18)-(20) none of the keys of the first-order loads (15)-(17) alone.
  const std::vector<std::string> generated{""};
  const std::vector<std::string> short_crested{"short"};
  const std::vector<std::string> first_order{"both", "first-order"};
  auto phase = choice_param("phase", "encounter", {"encounter", "spatial"},
                            "phase of eqs. (15)-(17): the paper's omega_e t - eps, or omega t - k (x cos theta + y sin "
                            "theta) - eps (PAPER-NOTES note 7)");
  auto precision = choice_param("kernel_precision", "double", {"double", "single"},
                   "arithmetic of the first-order loads (15)-(17): double, or single (float, 16 components per "
                   "AVX-512 vector; the phase reduced in double, the sums in double), within a bound of the double "
                   "loads that holds at every state: on the paper's sea 4e-6 (X), 3.1e-6 (Y), 1.8e-5 (N) of the "
                   "largest possible load, measured below 1e-6 of the sum of |terms| (docs/PERFORMANCE.md)");
  return {
      used_when(spectrum, "file", generated),
      used_when(above(height, 0.0), "file", generated),
      used_when(above(period, 0.0), "file", generated),
      used_when(above(gamma, 1.0, false), "spectrum", {"jonswap"}),
      used_when(below(above(main, 0.0, false), 360.0), "file", generated),
      used_when(below(above(dmin, 0.0, false), 360.0), "crest", short_crested),
      used_when(below(above(dmax, 0.0, false), 360.0), "crest", short_crested),
      // bounded: a realization holds bands x directions components, counted in int
      used_when(below(above(bands, 1.0, false), 100000.0, false), "file", generated),
      used_when(below(above(dirs, 1.0, false), 100000.0, false), "crest", short_crested),
      used_when(above(wmax, 0.0), "file", generated),
      used_when(below(above(seed, 0.0, false), 9007199254740992.0, false), "file", generated),
      file,
      used_when(frequency_selection, "file", generated),
      used_when(direction_selection, "crest", short_crested),
      used_when(crest, "file", generated),
      choice_param("loads", "both", {"both", "first-order", "drift"},
                   "which loads act: eqs. (15)-(17), (18)-(20) or both"),
      used_when(phase, "loads", first_order),
      above(length, 0.0),
      used_when(above(breadth, 0.0), "loads", first_order),
      used_when(above(draft, 0.0), "loads", first_order),
      above(density, 0.0),
      above(gravity, 0.0),
      used_when(below(above(skip, 0.0, false), 1.0), "loads", first_order),
      used_when(precision, "loads", first_order),
  };
}

WaveModelSettings wave_settings_from(const ParameterView& p) {
  WaveModelSettings s;
  auto& r = s.realization;
  r.spectrum.kind = spectrum_kind_from_name(p.text("spectrum"));
  r.spectrum.significant_height = p.real("significant_height");
  r.spectrum.peak_period = p.real("peak_period");
  r.spectrum.peak_enhancement = p.real("peak_enhancement");
  r.main_direction = p.real("main_direction") * degree;
  r.direction_min = p.real("direction_min") * degree;
  r.direction_max = p.real("direction_max") * degree;
  r.frequency_bands = static_cast<int>(p.integer("frequency_bands"));
  r.directions = static_cast<int>(p.integer("directions"));
  r.frequency_max = p.real("frequency_max");
  r.seed = static_cast<std::uint64_t>(p.integer("seed"));
  r.frequency_selection = band_selection_from_name(p.text("frequency_selection"));
  r.direction_selection = band_selection_from_name(p.text("direction_selection"));
  r.crest = p.text("crest") == "long" ? CrestKind::long_crested : CrestKind::short_crested;
  if (p.is_set("file")) s.file = p.text("file");
  s.dimensions = {p.real("length"), p.real("breadth"), p.real("draft"), p.real("water_density"), p.real("gravity")};
  const std::string& loads = p.text("loads");
  s.loads = loads == "first-order" ? WaveLoadParts::first_order
            : loads == "drift"     ? WaveLoadParts::drift
                                   : WaveLoadParts::both;
  s.phase = p.text("phase") == "spatial" ? WavePhase::spatial : WavePhase::encounter;
  s.skip_tolerance = p.real("skip_tolerance");
  s.precision = p.text("kernel_precision") == "single" ? KernelPrecision::single_precision : KernelPrecision::double_precision;
  return s;
}

WaveRealization realization_for(const WaveModelSettings& settings) {
  check_dimensions(settings.dimensions);
  if (!settings.file.empty()) return read_wave_file(settings.file);
  return make_realization(settings.realization);
}

std::string describe(const WaveModelSettings& s) {
  const auto& r = s.realization;
  std::ostringstream o;
  o.precision(15);  // for reading; the numbers that matter are the rows, written exactly
  if (!s.file.empty()) {
    o << "read from wave file " << s.file << "\n";
    return o.str();
  }
  o << "short-crested irregular sea, usvtrack section 3 model\n"
    << "spectrum = " << spectrum_kind_name(r.spectrum.kind) << ", significant_height = " << r.spectrum.significant_height
    << " m, peak_period = " << r.spectrum.peak_period << " s\n"
    << "frequency_bands = " << r.frequency_bands << " over [0, " << r.frequency_max << "] rad/s, directions = "
    << (r.crest == CrestKind::long_crested ? 1 : r.directions) << " over [" << r.direction_min / degree << ", "
    << r.direction_max / degree << "] deg, main direction " << r.main_direction / degree << " deg\n"
    << "frequency_selection = " << selection_name(r.frequency_selection)
    << ", direction_selection = " << selection_name(r.direction_selection)
    << ", crest = " << (r.crest == CrestKind::long_crested ? "long" : "short") << "\n"
    << "seed = " << r.seed << " (std::mt19937_64; uniform = (x >> 11) * 2^-53; draws: frequencies, directions, "
    << "then phases in component order)\n";
  return o.str();
}

WaveDisturbance::WaveDisturbance(const WaveRealization& realization, const WaveModelSettings& settings)
    : realization_(realization), settings_(settings),
      kernel_(realization_, settings.dimensions, settings.skip_tolerance, settings.precision) {}

WaveLoads WaveDisturbance::loads(double t, const Vec3& eta, const Vec3& nu) const {
  WaveLoads l = kernel_.evaluate(settings_.phase, t, eta, nu);
  if (settings_.loads == WaveLoadParts::drift) l.first_order.setZero();
  if (settings_.loads == WaveLoadParts::first_order) l.drift.setZero();
  return l;
}

Vec3 WaveDisturbance::force(double t, const Vec3& eta, const Vec3& nu) const { return loads(t, eta, nu).total(); }

std::vector<std::string> WaveDisturbance::signal_names() const {
  return {"first_order_X", "first_order_Y", "first_order_N", "drift_X", "drift_Y", "drift_N"};
}

void WaveDisturbance::signals(double t, const Vec3& eta, const Vec3& nu, double* out) const {
  const WaveLoads l = loads(t, eta, nu);
  for (int a = 0; a < 3; ++a) {
    out[a] = l.first_order[a];
    out[3 + a] = l.drift[a];
  }
}

Diagnostics WaveDisturbance::diagnostics() const {
  using About = Diagnostic::About;
  const bool single = kernel_.precision() == KernelPrecision::single_precision;
  return {{About::host, "wave_kernel_instruction_set", kernel_.variant()},
          {About::realisation, "wave_kernel_precision", std::string(single ? "single" : "double")},
          {About::realisation, "wave_components", static_cast<double>(kernel_.components())},
          {About::realisation, "wave_active_components", static_cast<double>(kernel_.active_components())}};
}

namespace {

DisturbanceFactory waves_factory() {
  DisturbanceFactory f;
  f.name = "waves";
  f.summary = "short-crested irregular waves, section 3: first-order (15)-(17) and drift (18)-(23) loads";
  f.parameters = wave_parameter_specs();
  f.create = [](const ParameterView& p) -> std::unique_ptr<Disturbance> {
    const WaveModelSettings settings = wave_settings_from(p);
    return std::make_unique<WaveDisturbance>(realization_for(settings), settings);
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_DISTURBANCE(waves_factory)

}  // namespace usv::waves
