"""Periodic orbits by single shooting on the flow map: Newton's method on
(phi_T(x0) - x0, phase condition, one more equation), unknowns (x0, T, p).

The monodromy matrix M = d phi_T / d x0 comes from central differences of the flow map: an
FMI 2.0 Co-Simulation FMU offers directional derivatives of its outputs and derivatives at
one instant, but none of a DoStep (there are no variational equations through FMI), so the
only derivative of the flow is a difference of flows. Central differences: their error is
O(h^2) where the flow is smooth and O(h) only where a perturbed orbit crosses a switching
surface of the damper law (the Jacobian jumps, the flow stays C^1 there), against O(h) for
one-sided differences everywhere, for n more flows; with the integrator at 1e-10 the
perturbation h = 1e-4 of the state's scale balances truncation (~1e-8) and the integration
noise divided by h (~1e-6 of an entry). d phi / dT = f(phi_T(x0)), read from the FMU's
der(...) variables; d phi / dp by central differences too.

All linear algebra runs in scaled unknowns z = u / scale (the states by the amplitude unit
times the critical eigenvector's shape, T by the Hopf period, p by its unit), so that Newton's
norms, the arclength and the tangent weigh the states, the period and the parameter alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import null_space

from wheelset_hunting.continuation.flow import FlowMap
from wheelset_hunting.errors import FmuRefused


@dataclass
class Linearisation:
    """The periodicity residual and its Jacobian at u = (x0, T, p), in scaled units."""

    residual: np.ndarray
    """(phi_T(x0) - x0) / scale_x"""
    jacobian: np.ndarray
    """d residual / dz, n x (n + 2)"""
    rate_end: np.ndarray
    """f(phi_T(x0)), physical"""


def linearise(flow: FlowMap, u: np.ndarray, scale: np.ndarray, delta: float = 1e-4) -> Linearisation:
    n = flow.n
    x0, T, p = u[:n], u[n], u[n + 1]
    sx = scale[:n]
    end, rate_end = flow.end_and_rate(x0, T, p)
    jac = np.empty((n, n + 2))
    for j in range(n):
        e = np.zeros(n)
        e[j] = delta * sx[j]
        jac[:, j] = (flow(x0 + e, T, p) - flow(x0 - e, T, p)) / (2 * delta) / sx
        jac[j, j] -= 1.0
    jac[:, n] = rate_end * scale[n] / sx
    hp = delta * scale[n + 1]
    lo, hi = flow.parameter_range
    up, down = min(p + hp, hi), max(p - hp, lo)
    jac[:, n + 1] = ((flow(x0, T, up) - flow(x0, T, down)) / ((up - down) / scale[n + 1])) / sx
    return Linearisation((end - x0) / sx, jac, rate_end)


@dataclass
class Phase:
    """The phase condition: x0 on the hyperplane through x_ref normal to f(x_ref) (in
    scaled states), the Poincare section of the previous orbit."""

    x_ref: np.ndarray
    normal: np.ndarray
    """f(x_ref) / scale_x, unit length"""

    @classmethod
    def at(cls, x_ref, rate, scale_x):
        normal = rate / scale_x
        return cls(np.array(x_ref, dtype=float), normal / np.linalg.norm(normal))

    def value(self, x0, scale_x) -> float:
        return float(self.normal @ ((x0 - self.x_ref) / scale_x))


@dataclass
class Solution:
    u: np.ndarray
    lin: Linearisation | None
    """At the solution (None if not asked for: `newton(..., exact=False)`)."""
    iterations: int
    evaluations: int
    refreshes: int = 0
    """Jacobians by finite differences taken during the iterations."""


class NewtonFailed(Exception):
    pass


def residual_at(flow: FlowMap, u: np.ndarray, scale: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(phi_T(x0) - x0) / scale_x and the column d residual / dT (f at the end), one flow."""
    n = flow.n
    end, rate_end = flow.end_and_rate(u[:n], u[n], u[n + 1])
    return (end - u[:n]) / scale[:n], rate_end * scale[n] / scale[:n]


def newton(flow: FlowMap, u: np.ndarray, scale: np.ndarray, phase: Phase, extra,
           tol: float = 1e-9, max_iter: int = 8, max_step: float = 5.0,
           chord: np.ndarray | None = None, exact: bool = True) -> Solution:
    """Newton's method on (residual, phase, extra(z) -> (value, gradient in z)). Converged
    once the scaled update is below `tol`; fails (NewtonFailed) after `max_iter`, on an
    update over `max_step` (scaled), on growing updates, or if the FMU refuses a step (an
    orbit that ran away).

    `chord`: the residual's Jacobian (n x (n + 2), scaled) at a nearby solution, the
    previous point of a branch. The iterations then cost one flow map each instead of the
    2n + 3 of a Jacobian by differences: the matrix is corrected after each step by
    Broyden's rank-one update (superlinear convergence), its period column is the exact
    f(phi_T) of each flow; should an update not shrink the error (a kink passed between
    the two points, a sharp turn), the Jacobian is taken afresh by differences there and
    Newton goes on as without `chord`. With `exact` the solution is linearised once more
    (tangent and multipliers at the solution itself, and the next point's chord)."""
    n = flow.n
    z = u / scale
    start = flow.evaluations
    jac_flow = None if chord is None else np.array(chord, dtype=float)
    fresh = chord is None
    refreshes = 0
    limit = max_iter if chord is None else max_iter + 6
    last, previous = np.inf, None  # (residual, step) of the previous iteration
    row_phase = np.concatenate([phase.normal, [0.0, 0.0]])
    it = 0
    while it < limit:
        it += 1
        try:
            if jac_flow is None:
                lin = linearise(flow, z * scale, scale)
                res, jac_flow, fresh = lin.residual, lin.jacobian.copy(), True
                refreshes += 1
            else:
                res, column_T = residual_at(flow, z * scale, scale)
                if previous is not None:
                    r_old, dz_old = previous
                    jac_flow += np.outer(res - r_old - jac_flow @ dz_old, dz_old) / (dz_old @ dz_old)
                jac_flow[:, n] = column_T
        except FmuRefused as refused:
            raise NewtonFailed(str(refused)) from None
        value, gradient = extra(z)
        r = np.concatenate([res, [phase.value(z[:n] * scale[:n], scale[:n]), value]])
        jac = np.vstack([jac_flow, row_phase, gradient])
        try:
            dz = np.linalg.solve(jac, -r)
        except np.linalg.LinAlgError:
            dz = np.full(n + 2, np.nan)
        size = float(np.max(np.abs(dz)))
        bad = not np.isfinite(size) or size > max_step or (it > 2 and size > 0.5 * last)
        fresh = fresh or refreshes >= 3  # no more refreshes: judged as Newton's own
        if bad and not fresh:
            # The chord misleads: differences here, and Newton's own rate from there on.
            jac_flow, previous, last = None, None, np.inf
            limit = max(limit, it + max_iter)
            continue
        if not np.isfinite(size):
            raise NewtonFailed("singular Jacobian")
        if size > max_step:
            raise NewtonFailed(f"update {size:.3g} too large")
        if it > 2 and size > 0.5 * last:
            raise NewtonFailed(f"slow convergence ({size:.3g} after {last:.3g})")
        z = z + dz
        last, previous = size, (res, dz)
        fresh = False
        if size < tol:
            lin = None
            if exact:
                try:
                    lin = linearise(flow, z * scale, scale)
                except FmuRefused as refused:
                    raise NewtonFailed(str(refused)) from None
            return Solution(z * scale, lin, it, flow.evaluations - start, refreshes)
    raise NewtonFailed(f"no convergence in {limit} iterations (last update {last:.3g})")


def at_parameter(n: int, p_scaled: float):
    """The extra equation of `newton` that holds the parameter (scaled) at `p_scaled`: a
    cycle at a given speed (natural-parameter shooting). Its gradient, the unit vector of the
    parameter, is also the callable's `gradient`."""
    unit = np.zeros(n + 2)
    unit[n + 1] = 1.0

    def extra(z):
        return float(z[n + 1] - p_scaled), unit

    extra.gradient = unit
    return extra


def tangent(lin: Linearisation, phase: Phase, previous=None) -> tuple[np.ndarray, float]:
    """The unit tangent of the branch in scaled unknowns (null vector of the Jacobian of
    residual and phase), oriented like `previous`; and the ratio of the two smallest
    singular values (near 0: the null space is more than one direction, no isolated branch
    or a branch point)."""
    n = lin.jacobian.shape[0]
    k = np.vstack([lin.jacobian, np.concatenate([phase.normal, [0.0, 0.0]])])
    _, sv, vt = np.linalg.svd(k)
    t = vt[-1]
    if previous is not None and t @ previous < 0:
        t = -t
    return t, float(sv[-1] / sv[0])


def floquet(lin: Linearisation, scale_x) -> tuple[np.ndarray, float]:
    """The non-trivial Floquet multipliers (the eigenvalues of the Poincare map on the
    section normal to the flow, in scaled states), sorted by modulus, largest first; and the
    check of the trivial one: |M f - f| / |f|, 0 for an exact orbit and monodromy."""
    n = lin.jacobian.shape[0]
    m = lin.jacobian[:, :n] + np.eye(n)
    f = lin.rate_end / scale_x
    basis = null_space(f[None, :])
    mu = np.linalg.eigvals(basis.T @ m @ basis)
    trivial = float(np.linalg.norm(m @ f - f) / np.linalg.norm(f))
    return mu[np.argsort(-np.abs(mu))], trivial


def monodromy_eigenvalues(lin: Linearisation) -> np.ndarray:
    """All eigenvalues of M (the trivial one among them)."""
    n = lin.jacobian.shape[0]
    return np.linalg.eigvals(lin.jacobian[:, :n] + np.eye(n))
