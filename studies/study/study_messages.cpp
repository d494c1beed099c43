#include "studies/study/study_messages.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace usv {

namespace {

// Tripwires: a field added to either struct changes its size, and this file must then
// carry the new field too (the mirrors list the members in order).
struct RunMetricsMirror {
  Vec3 iae, itae, control_energy;
  std::array<std::optional<double>, 3> convergence_time;
  std::optional<double> convergence_time_overall;
  std::array<int, 3> tolerance_crossings;
  double duration, tolerance;
  std::optional<double> predefined_time;
  Vec3 peak_tau, tau_total_variation, chattering_index;
  std::size_t samples;
};
struct StudyRunResultMirror {
  std::string status, reason, controller;
  RunMetrics metrics;
  double t_final;
  long steps, rhs_evals;
  double wall_s;
};
static_assert(sizeof(RunMetricsMirror) == sizeof(RunMetrics), "RunMetrics changed: encode the new field here");
static_assert(sizeof(StudyRunResultMirror) == sizeof(StudyRunResult),
              "StudyRunResult changed: encode the new field here");

template <typename T>
void append_raw(std::string& bytes, const T& value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

template <typename T>
T read_raw(std::string_view bytes, std::size_t& offset) {
  if (offset > bytes.size() || bytes.size() - offset < sizeof(T))
    throw std::runtime_error("study message: the message ends inside a field");
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  offset += sizeof(T);
  return value;
}

void append_vec3(std::string& bytes, const Vec3& v) {
  for (int i = 0; i < 3; ++i) append_raw(bytes, v[i]);
}

Vec3 read_vec3(std::string_view bytes, std::size_t& offset) {
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = read_raw<double>(bytes, offset);
  return v;
}

void append_optional(std::string& bytes, const std::optional<double>& value) {
  append_raw<std::uint8_t>(bytes, value.has_value() ? 1 : 0);
  append_raw(bytes, value.value_or(0.0));
}

std::optional<double> read_optional(std::string_view bytes, std::size_t& offset) {
  const auto present = read_raw<std::uint8_t>(bytes, offset);
  const auto value = read_raw<double>(bytes, offset);
  if (present > 1) throw std::runtime_error("study message: a malformed optional value");
  return present ? std::optional<double>(value) : std::nullopt;
}

void append_text(std::string& bytes, std::string_view text) {
  append_raw<std::uint64_t>(bytes, text.size());
  bytes.append(text);
}

std::string read_text(std::string_view bytes, std::size_t& offset) {
  const auto size = read_raw<std::uint64_t>(bytes, offset);
  if (offset > bytes.size() || bytes.size() - offset < size)
    throw std::runtime_error("study message: the message ends inside a text");
  std::string text(bytes.substr(offset, size));
  offset += size;
  return text;
}

void append_texts(std::string& bytes, const std::vector<std::string>& texts) {
  append_raw<std::uint64_t>(bytes, texts.size());
  for (const auto& t : texts) append_text(bytes, t);
}

std::vector<std::string> read_texts(std::string_view bytes, std::size_t& offset) {
  const auto count = read_raw<std::uint64_t>(bytes, offset);
  if (count > (bytes.size() - offset) / 8) throw std::runtime_error("study message: more texts than the message can hold");
  std::vector<std::string> texts(count);
  for (auto& t : texts) t = read_text(bytes, offset);
  return texts;
}

}  // namespace

void append_u64(std::string& bytes, unsigned long long value) { append_raw<std::uint64_t>(bytes, value); }

unsigned long long read_u64(std::string_view bytes, std::size_t& offset) {
  return read_raw<std::uint64_t>(bytes, offset);
}


void append_run_result(std::string& bytes, const StudyRunResult& r) {
  append_text(bytes, r.status);
  append_text(bytes, r.reason);
  append_text(bytes, r.controller);
  const RunMetrics& m = r.metrics;
  append_vec3(bytes, m.iae);
  append_vec3(bytes, m.itae);
  append_vec3(bytes, m.control_energy);
  for (const auto& t : m.convergence_time) append_optional(bytes, t);
  append_optional(bytes, m.convergence_time_overall);
  for (int c : m.tolerance_crossings) append_raw<std::int32_t>(bytes, c);
  append_raw(bytes, m.duration);
  append_raw(bytes, m.tolerance);
  append_optional(bytes, m.predefined_time);
  append_vec3(bytes, m.peak_tau);
  append_vec3(bytes, m.tau_total_variation);
  append_vec3(bytes, m.chattering_index);
  append_u64(bytes, m.samples);
  append_raw(bytes, r.t_final);
  append_raw<std::int64_t>(bytes, r.steps);
  append_raw<std::int64_t>(bytes, r.rhs_evals);
  append_raw(bytes, r.wall_s);
}

StudyRunResult read_run_result(std::string_view bytes, std::size_t& offset) {
  StudyRunResult r;
  r.status = read_text(bytes, offset);
  r.reason = read_text(bytes, offset);
  r.controller = read_text(bytes, offset);
  RunMetrics& m = r.metrics;
  m.iae = read_vec3(bytes, offset);
  m.itae = read_vec3(bytes, offset);
  m.control_energy = read_vec3(bytes, offset);
  for (auto& t : m.convergence_time) t = read_optional(bytes, offset);
  m.convergence_time_overall = read_optional(bytes, offset);
  for (int& c : m.tolerance_crossings) c = read_raw<std::int32_t>(bytes, offset);
  m.duration = read_raw<double>(bytes, offset);
  m.tolerance = read_raw<double>(bytes, offset);
  m.predefined_time = read_optional(bytes, offset);
  m.peak_tau = read_vec3(bytes, offset);
  m.tau_total_variation = read_vec3(bytes, offset);
  m.chattering_index = read_vec3(bytes, offset);
  m.samples = static_cast<std::size_t>(read_u64(bytes, offset));
  r.t_final = read_raw<double>(bytes, offset);
  r.steps = static_cast<long>(read_raw<std::int64_t>(bytes, offset));
  r.rhs_evals = static_cast<long>(read_raw<std::int64_t>(bytes, offset));
  r.wall_s = read_raw<double>(bytes, offset);
  return r;
}

namespace {

void append_spec(std::string& bytes, const StudyRunSpec& run) {
  append_text(bytes, run.label);
  append_raw<std::uint64_t>(bytes, run.parameters.size());
  for (const auto& [key, value] : run.parameters) {
    append_text(bytes, key);
    append_text(bytes, value);
  }
  append_texts(bytes, run.overrides);
  append_text(bytes, run.subdir);
}

StudyRunSpec read_spec(std::string_view bytes, std::size_t& offset) {
  StudyRunSpec run;
  run.label = read_text(bytes, offset);
  const auto parameters = read_raw<std::uint64_t>(bytes, offset);
  if (parameters > (bytes.size() - offset) / 16) throw std::runtime_error("study message: more parameters than the message can hold");
  run.parameters.resize(parameters);
  for (auto& [key, value] : run.parameters) {
    key = read_text(bytes, offset);
    value = read_text(bytes, offset);
  }
  run.overrides = read_texts(bytes, offset);
  run.subdir = read_text(bytes, offset);
  return run;
}

// A listed study sends its specs; a grid study its axes, whatever its number of runs.
constexpr std::uint8_t runs_listed = 0, runs_grid = 1;

void append_runs(std::string& bytes, const StudyRuns& runs) {
  if (!runs.is_grid()) {
    append_raw(bytes, runs_listed);
    append_raw<std::uint64_t>(bytes, runs.listed_runs().size());
    for (const auto& run : runs.listed_runs()) append_spec(bytes, run);
    return;
  }
  append_raw(bytes, runs_grid);
  append_raw<std::uint64_t>(bytes, runs.axes().size());
  for (const auto& axis : runs.axes()) {
    append_text(bytes, axis.key);
    append_raw<std::uint64_t>(bytes, axis.pieces().size());
    for (const auto& piece : axis.pieces()) {
      append_raw<std::uint8_t>(bytes, piece.range ? 1 : 0);
      if (piece.range) {
        append_raw<std::int64_t>(bytes, piece.first);
        append_raw<std::int64_t>(bytes, piece.last);
      } else {
        append_text(bytes, piece.text);
      }
    }
  }
}

StudyRuns read_runs(std::string_view bytes, std::size_t& offset) {
  const auto form = read_raw<std::uint8_t>(bytes, offset);
  const auto count = read_raw<std::uint64_t>(bytes, offset);
  if (form == runs_listed) {
    // Each run takes at least its four counts: a count beyond that is a corrupt message.
    if (count > (bytes.size() - offset) / 32) throw std::runtime_error("study message: more runs than the message can hold");
    std::vector<StudyRunSpec> runs;
    runs.reserve(count);
    for (std::uint64_t i = 0; i < count; ++i) runs.push_back(read_spec(bytes, offset));
    return StudyRuns::listed(std::move(runs));
  }
  if (form != runs_grid) throw std::runtime_error("study message: an unknown form of the runs");
  if (count > (bytes.size() - offset) / 16) throw std::runtime_error("study message: more axes than the message can hold");
  std::vector<GridAxis> axes(count);
  for (auto& axis : axes) {
    axis.key = read_text(bytes, offset);
    const auto pieces = read_raw<std::uint64_t>(bytes, offset);
    if (pieces > (bytes.size() - offset) / 9) throw std::runtime_error("study message: more values than the message can hold");
    for (std::uint64_t k = 0; k < pieces; ++k) {
      const auto range = read_raw<std::uint8_t>(bytes, offset);
      if (range > 1) throw std::runtime_error("study message: a malformed grid value");
      if (range) {
        const auto first = read_raw<std::int64_t>(bytes, offset);
        const auto last = read_raw<std::int64_t>(bytes, offset);
        if (last < first) throw std::runtime_error("study message: a grid range that ends before it starts");
        axis.add_range(static_cast<long>(first), static_cast<long>(last));
      } else {
        axis.add_value(read_text(bytes, offset));
      }
    }
  }
  return StudyRuns::grid(std::move(axes));
}

}  // namespace

std::string encode_study(const StudyArguments& study, const std::vector<std::string>& plugins) {
  std::string bytes;
  append_text(bytes, study.config_path);
  append_texts(bytes, study.base_overrides);
  append_runs(bytes, study.runs);
  append_text(bytes, study.out_dir);
  append_raw<std::uint32_t>(bytes, study.options.jobs);
  append_text(bytes, study.options.label);
  append_texts(bytes, plugins);
  return bytes;
}

StudyDefinition decode_study(std::string_view bytes) {
  std::size_t offset = 0;
  StudyDefinition study;
  study.config_path = read_text(bytes, offset);
  study.base_overrides = read_texts(bytes, offset);
  study.runs = read_runs(bytes, offset);
  study.out_dir = read_text(bytes, offset);
  study.options.jobs = read_raw<std::uint32_t>(bytes, offset);
  study.options.label = read_text(bytes, offset);
  study.options.progress.quiet = true;
  study.plugins = read_texts(bytes, offset);
  if (offset != bytes.size()) throw std::runtime_error("study message: bytes after the study");
  return study;
}

}  // namespace usv
