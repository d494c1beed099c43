// The settling bound of a law comes from the role of its time event, whatever the event's name:
// PT-NTSMC's T declared under another name gives the same "settled within T" flag and after-T metrics.
#include <catch2/catch.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

// PT-NTSMC with its time events renamed (or, with role none, stripped of their meaning).
class RenamedEvents final : public Controller {
 public:
  RenamedEvents(std::unique_ptr<Controller> law, std::string name, EventRole role)
      : law_(std::move(law)), name_(std::move(name)), role_(role) {}
  std::size_t state_size() const override { return law_->state_size(); }
  std::vector<std::string> state_names() const override { return law_->state_names(); }
  void initial_state(double* state) const override { law_->initial_state(state); }
  void compute(const ControlInput& in, ControlOutput& out) const override { law_->compute(in, out); }
  std::vector<std::string> signal_names() const override { return law_->signal_names(); }
  std::vector<TimeEvent> time_events() const override {
    std::vector<TimeEvent> events = law_->time_events();
    for (auto& e : events) e = {name_, e.time, role_};
    return events;
  }
  ParameterReport parameters() const override { return {}; }

 private:
  std::unique_ptr<Controller> law_;
  std::string name_;
  EventRole role_;
};

void register_renamed(const std::string& name, EventRole role) {
  if (ControllerRegistry::instance().find(name)) return;
  ControllerFactory factory;
  factory.name = name;
  factory.summary = "PT-NTSMC whose predefined time is a time event of another name";
  factory.create = [role](const ControllerSetup& setup, const ParameterView& view) -> std::unique_ptr<Controller> {
    return std::make_unique<RenamedEvents>(make_controller("pt-ntsmc", setup, view.values()), "my_bound", role);
  };
  ControllerRegistry::instance().add(std::move(factory));
}

RunMetrics metrics_of(const std::string& controller) {
  const Scenario scenario(
      load_scenario_values(paper51, {"controller.name=" + controller, "simulation.duration=3",
                                     "output.timeseries=false", "simulation.convergence_tolerance=0.05"}));
  const RunRecord record = execute_run(scenario);
  REQUIRE(record.status == RunStatus::completed);
  return record.metrics;
}

}  // namespace

TEST_CASE("a law whose settling-bound time event has another name gets the after-T metrics of its T") {
  register_renamed("renamed-bound-law", EventRole::settling_bound);
  register_renamed("unmarked-event-law", EventRole::none);
  const RunMetrics builtin = metrics_of("pt-ntsmc");
  const RunMetrics renamed = metrics_of("renamed-bound-law");
  REQUIRE(builtin.predefined_time);
  CHECK(*builtin.predefined_time == 1.0);
  REQUIRE(renamed.predefined_time);
  CHECK(*renamed.predefined_time == *builtin.predefined_time);
  REQUIRE(renamed.converged_within_T);
  CHECK(*renamed.converged_within_T == *builtin.converged_within_T);
  CHECK(renamed.steady_state_start == builtin.steady_state_start);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(renamed.fraction_in_band_after_T[i]);
    CHECK(*renamed.fraction_in_band_after_T[i] == *builtin.fraction_in_band_after_T[i]);
    CHECK(*renamed.sup_abs_error_after_T[i] == *builtin.sup_abs_error_after_T[i]);
  }
  // The name alone means nothing: the same event without the role gives no T and no after-T window.
  const RunMetrics unmarked = metrics_of("unmarked-event-law");
  CHECK_FALSE(unmarked.predefined_time);
  CHECK_FALSE(unmarked.converged_within_T);
  CHECK_FALSE(unmarked.fraction_in_band_after_T[0]);
  CHECK(unmarked.iae == builtin.iae);  // the law itself is the same
}

TEST_CASE("a law that declares two settling bounds is refused where its bound is read") {
  class TwoBounds final : public Controller {
   public:
    void compute(const ControlInput&, ControlOutput& out) const override { out.tau.setZero(); }
    std::vector<TimeEvent> time_events() const override {
      return {{"first", 1.0, EventRole::settling_bound}, {"second", 2.0, EventRole::settling_bound}};
    }
    ParameterReport parameters() const override { return {}; }
  };
  CHECK_THROWS_WITH(settling_bound(TwoBounds{}), Catch::Contains("two settling bounds") && Catch::Contains("second"));
}
