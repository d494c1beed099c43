#include <catch2/catch.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/registry.hpp"

using namespace usv;

namespace {

// A kind of its own, so that the tests touch no registry of the framework.
struct WidgetFactory {
  std::string name;
  std::string summary;
  std::vector<ParameterSpec> parameters;
  std::function<int(const ParameterView&)> create;
};

WidgetFactory widget(const std::string& name, std::vector<ParameterSpec> parameters = {}) {
  return {name, "a widget", std::move(parameters), [](const ParameterView&) { return 1; }};
}

std::string refusal(Registry<WidgetFactory>& registry, WidgetFactory factory) {
  try {
    registry.add(std::move(factory));
  } catch (const std::exception& e) {  // ConfigError for a name, std::invalid_argument otherwise
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a registry refuses a name outside the name rule, a factory without create and a taken name, naming the kind") {
  Registry<WidgetFactory> registry({"widget", "", ""});
  registry.add(widget("knob"));
  CHECK(refusal(registry, widget("")) ==
        "widget name '' is not allowed: it is empty; allowed: 1 to 64 characters: ASCII letters, digits, '-' and '_', "
        "the first a letter or digit");
  CHECK_THAT(refusal(registry, widget("../knob")), Catch::StartsWith("widget name '../knob' is not allowed: it starts with '.'"));
  CHECK_THAT(refusal(registry, widget("kn/ob")), Catch::StartsWith("widget name 'kn/ob' is not allowed: it contains '/'"));
  WidgetFactory no_create = widget("lever");
  no_create.create = nullptr;
  CHECK(refusal(registry, no_create) == "widget 'lever' has no create function");
  CHECK(refusal(registry, widget("knob")) == "a widget named 'knob' is already registered");
  CHECK(registry.all().size() == 1);
  CHECK(registry.find("knob") != nullptr);
  CHECK(registry.find("lever") == nullptr);
}

TEST_CASE("a registry records who brought a factory: a user's has an origin, the framework's none") {
  Registry<WidgetFactory> registry({"widget", "", ""});
  registry.add(widget("knob"));
  registry.add(widget("dial"), "plugin '/opt/libdial.so'");
  CHECK_FALSE(registry.origin("knob"));
  CHECK_FALSE(registry.origin("lever"));
  const auto origin = registry.origin("dial");
  REQUIRE(origin);
  CHECK(origin->describe() == "widget 'dial' (plugin '/opt/libdial.so')");
}

TEST_CASE("a registry lists names sorted and keeps the registration order for a selector's choices") {
  Registry<WidgetFactory> registry({"widget", "", ""});
  for (const char* name : {"knob", "dial", "switch"}) registry.add(widget(name));
  CHECK(registry.names() == std::vector<std::string>{"dial", "knob", "switch"});
  CHECK(registry.names_in_registration_order() == std::vector<std::string>{"knob", "dial", "switch"});
}

TEST_CASE("a factory's keys go under a section of its own name when its kind has no shared section") {
  Registry<WidgetFactory> registry({"widget", "", ""});
  registry.add(widget("knob", {real_param("turns", "1", "turns"), real_param("detents", "12", "detents")}));
  registry.add(widget("dial", {real_param("turns", "3", "turns")}));
  const auto specs = registry.all_parameter_specs();
  REQUIRE(specs.size() == 3);
  CHECK(specs[0].key == "knob.turns");
  CHECK(specs[1].key == "knob.detents");
  CHECK(specs[2].key == "dial.turns");
  CHECK(specs[0].used_when.empty());
  CHECK(registry.section_of("dial") == "dial");
}

TEST_CASE("in a shared section a factory's keys act only with the selector naming it, and under their own condition") {
  Registry<WidgetFactory> registry({"widget", "panel", "type"});
  auto mode = choice_param("mode", "fine", {"fine", "coarse"}, "mode");
  auto step = real_param("step", "0.1", "step");
  registry.add(widget("knob", {mode, used_when(step, "mode", {"fine"})}));
  const auto specs = registry.all_parameter_specs();
  REQUIRE(specs.size() == 2);
  CHECK(specs[0].key == "panel.mode");
  REQUIRE(specs[0].used_when.size() == 1);
  REQUIRE(specs[0].used_when[0].size() == 1);
  CHECK(specs[0].used_when[0][0].key == "type");
  CHECK(specs[0].used_when[0][0].values == std::vector<std::string>{"knob"});
  // Its own condition stays, and the selector joins it: both must hold.
  CHECK(specs[1].key == "panel.step");
  REQUIRE(specs[1].used_when.size() == 1);
  REQUIRE(specs[1].used_when[0].size() == 2);
  CHECK(specs[1].used_when[0][0].key == "mode");
  CHECK(specs[1].used_when[0][0].values == std::vector<std::string>{"fine"});
  CHECK(specs[1].used_when[0][1].key == "type");
  CHECK(specs[1].used_when[0][1].values == std::vector<std::string>{"knob"});
  CHECK(registry.section_of("knob") == "panel");
}
