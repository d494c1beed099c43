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

struct EventRecord {
  std::string name;
  double time = 0.0;
  int direction = 0;  // +1 rising, -1 falling, 0 a time event
};

}  // namespace usv
USVTRACK_API_END
