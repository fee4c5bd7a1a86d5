"""The flow map of a Co-Simulation FMU, x0 -> x(T): the states' start values set, the FMU
initialised, ONE fmi2DoStep (fmi3DoStep) of length T taken by the FMU's own adaptive
integrator with its switching points, and the states read. Also the vector field f(x) (the
`der(...)` variables after initialisation) and its Jacobian (directional derivatives), and
one period sampled finely for the amplitudes.

Which states make the orbit and which start values set them is read from the
modelDescription: the continuous states are the variables the `der(...)` variables are
derivatives of; a quadrature such as `E_diss` (a state no derivative depends on) is not part
of the orbit; the start value of state `s` is the parameter `s0` (`y` -> `y0`,
`front.yd` -> `front.yd0`). A user's FMU with other names gives the mapping itself.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from wheelset_hunting.continuation.instance import open_instance
from wheelset_hunting.errors import UsageError

SHOOTING_TOLERANCE = 1e-10
"""Relative tolerance of the FMU's integrator for shooting (fmi2SetupExperiment). Newton
differences flow maps: the monodromy matrix by finite differences divides the integration
error by the perturbation (1e-4 of the amplitude here), so the FMU's default 1e-8 would leave
~1e-4 errors in the multipliers and a residual floor near 1e-7; 1e-10 puts both ~100 times
lower for ~1.6 times the cost of a step."""


@dataclass
class OrbitStates:
    """The orbit's states and how the FMU takes and gives them."""

    states: list[str]
    """The state variables, read after a step (outputs in Co-Simulation)."""
    starts: list[str]
    """The parameter that sets each state's start value."""
    rates: list[str]
    """The `der(...)` variable of each state: the vector field f."""
    quadratures: list[str] = field(default_factory=list)
    """States left out of the orbit (no derivative depends on them)."""


def orbit_states(description, mapping: dict[str, str] | None = None) -> OrbitStates:
    """The orbit's states of an FMU from its modelDescription (fmpy's), or, with `mapping`
    (state -> start-value variable), those states in that order."""
    names = {v.name for v in description.modelVariables}
    derivatives = {d.variable.derivative.name: d for d in description.derivatives}
    if mapping is not None:
        unknown = [s for s in mapping if s not in derivatives]
        if unknown:
            raise UsageError(f"not states of the FMU (no der(...) declares them): {', '.join(unknown)}")
        missing = [v for v in mapping.values() if v not in names]
        if missing:
            raise UsageError(f"the FMU has no variable {', '.join(missing)}")
        return OrbitStates(list(mapping), list(mapping.values()),
                           [derivatives[s].variable.name for s in mapping])
    depended_on = {dep.name for d in description.derivatives for dep in (d.dependencies or [])}
    states, quadratures = [], []
    for name in derivatives:
        (states if name in depended_on else quadratures).append(name)
    starts = [s + "0" for s in states]
    missing = [s for s in starts if s not in names]
    if missing:
        raise UsageError(f"no start-value parameter {', '.join(missing)}: give the mapping "
                         "state -> start-value variable")
    return OrbitStates(states, starts, [derivatives[s].variable.name for s in states], quadratures)


def variables_named(description, name: str) -> list[str]:
    """The FMU variables a short name means: `name` itself, else every `prefix.name` (the
    bogie's `chi` is `front.chi` and `rear.chi`)."""
    names = [v.name for v in description.modelVariables]
    if name in names:
        return [name]
    found = [n for n in names if n.endswith("." + name)]
    if not found:
        raise UsageError(f"the FMU has no variable {name!r} (nor any '*.{name}')")
    return found


def spread(description, values: dict) -> dict:
    """`values` by short name (`chi`, `damper_x.c`) as the FMU's variables (`front.chi`, ...)."""
    out = {}
    for name, value in values.items():
        for full in variables_named(description, name):
            out[full] = value
    return out


class FlowMap:
    """x0 -> x(T) of one FMU at fixed `values` (parameters and inputs), the continuation
    parameter `parameter` (one or more variables set to the same value) set per call.

    Counts: `evaluations` (flow maps: one fmi2DoStep each), `field_evaluations` (f or its
    Jacobian at a point: initialisation only)."""

    def __init__(self, fmu_path, values: dict, parameter="v",
                 mapping: dict[str, str] | None = None,
                 tolerance: float = SHOOTING_TOLERANCE):
        self.fmu_path = fmu_path
        self.instance = open_instance(fmu_path)
        description = self.instance.description
        self.orbit = orbit_states(description, mapping)
        self.parameter_name = parameter if isinstance(parameter, str) else ",".join(parameter)
        self.parameter = (variables_named(description, parameter) if isinstance(parameter, str)
                          else list(parameter))
        self.values = spread(description, values)
        self.tolerance = tolerance
        self.n = len(self.orbit.states)
        self.evaluations = 0
        self.field_evaluations = 0
        variables = {v.name: v for v in description.modelVariables}
        low = [variables[n].min for n in self.parameter]
        high = [variables[n].max for n in self.parameter]
        self.parameter_range = (max([float(x) for x in low if x is not None], default=-np.inf),
                                min([float(x) for x in high if x is not None], default=np.inf))
        """The range the FMU declares for the parameter (it refuses values outside)."""

    def default(self, name: str) -> float:
        """The value of a variable of this case: given, else the FMU's start value."""
        if name in self.values:
            return float(self.values[name])
        for v in self.instance.description.modelVariables:
            if v.name == name and v.start is not None:
                return float(v.start)
        raise UsageError(f"{name} has no start value")

    def _start(self, x0, p):
        values = dict(self.values)
        values.update(zip(self.orbit.starts, map(float, x0)))
        values.update({name: float(p) for name in self.parameter})
        self.instance.start(values, self.tolerance)

    def __call__(self, x0, T: float, p: float) -> np.ndarray:
        """x(T) from x(0) = x0 at parameter p: one DoStep of length T."""
        self._start(x0, p)
        self.instance.step(0.0, float(T))
        self.evaluations += 1
        return self.instance.get(self.orbit.states)

    def end_and_rate(self, x0, T: float, p: float) -> tuple[np.ndarray, np.ndarray]:
        """x(T) and f(x(T)) (the `der(...)` variables after the step): f(x(T)) is the
        derivative of the flow map by T."""
        self._start(x0, p)
        self.instance.step(0.0, float(T))
        self.evaluations += 1
        got = self.instance.get(self.orbit.states + self.orbit.rates)
        return got[:self.n], got[self.n:]

    def rate(self, x, p) -> np.ndarray:
        """f(x) at parameter p."""
        self._start(x, p)
        self.field_evaluations += 1
        return self.instance.get(self.orbit.rates)

    def field_jacobian(self, x, p) -> np.ndarray:
        """df/dx at x, from the FMU's directional derivatives of der(...) by the states."""
        self._start(x, p)
        self.field_evaluations += 1
        return self.instance.jacobian(self.orbit.rates, self.orbit.states)

    def sample(self, x0, T: float, p: float, names: list[str], n: int = 64) -> np.ndarray:
        """`names` at n + 1 times over one period (n DoSteps of T/n), rows by time."""
        self._start(x0, p)
        self.evaluations += 1
        return self.instance.trajectory(float(T), n, names)
