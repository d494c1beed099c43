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

struct TimeEvent {
  std::string name;
  double time = 0.0;
};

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
