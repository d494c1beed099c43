#pragma once
// Events of a simulation: named witness functions with a crossing direction (located by
// the integrator's rootfinding) and named time events (integrated to exactly, then restarted).
#include <string>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class Crossing { rising, falling, either };

struct WitnessSpec {
  std::string name;
  Crossing direction = Crossing::either;
};

// What a time event means to the framework, whatever its name.
//   none            a switching time of the law only: integrated to exactly, recorded as an event
//   settling_bound  the time by which the law says its errors have settled (a predefined time T,
//                   or a settling bound the law computes): the run's "settled within T" flag
//                   (within_predefined_time), predefined_time, the after-T metrics and the claim
//                   parameter T take it. A law declares at most one.
enum class EventRole { none, settling_bound };

struct TimeEvent {
  std::string name;
  double time = 0.0;
  EventRole role = EventRole::none;
};

// The word of a role ("none", "settling_bound"), as docs and Python write it.
inline const char* role_name(EventRole role) { return role == EventRole::settling_bound ? "settling_bound" : "none"; }

// A time event that recurs: at t0 + phase + k * period for k = 0, 1, ... (only those after t0 and
// before the end of the span), for a sampled-data controller's samples. Unlike a TimeEvent its
// occurrences are not listed among a run's events (there may be 10^5 of them); observers see each.
struct PeriodicTimeEvent {
  std::string name;
  double phase = 0.0;
  double period = 0.0;
};

struct EventRecord {
  std::string name;
  double time = 0.0;
  int direction = 0;  // +1 rising, -1 falling, 0 a time event
};

}  // namespace usv
USVTRACK_API_END
