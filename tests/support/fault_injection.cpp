// Test-only disturbance "fault-injection": eq. (54)'s load until `onset`, then one injected
// fault, so that every way a run can go wrong is exercised through the real closed loop,
// CVODE and summary.json. Registered only in the test executable.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/models/sinusoidal_disturbance.hpp"

namespace usv::testing {

namespace {

enum class FaultKind { none, nan, latched_nan, inf, throws, chatter, rough, step };


FaultKind fault_kind_from_name(const std::string& name) {
  if (name == "nan") return FaultKind::nan;
  if (name == "latched-nan") return FaultKind::latched_nan;
  if (name == "inf") return FaultKind::inf;
  if (name == "throw") return FaultKind::throws;
  if (name == "chatter") return FaultKind::chatter;
  if (name == "rough") return FaultKind::rough;
  if (name == "step") return FaultKind::step;
  return FaultKind::none;
}

// splitmix64: a well-mixed 64-bit value from any 64-bit input, mapped to [-1, 1).
double unit_noise(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * 0x1.0p-52 - 1.0;
}

class FaultInjectionDisturbance final : public Disturbance {
 public:
  FaultInjectionDisturbance(FaultKind kind, double onset, double amplitude, double rate)
      : kind_(kind), onset_(onset), amplitude_(amplitude), rate_(rate), nominal_(SinusoidParameters{10.0, 0.04, 0.04}) {}

  Vec3 force(double t, const Vec3& eta, const Vec3& nu) const override {
    const Vec3 d = nominal_.force(t, eta, nu);
    if (kind_ == FaultKind::latched_nan && tripped_) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    if (t != last_time_) {
      time_before_last_ = last_time_;
      last_time_ = t;
    }
    const double previous = time_before_last_;
    if (kind_ == FaultKind::rough && tripped_) return rough(d, t, previous);
    if (t < onset_) return d;
    switch (kind_) {
      case FaultKind::none:
        return d;
      case FaultKind::nan:
        return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      case FaultKind::latched_nan:
        // Once it has seen t >= onset, NaN at every later evaluation whatever its time, like a
        // sensor that fails and stays failed: no smaller step gets past it.
        tripped_ = true;
        return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      case FaultKind::inf:
        return Vec3(std::numeric_limits<double>::infinity(), 0.0, 0.0);
      case FaultKind::throws:
        throw std::runtime_error("injected fault: the disturbance model threw at t = " + format_real(t));
      case FaultKind::chatter:
        // A load that flips sign every pi / rate seconds: the solver follows it with steps of
        // that size, and runs out of steps.
        return d + Vec3(amplitude_ * (std::sin(rate_ * t) >= 0.0 ? 1.0 : -1.0), 0.0, 0.0);
      case FaultKind::rough:
        tripped_ = true;
        return rough(d, t, previous);
      case FaultKind::step:
        // A jump of the load at the onset, smooth in the state: the first step past it needs a
        // Newton correction of about h amplitude / m, far above the tolerances.
        return d + Vec3(amplitude_, 0.0, 0.0);
    }
    return d;
  }

 private:
  // Once t >= onset was seen: a load that is a function of t, continuous nowhere (independent
  // values for two distinct times), and as large as 1 / (distance to the previous time
  // evaluated): a step's local error, about h times the change of the load, no longer
  // shrinks with h, so every retry of the error test fails. At one time it is one value, so
  // the corrector converges.
  Vec3 rough(const Vec3& d, double t, double previous) const {
    const double gap = std::max(std::abs(t - previous), 1e-300);
    return d + Vec3(amplitude_ * unit_noise(std::bit_cast<std::uint64_t>(t)) / gap, 0.0, 0.0);
  }

  FaultKind kind_;
  double onset_, amplitude_, rate_;
  mutable double last_time_ = -1.0, time_before_last_ = -1.0;  // the last two distinct times seen
  // One disturbance per run, hence per thread.
  mutable bool tripped_ = false;
  SinusoidalDisturbance nominal_;
};

DisturbanceFactory fault_injection_factory() {
  DisturbanceFactory f;
  f.name = "fault-injection";
  f.summary = "test only: eq. (54) until onset, then an injected fault";
  auto onset = real_param("onset", "1", "time from which the fault acts", "s");
  auto amplitude = real_param("amplitude", "1e5", "size of the chatter, rough and step loads", "N");
  auto rate = real_param("rate", "1e12", "chatter: sign flips every pi / rate seconds", "rad/s");
  f.parameters = {choice_param("kind", "none", {"none", "nan", "latched-nan", "inf", "throw", "chatter", "rough", "step"},
                               "the injected fault"),
                  above(onset, 0.0, false), above(amplitude, 0.0, false), above(rate, 0.0, false)};
  f.create = [](const ParameterView& p) -> std::unique_ptr<Disturbance> {
    return std::make_unique<FaultInjectionDisturbance>(fault_kind_from_name(p.text("kind")), p.real("onset"),
                                                       p.real("amplitude"), p.real("rate"));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_DISTURBANCE(fault_injection_factory)

}  // namespace usv::testing
