"""Controllers written in Python, for prototyping a law before it is written in C++.

A subclass of usvtrack.Controller, registered under a name, is a controller like the framework's
own: a scenario names it (controller.name, overrides={"controller.name": NAME}), its parameters are
config keys of its section ([NAME] kp = ...) checked as any other, and every run and driver uses it.
The framework calls compute() from the right-hand side of the ODE, holding the GIL for the call.
"""
from . import _core


class Controller:
    """A tracking law. A subclass sets

    name: the registered name, also the config section of its parameters;
    summary: one line for usvtrack.controllers();
    parameters: {name: default}, {name: (default, description)} or {name: usvtrack.Parameter(...)}
        (with bounds, a unit or choices), where the default's type gives the key's kind: float or
        int for a real, a list or tuple of three for a vector (x, y, psi), bool, or str for text;
    states: names of its own states (integrals, estimates), integrated with the plant;
    signals: names of extra time-series signals (timeseries.csv's ctrl_<name>);
    anti_windup: None, "integral", "estimate" or ("integral", "estimate"): the states the framework's
        anti-windup keys are for (anti_windup, anti_windup_gain, integral_limit,
        adaptation_when_saturated, saturation_threshold, saturation_band of the section, as a C++
        law holding usv::AntiWindupParameters declares them);
    claims: {name: formula} in verify's claim language;
    compiled: None, or a numba cfunc of usvtrack.compiled.signature() that is the law's arithmetic,
        called without the GIL in place of compute() (usvtrack.compiled, docs/PYTHON.md);

    and defines compute(input), which returns tau (3 numbers, body frame: X, Y, N), or, with states,
    (tau, state_derivative), or a dict {"tau": ..., "state_derivative": ..., "signals": {name: value}
    or a sequence, "sliding": ...} (signals needs the dict). It may define time_events(), a list of
    usvtrack.TimeEvent: times the integrator hits exactly, one of them with role "settling_bound"
    (its T: the run's within-T flag and after-T metrics take it, whatever its name).

    The input (usvtrack.ControlInput) holds t, eta, nu, eta_dot, eta_d, eta_d_dot, eta_d_ddot and
    state as arrays, and during the call nominal() -> (M, C, D) of the controller's model,
    applied(tau), what the actuators deliver, limits(), their tau_lim, and with anti_windup
    saturation_depth(tau), effective_integral(state), integral_rate(tau, state, rate, correction)
    and estimate_rate(rate, tau), the framework's schemes (controllers/anti_windup.hpp), which
    also write the anti-windup signals the run's summary reports.

    One instance is made per run, as cls(setup, parameters): setup holds t0, eta0 and nu0, and
    parameters the checked values of the section, by name.
    """

    name = None
    summary = ""
    parameters = {}
    states = ()
    signals = ()
    anti_windup = None
    compiled = None

    def __init__(self, setup, parameters):
        self.setup = setup
        self.parameters = parameters

    def initial_state(self):
        return [0.0] * len(self.states)

    def time_events(self):
        return []

    def compute(self, input):
        raise NotImplementedError(f"{type(self).__name__}.compute(input) returns tau")


class TimeEvent:
    """A time the integrator hits exactly (the law switches there). role "settling_bound" marks the
    law's settling bound T (at most one per law); "none", the default, is a switching time only."""

    ROLES = ("none", "settling_bound")

    def __init__(self, name, time, role="none"):
        if role not in self.ROLES:
            raise _config_error(f"time event '{name}': the role {role!r}; allowed: none, settling_bound")
        self.name = str(name)
        self.time = float(time)
        self.role = role

    def __repr__(self):
        return f"TimeEvent({self.name!r}, {self.time!r}, role={self.role!r})"


class Parameter:
    """A parameter of a Python controller with what the framework checks of it, as it checks its
    own keys: minimum/maximum (inclusive) or above/below (exclusive) bound a real or each
    component of a vector; choices makes a str parameter one of the listed words; unit is shown by
    usvtrack.keys(). A value outside is refused naming the key and what is allowed."""

    def __init__(self, default, description="", unit="", minimum=None, maximum=None, above=None, below=None,
                 choices=None):
        if minimum is not None and above is not None:
            raise _config_error("a parameter takes minimum or above, not both")
        if maximum is not None and below is not None:
            raise _config_error("a parameter takes maximum or below, not both")
        self.default = default
        self.description = description
        self.unit = unit
        self.lower = minimum if minimum is not None else above
        self.upper = maximum if maximum is not None else below
        self.lower_open = above is not None
        self.upper_open = below is not None
        self.choices = None if choices is None else [str(c) for c in choices]
        if self.choices is not None and not isinstance(default, str):
            raise _config_error("a parameter with choices has a str default, one of them")


def _parameter_of(key, value):
    """The _core._Parameter of one entry of a controller's parameters."""
    if not isinstance(value, Parameter):
        default, description = value if isinstance(value, tuple) and len(value) == 2 and isinstance(
            value[1], str) else (value, "")
        value = Parameter(default, description)
    kind, text = _kind_and_text(value.default)
    if value.choices is not None:
        kind = "choice"
    bounds = {}
    for side in ("lower", "upper"):
        bound = getattr(value, side)
        if bound is not None:
            if isinstance(bound, bool) or not isinstance(bound, (int, float)):
                raise _config_error(f"parameter '{key}': its {side} bound {bound!r} is not a number")
            bounds[side] = float(bound)
    return _core._Parameter(key, kind, text, value.description or key, value.unit, lower_open=value.lower_open,
                            upper_open=value.upper_open, choices=value.choices or [], **bounds)


def _kind_and_text(default):
    if isinstance(default, bool):
        return "bool", "true" if default else "false"
    if isinstance(default, (int, float)):
        return "real", repr(default)
    if isinstance(default, (list, tuple)):
        if len(default) != 3:
            raise _config_error(f"a vector parameter has 3 components, not {len(default)}")
        return "vec3", ",".join(repr(v) for v in default)
    if isinstance(default, str):
        return "text", default
    raise _config_error(f"a parameter default of type {type(default).__name__}; "
                         "allowed: float, int, bool, a list of three, str")


def _config_error(message):
    """Bad input, as the framework reports it."""
    return _core.ConfigError(message)


def register_controller(cls):
    """Registers a usvtrack.Controller subclass under cls.name; returns cls (usable as a decorator)."""
    if not (isinstance(cls, type) and issubclass(cls, Controller)):
        raise TypeError("register_controller takes a subclass of usvtrack.Controller")
    if not cls.name:
        raise _config_error(f"{cls.__name__} has no name; allowed: a class attribute name = '...'")
    specs = [_parameter_of(key, value) for key, value in cls.parameters.items()]
    summary = cls.summary or ((cls.__doc__ or "").strip().splitlines() or [cls.name])[0]
    windup = _windup_states(cls)
    _core._register_controller(cls.name, summary, specs, cls, integral_windup="integral" in windup,
                               estimate_windup="estimate" in windup)
    return cls


def _windup_states(cls):
    """The states of cls.anti_windup: None, "integral", "estimate" or both in a tuple or list."""
    value = cls.anti_windup
    states = () if value is None else (value,) if isinstance(value, str) else tuple(value)
    for state in states:
        if state not in ("integral", "estimate"):
            raise _config_error(f"{cls.__name__}.anti_windup names {state!r}; allowed: None, \"integral\", "
                                "\"estimate\" or both")
    return states
