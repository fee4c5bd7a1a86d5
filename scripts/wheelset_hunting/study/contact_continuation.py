"""The contact study by numerical continuation (`wheelset-hunting contact`, the default
`--method continuation`; issue 27): for each damper law and creep coefficient the hunting
branch is followed on the FMU from its Hopf point (`wheelset_hunting.continuation`), through
the folds that the flange and the friction limit put into it, up to the top speed.

- v_linear: the FMU's `v_crit_linear`, as for `--method simulation`; the Hopf point of the
  continuation (`v_hopf`) is the same speed from the FMU's directional derivatives.
- v_nonlinear: the lowest speed of a stable cycle, `Branch.nonlinear_critical()`: the lowest
  fold, or the Hopf point where the small cycles are stable (supercritical).
- amplitude_at_v_nonlinear_mm: the amplitude of y on the branch at v_nonlinear: the fold's
  own, or 0 at a supercritical Hopf point (the branch starts from zero there).
- every cycle of the branch, stable and unstable, with its multipliers, and where it touches
  the flange (|y| > clearance) or reaches the friction limit (|T| = mu N on a wheel: full
  saturation) somewhere on the cycle, for the record of Newton's iterations at the kinks.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pandas as pd

from wheelset_hunting.laws import V_300, law_values
from wheelset_hunting.study.branches import NEWTON, SHOOTING_TOLERANCE
from wheelset_hunting.study.options import describe

STATES = ("y", "yd", "psi", "psid")
SATURATED = 1 - 1e-9
"""|T| / (mu N) at or above which a wheel's creep force is at the friction limit."""


def case_values(law: str, chi: float, contact: dict) -> dict:
    return {**law_values(law, chi), **contact}


def branch_settings(top_speed: float):
    """The continuation's settings of the study: the package's, with `NEWTON`, the speed up
    to the top speed."""
    from wheelset_hunting.continuation import ContinuationSettings

    return ContinuationSettings(p_max=float(top_speed), **NEWTON)


def contact_continued(model, spec: dict) -> dict:
    """The task (`tasks.TASKS['contact_continued']`): the branch of one law, chi and contact.
    spec: values, top_speed, amplitude_limit [m], force_limit [N]."""
    from wheelset_hunting.continuation import Continuation, FlowMap
    from wheelset_hunting.continuation.on_branch import (complete_folds, hopf_exponent,
                                                         stable_cycles_at)
    from wheelset_hunting.study.linear import python_critical_speed

    started = time.perf_counter()
    values = spec["values"]
    flow = FlowMap(model, values, tolerance=SHOOTING_TOLERANCE)
    cont = Continuation(flow, branch_settings(spec["top_speed"]),
                        {"amplitude_y": spec["amplitude_limit"], "max_Y": spec["force_limit"]})
    branch = cont.run()
    # A fold at the flange's grazing is a corner of the branch, where locating it can fail.
    added = complete_folds(cont, branch)
    rows = branch.to_rows()
    n = flow.n
    friction = float(values["mu"]) * flow.default("Q") / 2
    clearance = float(values["flange_clearance"]) if float(values["flange_stiffness"]) > 0 else math.inf
    for row, pt in zip(rows, branch.points):
        row["on_flange"] = bool(pt.amplitude_y > clearance)
        if pt.kind == "HB":
            row["saturated"] = False
            continue
        forces = flow.sample(pt.x0, pt.T, pt.p, ["Tx", "Ty"], 32)
        row["saturated"] = bool(values["creep_law"] == 1 and
                                np.hypot(forces[:, 0], forces[:, 1]).max() >= SATURATED * friction)
    v_nonlinear = branch.nonlinear_critical()
    folds = branch.folds
    lowest = min(folds, key=lambda p: p.p) if folds else None
    if lowest is not None and (branch.hopf_type != "supercritical" or lowest.p < branch.hopf.p):
        how, amplitude = "fold", lowest.amplitude_y
    elif math.isfinite(v_nonlinear):
        how, amplitude = "supercritical Hopf point", 0.0
    else:
        how, amplitude = branch.status, math.nan
    at_300 = [p.amplitude_y for p in stable_cycles_at(cont, branch, V_300)] if branch.hopf else []
    return {"v_linear": model.calculated(values)["v_crit_linear"],
            "v_python": python_critical_speed({**model.starts, **values}),
            "v_hopf": branch.hopf.p if branch.hopf else math.nan,
            "hopf_hz": branch.hopf.omega / (2 * math.pi) if branch.hopf else math.nan,
            "hopf_type": branch.hopf_type, "status": branch.status, "reason": branch.reason,
            "v_nonlinear": v_nonlinear, "amplitude_at_v_nonlinear": amplitude, "how": how,
            "folds": [(p.p, p.amplitude_y) for p in folds],
            "exponent": hopf_exponent(branch), "amplitude_300kmh": at_300,
            "folds_at_corners": len(added),
            "points": rows, "evaluations": branch.evaluations,
            "field_evaluations": branch.field_evaluations, "branch_seconds": branch.seconds,
            "seconds": time.perf_counter() - started, "states": n}


def run_contact_continuation(runner, laws, chis, contact: dict, top_speed: float,
                             amplitude_limit: float, force_limit: float) -> dict:
    """{(law, chi): result of `contact_continued`}, one task per branch."""
    keys = [(law, float(chi)) for law in laws for chi in chis]
    specs = [{"values": case_values(law, chi, contact), "top_speed": float(top_speed),
              "amplitude_limit": amplitude_limit, "force_limit": force_limit}
             for law, chi in keys]
    return dict(zip(keys, runner.map("contact_continued", specs, "branches")))


# --- tables ---------------------------------------------------------------------------------

def critical_table(results: dict, contact: dict) -> pd.DataFrame:
    rows = []
    for (law, chi), r in results.items():
        iterations = [p["newton_iterations"] for p in r["points"] if p["newton_iterations"]]
        rows.append({"law": law, "chi": chi, "creep_law": contact["creep_law"],
                     "flange": contact["flange_stiffness"], "v_linear": r["v_linear"],
                     "v_nonlinear": r["v_nonlinear"],
                     "amplitude_at_v_nonlinear_mm": r["amplitude_at_v_nonlinear"] * 1e3,
                     "how": r["how"], "folds_at_corners": r["folds_at_corners"],
                     "v_hopf": r["v_hopf"], "hopf_type": r["hopf_type"],
                     "exponent": r["exponent"], "v_python": r["v_python"],
                     "points": len(r["points"]), "evaluations": r["evaluations"],
                     "newton_mean": float(np.mean(iterations)) if iterations else math.nan,
                     "seconds": r["seconds"], "status": r["status"]})
    return pd.DataFrame(rows)


def bifurcation_table(results: dict) -> pd.DataFrame:
    """Every cycle of every branch: `branch` is 'stable' or 'unstable' (by its multipliers);
    `down`/`cycle` as the simulation's table has them, so that the answer reads both."""
    rows = []
    for (law, chi), r in results.items():
        for p in r["points"]:
            if p["kind"] == "HB":
                continue
            stable = bool(p["stable"])
            rows.append({"law": law, "chi": chi, "branch": "stable" if stable else "unstable",
                         "kind": p["kind"], "v": p["v"], "amplitude_y_mm": p["amplitude_y"] * 1e3,
                         "amplitude_psi_mrad": p["amplitude_psi"] * 1e3,
                         "max_Y_kN": p["max_Y"] / 1e3, "frequency_hz": p["frequency_hz"],
                         "max_multiplier": p["max_multiplier"], "on_flange": p["on_flange"],
                         "saturated": p["saturated"], "newton_iterations": p["newton_iterations"],
                         "ds": p["ds"], "cycle": stable})
    return pd.DataFrame(rows)


def for_the_answer(results: dict) -> pd.DataFrame:
    """The stable cycles at 300 km/h solved on each branch, under the simulation's names
    (branch 'down', cycle True), which `report.contact_answer` compares there."""
    rows = [{"law": law, "chi": chi, "branch": "down", "cycle": True, "v": V_300,
             "amplitude_y_mm": a * 1e3}
            for (law, chi), r in results.items() for a in r["amplitude_300kmh"][:1]]
    return pd.DataFrame(rows, columns=["law", "chi", "branch", "cycle", "v", "amplitude_y_mm"])


def kink_table(results: dict) -> pd.DataFrame:
    """Newton's iterations per point by the kinks the cycle crosses besides the dampers'
    (which every cycle of a nonlinear damper law crosses twice a period): the flange dead
    band (|y| > clearance somewhere) and the friction limit (full saturation somewhere)."""
    rows = []
    for (law, chi), r in results.items():
        for p in r["points"]:
            if p["kind"] or not p["newton_iterations"]:
                continue
            where = (("on the flange" if p["on_flange"] else "off the flange") + ", "
                     + ("at the friction limit" if p["saturated"] else "below the friction limit"))
            rows.append({"law": law, "where": where, "iterations": p["newton_iterations"]})
    df = pd.DataFrame(rows)
    if df.empty:
        return df
    return (df.groupby(["law", "where"]).iterations
            .agg(points="size", mean="mean", max="max").reset_index())


def flange_turn(points: list[dict]) -> dict | None:
    """How the step control passed the first cycle that touches the flange: the smallest
    accepted step there, the step before, the points it took to get going again."""
    cycles = [p for p in points if p["kind"] == "" and p["ds"] > 0]
    first = next((k for k, p in enumerate(cycles) if p["on_flange"]), None)
    if first is None:
        return None
    window = cycles[max(first - 3, 0):first + 8]
    smallest = min(window, key=lambda p: p["ds"])
    return {"v": cycles[first]["v"], "ds_before": cycles[max(first - 1, 0)]["ds"],
            "ds_min": smallest["ds"], "ds_after": window[-1]["ds"],
            "iterations": [p["newton_iterations"] for p in window]}


# --- the diagram ----------------------------------------------------------------------------

def draw_branch(ax, points: list[dict], v_hopf: float, color: str, clearance_mm: float | None,
                amplitude_limit_mm: float):
    """One branch on a log axis of the amplitude of y: stable solid, unstable dashed, folds
    marked, the equilibrium on the speed axis (solid up to the Hopf point, dashed above)."""
    cycles = [p for p in points if p["kind"] != "HB" and p["amplitude_y"] > 0]
    if not cycles:
        return
    run = [cycles[0]]
    for p in cycles[1:] + [None]:
        if p is not None and bool(p["stable"]) == bool(run[-1]["stable"]):
            run.append(p)
            continue
        if p is not None:
            run.append(p)
        ax.plot([q["v"] for q in run], [q["amplitude_y"] * 1e3 for q in run], color=color,
                ls="-" if run[0]["stable"] else "--", lw=1.6 if run[0]["stable"] else 1.1)
        run = [p] if p is not None else []
    folds = [p for p in points if p["kind"] == "LP"]
    ax.plot([f["v"] for f in folds], [f["amplitude_y"] * 1e3 for f in folds], "v", color="r",
            ms=6, label="fold" if folds else None)
    ax.set_yscale("log")
    bottom = min(p["amplitude_y"] for p in cycles) * 1e3 / 2
    top = max(p["amplitude_y"] for p in cycles) * 1e3 * 1.5
    ax.set_ylim(bottom, top)
    lo, hi = ax.get_xlim()
    ax.plot([lo, v_hopf], [bottom, bottom], "b-", lw=4, clip_on=False)
    ax.plot([v_hopf, hi], [bottom, bottom], "b--", lw=4, clip_on=False)
    ax.plot([v_hopf], [bottom], "bo", ms=6, clip_on=False, label=f"Hopf {v_hopf:.3f} m/s")
    ax.set_xlim(lo, hi)
    ax.axhline(amplitude_limit_mm, color="g", lw=0.8, ls=":", label=f"{amplitude_limit_mm:g} mm limit")
    if clearance_mm is not None:
        ax.axhline(clearance_mm, color="m", lw=0.8, ls="-.", label="flange clearance")


def contact_figure(out, chi, laws, results, contact, amplitude_limit_mm):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from wheelset_hunting.study.figures import COLORS

    cols = 2 if len(laws) > 1 else 1
    rows = math.ceil(len(laws) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.2 * cols, 4.2 * rows), squeeze=False)
    clearance = contact["flange_clearance"] * 1e3 if contact["flange_stiffness"] > 0 else None
    for ax, law in zip(axes.flat, laws):
        r = results[(law, chi)]
        if math.isfinite(r["v_hopf"]):
            draw_branch(ax, r["points"], r["v_hopf"], COLORS.get(law, "k"), clearance,
                        amplitude_limit_mm)
        ax.plot([], [], "k-", label="stable cycles")
        ax.plot([], [], "k--", label="unstable cycles")
        ax.set_title(f"{law}: {r['hopf_type']}, v_nonlinear {r['v_nonlinear']:.3f} m/s", fontsize=9)
        ax.set_xlabel("v [m/s]")
        ax.set_ylabel("amplitude of y [mm]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6, loc="lower right")
    for ax in list(axes.flat)[len(laws):]:
        ax.set_visible(False)
    creep = "saturated (Johnson-Vermeulen)" if contact["creep_law"] == 1 else "linear"
    fig.suptitle(f"Hunting branches by continuation, chi = {chi:g}: {creep} creep, mu = "
                 f"{contact['mu']:g}, flange k0 = {contact['flange_stiffness']:g} N/m")
    name = f"bifurcation_contact_chi{chi:g}.png"
    # Fixed margins: tight_layout took half of each figure's time (15 figures a study).
    fig.subplots_adjust(left=0.07 if cols > 1 else 0.12, right=0.98, bottom=0.08 / rows,
                        top=1 - 0.09 / rows, hspace=0.32, wspace=0.18)
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


# --- the study ------------------------------------------------------------------------------

def contact_study_continued(args, laws, chis, contact):
    """`wheelset-hunting contact --method continuation`: the tables, diagrams and report."""
    from wheelset_hunting.study.reproduction import make_runner
    from wheelset_hunting.study.settings import Settings

    # The limits located on the branch: the study's (the contact study has no options for them).
    limits = {"amplitude_limit": Settings.amplitude_limit, "force_limit": Settings.force_limit}
    args.out.mkdir(parents=True, exist_ok=True)
    runner = make_runner(args)
    start = time.perf_counter()
    try:
        results = run_contact_continuation(runner, laws, chis, contact, args.top_speed, **limits)
    finally:
        runner.close()
    table = critical_table(results, contact)
    from wheelset_hunting.study.contact import write_critical_csv

    write_critical_csv(table, args.out / "critical_speed_contact.csv")
    bif = bifurcation_table(results)
    bif.to_csv(args.out / "bifurcation_contact.csv", index=False)
    kinks = kink_table(results)
    kinks.to_csv(args.out / "newton_at_kinks.csv", index=False)
    table.to_csv(args.out / "branches_contact.csv", index=False)  # the costs per branch too
    figures = draw_figures(args.out, chis, laws, results, contact, limits["amplitude_limit"] * 1e3,
                           args.workers if args.scheduler in ("local", "dask") else 1)
    wall = time.perf_counter() - start
    ctx = {"table": table, "bifurcation": bif, "kinks": kinks, "figures": figures,
           "results": results, "contact": contact, "laws": laws, "chis": chis,
           "out_name": args.out.name, "fmu_name": args.fmu.name, "digest": runner.digest,
           "wall": wall, "computed": runner.computed, "from_cache": runner.from_cache,
           "top_speed": args.top_speed, "where": describe(args.scheduler, args.workers)}
    (args.out / "report_contact.md").write_text(report(ctx))
    print(f"wrote {args.out / 'report_contact.md'}, {args.out / 'critical_speed_contact.csv'}, "
          f"bifurcation_contact.csv, branches_contact.csv, newton_at_kinks.csv and {len(figures)} diagrams in "
          f"{wall:.1f} s ({runner.computed} branches continued, {runner.from_cache} from the cache)")
    return table, results


def _figure(job):
    return contact_figure(*job)


def draw_figures(out, chis, laws, results, contact, amplitude_limit_mm, workers: int) -> list:
    """A diagram per chi, drawn by `workers` processes (matplotlib takes ~0.6 s a figure,
    as long as the continuation of its four branches)."""
    jobs = [(out, float(chi), laws, {k: r for k, r in results.items() if k[1] == float(chi)},
             contact, amplitude_limit_mm) for chi in chis]
    if workers <= 1 or len(jobs) <= 1:
        return [_figure(job) for job in jobs]
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(min(workers, len(jobs))) as pool:
        return list(pool.map(_figure, jobs))


def report(ctx) -> str:
    from wheelset_hunting.study import report as rp
    from wheelset_hunting.study.contact import CSV_HEADER

    c, table, results = ctx["contact"], ctx["table"], ctx["results"]
    creep = ("saturated, Johnson-Vermeulen per wheel with N = Q/2 (`creep_law = 1`)"
             if c["creep_law"] == 1 else "linear, eq. (1) (`creep_law = 0`)")
    cached = f", {ctx['from_cache']} from the cache" if ctx["from_cache"] else ""
    points = sum(len(r["points"]) for r in results.values())
    evaluations = sum(r["evaluations"] for r in results.values())
    iterations = [p["newton_iterations"] for r in results.values() for p in r["points"]
                  if p["newton_iterations"]]
    turns = {key: flange_turn(r["points"]) for key, r in results.items()}
    turns = {key: t for key, t in turns.items() if t}
    parts = [f"""# The contact study by continuation: hunting with saturated creep and a flange

Generated by `wheelset-hunting contact --method continuation --out {ctx['out_name']}` with the
FMU `{ctx['fmu_name']}` (sha256 {ctx['digest']}): {ctx['computed']} branches continued in
{ctx['wall']:.1f} s wall time on {ctx['where']}{cached}; {points} cycles, {evaluations} flow
evaluations (one DoStep of a period each), {np.mean(iterations):.2f} Newton iterations per
cycle on average (max {max(iterations)}).

Contact: creep {creep}, μ = {c['mu']:g}; flange stiffness k0 = {c['flange_stiffness']:g} N/m
beyond the clearance δ = {c['flange_clearance'] * 1e3:g} mm. Laws: {', '.join(f'`{law}`' for law in ctx['laws'])};
χ = {rp._chi_list(ctx['chis'])}. Everything else is the FMU's defaults.

## How the numbers are computed (method: continuation)

* **v_linear**: the FMU's calculated parameter `v_crit_linear` (eigenvalues at the centre);
  the continuation's Hopf point `v_hopf` (the FMU's directional derivatives) is the same
  speed (largest difference {float((table.v_hopf - table.v_linear).abs().max()):.1e} m/s).
* **The branch**: every periodic orbit by shooting (one DoStep of a period per flow map, the
  FMU's integrator at 1e-10), followed by pseudo-arclength continuation from the Hopf point
  up to {ctx['top_speed']:g} m/s; stable or unstable by the Floquet multipliers; folds where
  the tangent's speed component changes sign, located on the branch.
* **v_nonlinear**: the lowest speed of a stable cycle: the lowest fold, or the Hopf point
  where it is supercritical (the small cycles stable). `amplitude_at_v_nonlinear_mm` is the
  amplitude of y of the branch *at* v_nonlinear: the fold's own cycle, or 0 at a
  supercritical Hopf point, where the branch starts from zero.
* **Exponent**: next to the Hopf point the amplitude follows |v − v_hopf|^β, β measured from
  the second and third cycles of the branch (0.2 mm of y at the phase point and the next). A damper force of degree
  k = α + β in the motion gives β = 1/(k − 1) (1/2 only for a cubic); the saturation of the
  creep force is of second order (φ(u) = u − u²/3 + …), which alone gives β = 1.

## Critical speeds (m/s)

`critical_speed_contact.csv` (`{','.join(CSV_HEADER)}`; `flange` is k0 in N/m):

"""]
    parts.append(rp.markdown_table(table, {
        "law": None, "chi": 0, "v_linear": 3, "v_nonlinear": 3, "amplitude_at_v_nonlinear_mm": 3,
        "how": None, "hopf_type": None, "exponent": 3, "points": 0, "evaluations": 0,
        "newton_mean": 2, "seconds": 2}))
    parts.append(f"""

## The paper's question, asked again

{rp.contact_answer(table, for_the_answer(results), 0.01, V_300)}

## Newton at the kinks

Iterations per cycle (`newton_at_kinks.csv`), by the kinks the cycle crosses: the dampers'
(every cycle of a nonlinear damper law crosses them twice a period; `none` has none), the
flange dead band (|y| > δ somewhere on the cycle) and the friction limit (|T| = μN on a wheel
somewhere on the cycle, u = 3 of the Johnson-Vermeulen law):

""")
    parts.append(rp.markdown_table(ctx["kinks"], {"law": None, "where": None, "points": 0,
                                                  "mean": 2, "max": 0}) if len(ctx["kinks"]) else "none")
    if turns:
        lines = [f"| {law} | {chi:g} | {t['v']:.3f} | {t['ds_before']:.3g} | {t['ds_min']:.3g} | "
                 f"{t['ds_after']:.3g} | {' '.join(map(str, t['iterations']))} |"
                 for (law, chi), t in sorted(turns.items())]
        parts.append("\n\nWhere a cycle first touches the flange the branch turns sharply: the "
                     "step control (tangent angle capped at 0.25 rad, the step halved on a "
                     "sharper turn or a failed Newton) takes there\n\n"
                     "| law | χ | v [m/s] | ds before | smallest ds | ds 8 points on | "
                     "Newton iterations there |\n|---|---|---|---|---|---|---|\n"
                     + "\n".join(lines[:20]) + ("\n| ... | | | | | | |" if len(lines) > 20 else ""))
    parts.append("\n\n## Bifurcation diagrams\n\nAmplitude of y (log axis) against speed: "
                 "stable cycles solid, unstable dashed, folds red, the centred running on the "
                 "speed axis (solid while stable), the flange clearance and the amplitude limit "
                 "as lines. Every cycle is in `bifurcation_contact.csv`.\n\n"
                 + "\n".join(f"![{f}]({f})" for f in ctx["figures"]) + "\n")
    return "".join(parts)


def compare_tables(continued, simulated) -> pd.DataFrame:
    """critical_speed_contact.csv of both methods side by side (paths or frames): v_nonlinear
    and its amplitude, their differences, and the simulation's amplitude read where it is
    read (the lowest settled cycle, not necessarily at v_nonlinear)."""
    a = continued if isinstance(continued, pd.DataFrame) else pd.read_csv(continued)
    b = simulated if isinstance(simulated, pd.DataFrame) else pd.read_csv(simulated)
    both = a.merge(b, on=["law", "chi"], suffixes=("_continued", "_simulated"))
    both["dv_nonlinear"] = both.v_nonlinear_continued - both.v_nonlinear_simulated
    both["dv_linear"] = both.v_linear_continued - both.v_linear_simulated
    return both[["law", "chi", "v_linear_continued", "v_linear_simulated",
                 "v_nonlinear_continued", "v_nonlinear_simulated", "dv_nonlinear", "dv_linear",
                 "amplitude_at_v_nonlinear_mm_continued", "amplitude_at_v_nonlinear_mm_simulated"]]
