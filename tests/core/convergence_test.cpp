#include <catch2/catch.hpp>

#include "core/convergence.hpp"

using namespace usv;

TEST_CASE("convergence time is the last entry into the tolerance band") {
  ConvergenceTracker tracker({"cx", "cy", "cpsi"}, {false, true, false}, 0.0);
  tracker.on_event({"cx", 0.5, -1});
  tracker.on_event({"cx", 0.7, +1});
  tracker.on_event({"cx", 0.9, -1});
  tracker.on_event({"cpsi", 0.4, -1});
  const auto times = tracker.convergence_times();
  REQUIRE(times[0]);
  CHECK(*times[0] == 0.9);
  CHECK(*times[1] == 0.0);  // inside from the start
  CHECK(*times[2] == 0.4);
  CHECK(*tracker.overall() == 0.9);
  CHECK(tracker.crossings()[0] == 3);
}

TEST_CASE("a DOF outside its band at the end has not converged") {
  ConvergenceTracker tracker({"cx", "cy", "cpsi"}, {false, false, false}, 0.0);
  tracker.on_event({"cx", 0.5, -1});
  tracker.on_event({"cy", 0.5, -1});
  tracker.on_event({"cy", 0.8, +1});
  tracker.on_event({"cpsi", 0.5, -1});
  CHECK_FALSE(tracker.convergence_times()[1].has_value());
  CHECK_FALSE(tracker.overall().has_value());
}
