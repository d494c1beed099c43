// A plugin whose parts fault, each in one way, for tests/studies/user_faults_test.cpp: the framework
// must fail the run that calls them with a message naming the part, this plugin and the call, and
// write nothing half. Each fault starts at `onset` (0 by default); before it a controller commands
// no force, which is a run that completes.
#include <csignal>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/reference.hpp"
#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/vessel.hpp"
#include "usvtrack/core/vessel_registry.hpp"

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

enum class Fault {
  throws_int,           // compute: throw 42
  throws_in_signals,    // compute, at output samples only (where signals are asked): std::runtime_error
  returns_nan,          // compute: tau = NaN
  exits,                // compute: exit(USVTRACK_TEST_EXIT_STATUS) when that variable is set (quick_exit
                        // when USVTRACK_TEST_QUICK_EXIT is set too)
  aborts,               // compute: abort()
  crashes,              // compute: SIGSEGV, raised (a real invalid access is reported by UBSan first)
  none,                 // the faults below are not in compute
};

class FaultyLaw final : public usv::Controller {
 public:
  FaultyLaw(Fault fault, double onset, bool bad_parameters) : fault_(fault), onset_(onset), bad_parameters_(bad_parameters) {}

  void compute(const usv::ControlInput& in, usv::ControlOutput& out) const override {
    out.tau.setZero();
    if (out.signals) out.signals[0] = in.t;
    if (in.t < onset_) return;
    switch (fault_) {
      case Fault::throws_int: throw 42;
      case Fault::throws_in_signals:
        if (out.signals) throw std::runtime_error("no signal here");
        return;
      case Fault::returns_nan: out.tau[1] = nan; return;
      case Fault::exits:
        if (const char* status = std::getenv("USVTRACK_TEST_EXIT_STATUS")) {
          if (std::getenv("USVTRACK_TEST_QUICK_EXIT")) std::quick_exit(std::atoi(status));
          std::exit(std::atoi(status));
        }
        return;
      case Fault::aborts: std::abort();
      case Fault::crashes: std::raise(SIGSEGV); return;
      case Fault::none: return;
    }
  }
  std::vector<std::string> signal_names() const override { return {"t_seen"}; }
  usv::ParameterReport parameters() const override {
    if (bad_parameters_) throw std::runtime_error("parameters are secret");
    return {{"onset", {onset_}, "", ""}};
  }

 private:
  Fault fault_;
  double onset_;
  bool bad_parameters_;
};

class BadlyNamedSignals final : public usv::Controller {
 public:
  void compute(const usv::ControlInput&, usv::ControlOutput& out) const override {
    out.tau.setZero();
    if (out.signals) out.signals[0] = 0.0;
  }
  std::vector<std::string> signal_names() const override { return {"x,y"}; }
  usv::ParameterReport parameters() const override { return {}; }
};

class BadlyNamedClaims final : public usv::Controller {
 public:
  void compute(const usv::ControlInput&, usv::ControlOutput& out) const override { out.tau.setZero(); }
  std::vector<std::pair<std::string, std::string>> claims() const override { return {{"it settles/stays", "e_x <= 1"}}; }
  usv::ParameterReport parameters() const override { return {}; }
};

// A destructor is noexcept: one that throws ends in std::terminate (and abort). The throw is in a
// function of its own, as a law's cleanup code would be.
[[noreturn]] void fail_to_clean_up() { throw std::runtime_error("cannot let go"); }

class ThrowingDestructor final : public usv::Controller {
 public:
  ~ThrowingDestructor() override { fail_to_clean_up(); }
  void compute(const usv::ControlInput&, usv::ControlOutput& out) const override { out.tau.setZero(); }
  usv::ParameterReport parameters() const override { return {}; }
};

class ThrowingConstructor final : public usv::Controller {
 public:
  ThrowingConstructor() { throw std::runtime_error("the gains do not fit in this boat"); }
  void compute(const usv::ControlInput&, usv::ControlOutput&) const override {}
  usv::ParameterReport parameters() const override { return {}; }
};

// The one key of a faulty part: when its fault begins.
struct Onset {
  double onset = 0.0;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("onset", onset, "0", "when the fault begins", "s");
  }
};

usv::ControllerFactory law(const std::string& name, const std::string& summary,
                           std::function<std::unique_ptr<usv::Controller>(double onset)> make) {
  return usv::controller_factory<Onset>(name, summary,
                                        [make](const usv::ControllerSetup&, const Onset& p) { return make(p.onset); });
}

usv::ControllerFactory in_compute(const std::string& name, Fault fault) {
  return law(name, "faults in compute()", [fault](double onset) { return std::make_unique<FaultyLaw>(fault, onset, false); });
}

usv::ControllerFactory throws_int() { return in_compute("fault-throws-int", Fault::throws_int); }
usv::ControllerFactory throws_in_signals() { return in_compute("fault-throws-in-signals", Fault::throws_in_signals); }
usv::ControllerFactory returns_nan() { return in_compute("fault-returns-nan", Fault::returns_nan); }
usv::ControllerFactory exits() { return in_compute("fault-exits", Fault::exits); }
usv::ControllerFactory aborts() { return in_compute("fault-aborts", Fault::aborts); }
usv::ControllerFactory crashes() { return in_compute("fault-crashes", Fault::crashes); }
usv::ControllerFactory null_law() {
  return law("fault-null-law", "its factory makes nothing", [](double) { return std::unique_ptr<usv::Controller>(); });
}
usv::ControllerFactory throwing_parameters() {
  return law("fault-throws-in-parameters", "parameters() throws",
             [](double onset) { return std::make_unique<FaultyLaw>(Fault::none, onset, true); });
}
usv::ControllerFactory throwing_constructor() {
  return law("fault-throws-in-constructor", "its constructor throws",
             [](double) { return std::make_unique<ThrowingConstructor>(); });
}
usv::ControllerFactory throwing_destructor() {
  return law("fault-throws-in-destructor", "its destructor throws",
             [](double) { return std::make_unique<ThrowingDestructor>(); });
}
usv::ControllerFactory exits_in_constructor() {
  return law("fault-exits-in-constructor", "its factory calls exit(0)", [](double) -> std::unique_ptr<usv::Controller> {
    std::exit(0);
  });
}
usv::ControllerFactory refuses_values() {
  return law("fault-refuses-values", "its factory refuses values that do not go together",
             [](double) -> std::unique_ptr<usv::Controller> { throw std::invalid_argument("onset and gains do not go together"); });
}
usv::ControllerFactory badly_named_claims() {
  return law("fault-badly-named-claims", "a claim name with a slash",
             [](double) { return std::make_unique<BadlyNamedClaims>(); });
}
usv::ControllerFactory badly_named_signals() {
  return law("fault-badly-named-signals", "a signal name with a comma",
             [](double) { return std::make_unique<BadlyNamedSignals>(); });
}

// A disturbance that throws from `onset` on (a std::logic_error, so not a runtime_error).
class ThrowingLoad final : public usv::Disturbance {
 public:
  explicit ThrowingLoad(double onset) : onset_(onset) {}
  usv::Vec3 force(double t, const usv::Vec3&, const usv::Vec3&) const override {
    if (t >= onset_) throw std::logic_error("the sea is closed");
    return usv::Vec3::Zero();
  }

 private:
  double onset_;
};

usv::DisturbanceFactory throwing_load() {
  return usv::disturbance_factory<Onset>("fault-throwing-load", "throws from onset on",
                                         [](const Onset& p) { return std::make_unique<ThrowingLoad>(p.onset); });
}

usv::ReferenceFactory null_reference() {
  usv::ReferenceFactory f;
  f.name = "fault-null-reference";
  f.summary = "its factory makes nothing";
  f.create = [](const usv::ParameterView&) { return std::unique_ptr<usv::Reference>(); };
  return f;
}

// A vessel whose plant gives a NaN inertia from vessel.fault_onset on.
class NanInertia final : public usv::VesselModel {
 public:
  explicit NanInertia(double onset) : onset_(onset) {}
  void evaluate(double t, const usv::Vec3&, usv::RigidBodyTerms& out) const override {
    out.inertia = usv::Mat3::Identity() * 25.0;
    out.coriolis = usv::Mat3::Zero();
    out.damping = usv::Mat3::Identity() * 2.0;
    if (t >= onset_) out.inertia(0, 0) = nan;
  }

 private:
  double onset_;
};

// A vessel model's keys share the section [vessel]: its onset has a name of its own there.
struct VesselOnset {
  double fault_onset = 0.0;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("fault_onset", fault_onset, "0", "when the fault begins", "s");
  }
};

usv::VesselFactory nan_vessel() {
  return usv::vessel_factory<VesselOnset>("fault-nan-vessel", "its plant's inertia turns NaN", [](const VesselOnset& p) {
    return usv::VesselModels{std::make_unique<NanInertia>(p.fault_onset),
                             std::make_unique<NanInertia>(std::numeric_limits<double>::infinity())};
  });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(throws_int)
USVTRACK_REGISTER_CONTROLLER(throws_in_signals)
USVTRACK_REGISTER_CONTROLLER(returns_nan)
USVTRACK_REGISTER_CONTROLLER(exits)
USVTRACK_REGISTER_CONTROLLER(aborts)
USVTRACK_REGISTER_CONTROLLER(crashes)
USVTRACK_REGISTER_CONTROLLER(null_law)
USVTRACK_REGISTER_CONTROLLER(throwing_parameters)
USVTRACK_REGISTER_CONTROLLER(throwing_constructor)
USVTRACK_REGISTER_CONTROLLER(throwing_destructor)
USVTRACK_REGISTER_CONTROLLER(exits_in_constructor)
USVTRACK_REGISTER_CONTROLLER(refuses_values)
USVTRACK_REGISTER_CONTROLLER(badly_named_signals)
USVTRACK_REGISTER_CONTROLLER(badly_named_claims)
USVTRACK_REGISTER_DISTURBANCE(throwing_load)
USVTRACK_REGISTER_REFERENCE(null_reference)
USVTRACK_REGISTER_VESSEL(nan_vessel)
