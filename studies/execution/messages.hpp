#pragma once
// What the processes of a distributed study send each other, as bytes: the study's plan (its
// config's text, its overrides, its runs as listed specs or as a grid's axes, and where they
// write) and each run's StudyRunResult. Every result field is kept; doubles travel
// as their bit patterns, so a decoded result is identical to the encoded one (NaN payloads and
// -0.0 included) and runs.csv does not depend on where a run ran. The bytes are in host byte
// order: both ends are the same kind of machine (one cluster).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "usvtrack/studies/execution/study_plan.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"

namespace usv {

// Appends the encoding of `result` to `bytes`.
void append_run_result(std::string& bytes, const StudyRunResult& result);

// Decodes one result starting at `offset` and moves `offset` past it. Throws
// std::runtime_error when the bytes end before the result does.
StudyRunResult read_run_result(std::string_view bytes, std::size_t& offset);

// A study plan as it crosses to the other ranks: the config as the text rank 0 read (not its path,
// so that a config edited or deleted during the study changes no rank's runs), the study's
// overrides with their origins, the runs (listed specs, or a grid's axes whatever its number of
// runs), the folder, the options every rank needs and the plugins to load before the config is
// parsed. Decoding does not parse the config: plan() does, once the plugins are loaded.
struct StudyDefinition {
  std::string config_path;  // names the config in messages and summaries; not opened
  std::string config_text;
  std::vector<StudyOverride> overrides;
  StudyRuns runs;
  std::string out_dir;
  StudyOptions options;  // jobs, label and axis_origin; the progress line and the journal are rank 0's alone
  std::vector<std::string> plugins;  // the controller plugins loaded where the study was defined

  // The plan these describe; throws ConfigError when the config text does not parse.
  StudyPlan plan() const;
};

StudyDefinition study_definition(const StudyPlan& plan, const std::vector<std::string>& plugins);
std::string encode_study(const StudyDefinition& study);
std::string encode_study(const StudyPlan& plan, const std::vector<std::string>& plugins);
// Throws std::runtime_error on bytes that are not a whole study.
StudyDefinition decode_study(std::string_view bytes);

void append_u64(std::string& bytes, unsigned long long value);
unsigned long long read_u64(std::string_view bytes, std::size_t& offset);

}  // namespace usv
