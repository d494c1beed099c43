#include "usvtrack/core/parameter_struct.hpp"

namespace usv {

Field& Field::above(double lower, bool open) {
  if (spec_) usv::above(*spec_, lower, open);
  return *this;
}

Field& Field::below(double upper, bool open) {
  if (spec_) usv::below(*spec_, upper, open);
  return *this;
}

Field& Field::used_when(std::string key, std::vector<std::string> values) {
  if (spec_) usv::used_when(*spec_, std::move(key), std::move(values));
  return *this;
}

Field& Field::used_when(std::vector<UseClause> clauses) {
  if (spec_) usv::used_when(*spec_, std::move(clauses));
  return *this;
}

Field& Field::also_needs(UseTerm term) {
  if (spec_) usv::also_needs(*spec_, std::move(term));
  return *this;
}

Field& Field::also_allowing(double value) {
  if (spec_) usv::also_allowing(*spec_, value);
  return *this;
}

Field& Field::components(std::vector<std::string> names) {
  if (spec_) spec_->components = std::move(names);
  return *this;
}

Field SchemaArchive::add(ParameterSpec spec) {
  specs_.push_back(std::move(spec));
  // The specs grow as fields are declared: a Field refers to its spec only until the next one.
  return Field(&specs_.back());
}

Field SchemaArchive::real(const char* name, double&, std::string default_text, std::string description,
                          std::string unit) {
  return add(real_param(prefix_ + name, std::move(default_text), std::move(description), std::move(unit)));
}

Field SchemaArchive::optional_real(const char* name, std::optional<double>&, std::string description, std::string unit) {
  ParameterSpec spec = real_param(prefix_ + name, "", std::move(description), std::move(unit));
  spec.optional = true;
  return add(std::move(spec));
}

Field SchemaArchive::real_or(const char* name, double&, const double&, std::string description, std::string unit) {
  ParameterSpec spec = real_param(prefix_ + name, "", std::move(description), std::move(unit));
  spec.optional = true;
  return add(std::move(spec));
}

Field SchemaArchive::boolean(const char* name, bool&, std::string default_text, std::string description) {
  return add(bool_param(prefix_ + name, std::move(default_text), std::move(description)));
}

Field SchemaArchive::vec3(const char* name, Vec3&, std::string default_text, std::string description, std::string unit) {
  return add(vec3_param(prefix_ + name, std::move(default_text), std::move(description), std::move(unit)));
}

Field SchemaArchive::optional_vec3(const char* name, std::optional<Vec3>&, std::string description, std::string unit) {
  ParameterSpec spec = vec3_param(prefix_ + name, "", std::move(description), std::move(unit));
  spec.optional = true;
  return add(std::move(spec));
}

Field SchemaArchive::vec3_or_one(const char* name, Vec3&, std::string default_text, std::string description,
                                 std::string unit) {
  ParameterSpec spec = vec3_param(prefix_ + name, std::move(default_text), std::move(description), std::move(unit));
  spec.one_for_all = true;
  return add(std::move(spec));
}

Field SchemaArchive::text(const char* name, std::string&, std::string default_text, std::string description) {
  return add(text_param(prefix_ + name, std::move(default_text), std::move(description)));
}

Field SchemaArchive::optional_text(const char* name, std::optional<std::string>&, std::string description) {
  ParameterSpec spec = text_param(prefix_ + name, "", std::move(description));
  spec.optional = true;
  return add(std::move(spec));
}

Field SchemaArchive::choice(const char* name, std::string&, std::string default_text, std::vector<std::string> words,
                            std::string description) {
  return add(choice_param(prefix_ + name, std::move(default_text), std::move(words), std::move(description)));
}

}  // namespace usv
