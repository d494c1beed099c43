#include <catch2/catch.hpp>

#include "usvtrack/core/settling.hpp"

using namespace usv;

namespace {
SettlingOptions options(double hold, std::optional<double> T = std::nullopt) {
  SettlingOptions o;
  o.t0 = 0.0;
  o.hold = hold;
  o.predefined_time = T;
  o.window_start = T;
  return o;
}
}  // namespace

TEST_CASE("a DOF settles at its last entry into the band when the run goes on for the hold time after it") {
  SettlingTracker tracker({"cx", "cy", "cpsi"}, {false, true, false}, options(1.0, 2.0));
  tracker.on_event({"cx", 0.5, -1});
  tracker.on_event({"cx", 0.7, +1});
  tracker.on_event({"cx", 0.9, -1});
  tracker.on_event({"cpsi", 0.4, -1});
  const SettlingReport r = tracker.finish(10.0);
  REQUIRE(r.dof[0].settling_time);
  CHECK(*r.dof[0].settling_time == 0.9);
  CHECK(*r.dof[0].first_entry == 0.5);
  CHECK(r.dof[0].crossings == 3);
  CHECK(*r.dof[1].settling_time == 0.0);  // inside from the start
  CHECK(*r.dof[1].first_entry == 0.0);
  CHECK(*r.dof[2].settling_time == 0.4);
  CHECK_FALSE(r.overall_censored);
  CHECK(*r.overall == 0.9);
  CHECK(*r.within_predefined_time);
  CHECK(*r.dof[0].fraction_in_band_after == 1.0);
}

TEST_CASE("a last entry too close to the end of the run is censored, never a settling time") {
  // The error rides at the band's edge and enters it for the last time 0.33 s before t_end.
  SettlingTracker tracker({"cx", "cy", "cpsi"}, {true, true, false}, options(5.0, 3.0));
  for (int k = 0; k < 95; ++k) {
    tracker.on_event({"cpsi", 2.0 + 0.5 * k, -1});
    tracker.on_event({"cpsi", 2.2 + 0.5 * k, +1});
  }
  tracker.on_event({"cpsi", 49.67, -1});
  const SettlingReport r = tracker.finish(50.0);
  CHECK(r.dof[2].censored);
  CHECK_FALSE(r.dof[2].settling_time);
  CHECK(*r.dof[2].last_entry == 49.67);
  CHECK(r.dof[2].crossings == 191);
  CHECK(r.overall_censored);
  CHECK_FALSE(r.overall);
  CHECK(*r.within_predefined_time == false);  // it was outside its band after T
  // 0.2 s in every 0.5 s from T = 3 s on, plus the last 0.33 s: time inside over 47 s.
  REQUIRE(r.dof[2].fraction_in_band_after);
  double inside = 0.0;
  for (int k = 0; k < 95; ++k) {
    const double a = std::max(2.0 + 0.5 * k, 3.0), b = 2.2 + 0.5 * k;
    if (b > a) inside += b - a;
  }
  inside += 50.0 - 49.67;
  CHECK(*r.dof[2].fraction_in_band_after == Approx(inside / 47.0));
}

TEST_CASE("a run that ends inside the band before the hold time has passed cannot tell whether it settled within T") {
  SettlingTracker tracker({"cx", "cy", "cpsi"}, {false, false, false}, options(2.0, 1.0));
  tracker.on_event({"cx", 0.9, -1});
  tracker.on_event({"cy", 0.95, -1});
  tracker.on_event({"cpsi", 0.8, -1});
  const SettlingReport r = tracker.finish(2.5);  // 2.5 - 0.95 < 2
  CHECK(r.dof[0].censored);
  CHECK(r.overall_censored);
  CHECK_FALSE(r.within_predefined_time.has_value());
  const SettlingReport longer = tracker.finish(3.0);  // 3 - 0.95 >= 2
  CHECK(*longer.overall == 0.95);
  CHECK(*longer.within_predefined_time);
}

TEST_CASE("a DOF outside its band at the end is censored and the run did not settle within T") {
  SettlingTracker tracker({"cx", "cy", "cpsi"}, {false, false, false}, options(0.0, 1.0));
  tracker.on_event({"cx", 0.5, -1});
  tracker.on_event({"cy", 0.5, -1});
  tracker.on_event({"cy", 0.8, +1});
  tracker.on_event({"cpsi", 0.5, -1});
  const SettlingReport r = tracker.finish(4.0);
  CHECK(r.dof[1].censored);
  CHECK_FALSE(r.dof[1].last_entry);
  CHECK(*r.dof[1].first_entry == 0.5);
  CHECK(*r.dof[1].fraction_in_band_after == 0.0);
  CHECK_FALSE(r.overall.has_value());
  CHECK(*r.within_predefined_time == false);
}

TEST_CASE("the largest error after T is taken over the samples from the window's start on") {
  SettlingTracker tracker({"cx", "cy", "cpsi"}, {true, true, true}, options(0.0, 3.0));
  tracker.on_sample(2.9, Vec3(5.0, 5.0, 5.0));  // before the window: ignored
  tracker.on_sample(3.0, Vec3(0.001, -0.002, 0.0047));
  tracker.on_sample(3.5, Vec3(-0.003, 0.001, -0.001));
  const SettlingReport r = tracker.finish(4.0);
  CHECK(*r.dof[0].sup_abs_error_after == 0.003);
  CHECK(*r.dof[1].sup_abs_error_after == 0.002);
  CHECK(*r.dof[2].sup_abs_error_after == 0.0047);
  SettlingTracker no_window({"cx", "cy", "cpsi"}, {true, true, true}, options(0.0));
  no_window.on_sample(3.0, Vec3(1, 1, 1));
  CHECK_FALSE(no_window.finish(4.0).dof[0].sup_abs_error_after);
  CHECK_FALSE(no_window.finish(4.0).dof[0].fraction_in_band_after);
  CHECK_FALSE(no_window.finish(4.0).within_predefined_time);
}
