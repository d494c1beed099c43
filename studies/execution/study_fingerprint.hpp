#pragma once
// What identifies a study in its journal: its kind and its definition, hashed, so that --resume
// refuses the journal of another study (studies/storage/journal.hpp keeps it; this says what it is).
#include <cstdint>
#include <string>
#include <vector>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/records/study_run.hpp"

namespace usv {

// 16 hex digits identifying a study: its kind and, for every run in order, its label, its
// folder and every resolved value (the config file's contents, --set, the grid point).
std::string study_fingerprint(const std::string& kind, const std::vector<StudyRunSpec>& runs,
                              const std::vector<ParameterValues>& values);

// The same fingerprint, built one run at a time, so that a study need not keep every run's
// values (a study of 10^5 runs would hold gigabytes of them).
class StudyFingerprint {
 public:
  explicit StudyFingerprint(const std::string& kind);
  void add_run(const StudyRunSpec& run, const ParameterValues* values);
  // A grid study by its definition: the values every run starts from and the axes (their keys and
  // pieces), which fix every run's values, in a time that does not grow with the number of runs.
  void add_grid(const ParameterValues& base, const std::vector<GridAxis>& axes);
  std::string finish() const;

 private:
  std::uint64_t hash_;
};

}  // namespace usv
