#include "usvtrack/studies/execution/study_fingerprint.hpp"

#include "usvtrack/studies/storage/record_text.hpp"

namespace usv {

using record_text::escape;
using record_text::fnv1a_basis;
using record_text::fnv1a_update;
using record_text::hex16;

StudyFingerprint::StudyFingerprint(const std::string& kind) : hash_(fnv1a_update(fnv1a_basis, kind + "\n")) {}

void StudyFingerprint::add_run(const StudyRunSpec& run, const ParameterValues* values) {
  hash_ = fnv1a_update(hash_, "run\t" + escape(run.label) + "\t" + escape(run.subdir) + "\n");
  if (!values) return;
  for (const auto& [key, value] : values->all()) hash_ = fnv1a_update(hash_, escape(key) + "=" + escape(value) + "\n");
}

void StudyFingerprint::add_grid(const ParameterValues& base, const std::vector<GridAxis>& axes) {
  hash_ = fnv1a_update(hash_, "grid\n");
  for (const auto& [key, value] : base.all()) hash_ = fnv1a_update(hash_, escape(key) + "=" + escape(value) + "\n");
  for (const auto& axis : axes) {
    hash_ = fnv1a_update(hash_, "axis\t" + escape(axis.key) + "\n");
    for (const auto& piece : axis.pieces())
      hash_ = fnv1a_update(hash_, piece.range ? "range\t" + std::to_string(piece.first) + "\t" + std::to_string(piece.last) + "\n"
                                              : "value\t" + escape(piece.text) + "\n");
  }
}

std::string StudyFingerprint::finish() const { return hex16(hash_); }

std::string study_fingerprint(const std::string& kind, const std::vector<StudyRunSpec>& runs,
                              const std::vector<ParameterValues>& values) {
  StudyFingerprint fingerprint(kind);
  for (std::size_t i = 0; i < runs.size(); ++i) fingerprint.add_run(runs[i], i < values.size() ? &values[i] : nullptr);
  return fingerprint.finish();
}

}  // namespace usv
