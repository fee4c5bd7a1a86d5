"""The contact study (issue 12, `wheelset-hunting contact`): hunting beyond the paper's small
motions, with saturated creep and a flange. For each damper law and creep coefficient: the
linear critical speed, the nonlinear one (the lowest speed of a stable hunting cycle), and
the bifurcation diagram with its stable and unstable branches; then the paper's question
asked again: do the displacement-dependent dampers raise the nonlinear critical speed
compared with the linear ones?
"""

from __future__ import annotations

import math
import time

import pandas as pd

from wheelset_hunting.laws import law_values
from wheelset_hunting.study import analysis as an
from wheelset_hunting.study import figures as fg
from wheelset_hunting.study import report as rp
from wheelset_hunting.study.checks import contact_laws
from wheelset_hunting.study.options import DEFAULT_CHI, contact_values, describe
from wheelset_hunting.study.paper import csv_cell
from wheelset_hunting.study.reproduction import make_runner

CSV_HEADER = ["law", "chi", "creep_law", "flange", "v_linear", "v_nonlinear",
              "amplitude_at_v_nonlinear_mm"]
LARGE_START = 0.012
"""Lateral displacement [m] from which the branch of large cycles is continued downward (and
restarted where it left it): 12 mm, beyond the flange clearance."""
UNSTABLE_REL_TOL = 0.02
"""Width of the final bracket of start amplitudes of the unstable cycle, relative to its
upper end."""


def contact_settings(args) -> an.Settings:
    """The numerical settings of the contact study: the top speed and speed step of the
    options, the reproduction's settling rules, finer sampling and the tolerances of a fold
    search.

    - sample_step 5 ms: the hunting frequency runs from ~6 Hz near the critical speeds to
      ~10 Hz on the flange at 150 m/s (~12 Hz with linear creep), so >= 16 samples per
      cycle for the Hermite peaks, whose accuracy the trend decisions need (1e-4).
    - chunk 1 s (6-12 cycles) and t_max 40 s: runs far from a bifurcation settle in 3-10 s;
      near a fold or a Hopf point the slow drift is judged by its trend at 40 s.
    - sweep_low 30 m/s: the grid starts there (the branch of large cycles is followed lower
      if it still holds a cycle).
    - limit_tol 0.05 m/s: the issue's resolution of v_nonlinear.
    - transient_chunks 1: a start on a scaled or continued cycle needs a chunk to lose its
      other modes before a trend is read.
    """
    return an.Settings(sweep_high=args.top_speed, sweep_step=args.sweep_step, sample_step=0.005,
                       chunk=1.0, t_max=40.0, sweep_low=30.0, limit_tol=0.05, transient_chunks=1)


def case_values(law: str, chi: float, contact: dict) -> dict:
    return {**law_values(law, chi), **contact}


# --- the tasks ------------------------------------------------------------------------------

def branch_specs(laws, chis, contact: dict, settings: an.Settings):
    keys = [(law, float(chi)) for law in laws for chi in chis]
    specs = [{"values": case_values(law, chi, contact), "settings": settings.as_dict(),
              "large_start": LARGE_START} for law, chi in keys]
    return keys, specs


def unstable_specs(branches: dict, contact: dict, settings: an.Settings):
    """The speeds of the unstable cycle: every grid speed where the branch of large cycles
    holds a settled cycle and the branch of small disturbances a distinctly lower settled
    motion (the centre or a small cycle); and, where the subcritical range is narrower than
    the grid, its inside: the lowest cycle and three speeds between it and v_linear (or the
    first grid cycle), each started from the lowest cycle."""
    keys, specs = [], []
    for (law, chi), r in branches.items():
        up = {round(p["v"], 6): p for p in r["up"]}
        todo = []
        for p in r["down"]:
            low = up.get(round(p["v"], 6))
            # Only a settled lower motion: a run from the small disturbance still drifting at
            # t_max (slow growth next to the Hopf point) has not shown where it goes.
            if not p["cycle"] or p["status"] != "steady" or low is None or low["status"] not in (
                    "steady", "equilibrium"):
                continue
            if low["amplitude_y"] < 0.8 * p["amplitude_y"]:
                todo.append((p["v"], p["state"], low["amplitude_y"]))
        lowest = r["lowest"]
        if lowest["state"] and lowest["v_cycle"] < r["v_linear"]:
            grid = [p["v"] for p in r["down"] if p["cycle"]]
            top = min([r["v_linear"], *grid])
            inside = [lowest["v_cycle"] + f * (top - lowest["v_cycle"]) for f in (0.0, 0.25, 0.5, 0.75)]
            taken = {round(v, 6) for v, *_ in todo}
            todo += [(v, lowest["state"], 0.0) for v in inside if round(v, 6) not in taken
                     and (v == lowest["v_cycle"] or top - lowest["v_cycle"] > 2 * settings.limit_tol)]
        for v, state, lower in sorted(todo, key=lambda item: item[0]):
            keys.append((law, chi, v))
            specs.append({"values": case_values(law, chi, contact), "settings": settings.as_dict(),
                          "v": v, "cycle_start": state, "lower_amplitude": lower,
                          "rel_tol": UNSTABLE_REL_TOL})
    return keys, specs


def run_contact(runner, laws, chis, contact: dict, settings: an.Settings):
    """Both stages: the stable branches and v_nonlinear, then the unstable cycles."""
    keys, specs = branch_specs(laws, chis, contact, settings)
    branches = dict(zip(keys, runner.map("contact_branches", specs, "stable branches")))
    u_keys, u_specs = unstable_specs(branches, contact, settings)
    found = runner.map("unstable_cycle", u_specs, "unstable cycles")
    unstable = {key: u for key, u in zip(u_keys, found) if u is not None}
    return branches, unstable


# --- tables ---------------------------------------------------------------------------------

def critical_table(branches: dict, contact: dict, creep_law) -> pd.DataFrame:
    rows = []
    for (law, chi), r in branches.items():
        lowest = r["lowest"]
        rows.append({"law": law, "chi": chi, "creep_law": creep_law,
                     "flange": contact["flange_stiffness"], "v_linear": r["v_linear"],
                     "v_nonlinear": lowest["v"],
                     "amplitude_at_v_nonlinear_mm": lowest["amplitude_y"] * 1e3,
                     "v_cycle": lowest["v_cycle"], "how": lowest["how"],
                     "v_python": r["v_python"]})
    return pd.DataFrame(rows)


def write_critical_csv(table: pd.DataFrame, path):
    """The issue's header; speeds in m/s, the flange as its stiffness k0 in N/m (0: none),
    'inf' where no stable cycle was found up to the top speed, '' where there is no value."""
    lines = [",".join(CSV_HEADER)]
    for row in table.itertuples(index=False):
        lines.append(",".join([row.law, f"{row.chi:g}", str(row.creep_law), f"{row.flange:g}",
                               csv_cell(row.v_linear), csv_cell(row.v_nonlinear),
                               csv_cell(row.amplitude_at_v_nonlinear_mm)]))
    path.write_text("\n".join(lines) + "\n")


def bifurcation_table(branches: dict, unstable: dict, clearance: float) -> pd.DataFrame:
    """Every point of the diagrams: branch `up` and `down` (stable, from continuation) and
    `unstable` (bisection on the starting amplitude)."""
    rows = []
    for (law, chi), r in branches.items():
        for branch in ("up", "down"):
            for p in r[branch]:
                rows.append({"law": law, "chi": chi, "branch": branch, "v": p["v"],
                             "amplitude_y_mm": p["amplitude_y"] * 1e3, "status": p["status"],
                             "cycle": p["cycle"] if branch == "down" else None,
                             "frequency_hz": p["frequency"], "max_Y_kN": p["max_Y"] / 1e3,
                             "flange_touched": bool(p["amplitude_y"] > clearance)})
    for (law, chi, v), u in unstable.items():
        rows.append({"law": law, "chi": chi, "branch": "unstable", "v": v,
                     "amplitude_y_mm": u["amplitude_y"] * 1e3, "status": "unstable",
                     "cycle": None, "frequency_hz": math.nan, "max_Y_kN": math.nan,
                     "flange_touched": bool(u["amplitude_y"] > clearance),
                     "decays_from_mm": u["decays_from"] * 1e3, "grows_from_mm": u["grows_from"] * 1e3,
                     "stable_cycle_mm": u["cycle_amplitude"] * 1e3,
                     "lower_motion_mm": u["lower_amplitude"] * 1e3})
    return pd.DataFrame(rows).sort_values(["law", "chi", "branch", "v"]).reset_index(drop=True)


# --- the study ------------------------------------------------------------------------------

def contact_study(args):
    """`wheelset-hunting contact --out DIR`: the tables, diagrams and report of the contact study."""
    chis = args.chi or DEFAULT_CHI
    laws = contact_laws(args)
    contact = contact_values(args)
    if args.method == "continuation":
        from wheelset_hunting.study.contact_continuation import contact_study_continued

        return contact_study_continued(args, laws, chis, contact)
    creep_law = contact["creep_law"]
    settings = contact_settings(args)
    args.out.mkdir(parents=True, exist_ok=True)
    runner = make_runner(args)
    start = time.perf_counter()
    try:
        branches, unstable = run_contact(runner, laws, chis, contact, settings)
    finally:
        runner.close()
    table = critical_table(branches, contact, creep_law)
    write_critical_csv(table, args.out / "critical_speed_contact.csv")
    bif = bifurcation_table(branches, unstable, contact["flange_clearance"])
    bif.to_csv(args.out / "bifurcation_contact.csv", index=False)
    figures = [fg.contact_bifurcation(args.out, chi, laws, branches, unstable, contact)
               for chi in map(float, chis)]
    wall = time.perf_counter() - start
    ctx = {"table": table, "bifurcation": bif, "figures": figures, "contact": contact,
           "creep_law": creep_law, "settings": settings, "laws": laws, "chis": chis,
           "out_name": args.out.name, "fmu_name": args.fmu.name, "digest": runner.digest,
           "tolerance": settings.tolerance, "wall": wall, "computed": runner.computed,
           "from_cache": runner.from_cache, "large_start": LARGE_START,
           "unstable_tol": UNSTABLE_REL_TOL, "csv_header": CSV_HEADER,
           "where": describe(args.scheduler, args.workers)}
    (args.out / "report_contact.md").write_text(rp.contact_report(ctx))
    print(f"wrote {args.out / 'report_contact.md'}, {args.out / 'critical_speed_contact.csv'}, "
          f"bifurcation_contact.csv and {len(figures)} diagrams in {wall:.1f} s "
          f"({runner.computed} tasks computed, {runner.from_cache} from the cache)")
    return table, branches, unstable
