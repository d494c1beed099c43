#pragma once
// Classical fixed-step Runge-Kutta 4 with the simulator's semantics (integrators/simulator.hpp):
// output samples on the fixed output grid from the cubic Hermite interpolant of each step (the
// output never shortens a step), witness-function events located by a root search on that
// interpolant, and time events landed on exactly by shortening the one step that crosses them.
// A failed right-hand side or a non-finite state ends the run with a SimulationFailure whose
// flag_name names one of the codes below. The step is options.fixed_step; the tolerances,
// max_step, max_steps and max_order of SolverOptions do not apply to a fixed-step method.
#include <vector>

#include "usvtrack/core/ode_system.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/integrators/solver_options.hpp"

namespace usv {

// Failure codes of the RK4 integrator (SimulationFailure::code), negative like CVODE's.
inline constexpr int rk4_rhs_fail = -1;          // RK4_RHS_FAIL: rhs_unrecoverable, or the RHS threw
inline constexpr int rk4_rhs_recoverable_fail = -2;  // RK4_RHS_RECOVERABLE_FAIL: no smaller step to retry with
inline constexpr int rk4_nonfinite_state = -3;   // RK4_NONFINITE_STATE: a step produced Inf or NaN
inline constexpr int rk4_witness_fail = -4;      // RK4_WITNESS_FAIL: a witness function threw

// Throws std::invalid_argument for a non-positive or non-finite fixed step, a y0 of the wrong
// size or a span that does not end after it starts.
SimulationResult simulate_rk4(const OdeSystem& system, const std::vector<double>& y0, const SimulationSpan& span,
                              const SolverOptions& options, SimulationObserver* observer = nullptr);

}  // namespace usv
