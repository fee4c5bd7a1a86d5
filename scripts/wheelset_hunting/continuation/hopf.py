"""The equilibrium and its Hopf point, from the FMU's analytical Jacobian.

The Jacobian J = df/dx of the `der(...)` variables by the states comes from the FMU's
directional derivatives (in Co-Simulation too: both editions declare them), one column per
state. The Hopf point is where the critical complex pair of eigenvalues crosses the
imaginary axis: scanned on a grid of the parameter, then Brent's method (secant steps
safeguarded by bisection) on the largest real part of the complex eigenvalues."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from wheelset_hunting.continuation.flow import FlowMap


@dataclass
class Equilibrium:
    x: np.ndarray
    p: float
    eigenvalues: np.ndarray
    eigenvectors: np.ndarray


def equilibrium(flow: FlowMap, p: float, guess=None, tol: float = 1e-14,
                max_iter: int = 20) -> Equilibrium:
    """The equilibrium near `guess` (default x = 0, the centred wheelset, where f vanishes
    by symmetry: Newton then stops at once) and the eigenvalues of J there."""
    x = np.zeros(flow.n) if guess is None else np.array(guess, dtype=float)
    for _ in range(max_iter):
        f = flow.rate(x, p)
        if np.max(np.abs(f)) <= tol:
            break
        x = x - np.linalg.solve(flow.field_jacobian(x, p), f)
    jac = flow.field_jacobian(x, p)
    values, vectors = np.linalg.eig(jac)
    return Equilibrium(x, float(p), values, vectors)


def critical_growth(flow: FlowMap, p: float) -> float:
    """The largest real part of the complex eigenvalues at the equilibrium (-inf if none)."""
    lam = equilibrium(flow, p).eigenvalues
    complex_ = lam[np.abs(lam.imag) > 1e-9 * np.maximum(np.abs(lam), 1.0)]
    return float(complex_.real.max()) if len(complex_) else -math.inf


@dataclass
class HopfPoint:
    p: float
    omega: float
    """The critical pair is +/- i omega [rad/s]."""
    eigenvector: np.ndarray
    """The critical eigenvector q (for +i omega), scaled so that its `reference` component
    is 1: the small cycle is x* + eps Re(q e^{i omega t})."""
    equilibrium: Equilibrium
    reference: int
    crossing_rate: float
    """d Re(lambda) / dp at the Hopf point (> 0: the equilibrium is unstable above it)."""

    @property
    def period(self) -> float:
        return 2 * math.pi / self.omega


def hopf_point(flow: FlowMap, low: float, high: float, points: int = 60,
               reference: int = 0, xtol: float = 1e-12) -> HopfPoint | None:
    """The lowest Hopf point of the equilibrium between `low` and `high` (None if the
    critical pair does not cross there): the first sign change of `critical_growth` on a
    grid of `points` (geometric if both ends are positive), refined by Brent's method to
    `xtol` relative."""
    grid = (np.geomspace(low, high, points) if low > 0 else np.linspace(low, high, points))
    previous = None
    for p in grid:
        g = critical_growth(flow, p)
        if previous is not None and previous[1] < 0 <= g:
            p_h = brentq(lambda q: critical_growth(flow, q), previous[0], p,
                         xtol=xtol * abs(p), rtol=4 * np.finfo(float).eps, maxiter=200)
            return _hopf_at(flow, p_h, reference)
        previous = (p, g)
    return None


def _hopf_at(flow: FlowMap, p_h: float, reference: int) -> HopfPoint:
    eq = equilibrium(flow, p_h)
    k = int(np.argmax(np.where(eq.eigenvalues.imag > 0, eq.eigenvalues.real, -np.inf)))
    lam, q = eq.eigenvalues[k], eq.eigenvectors[:, k]
    q = q / q[reference]
    h = 1e-6 * max(abs(p_h), 1.0)
    rate = (critical_growth(flow, p_h + h) - critical_growth(flow, p_h - h)) / (2 * h)
    return HopfPoint(float(p_h), float(lam.imag), q, eq, reference, float(rate))
