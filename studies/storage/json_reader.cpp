#include "usvtrack/studies/storage/json_reader.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/input_file.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

double JsonValue::number() const {
  if (kind_ != Kind::number) throw ConfigError("JSON value is not a number");
  return number_;
}
const std::string& JsonValue::string() const {
  if (kind_ != Kind::string) throw ConfigError("JSON value is not a string");
  return string_;
}
bool JsonValue::boolean() const {
  if (kind_ != Kind::boolean) throw ConfigError("JSON value is not a boolean");
  return boolean_;
}
const std::vector<JsonValue>& JsonValue::items() const {
  if (kind_ != Kind::array) throw ConfigError("JSON value is not an array");
  return items_;
}
const JsonValue* JsonValue::find(const std::string& key) const {
  if (kind_ != Kind::object) return nullptr;
  const auto it = members_.find(key);
  return it == members_.end() ? nullptr : &it->second;
}
std::optional<double> JsonValue::optional_number(const std::string& key) const {
  const JsonValue* v = find(key);
  if (!v || !v->is_number()) return std::nullopt;
  return v->number_;
}

JsonValue JsonValue::make_boolean(bool b) {
  JsonValue v;
  v.kind_ = Kind::boolean;
  v.boolean_ = b;
  return v;
}
JsonValue JsonValue::make_number(double x) {
  JsonValue v;
  v.kind_ = Kind::number;
  v.number_ = x;
  return v;
}
JsonValue JsonValue::make_string(std::string s) {
  JsonValue v;
  v.kind_ = Kind::string;
  v.string_ = std::move(s);
  return v;
}
JsonValue JsonValue::make_array(std::vector<JsonValue> items) {
  JsonValue v;
  v.kind_ = Kind::array;
  v.items_ = std::move(items);
  return v;
}
JsonValue JsonValue::make_object(std::map<std::string, JsonValue> members) {
  JsonValue v;
  v.kind_ = Kind::object;
  v.members_ = std::move(members);
  return v;
}

namespace {

// Builds a JsonValue from nlohmann-json's SAX events (its lexer does the strict reading: no '+1',
// '007', '.5', bad escapes, lone surrogates or ill-formed UTF-8). What it lets through, this refuses:
// a member given twice in one object, a number beyond the range of a double, nesting deeper than
// max_depth (the tree is built and walked recursively).
class Builder {
 public:
  using json = nlohmann::json;
  static constexpr std::size_t max_depth = 256;

  explicit Builder(const std::string& source) : source_(source) {}

  bool null() { return put(JsonValue::make_null()); }
  bool boolean(bool b) { return put(JsonValue::make_boolean(b)); }
  bool number_integer(json::number_integer_t v) { return put(JsonValue::make_number(static_cast<double>(v))); }
  bool number_unsigned(json::number_unsigned_t v) { return put(JsonValue::make_number(static_cast<double>(v))); }
  bool number_float(json::number_float_t v, const json::string_t& text) {
    if (!std::isfinite(v)) fail("the number " + printable(text) + " is beyond the range of a double");
    return put(JsonValue::make_number(v));
  }
  bool string(json::string_t& s) { return put(JsonValue::make_string(std::move(s))); }
  bool binary(json::binary_t&) { return false; }  // JSON text has none
  bool start_object(std::size_t) { return open(true); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    if (f.members.count(k)) fail("the member '" + printable(k) + "' is given twice in one object");
    f.key = std::move(k);
    return true;
  }
  bool end_object() {
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    return put(JsonValue::make_object(std::move(f.members)));
  }
  bool start_array(std::size_t) { return open(false); }
  bool end_array() {
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    return put(JsonValue::make_array(std::move(f.items)));
  }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    if (e.id == 406)  // out_of_range.406: the lexer's own report of a number no double holds
      throw ConfigError(printable(source_, 400) + ": invalid JSON at offset " + std::to_string(position) +
                        ": the number " + printable(token, 60) + " is beyond the range of a double");
    // "[json.exception.parse_error.101] parse error at line 1, column 9: syntax error ...": the
    // part after the place, which this message gives as the offset.
    std::string what = e.what();
    const std::size_t column = what.find("column ");
    const std::size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw ConfigError(printable(source_, 400) + ": invalid JSON at offset " + std::to_string(position) + ": " +
                      printable(what, 300));
  }

  JsonValue result() { return std::move(root_); }

 private:
  struct Frame {
    bool object = false;
    std::string key;
    std::vector<JsonValue> items;
    std::map<std::string, JsonValue> members;
  };

  [[noreturn]] void fail(const std::string& what) const {
    throw ConfigError(printable(source_, 400) + ": invalid JSON: " + what);
  }
  bool open(bool object) {
    if (frames_.size() >= max_depth) fail("nesting deeper than " + std::to_string(max_depth) + " levels");
    frames_.push_back(Frame{object, {}, {}, {}});
    return true;
  }
  bool put(JsonValue v) {
    if (frames_.empty()) {
      root_ = std::move(v);
    } else if (frames_.back().object) {
      frames_.back().members.emplace(std::move(frames_.back().key), std::move(v));
    } else {
      frames_.back().items.push_back(std::move(v));
    }
    return true;
  }

  const std::string& source_;
  std::vector<Frame> frames_;
  JsonValue root_;
};

}  // namespace

JsonValue parse_json(const std::string& text, const std::string& source) {
  Builder builder(source);
  if (!nlohmann::json::sax_parse(text, &builder, nlohmann::json::input_format_t::json, true))
    throw ConfigError(printable(source, 400) + ": invalid JSON");
  return builder.result();
}

JsonValue read_json_file(const std::string& path) {
  const std::string text = read_input_file(path, {"JSON file", "a summary.json or study.json written by usvtrack",
                                                  json_file_max_bytes, ""});
  return parse_json(without_bom(text), path);  // an editor may have put a byte-order mark in front
}

}  // namespace usv
