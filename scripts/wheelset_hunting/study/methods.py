"""The study's two methods side by side (issue 27): the critical speeds of
`critical_speed.csv` and the motion at 300 km/h of `margins_300kmh.csv` by continuation
against simulation, each row to the study's tolerances (0.01 m/s, 1e-4 relative;
`study.compare`), and, where they differ, which is right: a long settling run (60 s, the
study's `t_max`) at that speed started on the continued cycle, sampled 512 times a period at
the shooting tolerance, its last two seconds' peaks (Hermite, with the rates) held against
both methods.

    .venv/bin/python -m wheelset_hunting.study.methods out/simulation out/continuation
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import pandas as pd

from wheelset_hunting.laws import V_300, law_values
from wheelset_hunting.study.compare import AMPLITUDE_TOL, SPEED_TOL
from wheelset_hunting.study.settings import Settings

SPEEDS = ["v_linear", "v_sim", "v_amplitude_limit", "v_force_limit"]
MOTION = {"amplitude_y_300_mm": ("amplitude_y", 1e3), "max_Y_300_kN": ("max_Y", 1e-3)}
LIMIT_OF = {"v_amplitude_limit": "amplitude_y", "v_force_limit": "max_Y"}


def deviations(sim: pd.DataFrame, cont: pd.DataFrame) -> pd.DataFrame:
    """One row per law, chi and column: both values, the deviation (absolute for speeds,
    relative for the motion at 300 km/h) and whether it is within the tolerance."""
    rows = []
    merged = sim.merge(cont, on=["law", "chi"], suffixes=("_sim", "_cont"))
    for r in merged.to_dict("records"):
        for c in SPEEDS + list(MOTION):
            a, b = float(r[f"{c}_sim"]), float(r[f"{c}_cont"])
            if c in MOTION:
                d = 0.0 if a == b else abs(b - a) / abs(a) if a else math.inf
                tol = AMPLITUDE_TOL
            else:
                d = 0.0 if a == b or (math.isnan(a) and math.isnan(b)) else abs(b - a)
                tol = SPEED_TOL
            rows.append({"law": r["law"], "chi": r["chi"], "column": c, "simulation": a,
                         "continuation": b, "deviation": d if math.isfinite(d) or d == math.inf
                         else math.inf, "ok": d <= tol})
    return pd.DataFrame(rows)


def long_run(model, values: dict, v: float, s: Settings = Settings(), t_end: float = None,
             per_period: int = 512) -> dict:
    """The continued stable cycle at `v`, and a run of `t_end` (the study's t_max) from its
    phase point: the cycle's amplitude of y and largest |Y|, and the run's over its first and
    last two seconds."""
    from wheelset_hunting.continuation import SHOOTING_TOLERANCE
    from wheelset_hunting.fmu import Segment
    from wheelset_hunting.signals import peaks_hermite
    from wheelset_hunting.study.branches import continued

    branch = continued(model, values, s, marks=(v,))
    stable = [p for p in branch.at(v) if p.stable]
    if not stable:
        return {"cycle": None}
    cycle = max(stable, key=lambda p: p.amplitude_y)
    start = dict(zip(branch.states, map(float, cycle.x0)))
    start = {f"{k}0": x for k, x in start.items()}
    h = cycle.T / per_period
    t_end = t_end or s.t_max
    run = model.run({**values, **start, "v": v}, [Segment(round(t_end / h) * h, h)],
                    ["y", "yd", "Y", "Y_rate"], tolerance=SHOOTING_TOLERANCE)
    t = run["time"]
    out = {"cycle": {"amplitude_y": cycle.amplitude_y, "max_Y": cycle.max_Y}, "t_end": t[-1]}
    for name, window in (("first", t <= 2.0), ("last", t >= t[-1] - 2.0)):
        _, ay = peaks_hermite(t[window], run["y"][window], run["yd"][window])
        _, aY = peaks_hermite(t[window], run["Y"][window], run["Y_rate"][window])
        out[name] = {"amplitude_y": float(np.max(ay)), "max_Y": float(np.max(aY))}
    return out


def arbitrate(model, row, s: Settings = Settings(), t_end: float | None = None) -> str:
    """Which method a deviating row's long run (`t_end`, default the study's t_max) at that
    speed bears out, in one line ending in the method's name."""
    values = law_values(row["law"], row["chi"])
    c = row["column"]
    if c in MOTION:
        key, unit = MOTION[c]
        found = long_run(model, values, V_300, s, t_end)
        if found["cycle"] is None:
            return "no stable cycle on the branch at 300 km/h"
        last = found["last"][key] * unit
        err_c = abs(row["continuation"] - last) / last
        err_s = abs(row["simulation"] - last) / last
        return (f"{found['t_end']:.0f} s from the continued cycle at 300 km/h: {key} {last:.6g} at the end; "
                f"continuation off by {err_c:.1e}, simulation by {err_s:.1e} -> "
                + ("continuation" if err_c < err_s else "simulation"))
    if c in LIMIT_OF:
        key = LIMIT_OF[c]
        limit = s.amplitude_limit if key == "amplitude_y" else s.force_limit
        v_c, v_s = row["continuation"], row["simulation"]
        v = 0.5 * (v_c + v_s)
        found = long_run(model, values, v, s, t_end)
        if found["cycle"] is None:
            return f"no stable cycle on the branch at {v:.4f} m/s"
        last = found["last"][key]
        over = last > limit
        # The continuation puts v over the limit iff v > v_c; the simulation iff v > v_s.
        right = "continuation" if over == (v > v_c) else "simulation"
        return (f"{found['t_end']:.0f} s from the continued cycle at {v:.4f} m/s (between the two): {key} "
                f"{found['first'][key]:.6g} in the first 2 s, {last:.6g} in the last "
                f"(continued cycle {found['cycle'][key]:.6g}), limit {limit:g}: "
                f"{'over' if over else 'under'} -> {right}")
    return "no arbiter for this column"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("simulation", type=Path, help="a study's folder by --method simulation")
    parser.add_argument("continuation", type=Path, help="the same study by continuation")
    parser.add_argument("--no-arbiter", action="store_true", help="only the comparison")
    args = parser.parse_args(argv)
    tables = {}
    for name, folder in (("sim", args.simulation), ("cont", args.continuation)):
        crit = pd.read_csv(folder / "critical_speed.csv")
        margins = pd.read_csv(folder / "margins_300kmh.csv")[["law", "chi", *MOTION]]
        tables[name] = crit.merge(margins, on=["law", "chi"])
    d = deviations(tables["sim"], tables["cont"])
    rows = len(tables["sim"])
    print(f"{rows} rows (law x chi), {len(d)} values; tolerances {SPEED_TOL:g} m/s, "
          f"{AMPLITUDE_TOL:g} relative")
    for c, group in d.groupby("column", sort=False):
        worst = group.loc[group.deviation.idxmax()]
        print(f"  {c:20s} within tolerance {int(group.ok.sum()):2d}/{len(group)}, worst "
              f"{worst.deviation:.3g} ({worst.law}, chi {worst.chi:g})")
    bad = d[~d.ok]
    if not len(bad):
        return d
    print(f"\n{len(bad)} values over the tolerance:")
    model = None
    if not args.no_arbiter:
        from wheelset_hunting.fmu import model_from_path
        from wheelset_hunting.paths import WHEELSET_FMU

        model = model_from_path(WHEELSET_FMU)
    for row in bad.to_dict("records"):
        line = (f"  {row['law']:13s} chi {row['chi']:5g} {row['column']:20s} simulation "
                f"{row['simulation']:.6g}, continuation {row['continuation']:.6g} "
                f"({row['deviation']:.2g})")
        print(line + ("" if model is None else "\n      " + arbitrate(model, row)), flush=True)
    return d


if __name__ == "__main__":
    main()
