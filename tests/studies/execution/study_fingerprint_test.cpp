// studies/execution/study_fingerprint: what identifies a study in its journal.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "usvtrack/studies/execution/study_fingerprint.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

TEST_CASE("the study fingerprint changes with the kind, a run's label or any resolved value") {
  const std::string config = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
  std::vector<StudyRunSpec> runs(2);
  runs[0].label = "0";
  runs[0].subdir = "runs/0";
  runs[1].label = "1";
  runs[1].subdir = "runs/1";
  const std::vector<ParameterValues> values{load_scenario_values(config, {"pt-ntsmc.predefined_time=1"}),
                                            load_scenario_values(config, {"pt-ntsmc.predefined_time=2"})};
  const std::string base = study_fingerprint("sweep", runs, values);
  CHECK(base.size() == 16);
  CHECK(study_fingerprint("sweep", runs, values) == base);
  // The same values reached another way (the grid point given twice) are the same study.
  const std::vector<ParameterValues> again{
      load_scenario_values(config, {"pt-ntsmc.predefined_time=3", "pt-ntsmc.predefined_time=1"}), values[1]};
  CHECK(study_fingerprint("sweep", runs, again) == base);
  CHECK(study_fingerprint("montecarlo", runs, values) != base);
  const std::vector<ParameterValues> other{values[0], load_scenario_values(config, {"pt-ntsmc.predefined_time=2",
                                                                                    "simulation.duration=3"})};
  CHECK(study_fingerprint("sweep", runs, other) != base);
  auto relabeled = runs;
  relabeled[1].label = "x";
  CHECK(study_fingerprint("sweep", relabeled, values) != base);
  const std::vector<ParameterValues> swapped{values[1], values[0]};
  CHECK(study_fingerprint("sweep", runs, swapped) != base);
}
