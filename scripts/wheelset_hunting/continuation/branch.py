"""Pseudo-arclength continuation of the branch of periodic orbits born at the Hopf point.

Start: the Hopf point of the equilibrium (`hopf.hopf_point`), its critical eigenvector the
first guess x* + eps Re(q), T = 2 pi / omega. Two small cycles are solved at fixed amplitude
of the reference state (y); if both lie at the Hopf parameter itself the cycles' amplitude is
undetermined (a linear centre, the `linear` law): no branch of isolated cycles, and the
continuation says so instead of following a family it cannot parametrise.

Then predictor (the tangent, null vector of the Jacobian of residual and phase) and
corrector (Newton with the arclength equation t . (z - z_pred) = 0), the step grown after
fast convergence, shrunk after slow or failed, and after a turn of the tangent by more than
`max_angle`. Between two accepted points a change of sign of the tangent's parameter
component is a fold (LP), a real multiplier through +1 without it a branch point (BP), one
through -1 period doubling (PD), a complex pair through |mu| = 1 Neimark-Sacker (NS); folds,
PD, NS and the crossings of given limits (amplitude, force) are located by secant steps on
their test function along the arclength from the point before."""

from __future__ import annotations

import csv
import math
import time
from dataclasses import dataclass, field

import numpy as np

from wheelset_hunting.continuation.flow import FlowMap
from wheelset_hunting.continuation.hopf import HopfPoint, hopf_point
from wheelset_hunting.continuation.measures import MEASURES, CycleMeasures
from wheelset_hunting.continuation.shooting import (NewtonFailed, Phase, at_parameter,
                                                    floquet, linearise, newton, tangent)


@dataclass(frozen=True)
class ContinuationSettings:
    amplitude_unit: float = 1e-3
    """Scale of the reference state (y: 1 mm); the other states' scales follow the shape of
    the critical eigenvector."""
    parameter_unit: float | None = None
    """Scale of the parameter in the arclength; None: 1% of its Hopf value."""
    first_amplitude: float = 0.02
    second_amplitude: float = 0.2
    """The two starting cycles' reference amplitude at the phase point [amplitude units]."""
    centre_tol: float = 1e-6
    """Both starting cycles within this (parameter units) of the Hopf point: a centre."""
    start_tolerance: float | None = 1e-10
    start_newton_tol: float | None = 1e-9
    """The FMU's integrator tolerance and Newton's for the two starting cycles, whatever the
    branch's (None: the branch's): their distance from the Hopf point tells a centre from a
    weak nonlinearity (the wheelset's power law at chi = 400 moves 6e-6 m/s at 0.2 mm,
    where a looser integration of the 0.02 mm cycle alone errs by 4e-6), for ~20 flow maps
    each."""
    ds: float = 0.5
    ds_min: float = 1e-3
    ds_max: float = 60.0
    grow: float = 1.6
    shrink: float = 0.5
    fast: int = 6
    """Corrector iterations (one flow map each, `shooting.newton` with a chord) at or below
    which the step grows, if the Jacobian was not taken afresh on the way."""
    slow: int = 10
    """Corrector iterations at or above which it shrinks."""
    max_angle: float = 0.25
    """Largest angle between successive tangents [rad]."""
    max_points: int = 300
    max_amplitude: float = 0.1
    """Stop once the amplitude of y exceeds this [m] (the creep model means nothing there)."""
    p_min: float | None = None
    p_max: float | None = None
    """The parameter's range of the branch; None: the FMU's declared range."""
    newton_tol: float = 1e-9
    samples: int = 64
    locate_tol: float = 1e-6
    """Bracket width (arclength) at which a special point is taken as located."""


@dataclass
class BranchPoint:
    p: float
    T: float
    x0: np.ndarray
    multipliers: np.ndarray
    """Non-trivial Floquet multipliers, largest modulus first."""
    trivial_check: float
    stable: bool
    amplitude_y: float
    amplitude_psi: float
    max_Y: float
    iterations: int
    evaluations: int
    ds: float
    tangent_p: float
    kind: str = ""
    """'' for a regular point; HB, LP, BP, PD, NS, or 'limit amplitude_y' ..."""

    @property
    def frequency(self) -> float:
        return 1.0 / self.T if self.T > 0 else math.nan


@dataclass
class Branch:
    parameter: str
    states: list[str]
    hopf: HopfPoint | None
    points: list[BranchPoint] = field(default_factory=list)
    status: str = "running"
    """'done', 'centre' (no isolated cycles), 'no Hopf point', 'stopped', 'closed' (an
    isola, from `Continuation.run_from_cycle`)."""
    reason: str = ""
    evaluations: int = 0
    field_evaluations: int = 0
    seconds: float = 0.0

    @property
    def special(self) -> list[BranchPoint]:
        return [p for p in self.points if p.kind]

    @property
    def regular(self) -> list[BranchPoint]:
        return [p for p in self.points if p.kind in ("",)]

    @property
    def folds(self) -> list[BranchPoint]:
        return [p for p in self.points if p.kind == "LP"]

    @property
    def hopf_type(self) -> str:
        """supercritical: the small cycles lie where the equilibrium is unstable."""
        if self.hopf is None or self.status == "centre":
            return "degenerate (linear centre)" if self.status == "centre" else "none"
        cycles = [p for p in self.points if p.kind != "HB"]
        if not cycles:
            return "unknown"
        side = np.sign(cycles[0].p - self.hopf.p) * np.sign(self.hopf.crossing_rate)
        return "supercritical" if side > 0 else "subcritical"

    def nonlinear_critical(self) -> float:
        """The lowest parameter of a stable cycle: the lowest fold, or the Hopf point where
        the small cycles are stable (supercritical) and no fold lies below it."""
        candidates = [p.p for p in self.folds]
        if self.hopf is not None and self.hopf_type == "supercritical":
            candidates.append(self.hopf.p)
        return min(candidates) if candidates else math.inf

    def crossings(self, key: str) -> list[BranchPoint]:
        return [p for p in self.points if p.kind == f"limit {key}"]

    def lowest_stable_crossing(self, key: str, limit: float) -> float:
        """The lowest parameter where the stable branch crosses the limit of `key`."""
        found = [p.p for p in self.crossings(key) if p.stable]
        # A stable part that begins at a fold already over the limit.
        found += [p.p for p in folds_next_to_stable(self.points) if getattr(p, key) > limit]
        return min(found) if found else math.inf

    def at(self, p: float) -> list[BranchPoint]:
        """The cycles located at parameter value `p` (one of the `marks` of the run)."""
        return [q for q in self.points if q.kind == f"at {p:.17g}"]

    def to_rows(self) -> list[dict]:
        rows = []
        for k, pt in enumerate(self.points):
            mu = pt.multipliers
            row = {"index": k, "kind": pt.kind, self.parameter: pt.p, "period": pt.T,
                   "frequency_hz": pt.frequency, "amplitude_y": pt.amplitude_y,
                   "amplitude_psi": pt.amplitude_psi, "max_Y": pt.max_Y,
                   "stable": int(pt.stable),
                   "max_multiplier": float(np.max(np.abs(mu))) if len(mu) else math.nan,
                   "multipliers": " ".join(f"{m.real:.8g}{m.imag:+.8g}j" for m in mu),
                   "trivial_check": pt.trivial_check, "newton_iterations": pt.iterations,
                   "evaluations": pt.evaluations, "ds": pt.ds}
            row.update({f"x0.{s}": float(v) for s, v in zip(self.states, pt.x0)})
            rows.append(row)
        return rows

    def to_csv(self, path):
        rows = self.to_rows()
        if not rows:
            rows = [{"index": "", "kind": "", self.parameter: ""}]
        with open(path, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)


def folds_next_to_stable(points: list[BranchPoint]) -> list[BranchPoint]:
    """The folds among `points` (in the branch's order) next to a stable cycle: where a
    stable part begins or ends. The fold's own flag does not count: one of its multipliers
    sits at +1, so which side of the unit circle it reads is the rounding's."""
    return [p for k, p in enumerate(points) if p.kind == "LP"
            and any(q.stable for q in points[max(k - 1, 0):k + 2] if q is not p)]


def reference_index(states: list[str]) -> int:
    """The state whose amplitude fixes the first cycles: y (front.y), else the first."""
    for k, s in enumerate(states):
        if s == "y" or s.endswith(".y"):
            return k
    return 0


class Continuation:
    """The branch of cycles of one FlowMap; `run()` returns the Branch."""

    def __init__(self, flow: FlowMap, settings: ContinuationSettings = ContinuationSettings(),
                 limits: dict[str, float] | None = None, hopf: HopfPoint | None = None,
                 marks=(), enough=None):
        self.flow = flow
        self.enough = enough
        """None, or enough(branch) -> a reason to end the branch after an accepted point
        (the answers wanted are known), else ''."""
        self.marks = [float(m) for m in marks]
        """Parameter values at which every crossing cycle is located (kind 'at <p>')."""
        self.s = settings
        self.limits = {k: v for k, v in (limits or {}).items() if k in MEASURES}
        lo, hi = flow.parameter_range
        self.p_min = settings.p_min if settings.p_min is not None else lo
        self.p_max = settings.p_max if settings.p_max is not None else hi
        self.hopf = hopf
        self.measures = CycleMeasures(flow.instance.description, flow.orbit.states,
                                      settings.samples)
        self.ref = reference_index(flow.orbit.states)
        self.chord = None
        """The residual's Jacobian at the last point of the branch: the next corrector's
        starting matrix (`shooting.newton`)."""

    # -- one point ------------------------------------------------------------------------
    def _point(self, sol, t, ds, kind="") -> BranchPoint:
        n = self.flow.n
        u = sol.u
        if sol.lin is None:
            sol.lin = linearise(self.flow, u, self.scale)
        mu, trivial = floquet(sol.lin, self.scale[:n])
        m = self.measures.measure(self.flow, u[:n], u[n], u[n + 1])
        return BranchPoint(float(u[n + 1]), float(u[n]), u[:n].copy(), mu, trivial,
                           bool(np.all(np.abs(mu) < 1.0)), m["amplitude_y"],
                           m["amplitude_psi"], m["max_Y"], sol.iterations, sol.evaluations,
                           ds, float(t[n + 1]), kind)

    def _solve_arclength(self, z, t, sigma, phase, exact=True, at=None):
        """The cycle at arclength `sigma` from `z` along `t`; with `exact` its tangent too
        (else None: a search that needs only the cycle). With `at`, the cycle at that value
        of the parameter instead, from the same predictor (the end of its range, which the
        arclength's corrector would miss by its own small move)."""
        z_pred = z + sigma * t
        if at is None:
            def extra(zz):
                return float(t @ (zz - z_pred)), t
        else:
            extra = at_parameter(self.flow.n, at / self.scale[self.flow.n + 1])
        sol = newton(self.flow, z_pred * self.scale, self.scale, phase, extra,
                     tol=self.s.newton_tol, chord=self.chord, exact=exact)
        # The new tangent points on from the step just taken (the secant), which a sharp
        # fold turns by less than it turns the tangent: oriented like the old tangent, the
        # new one would point back along the branch past such a fold.
        secant = sol.u / self.scale - z
        t_new = tangent(sol.lin, phase, secant if np.any(secant) else t)[0] if exact else None
        return sol, t_new

    # -- the branch -----------------------------------------------------------------------
    def run(self) -> Branch:
        """The branch from the Hopf point."""
        return self._counted(self._run)

    def _counted(self, follow) -> Branch:
        """A new branch filled by `follow(branch)`, with the flow maps, field evaluations and
        seconds it cost (also when it raises)."""
        start_time = time.perf_counter()
        flow = self.flow
        e0, f0 = flow.evaluations, flow.field_evaluations
        branch = Branch(flow.parameter_name, list(flow.orbit.states), None)
        try:
            follow(branch)
        finally:
            branch.evaluations = flow.evaluations - e0
            branch.field_evaluations = flow.field_evaluations - f0
            branch.seconds = time.perf_counter() - start_time
        return branch

    def _run(self, branch: Branch):
        flow, s, n = self.flow, self.s, self.flow.n
        hopf = self.hopf or hopf_point(flow, self.p_min, self.p_max, reference=self.ref)
        branch.hopf = hopf
        if hopf is None:
            branch.status, branch.reason = "no Hopf point", (
                f"the equilibrium has no Hopf point for {branch.parameter} in "
                f"[{self.p_min:g}, {self.p_max:g}]")
            return
        p_unit = s.parameter_unit or 0.01 * max(abs(hopf.p), 1e-12)
        shape = np.abs(hopf.eigenvector)
        shape = np.maximum(shape, 1e-6 * shape.max())
        self.scale = np.concatenate([shape * s.amplitude_unit, [hopf.period, p_unit]])
        sx = self.scale[:n]
        x_eq = hopf.equilibrium.x
        branch.points.append(BranchPoint(
            hopf.p, hopf.period, x_eq.copy(),
            np.exp(np.sort_complex(hopf.equilibrium.eigenvalues) * hopf.period), 0.0,
            False, 0.0, 0.0, 0.0, 0, 0, 0.0, math.nan, "HB"))

        branch_tolerance = flow.tolerance
        flow.tolerance = min(flow.tolerance, s.start_tolerance or flow.tolerance)
        try:
            sols, last_phase = self._starting_cycles(branch, hopf, x_eq)
        finally:
            flow.tolerance = branch_tolerance
        if not sols:
            return
        p1, p2 = sols[0].u[n + 1], sols[1].u[n + 1]
        if abs(p1 - hopf.p) < s.centre_tol and abs(p2 - hopf.p) < s.centre_tol:
            for sol in sols:
                branch.points.append(self._point(sol, np.zeros(n + 2), 0.0))
            branch.status, branch.reason = "centre", (
                f"no branch of isolated cycles: cycles of {s.first_amplitude:g} and "
                f"{s.second_amplitude:g} amplitude units both lie at the Hopf point "
                f"({p1 - hopf.p:+.2e}, {p2 - hopf.p:+.2e}): the amplitude is undetermined "
                "(a linear centre)")
            return
        t, _ = tangent(sols[1].lin, last_phase)
        if t[self.ref] < 0:
            t = -t
        first = self._point(sols[0], t, 0.0)
        branch.points.append(first)
        z = sols[1].u / self.scale
        self.chord = sols[1].lin.jacobian
        current = self._point(sols[1], t, 0.0)
        branch.points.append(current)
        self._follow(branch, z, t, sols[1].lin.rate_end, current)

    def _follow(self, branch: Branch, z, t, rate, current: BranchPoint, origin=None):
        """Predictor and corrector from the cycle `z` (scaled) along the tangent `t`, each
        accepted point appended to the branch, until an end (status and reason set). With
        `origin` (scaled), the branch also ends where it comes back to within a step of
        it: a closed branch (an isola)."""
        s, n = self.s, self.flow.n
        start_points = len(branch.points)
        sx, p_unit = self.scale[:n], self.scale[n + 1]
        ds = s.ds
        while len(branch.points) < s.max_points:
            if current.amplitude_y > s.max_amplitude:
                branch.status, branch.reason = "done", f"amplitude of y over {s.max_amplitude:g} m"
                return
            phase = Phase.at(z[:n] * sx, rate, sx)
            # Stop at the parameter's range: the last step ends on its boundary.
            p_pred = (z[n + 1] + ds * t[n + 1]) * p_unit
            at_end = None
            for bound in (self.p_min, self.p_max):
                if (p_pred - bound) * (z[n + 1] * p_unit - bound) < 0 and abs(t[n + 1]) > 1e-12:
                    ds = (bound / p_unit - z[n + 1]) / t[n + 1]
                    at_end = bound
            try:
                sol, t_new = self._solve_arclength(z, t, ds, phase, at=at_end)
            except NewtonFailed as failed:
                ds *= s.shrink
                if ds < s.ds_min:
                    branch.status, branch.reason = "stopped", f"step below {s.ds_min:g}: {failed}"
                    return
                continue
            angle = math.acos(min(1.0, max(-1.0, float(t_new @ t))))
            if angle > s.max_angle and ds > s.ds_min and at_end is None:
                ds = max(ds * s.shrink, s.ds_min)
                continue
            point = self._point(sol, t_new, ds)
            self._events(branch, current, point, z, t, phase, ds)
            branch.points.append(point)
            z, t, rate, current = sol.u / self.scale, t_new, sol.lin.rate_end, point
            self.chord = sol.lin.jacobian
            if at_end is not None:
                branch.status, branch.reason = "done", f"{branch.parameter} = {at_end:g}, the end of its range"
                return
            reason = self.enough(branch) if self.enough else ""
            if reason:
                branch.status, branch.reason = "done", reason
                return
            if (origin is not None and len(branch.points) - start_points > 4
                    and np.linalg.norm(z - origin) < max(ds, s.ds_min)):
                branch.status, branch.reason = "closed", "the branch closes on itself (an isola)"
                return
            if (len(branch.points) - start_points > 4
                    and point.amplitude_y < s.first_amplitude * s.amplitude_unit):
                # Through zero amplitude the same cycles come back half a period on.
                branch.status, branch.reason = "done", (
                    f"back at the equilibrium at {branch.parameter} = {point.p:.6g}: the branch "
                    "ends at a Hopf point")
                return
            if sol.iterations <= s.fast and not sol.refreshes:
                ds = min(ds * s.grow, s.ds_max)
            elif sol.iterations >= s.slow:
                ds = max(ds * s.shrink, s.ds_min)
        branch.status, branch.reason = "stopped", f"{s.max_points} points"

    # -- a branch through a given cycle ---------------------------------------------------
    def run_from_cycle(self, x0, T: float, p: float, shape=None) -> Branch:
        """The branch through the cycle near (x0, T) at parameter p (one a simulation
        settled on: `from_run.settled_cycle`), followed from it both ways: the part that
        sets out towards lower p, reversed, then the part towards higher p, as one branch
        in arclength order. `shape`: each state's scale relative to the reference state's
        (default: |x0| relative to the reference's, floored at 1e-3). No Hopf point
        (`hopf` is None); the reason names both parts' ends."""
        return self._counted(lambda branch: self._run_from_cycle(
            branch, np.asarray(x0, dtype=float), float(T), float(p), shape))

    def _run_from_cycle(self, branch, x0, T, p, shape):
        flow, s, n = self.flow, self.s, self.flow.n
        if shape is None:
            shape = np.abs(x0) / max(abs(x0[self.ref]), 1e-300)
        shape = np.maximum(np.asarray(shape, dtype=float), 1e-3)
        p_unit = s.parameter_unit or 0.01 * max(abs(p), 1e-12)
        self.scale = np.concatenate([shape * s.amplitude_unit, [T, p_unit]])
        sx = self.scale[:n]
        phase = Phase.at(x0, flow.rate(x0, p), sx)
        try:
            sol = newton(flow, np.concatenate([x0, [T, p]]), self.scale, phase,
                         at_parameter(n, p / p_unit), tol=s.newton_tol, max_iter=20)
        except NewtonFailed as failed:
            branch.status, branch.reason = "stopped", f"no cycle near the one given: {failed}"
            return
        t, _ = tangent(sol.lin, phase)
        origin = sol.u / self.scale
        parts = []
        for direction in (-1.0, 1.0):
            part = Branch(branch.parameter, branch.states, None)
            tt = t * direction * (1.0 if t[n + 1] >= 0 else -1.0)
            self.chord = sol.lin.jacobian
            here = self._point(sol, tt, 0.0)
            part.points.append(here)
            self._follow(part, origin, tt, sol.lin.rate_end, here, origin)
            parts.append(part)
            if part.status == "closed":  # all of it, one way round
                branch.points, branch.status, branch.reason = part.points, "closed", part.reason
                return
        down, up = parts
        for q in down.points:  # in the branch's order, the arclength runs the other way
            q.tangent_p = -q.tangent_p
        branch.points = down.points[::-1] + up.points[1:]
        branch.status = "done" if "done" == down.status == up.status else "stopped"
        branch.reason = f"down: {down.reason}; up: {up.reason}"

    def _starting_cycles(self, branch: Branch, hopf: HopfPoint, x_eq):
        """Two small cycles at fixed amplitude of the reference state, from the critical
        eigenvector; ([], None) with the branch stopped if Newton fails."""
        flow, s, n = self.flow, self.s, self.flow.n
        sx = self.scale[:n]
        sols, phase = [], None
        guess = np.concatenate([x_eq + s.first_amplitude * s.amplitude_unit
                                * hopf.eigenvector.real, [hopf.period, hopf.p]])
        e_ref = np.zeros(n + 2)
        e_ref[self.ref] = 1.0
        for eps in (s.first_amplitude, s.second_amplitude):
            if sols:
                prev = sols[-1].u
                guess = prev.copy()
                guess[:n] = x_eq + (prev[:n] - x_eq) * (eps / s.first_amplitude)
            target = (x_eq[self.ref] + eps * s.amplitude_unit) / sx[self.ref]
            phase = Phase.at(guess[:n], flow.rate(guess[:n], guess[n + 1]), sx)
            try:
                sols.append(newton(flow, guess, self.scale, phase,
                                   lambda zz, target=target: (float(zz[self.ref] - target), e_ref),
                                   tol=s.start_newton_tol or s.newton_tol, max_iter=12))
            except NewtonFailed as failed:
                branch.status, branch.reason = "stopped", f"no small cycle near the Hopf point: {failed}"
                return [], None
        return sols, phase

    # -- special points -------------------------------------------------------------------
    @staticmethod
    def _counts(mu):
        real = np.abs(mu.imag) < 1e-7
        return (int(np.sum(real & (mu.real > 1))), int(np.sum(real & (mu.real < -1))),
                int(np.sum(~real & (np.abs(mu) > 1))))

    def _events(self, branch, a: BranchPoint, b: BranchPoint, z, t, phase, ds):
        n = self.flow.n
        fold = a.tangent_p * b.tangent_p < 0
        above_a, below_a, complex_a = self._counts(a.multipliers)
        above_b, below_b, complex_b = self._counts(b.multipliers)
        tests = []
        if fold:
            tests.append(("LP", lambda sol, tt: tt[n + 1], a.tangent_p, b.tangent_p))
        elif above_a != above_b:
            branch.points.append(_copy(b, "BP"))
        if below_a != below_b:
            tests.append(("PD", lambda sol, tt: _nearest(floquet(sol.lin, self.scale[:n])[0], -1.0),
                          _nearest(a.multipliers, -1.0), _nearest(b.multipliers, -1.0)))
        if complex_a != complex_b:
            tests.append(("NS", lambda sol, tt: _unit_circle(floquet(sol.lin, self.scale[:n])[0]),
                          _unit_circle(a.multipliers), _unit_circle(b.multipliers)))
        for key, limit in self.limits.items():
            if (getattr(a, key) - limit) * (getattr(b, key) - limit) < 0:
                tests.append((f"limit {key}", lambda sol, tt, key=key, limit=limit:
                              self.measures.measure(self.flow, sol.u[:n], sol.u[n], sol.u[n + 1])[key] - limit,
                              getattr(a, key) - limit, getattr(b, key) - limit))
        for mark in self.marks:
            if (a.p - mark) * (b.p - mark) < 0:
                tests.append((f"at {mark:.17g}", lambda sol, tt, mark=mark: float(sol.u[n + 1]) - mark,
                              a.p - mark, b.p - mark))
        found = []
        for kind, test, g_a, g_b in tests:
            if not (np.isfinite(g_a) and np.isfinite(g_b)) or g_a * g_b > 0:
                continue
            located = self._locate(z, t, phase, ds, test, g_a, g_b, kind)
            if located is not None:
                found.append(located)
        branch.points.extend(sorted(found, key=lambda p: p.ds))

    def _locate(self, z, t, phase, ds, test, g_lo, g_hi, kind):
        """Regula falsi (Illinois) on test(solution at arclength sigma) over (0, ds)."""

        exact = kind in ("LP", "PD", "NS")  # their tests read the tangent or multipliers

        def test_at(sigma):
            sol, t_new = self._solve_arclength(z, t, sigma, phase, exact)
            return test(sol, t_new), (sol, t_new, sigma)

        try:
            sol, t_new, sigma = illinois(
                test_at, (0.0, ds), (g_lo, g_hi), steps=30,
                done=lambda lo, hi, g, _: hi - lo < self.s.locate_tol or g == 0)
        except NewtonFailed:
            return None
        if t_new is None:
            sol.lin = linearise(self.flow, sol.u, self.scale)
            t_new = tangent(sol.lin, phase, t)[0]
        return self._point(sol, t_new, sigma, kind)


def illinois(g_at, bracket, g_ends, steps, done):
    """Regula falsi with the Illinois modification on `bracket` = (lo, hi), where the values
    `g_ends` of g differ in sign: `g_at(w)` gives (g(w), what it solved at w), or None where it
    cannot solve (the search ends there); `done(lo, hi, g, solved)` ends it sooner. Returns
    the last solved (None if none); an exception of `g_at` propagates. Halving the value of
    the end that stays put twice keeps the bracket shrinking from both sides."""
    (lo, hi), (g_lo, g_hi) = bracket, g_ends
    side, solved = 0, None
    for _ in range(steps):
        w = hi - g_hi * (hi - lo) / (g_hi - g_lo) if g_hi != g_lo else 0.5 * (lo + hi)
        if not lo < w < hi:
            w = 0.5 * (lo + hi)
        step = g_at(w)
        if step is None:
            break
        g, solved = step
        if g * g_hi > 0:
            hi, g_hi = w, g
            if side == -1:
                g_lo *= 0.5
            side = -1
        else:
            lo, g_lo = w, g
            if side == 1:
                g_hi *= 0.5
            side = 1
        if done(lo, hi, g, solved):
            break
    return solved


def _copy(point: BranchPoint, kind: str) -> BranchPoint:
    from dataclasses import replace

    return replace(point, kind=kind)


def _nearest(mu, target) -> float:
    real = mu[np.abs(mu.imag) < 1e-7].real
    if not len(real):
        return math.nan
    return float(real[np.argmin(np.abs(real - target))] - target)


def _unit_circle(mu) -> float:
    pairs = mu[mu.imag > 1e-7]
    if not len(pairs):
        return math.nan
    k = int(np.argmin(np.abs(np.abs(pairs) - 1)))
    return float(np.abs(pairs[k]) - 1)


def continue_branch(flow: FlowMap, settings: ContinuationSettings = ContinuationSettings(),
                    limits: dict[str, float] | None = None, marks=(), enough=None) -> Branch:
    """The branch of cycles of `flow` from its Hopf point (see the module); every cycle at a
    parameter value of `marks` located on it (`Branch.at`); ended early where
    `enough(branch)` gives a reason."""
    return Continuation(flow, settings, limits, marks=marks, enough=enough).run()
