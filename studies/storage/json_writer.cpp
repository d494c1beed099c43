#include "usvtrack/studies/storage/json_writer.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "usvtrack/core/parameters.hpp"

namespace usv {

void JsonWriter::separator() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ << ",";
    first_.back() = false;
    out_ << "\n" << std::string(2 * first_.size(), ' ');
  }
}

JsonWriter& JsonWriter::begin_object() {
  separator();
  out_ << "{";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ << "\n" << std::string(2 * first_.size(), ' ');
  out_ << "}";
  if (first_.empty()) out_ << "\n";
  return *this;
}
JsonWriter& JsonWriter::begin_array() {
  separator();
  out_ << "[";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ << "\n" << std::string(2 * first_.size(), ' ');
  out_ << "]";
  return *this;
}
JsonWriter& JsonWriter::key(const std::string& k) {
  separator();
  out_ << escape(k) << ": ";
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::value(double v) {
  separator();
  if (std::isfinite(v))
    out_ << format_real(v);
  else
    out_ << "null";
  return *this;
}
JsonWriter& JsonWriter::value(long v) {
  separator();
  out_ << v;
  return *this;
}
JsonWriter& JsonWriter::value(bool v) {
  separator();
  out_ << (v ? "true" : "false");
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& v) {
  separator();
  out_ << escape(v);
  return *this;
}
JsonWriter& JsonWriter::null() {
  separator();
  out_ << "null";
  return *this;
}
JsonWriter& JsonWriter::array(const std::vector<double>& v) {
  separator();
  out_ << "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out_ << ", ";
    if (std::isfinite(v[i]))
      out_ << format_real(v[i]);
    else
      out_ << "null";
  }
  out_ << "]";
  return *this;
}

std::string JsonWriter::escape(const std::string& s) {
  // nlohmann-json's serializer: every control character escaped, and bytes that are not UTF-8
  // (a config value can hold any) replaced by U+FFFD, so that what is written is always JSON.
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace usv
