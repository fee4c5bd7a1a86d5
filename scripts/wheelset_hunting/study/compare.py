"""Two runs of the study compared table by table: the critical speeds to an absolute
tolerance [m/s], the amplitudes (and the largest track forces) to a relative one. The study's
stated tolerances are 0.01 m/s and 1e-4; `study_benchmark.py --baseline DIR` checks a run
against the CSVs of an earlier one with them."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

SPEED_TOL = 0.01
"""m/s"""
AMPLITUDE_TOL = 1e-4
"""relative"""

TABLES = {
    # file: (key columns, speed columns, amplitude columns)
    "critical_speed.csv": (["law", "chi"], ["v_linear", "v_formula8", "v_formula8_approx", "v_sim",
                                             "v_amplitude_limit", "v_force_limit"], []),
    "margins_300kmh.csv": (["law", "chi"], ["v_amplitude_limit", "v_force_limit"],
                           ["amplitude_y_300_mm", "max_Y_300_kN"]),
    "energy_per_cycle.csv": (["law", "chi"], ["v"], ["amplitude_y_mm", "max_Y_kN"]),
    "bifurcation.csv": (["law", "chi", "direction", "v"], [],
                        ["amplitude_y", "amplitude_psi", "max_Y"]),
    "map.csv": (["law", "chi"], ["v_linear", "v_sim", "v_amplitude_limit", "v_force_limit"],
                ["amplitude_y_300_mm", "max_Y_300_kN"]),
}


@dataclass
class Deviation:
    table: str
    column: str
    kind: str
    """'speed' (absolute, m/s) or 'amplitude' (relative)."""
    worst: float
    where: str
    tolerance: float

    @property
    def ok(self) -> bool:
        return self.worst <= self.tolerance

    def __str__(self):
        unit = " m/s" if self.kind == "speed" else " (relative)"
        flag = "ok" if self.ok else "OVER"
        return (f"{self.table:22s} {self.column:20s} worst {self.worst:.3g}{unit} at {self.where}"
                f" [{flag}, tolerance {self.tolerance:g}]")


def _deviation(new, old, relative):
    """Elementwise deviation; 0 where both are equal (also both inf or both nan), inf where
    only one is finite."""
    new, old = np.asarray(new, dtype=float), np.asarray(old, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        d = np.abs(new - old)
        if relative:
            d = np.where(old != 0, d / np.abs(old), np.where(new == 0, 0.0, np.inf))
    same = (new == old) | (np.isnan(new) & np.isnan(old))
    return np.where(same, 0.0, np.where(np.isnan(d), np.inf, d))


def compare_tables(new: pd.DataFrame, old: pd.DataFrame, name: str, keys, speeds, amplitudes,
                   speed_tol=SPEED_TOL, amplitude_tol=AMPLITUDE_TOL) -> list[Deviation]:
    """The worst deviation of each column, rows matched by `keys` (a row missing from
    either side counts as an infinite deviation)."""
    merged = new.merge(old, on=keys, how="outer", suffixes=("", "_old"), indicator=True)
    missing = merged["_merge"] != "both"
    out = []
    for columns, kind, tol in ((speeds, "speed", speed_tol), (amplitudes, "amplitude", amplitude_tol)):
        for c in columns:
            if c not in new or c not in old:
                continue
            d = _deviation(merged[c], merged[f"{c}_old"], kind == "amplitude")
            d = np.where(missing, np.inf, d)
            i = int(np.argmax(d)) if len(d) else 0
            where = ", ".join(f"{k}={merged[k].iloc[i]}" for k in keys) if len(d) else "-"
            out.append(Deviation(name, c, kind, float(d[i]) if len(d) else 0.0, where, tol))
    return out


def compare_dirs(new_dir, old_dir, **tolerances) -> list[Deviation]:
    """Every table of `TABLES` present in both folders."""
    found = []
    for name, (keys, speeds, amplitudes) in TABLES.items():
        a, b = Path(new_dir) / name, Path(old_dir) / name
        if a.exists() and b.exists():
            found += compare_tables(pd.read_csv(a), pd.read_csv(b), name, keys, speeds,
                                    amplitudes, **tolerances)
    return found


def map_table(specs_laws, results) -> pd.DataFrame:
    """The benchmark's 60-point map as a table: per law and chi, the critical speeds and the
    steady motion at 300 km/h."""
    rows = []
    for (law, chi), r in zip(specs_laws, results):
        rows.append({"law": law, "chi": float(chi), "v_linear": r["v_linear"], "v_sim": r["v_sim"],
                     "v_amplitude_limit": r["v_amplitude_limit"],
                     "v_force_limit": r["v_force_limit"],
                     "amplitude_y_300_mm": r["at_300"]["amplitude_y"] * 1e3,
                     "max_Y_300_kN": r["at_300"]["max_Y"] / 1e3})
    return pd.DataFrame(rows)
