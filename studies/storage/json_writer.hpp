#pragma once
// A streaming JSON writer: objects, arrays, numbers written so that they read back to the same
// double, NaN and infinities as null, strings escaped by nlohmann-json (text that is not UTF-8
// written with U+FFFD in its place). Streaming, because study.json grows with the runs of a study
// as they arrive and is never held whole; nlohmann-json serializes whole trees only.
#include <ostream>
#include <string>
#include <vector>

namespace usv {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(const std::string& k);
  JsonWriter& value(double v);
  JsonWriter& value(long v);
  JsonWriter& value(int v) { return value(static_cast<long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(const std::string& v);
  JsonWriter& value(const char* v) { return value(std::string(v)); }
  JsonWriter& null();
  JsonWriter& array(const std::vector<double>& v);

  static std::string escape(const std::string& s);

 private:
  void separator();
  std::ostream& out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace usv
