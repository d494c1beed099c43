#include <catch2/catch.hpp>

#include <string>

#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/models/waves/wave_disturbance.hpp"
#include "usvtrack/models/waves/wave_parameters.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;
using namespace usv::waves;

namespace {

const std::string paper_52 = USVTRACK_SOURCE_DIR "/configs/paper-5.2.ini";

WaveParameters read_waves(const std::vector<std::string>& overrides) {
  return read_parameters<WaveParameters>(load_scenario_values(paper_52, overrides), "waves.");
}

}  // namespace

TEST_CASE("the [waves] struct's own defaults are the ones it declares to the schema", "[waves]") {
  CHECK(parameter_texts(WaveParameters{}, "waves.") == parameter_texts(default_parameters<WaveParameters>(), "waves."));
}

TEST_CASE("the [waves] keys are read once into their types: choices as enums, the seed exactly, angles to radians",
          "[waves]") {
  const WaveParameters paper = read_waves({});
  CHECK(paper.spectrum == SpectrumKind::ittc);
  CHECK(paper.frequency_selection == BandSelection::random_in_band);
  CHECK(paper.direction_selection == BandSelection::band_centre);
  CHECK_FALSE(paper.file);
  const WaveModelSettings settings = wave_settings(paper);
  CHECK(settings.realization.main_direction == Approx(pi / 2));
  CHECK(settings.realization.direction_min == Approx(25.0 * pi / 180.0));
  CHECK(settings.realization.frequency_max == 14.0 * pi);
  CHECK(settings.file.empty());

  // The seed is an integer field, read at the top of its range as written.
  const WaveParameters seeded = read_waves({"waves.seed=9007199254740991", "waves.spectrum=pierson-moskowitz",
                                            "waves.crest=long", "waves.loads=first-order", "waves.phase=spatial",
                                            "waves.kernel_precision=single", "waves.frequency_selection=band-edge"});
  CHECK(seeded.seed == 9007199254740991ULL);
  const WaveModelSettings s = wave_settings(seeded);
  CHECK(s.realization.seed == 9007199254740991ULL);
  CHECK(s.realization.spectrum.kind == SpectrumKind::pierson_moskowitz);
  CHECK(s.realization.crest == CrestKind::long_crested);
  CHECK(s.realization.frequency_selection == BandSelection::band_edge);
  CHECK(s.loads == WaveLoadParts::first_order);
  CHECK(s.phase == WavePhase::spatial);
  CHECK(s.precision == KernelPrecision::single_precision);

  const WaveParameters from_file = read_waves({"waves.file=sea.csv"});
  REQUIRE(from_file.file);
  CHECK(wave_settings(from_file).file == "sea.csv");
  CHECK(parameter_texts(from_file, "waves.").at("waves.seed") == "1");
}
