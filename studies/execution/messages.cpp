#include "usvtrack/studies/execution/messages.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "usvtrack/studies/records/result_fields.hpp"

namespace usv {

namespace {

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

// The scalars of a result (studies/records/result_fields.hpp) as bytes.
void append_scalar(std::string& bytes, double v) { append_raw(bytes, v); }
void append_scalar(std::string& bytes, const std::optional<double>& v) {
  append_raw<std::uint8_t>(bytes, v.has_value() ? 1 : 0);
  append_raw(bytes, v.value_or(0.0));
}
void append_scalar(std::string& bytes, bool v) { append_raw<std::uint8_t>(bytes, v ? 1 : 0); }
void append_scalar(std::string& bytes, const std::optional<bool>& v) {
  append_raw<std::uint8_t>(bytes, v ? (*v ? 2 : 1) : 0);
}
void append_scalar(std::string& bytes, int v) { append_raw<std::int32_t>(bytes, v); }
void append_scalar(std::string& bytes, long v) { append_raw<std::int64_t>(bytes, v); }
void append_scalar(std::string& bytes, std::size_t v) { append_raw<std::uint64_t>(bytes, v); }
void append_scalar(std::string& bytes, const std::string& v);

void read_scalar(std::string_view bytes, std::size_t& offset, double& v) { v = read_raw<double>(bytes, offset); }
void read_scalar(std::string_view bytes, std::size_t& offset, std::optional<double>& v) {
  const auto present = read_raw<std::uint8_t>(bytes, offset);
  const auto value = read_raw<double>(bytes, offset);
  if (present > 1) throw std::runtime_error("study message: a malformed optional value");
  v = present ? std::optional<double>(value) : std::nullopt;
}
void read_scalar(std::string_view bytes, std::size_t& offset, bool& v) {
  const auto b = read_raw<std::uint8_t>(bytes, offset);
  if (b > 1) throw std::runtime_error("study message: a malformed bool");
  v = b == 1;
}
void read_scalar(std::string_view bytes, std::size_t& offset, std::optional<bool>& v) {
  const auto b = read_raw<std::uint8_t>(bytes, offset);
  if (b > 2) throw std::runtime_error("study message: a malformed optional bool");
  v = b == 0 ? std::nullopt : std::optional<bool>(b == 2);
}
void read_scalar(std::string_view bytes, std::size_t& offset, int& v) { v = read_raw<std::int32_t>(bytes, offset); }
void read_scalar(std::string_view bytes, std::size_t& offset, long& v) {
  v = static_cast<long>(read_raw<std::int64_t>(bytes, offset));
}
void read_scalar(std::string_view bytes, std::size_t& offset, std::size_t& v) {
  v = static_cast<std::size_t>(read_raw<std::uint64_t>(bytes, offset));
}
void read_scalar(std::string_view bytes, std::size_t& offset, std::string& v);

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

void append_scalar(std::string& bytes, const std::string& v) { append_text(bytes, v); }
void read_scalar(std::string_view bytes, std::size_t& offset, std::string& v) { v = read_text(bytes, offset); }
// A status travels as its word, and only a known word is read back.
void append_scalar(std::string& bytes, RunStatus v) { append_text(bytes, to_string(v)); }
void read_scalar(std::string_view bytes, std::size_t& offset, RunStatus& v) {
  const auto status = run_status_named(read_text(bytes, offset));
  if (!status) throw std::runtime_error("study message: a run result with an unknown status");
  v = *status;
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
  visit_study_run_result(r, [&](const FieldInfo& field, const auto& value) {
    for_each_column(field, value, [&](const Column&, const auto& scalar) { append_scalar(bytes, scalar); });
  });
}

StudyRunResult read_run_result(std::string_view bytes, std::size_t& offset) {
  StudyRunResult r;
  visit_study_run_result(r, [&](const FieldInfo& field, auto& value) {
    for_each_column(field, value, [&](const Column&, auto& scalar) { read_scalar(bytes, offset, scalar); });
  });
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
  append_raw<std::uint64_t>(bytes, run.integers.size());
  for (const auto& [key, value] : run.integers) {
    append_text(bytes, key);
    append_raw<std::int64_t>(bytes, value);
  }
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
  const auto integers = read_raw<std::uint64_t>(bytes, offset);
  if (integers > (bytes.size() - offset) / 16) throw std::runtime_error("study message: more integers than the message can hold");
  run.integers.resize(integers);
  for (auto& [key, value] : run.integers) {
    key = read_text(bytes, offset);
    value = static_cast<long>(read_raw<std::int64_t>(bytes, offset));
  }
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
    // Each run takes at least its five counts: a count beyond that is a corrupt message.
    if (count > (bytes.size() - offset) / 40) throw std::runtime_error("study message: more runs than the message can hold");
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

// An override travels with its origins and whether the study implied it.
void append_override(std::string& bytes, const StudyOverride& o) {
  append_text(bytes, o.key);
  append_text(bytes, o.value);
  append_text(bytes, o.option);
  append_text(bytes, o.origin);
  append_raw<std::uint8_t>(bytes, o.implied ? 1 : 0);
}

StudyOverride read_override(std::string_view bytes, std::size_t& offset) {
  StudyOverride o;
  o.key = read_text(bytes, offset);
  o.value = read_text(bytes, offset);
  o.option = read_text(bytes, offset);
  o.origin = read_text(bytes, offset);
  const auto implied = read_raw<std::uint8_t>(bytes, offset);
  if (implied > 1) throw std::runtime_error("study message: a malformed override");
  o.implied = implied == 1;
  return o;
}

}  // namespace

StudyPlan StudyDefinition::plan() const {
  StudyPlan plan;
  plan.config = std::make_shared<const ScenarioSource>(ScenarioSource::from_text(config_path, config_text));
  plan.overrides = overrides;
  plan.runs = runs;
  plan.out_dir = out_dir;
  plan.options = options;
  return plan;
}

StudyDefinition study_definition(const StudyPlan& plan, const std::vector<std::string>& plugins) {
  StudyDefinition study;
  study.config_path = plan.config_path();
  study.config_text = plan.config ? plan.config->text() : std::string();
  study.overrides = plan.overrides;
  study.runs = plan.runs;
  study.out_dir = plan.out_dir;
  study.options = plan.options;
  study.plugins = plugins;
  return study;
}

std::string encode_study(const StudyDefinition& study) {
  std::string bytes;
  append_text(bytes, study.config_path);
  append_text(bytes, study.config_text);
  append_raw<std::uint64_t>(bytes, study.overrides.size());
  for (const auto& o : study.overrides) append_override(bytes, o);
  append_runs(bytes, study.runs);
  append_text(bytes, study.out_dir);
  append_raw<std::uint32_t>(bytes, study.options.jobs);
  append_text(bytes, study.options.label);
  append_text(bytes, study.options.axis_origin);
  append_texts(bytes, study.plugins);
  return bytes;
}

std::string encode_study(const StudyPlan& plan, const std::vector<std::string>& plugins) {
  return encode_study(study_definition(plan, plugins));
}

StudyDefinition decode_study(std::string_view bytes) {
  std::size_t offset = 0;
  StudyDefinition study;
  study.config_path = read_text(bytes, offset);
  study.config_text = read_text(bytes, offset);
  const auto overrides = read_raw<std::uint64_t>(bytes, offset);
  // Each override takes at least its four lengths and its flag.
  if (overrides > (bytes.size() - offset) / 33) throw std::runtime_error("study message: more overrides than the message can hold");
  study.overrides.reserve(overrides);
  for (std::uint64_t k = 0; k < overrides; ++k) study.overrides.push_back(read_override(bytes, offset));
  study.runs = read_runs(bytes, offset);
  study.out_dir = read_text(bytes, offset);
  study.options.jobs = read_raw<std::uint32_t>(bytes, offset);
  study.options.label = read_text(bytes, offset);
  study.options.axis_origin = read_text(bytes, offset);
  study.options.progress.quiet = true;
  study.plugins = read_texts(bytes, offset);
  if (offset != bytes.size()) throw std::runtime_error("study message: bytes after the study");
  return study;
}

}  // namespace usv
