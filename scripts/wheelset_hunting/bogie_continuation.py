"""The bogie's critical speeds by numerical continuation (`wheelset-hunting bogie`, the default
`--method continuation`; issue 27): the hunting branch of `BogieHunting.fmu` (12 states) and
of the single wheelset `WheelsetHunting.fmu`, followed from the Hopf point, with the
columns of `bogie_critical` (whose docstring defines them for `--method simulation`, the
Rust `bogie-reference` swept and bisected) read off the branch:

- v_linear: the Hopf point (the FMU's Jacobian, directional derivatives).
- linear law: the branch is a linear centre (cycles of every amplitude at v_linear, none
  elsewhere): below v_linear every motion decays, above it grows without bound, so
  v_cycle = v_amplitude_limit = v_force_limit = v_linear; v_sim is not computed.
- otherwise: v_cycle, v_amplitude_limit, v_force_limit: the lowest speed where the stable
  branch crosses 0.1 mm, 5 mm, 35 kN (a fold opening a stable part above the level counts
  at the fold), each solved on the branch (`continuation.on_branch`); hysteresis: a fold
  or a subcritical Hopf point (stable cycles coexist with the stable centre).
- at 300 km/h: the stable cycle on the branch there ("steady"), "equilibrium" below a
  supercritical Hopf point, "unbounded" above it where no stable cycle under the
  simulation's cap (0.1 m) exists.
- where the branch's stable part ends otherwise than at a fold (a torus, NS; a period
  doubling; a branch point) the attractor beyond is not on this branch: a run from the
  paper's 5 mm start just above that end (`branch_from_run`) gives the cycle of another
  branch, which is followed both ways, and the columns are read on both branches. The bogie
  with secondary yaw dampers (`--frame cx2=2e5`) is such a case: a torus at 65.9 m/s (chi =
  100), and the large stable cycles below v_linear on a branch that folds at 53.27 m/s.
  Where no such run settles on one cycle, every column the stable part did not reach is
  left empty (nan, "off the branch" at 300 km/h) and the row says so (`note`), for
  `--method simulation` to answer (chi = 50 with the yaw dampers).

The single wheelset is the wheelset FMU itself (the simulation's is the reference binary
with an immovable frame, which the Rust tests show to be the same model).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from wheelset_hunting import bogie_critical as bc
from wheelset_hunting.laws import LAWS, V_300
from wheelset_hunting.paths import MONOLITHIC_FMU, VEHICLE_FMU, WHEELSET_FMU
from wheelset_hunting.study.branches import NEWTON, SHOOTING_TOLERANCE


def branch_settings(s):
    """Steps for a smooth branch without contact (the bogie's has no flange and no saturation:
    no sharp turns): a larger first step, faster growth, longer steps and a wider angle than
    the package's defaults; the studies' Newton (`NEWTON`) but to 1e-6 of the scales (1e-9 m
    of y), above the integration noise of the large bogie cycles (at 1e-9 Newton stalls
    there) and, measured at chi = 100 and 200, the same speeds to 2e-4 m/s as 1e-7 for 30%
    fewer flow maps; the centre test of the linear law loosened to match (both starting
    cycles within 1e-5 m/s of the Hopf point, at the branch's tolerances; the displacement
    law's lie 1e-3 m/s and more from it); the branch ends at the simulation's cap."""
    from wheelset_hunting.continuation import ContinuationSettings

    return ContinuationSettings(p_max=s.sweep_high, ds=1.0, ds_max=40.0, grow=2.0,
                                max_angle=0.5, centre_tol=1e-5, max_amplitude=s.cap,
                                start_tolerance=None, start_newton_tol=None,
                                **{**NEWTON, "newton_tol": 1e-6})


@dataclass
class Point:
    """A cycle of the branch as `bogie_critical.plot` draws it."""

    v: float
    amplitude_y: float


def case(law: str, chi: float, vehicle: str, frame: dict) -> tuple:
    """(FMU, values by short name) of one row: the bogie, the single wheelset, or the whole
    vehicle (`VehicleHunting.fmu`, its names in `frame` its own: `carbody.cx2`, ...)."""
    values = {"chi": float(chi), **LAWS[law]}
    if vehicle == "bogie":
        return MONOLITHIC_FMU, {**values, **frame}
    if vehicle == "vehicle":
        return VEHICLE_FMU, {**values, **frame}
    return WHEELSET_FMU, values


RESTART_OFFSETS = (0.0, 2.0, 5.0)
"""Speeds above the end of the stable part [m/s] at which a start from the paper's 5 mm is
simulated to find the cycle of another branch (`branch_from_run`), in turn."""


def branch_from_run(flow, s, v_end: float):
    """(Continuation, Branch) through the cycle that a run from the paper's start (front
    wheelset at 5 mm) settles on just above `v_end`, where the branch from the Hopf point
    stopped carrying the attractor; None if no such run settles on one cycle."""
    import numpy as np

    from wheelset_hunting.continuation import Continuation
    from wheelset_hunting.continuation.branch import reference_index
    from wheelset_hunting.continuation.from_run import NotPeriodic, settled_cycle
    from wheelset_hunting.errors import FmuRefused
    from wheelset_hunting.laws import PAPER_Y0

    ref = reference_index(flow.orbit.states)
    start = np.zeros(flow.n)
    start[ref] = PAPER_Y0
    for offset in RESTART_OFFSETS:
        v = v_end + offset
        try:
            found = settled_cycle(flow, start, v, ref)
        except (NotPeriodic, FmuRefused):
            continue
        if not abs(found.x0[ref]) < s.cap:
            continue
        cont = Continuation(flow, branch_settings(s))
        branch = cont.run_from_cycle(found.x0, found.T, v, found.shape)
        if branch.points:
            return cont, branch
    return None


def _loses_stability(end) -> str:
    return f"loses its stability at {end.kind or 'a change of its multipliers'} at {end.p:.2f} m/s"


def critical_speeds(law: str, chi: float, vehicle: str, frame: dict, s) -> bc.CriticalSpeeds:
    from wheelset_hunting.continuation import Continuation, FlowMap
    from wheelset_hunting.continuation.branch import folds_next_to_stable
    from wheelset_hunting.continuation.on_branch import (lowest_stable_level,
                                                         stable_cycles_at, stable_end)

    started = time.perf_counter()
    fmu, values = case(law, chi, vehicle, frame)
    flow = FlowMap(fmu, values, tolerance=SHOOTING_TOLERANCE)
    cont = Continuation(flow, branch_settings(s))
    branch = cont.run()
    hopf = branch.hopf.p if branch.hopf else math.inf
    row = bc.CriticalSpeeds(law, chi, vehicle, hopf, math.nan)
    pairs = [(cont, branch)]
    if branch.status == "centre" or branch.hopf is None:
        row.v_cycle = row.v_amplitude_limit = row.v_force_limit = hopf
        row.hysteresis = False
        row.status_300kmh = "unbounded" if V_300 > hopf else "equilibrium"
        row.amplitude_300kmh_mm = row.max_Y_300kmh_kN = math.inf if V_300 > hopf else 0.0
    elif not [p for p in branch.points if p.kind != "HB"]:
        # No cycle at all: the continuation could not start, which says nothing of the speeds.
        row.v_cycle = row.v_amplitude_limit = row.v_force_limit = math.nan
        row.status_300kmh, row.amplitude_300kmh_mm, row.max_Y_300kmh_kN = "not continued", math.nan, math.nan
        row.note = f"the continuation stopped at its start: {branch.reason}"
    else:
        end = stable_end(branch)
        other = branch_from_run(flow, s, end.p) if end is not None else None
        if other is not None:
            pairs.append(other)
            row.note = (f"the branch from the Hopf point {_loses_stability(end)}; the "
                        f"columns are read on it and on the branch through the cycle a run "
                        f"from 5 mm settles on above it ({len(other[1].points)} cycles)")
            end = stable_end(other[1])
        elif end is not None:
            row.note = (f"the branch {_loses_stability(end)}: what it does not reach is left "
                        "empty, and stable "
                        "cycles on other branches are not on it"
                        + (": --method simulation answers" if vehicle != "vehicle" else
                           " (no simulation study of the whole vehicle is built)"))
        # Not reached on the stable parts: inf, or unknown where the last part ends before the top.
        missing = math.inf if end is None else math.nan
        for name, key, level in (("v_cycle", "amplitude_y", s.cycle_amplitude),
                                 ("v_amplitude_limit", "amplitude_y", s.amplitude_limit),
                                 ("v_force_limit", "max_Y", s.force_limit)):
            found = [f.p for c, b in pairs if (f := lowest_stable_level(c, b, key, level))]
            setattr(row, name, min(found) if found else missing)
        row.hysteresis = (any(folds_next_to_stable(b.points) for _, b in pairs) or branch.hopf_type == "subcritical"
                          or (None if end is not None else False))
        at = [c for cc, b in pairs for c in stable_cycles_at(cc, b, V_300) if c.amplitude_y < s.cap]
        if at:
            cycle = max(at, key=lambda c: c.amplitude_y)  # the one a large start reaches
            row.status_300kmh = "steady"
            row.amplitude_300kmh_mm, row.max_Y_300kmh_kN = cycle.amplitude_y * 1e3, cycle.max_Y / 1e3
        elif end is not None and V_300 > end.p:
            row.status_300kmh = "off the branch"
            row.amplitude_300kmh_mm = row.max_Y_300kmh_kN = math.nan
        elif V_300 < hopf and branch.hopf_type == "supercritical":
            row.status_300kmh, row.amplitude_300kmh_mm, row.max_Y_300kmh_kN = "equilibrium", 0.0, 0.0
        else:
            row.status_300kmh = "unbounded"
            row.amplitude_300kmh_mm = row.max_Y_300kmh_kN = math.inf
    cycles = [p for _, b in pairs for p in b.points if p.kind in ("", "LP")]
    row.branches = {"stable": [Point(p.p, p.amplitude_y) for p in cycles if p.stable],
                    "unstable": [Point(p.p, p.amplitude_y) for p in cycles if not p.stable]}
    row.points = sum(len(b.points) for _, b in pairs)
    row.evaluations = flow.evaluations
    row.iterations = [p.iterations for _, b in pairs for p in b.points if p.iterations]
    row.seconds = time.perf_counter() - started
    return row


def _row(job):
    law, chi, vehicle, frame, s = job
    return critical_speeds(law, chi, vehicle, frame, s)


def run(s, chis, vehicles_to_run: dict[str, dict], out, workers: int = 2, log=None):
    """Every row of the table by continuation; writes `out/bogie_critical.csv` and
    `bogie_critical.png` as `bogie_critical.run` does; returns the rows. `vehicles_to_run`
    as `bogie_critical.vehicles` gives it (the bogie's frame values over the FMU's)."""
    import sys

    log = log or sys.stderr
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(law, float(chi), vehicle, vehicles_to_run[vehicle] if vehicle == "bogie" else {}, s)
            for law in bc.STUDY_LAWS for chi in chis for vehicle in vehicles_to_run]
    # The heavy rows first (the bogie's nonlinear branches, the dearest at high chi), so that
    # the workers end together.
    order = sorted(range(len(jobs)), key=lambda k: (jobs[k][0] == "linear", jobs[k][2] != "bogie",
                                                    -jobs[k][1]))
    if workers > 1 and len(jobs) > 1:
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(workers) as pool:
            done = dict(zip(order, pool.map(_row, [jobs[k] for k in order])))
    else:
        done = {k: _row(jobs[k]) for k in order}
    rows = [done[k] for k in range(len(jobs))]
    for row in rows:
        print(f"{row.law:12s} chi={row.chi:5g} {row.vehicle:8s} v_lin={row.v_linear:.2f} "
              f"v_nl={bc.speed(row.v_nonlinear)} ({row.points} cycles, {row.evaluations} flow "
              f"maps, {row.seconds:.1f} s)" + (f"; {row.note}" if getattr(row, "note", "") else ""),
              file=log)
    bc.write_csv(rows, out / "bogie_critical.csv")
    write_costs(rows, out / "branches_bogie.csv")
    bc.plot(rows, vehicles_to_run, s, out / "bogie_critical.png")
    return rows


def write_costs(rows, path):
    """Where the time of each row went: cycles on the branch, flow maps (DoSteps of a
    period, with the levels and the 300 km/h cycle solved on the branch), Newton iterations."""
    lines = ["law,chi,vehicle,points,evaluations,newton_mean,newton_max,seconds"]
    for r in rows:
        its = r.iterations or [0]
        lines.append(f"{r.law},{r.chi:g},{r.vehicle},{r.points},{r.evaluations},"
                     f"{sum(its) / len(its):.3f},{max(its)},{r.seconds:.3f}")
    path.write_text("\n".join(lines) + "\n")


SPEEDS = ("v_linear", "v_cycle", "v_amplitude_limit", "v_force_limit", "v_nonlinear")


def compare_tables(continued, simulated):
    """bogie_critical.csv of both methods side by side (paths or frames): each critical
    speed and the amplitude at 300 km/h, with the differences d<column> (continued minus
    simulated; nan where both are inf)."""
    import pandas as pd

    a = continued if isinstance(continued, pd.DataFrame) else pd.read_csv(continued)
    b = simulated if isinstance(simulated, pd.DataFrame) else pd.read_csv(simulated)
    both = a.merge(b, on=["law", "chi", "vehicle"], suffixes=("_continued", "_simulated"))
    for c in SPEEDS + ("amplitude_300kmh_mm",):
        both[f"d{c}"] = both[f"{c}_continued"] - both[f"{c}_simulated"]
    return both
