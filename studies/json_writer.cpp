#include "usvtrack/studies/storage/json_writer.hpp"

#include <cmath>
#include <cstdio>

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
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

}  // namespace usv
