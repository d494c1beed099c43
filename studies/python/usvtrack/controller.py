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
    parameters: {name: default} or {name: (default, description)}, where the default's type gives
        the key's kind: float or int for a real, a list or tuple of three for a vector (x, y, psi),
        bool, or str for text;
    states: names of its own states (integrals, estimates), integrated with the plant;

    and defines compute(input), which returns tau (3 numbers, body frame: X, Y, N), or, with states,
    (tau, state_derivative). The input (usvtrack.ControlInput) holds t, eta, nu, eta_dot, eta_d,
    eta_d_dot, eta_d_ddot and state as arrays, and during the call nominal() -> (M, C, D) of the
    controller's model and applied(tau), what the actuators deliver.

    One instance is made per run, as cls(setup, parameters): setup holds t0, eta0 and nu0, and
    parameters the checked values of the section, by name.
    """

    name = None
    summary = ""
    parameters = {}
    states = ()

    def __init__(self, setup, parameters):
        self.setup = setup
        self.parameters = parameters

    def initial_state(self):
        return [0.0] * len(self.states)

    def compute(self, input):
        raise NotImplementedError(f"{type(self).__name__}.compute(input) returns tau")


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
    specs = []
    for key, value in cls.parameters.items():
        default, description = value if isinstance(value, tuple) and len(value) == 2 and isinstance(
            value[1], str) else (value, "")
        kind, text = _kind_and_text(default)
        specs.append(_core._Parameter(key, kind, text, description or key))
    summary = cls.summary or ((cls.__doc__ or "").strip().splitlines() or [cls.name])[0]
    _core._register_controller(cls.name, summary, specs, cls)
    return cls
