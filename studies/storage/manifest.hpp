#pragma once
// study.json: what a study folder holds (its kind, config, the runs with their folders and
// parameters), so scripts/plot.py and readers find every run without guessing.
#include <cstddef>
#include <string>
#include <vector>

#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/json_writer.hpp"
#include "usvtrack/studies/records/study_run.hpp"

namespace usv {

struct StudyManifest {
  std::string kind;    // "compare", "sweep" or "montecarlo"
  std::string config;  // the scenario file
  std::vector<std::string> overrides;
  std::vector<std::string> grid_keys;  // sweep axes, in order
};

// Writes DIR/study.json as the runs arrive (add_run in run order), through an AtomicFile:
// the file appears, whole, on commit().
class StudyManifestWriter {
 public:
  StudyManifestWriter(const std::string& path, const StudyManifest& manifest);
  void add_run(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result);
  void commit();

 private:
  AtomicFile file_;
  JsonWriter json_;
};

}  // namespace usv
