#pragma once
// JSON as read from files (summary.json for run --from, a sweep's summaries for verify): a strict
// reader (nlohmann-json's lexer, and no member twice in one object, no number beyond a double) into
// a small tree of objects, arrays, numbers, strings, booleans and nulls.
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace usv {

class JsonValue {
 public:
  enum class Kind { null, boolean, number, string, array, object };

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::null; }
  bool is_number() const { return kind_ == Kind::number; }
  bool is_object() const { return kind_ == Kind::object; }
  bool is_array() const { return kind_ == Kind::array; }

  double number() const;             // throws ConfigError when not a number
  const std::string& string() const;  // throws ConfigError when not a string
  bool boolean() const;
  const std::vector<JsonValue>& items() const;  // array elements
  // Object member, or null when absent (or when this is not an object).
  const JsonValue* find(const std::string& key) const;
  const std::map<std::string, JsonValue>& members() const { return members_; }  // empty unless an object
  // A number member, empty when absent or null.
  std::optional<double> optional_number(const std::string& key) const;

  static JsonValue make_null() { return JsonValue(); }
  static JsonValue make_boolean(bool b);
  static JsonValue make_number(double v);
  static JsonValue make_string(std::string s);
  static JsonValue make_array(std::vector<JsonValue> items);
  static JsonValue make_object(std::map<std::string, JsonValue> members);

 private:
  Kind kind_ = Kind::null;
  bool boolean_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<JsonValue> items_;
  std::map<std::string, JsonValue> members_;
};

// Parses a whole JSON text (RFC 8259). Throws ConfigError naming `source` and what is wrong, with
// the offset of a syntax error.
JsonValue parse_json(const std::string& text, const std::string& source);
// The most read from a JSON file (a summary given to run --from, a sweep's study.json and summaries
// for verify --sweep): a summary is a few kB, tens of MB with a million events; the parsed tree
// takes several times the text (core/input_file.hpp).
inline constexpr std::size_t json_file_max_bytes = 64'000'000;
// parse_json of the file; ConfigError also for a file that is not a regular file or a pipe, or
// above json_file_max_bytes.
JsonValue read_json_file(const std::string& path);

}  // namespace usv
