"""What a converged cycle is measured by: the largest |y| and |psi| over the wheelsets, the
largest |Y|, from one period sampled in DoSteps of T/N, each extreme refined between two
samples by the cubic Hermite interpolant with the rates (der(y), der(psi), Y_rate)."""

from __future__ import annotations

import math

import numpy as np

MEASURES = ("amplitude_y", "amplitude_psi", "max_Y")


def hermite_peak(h: float, x: np.ndarray, rate: np.ndarray | None) -> float:
    """max |x(t)| from samples h apart and their rates: the samples' and, between two
    samples whose rates differ in sign, the cubic Hermite interpolant's extreme."""
    best = float(np.max(np.abs(x)))
    if rate is None:
        return best
    a, b, da, db = x[:-1], x[1:], h * rate[:-1], h * rate[1:]
    turn = da * db <= 0
    a, b, da, db = a[turn], b[turn], da[turn], db[turn]
    c1, c2, c3 = da, -3 * a - 2 * da + 3 * b - db, 2 * a + da - 2 * b + db
    qa, qb, qc = 3 * c3, 2 * c2, c1
    disc = np.sqrt(np.maximum(qb * qb - 4 * qa * qc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        roots = np.concatenate([(-qb + disc) / (2 * qa), (-qb - disc) / (2 * qa),
                                np.where(qb != 0, -qc / qb, np.nan)])
    coef = [np.tile(c, 3) for c in (a, c1, c2, c3)]
    ok = np.isfinite(roots) & (roots >= 0) & (roots <= 1)
    s = roots[ok]
    if len(s):
        values = coef[0][ok] + s * (coef[1][ok] + s * (coef[2][ok] + s * coef[3][ok]))
        best = max(best, float(np.max(np.abs(values))))
    return best


class CycleMeasures:
    """The variables a cycle of this FMU is measured by: for each wheelset (prefix '' for the
    wheelset FMU, `front.`, `rear.` for the bogie: every prefix with a `Y`), y, psi and Y
    with their rates; an FMU without them is measured by its first state alone."""

    def __init__(self, description, states: list[str], samples: int = 64):
        names = {v.name for v in description.modelVariables}
        prefixes = sorted({n[:-1] for n in names if n == "Y" or n.endswith(".Y")})
        self.samples = samples
        self.columns: dict[str, list[tuple[str, str | None]]] = {k: [] for k in MEASURES}
        for p in prefixes:
            for key, name, rate in (("amplitude_y", p + "y", f"der({p}y)"),
                                    ("amplitude_psi", p + "psi", f"der({p}psi)"),
                                    ("max_Y", p + "Y", p + "Y_rate")):
                if name in names:
                    self.columns[key].append((name, rate if rate in names else None))
        if not self.columns["amplitude_y"]:
            self.columns["amplitude_y"] = [(states[0], f"der({states[0]})")]
        self.names = sorted({n for cols in self.columns.values() for pair in cols
                             for n in pair if n is not None})

    def measure(self, flow, x0, T, p) -> dict[str, float]:
        rows = flow.sample(x0, T, p, self.names, self.samples)
        at = {n: rows[:, i] for i, n in enumerate(self.names)}
        h = T / self.samples
        out = {}
        for key, cols in self.columns.items():
            out[key] = (max(hermite_peak(h, at[n], at[r] if r else None) for n, r in cols)
                        if cols else math.nan)
        return out
