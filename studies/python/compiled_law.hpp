#pragma once
// The C interface of a compiled Python law (docs/PYTHON.md, "Compiled laws"): a C function, such
// as the `.address` of a numba cfunc, that the framework calls from the right-hand side without
// the GIL, so the runs of a study go on in parallel as those of a C++ law do.
//
//   int law(const double* input, const double* state, const double* parameters,
//           double* tau, double* state_derivative, double* signals);
//
// input (compiled_input::size numbers, at the offsets below): t, eta, nu, eta_dot = R(psi) nu,
// eta_d, eta_d_dot, eta_d_ddot (3 each), then the nominal model's M, C(nu) and D(nu) (row-major,
// 9 each) and the actuators' limits tau_lim (3; +inf on an axis without a limit).
// state: the law's states (as many as it names); parameters: the section's numbers in the order
// the class declares them (a real or int 1, a vec3 3, a bool 1 as 0 or 1, a choice 1 as the index
// of its word; text none). The law writes tau (3), state_derivative (one per state) and signals
// (one per signal it names), and returns 0; any other value fails the run at that time.
#include <cstddef>

#include "usvtrack/core/controller.hpp"

namespace usv::python {

using CompiledLaw = int (*)(const double* input, const double* state, const double* parameters, double* tau,
                            double* state_derivative, double* signals);

namespace compiled_input {
inline constexpr std::size_t t = 0, eta = 1, nu = 4, eta_dot = 7, eta_d = 10, eta_d_dot = 13, eta_d_ddot = 16,
                             inertia = 19, coriolis = 28, damping = 37, limits = 46, size = 49;
}  // namespace compiled_input

// The input array of the law at in, with the nominal model's terms at in.nu.
void pack_compiled_input(const ControlInput& in, const VesselModel& nominal, double* input);

}  // namespace usv::python
