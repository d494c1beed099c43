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

WaveModelSettings wave_settings(const WaveParameters& p) {
  WaveModelSettings s;
  auto& r = s.realization;
  r.spectrum = {p.spectrum, p.significant_height, p.peak_period, p.peak_enhancement};
  r.main_direction = p.main_direction * degree;
  r.direction_min = p.direction_min * degree;
  r.direction_max = p.direction_max * degree;
  r.frequency_bands = p.frequency_bands;
  r.directions = p.directions;
  r.frequency_max = p.frequency_max;
  r.seed = p.seed;
  r.frequency_selection = p.frequency_selection;
  r.direction_selection = p.direction_selection;
  r.crest = p.crest;
  s.file = p.file.value_or(std::string());
  s.dimensions = {p.length, p.breadth, p.draft, p.water_density, p.gravity};
  s.loads = p.loads;
  s.phase = p.phase;
  s.skip_tolerance = p.skip_tolerance;
  s.precision = p.kernel_precision;
  return s;
}

WaveModelSettings wave_settings_from(const ParameterView& view) { return wave_settings(read_parameters<WaveParameters>(view)); }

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
  return disturbance_factory<WaveParameters>(
      "waves", "short-crested irregular waves, section 3: first-order (15)-(17) and drift (18)-(23) loads",
      [](const WaveParameters& p) -> std::unique_ptr<Disturbance> {
        const WaveModelSettings settings = wave_settings(p);
        return std::make_unique<WaveDisturbance>(realization_for(settings), settings);
      });
}

}  // namespace

USVTRACK_REGISTER_DISTURBANCE(waves_factory)

}  // namespace usv::waves
