"""The linearised model in Python, an independent reference: eigenvalues of eq. (3) about
the centred position, the hunting mode and the linear critical speed."""

from __future__ import annotations

import math

import numpy as np

SCAN_MAX_SPEED = 2000.0
"""The highest speed at which the critical speed is looked for [m/s], the FMU's own
(v_crit_linear is inf if none up to it: SCAN_MAX_SPEED in src/model/linear.rs)."""


def linear_eigenvalues(params: dict, v: float) -> np.ndarray:
    """Eigenvalues of eq. (3) linearised about the centred position, written here from the
    paper's equations (independent of the FMU's Rust code). Dampers enter with their slope at
    rest: c, plus a when alpha = 0 and beta = 1."""
    p = params
    two_chi_q = 2.0 * p["chi"] * p["Q"]
    m, inertia, b, e = p["m0"], p["I0z"], p["b"], p["e"]

    def slope(side):
        c, a = p[f"damper_{side}.c"], p[f"damper_{side}.a"]
        return c + a if (p[f"damper_{side}.alpha"] == 0 and p[f"damper_{side}.beta"] == 1) else c

    cy, cx = slope("y"), slope("x")
    a = np.array([
        [0.0, 1.0, 0.0, 0.0],
        [-2 * p["ky"] / m, -(two_chi_q / v + 2 * cy) / m, two_chi_q / m, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-two_chi_q * e * p["lambda"] / (p["r"] * inertia), 0.0, -2 * b * b * p["kx"] / inertia,
         -(two_chi_q * e * e / v + 2 * b * b * cx) / inertia],
    ])
    return np.linalg.eigvals(a)


def hunting_mode(params: dict, v: float):
    """The least-damped eigenvalue: (growth rate [1/s], frequency [Hz])."""
    lam = linear_eigenvalues(params, v)
    k = int(np.argmax(lam.real))
    return float(lam[k].real), float(abs(lam[k].imag) / (2 * np.pi))


def python_critical_speed(params: dict, lo=1.0, hi=SCAN_MAX_SPEED) -> float:
    """The linear critical speed from the Python eigenvalues (bisection on the sign of the
    largest real part); inf if stable up to `hi`."""
    if hunting_mode(params, hi)[0] < 0:
        return math.inf
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if hunting_mode(params, mid)[0] > 0:
            hi = mid
        else:
            lo = mid
        if hi - lo < 1e-12 * hi:
            break
    return 0.5 * (lo + hi)
