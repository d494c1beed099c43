"""Compiled Python laws: the law's arithmetic as a C function (a numba cfunc) that the framework
calls from the right-hand side without the GIL, so a study's runs go on in parallel (--jobs, jobs=)
as those of a C++ law do. The interpreted compute() stays for laws that cannot be compiled.

    int law(const double* input, const double* state, const double* parameters,
            double* tau, double* state_derivative, double* signals)

input holds SIZE numbers at the offsets below (3 each, matrices 9 in row-major order):
t, eta, nu, eta_dot = R(psi) nu, eta_d, eta_d_dot, eta_d_ddot, the nominal M, C(nu), D(nu), and the
actuators' limits tau_lim (inf without a limit). parameters holds the section's numbers in the
order the class declares them: a real or int one, a vector three, a bool one (0 or 1), a choice
one (the index of its word); text none. The law writes tau (3), state_derivative (one per state)
and signals (one per name of the class's signals) and returns 0; any other value fails the run
at that time, as an exception of compute() does.

A class sets compiled = a cfunc of signature(); everything else (parameters, states,
initial_state(), signals, time_events(), claims) it declares as an interpreted law does. The
anti-windup schemes and applied(tau) call into the framework and are for interpreted laws only.
"""

T, ETA, NU, ETA_DOT, ETA_D, ETA_D_DOT, ETA_D_DDOT = 0, 1, 4, 7, 10, 13, 16
M, C, D, LIMITS = 19, 28, 37, 46
SIZE = 49


def signature():
    """The numba signature of a compiled law: int32(float64*, float64*, float64*, float64*, float64*, float64*)."""
    from numba import types
    pointer = types.CPointer(types.float64)
    return types.int32(pointer, pointer, pointer, pointer, pointer, pointer)
