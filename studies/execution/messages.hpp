#pragma once
// What the processes of a distributed study send each other, as bytes: the study (its runs, as
// listed specs or as a sweep's grid axes, and where they write) and each run's StudyRunResult. Every result field is kept; doubles travel
// as their bit patterns, so a decoded result is identical to the encoded one (NaN payloads and
// -0.0 included) and runs.csv does not depend on where a run ran. The bytes are in host byte
// order: both ends are the same kind of machine (one cluster).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "usvtrack/studies/execution/study_runner.hpp"

namespace usv {

// Appends the encoding of `result` to `bytes`.
void append_run_result(std::string& bytes, const StudyRunResult& result);

// Decodes one result starting at `offset` and moves `offset` past it. Throws
// std::runtime_error when the bytes end before the result does.
StudyRunResult read_run_result(std::string_view bytes, std::size_t& offset);

// The arguments of execute_study, which every process needs to build the same runs.
struct StudyArguments {
  const std::string& config_path;
  const std::vector<std::string>& base_overrides;
  const StudyRuns& runs;
  const std::string& out_dir;
  const StudyOptions& options;
};

// The same, owning its values: what a process receives.
struct StudyDefinition {
  std::string config_path;
  std::vector<std::string> base_overrides;
  StudyRuns runs;
  std::string out_dir;
  StudyOptions options;  // jobs and label; the progress line and the journal are rank 0's alone
  std::vector<std::string> plugins;  // the controller plugins loaded where the study was defined
};

std::string encode_study(const StudyArguments& study, const std::vector<std::string>& plugins);
// Throws std::runtime_error on bytes that are not a whole study.
StudyDefinition decode_study(std::string_view bytes);

void append_u64(std::string& bytes, unsigned long long value);
unsigned long long read_u64(std::string_view bytes, std::size_t& offset);

}  // namespace usv
