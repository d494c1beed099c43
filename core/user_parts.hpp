#pragma once
// What a user's factory makes (a plugin's or a Python controller's), wrapped so that every call the
// framework makes into it goes through call_user_code (core/user_code.hpp). The registries use these
// for every factory registered with an origin (make_controller, make_disturbance, make_reference,
// make_vessel), so no call into user code bypasses the guard:
// - create() is called under the guard; a null object is a fault ("it returned no controller").
// - What a part says of itself once (a controller's state_size(), state_names(), initial_state(),
//   signal_names(), time_events(), parameters(); a disturbance's signal_names()) is asked once, at
//   creation, under the guard, checked (a name for each state; names that pass the name rule of
//   core/names.hpp, since they become timeseries.csv's columns; finite numbers) and kept, so a fault
//   there fails the run before it starts and writes nothing.
// - Every number a call returns (tau, the sliding variable, state derivatives, signals, a load, a
//   reference sample, M, C, D) must be finite: a NaN or an infinity is the part's fault, reported at
//   once, instead of the solver shrinking its step towards it until it gives up.
// The make_user_* functions are internal to the simulation library; law_behind and
// user_origin_of are exported, for a query of the interfaces a user's law also implements.
#include <functional>
#include <memory>

#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/reference.hpp"
#include "usvtrack/core/user_code.hpp"
#include "usvtrack/core/vessel_registry.hpp"

namespace usv {

std::unique_ptr<Controller> make_user_controller(const UserCodeOrigin& origin,
                                                 const std::function<std::unique_ptr<Controller>()>& create);
std::unique_ptr<Disturbance> make_user_disturbance(const UserCodeOrigin& origin,
                                                   const std::function<std::unique_ptr<Disturbance>()>& create);
std::unique_ptr<Reference> make_user_reference(const UserCodeOrigin& origin,
                                               const std::function<std::unique_ptr<Reference>()>& create);
VesselModels make_user_vessel(const UserCodeOrigin& origin, const std::function<VesselModels()>& create);

}  // namespace usv

USVTRACK_API_BEGIN
namespace usv {

// The law a user's factory made, behind the guard: for asking what else it is (verify asks for a
// ManifoldProvider). A call made through it bypasses the guard, so make it with call_user_code
// and user_origin_of. For the framework's own controllers: the controller itself.
const Controller& law_behind(const Controller& controller);
// Who brought the controller (its plugin or Python class), or nullptr for the framework's own.
const UserCodeOrigin* user_origin_of(const Controller& controller);

}  // namespace usv
USVTRACK_API_END
