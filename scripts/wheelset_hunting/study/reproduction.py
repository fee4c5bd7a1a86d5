"""The whole study from one set of options (`options.Options`): the reproduction of the paper
(`reproduce`) and the critical-speed map over parameters (`parameter_map`), as
`wheelset-hunting study` and `wheelset-hunting map` run them."""

from __future__ import annotations

import math
import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pandas as pd

from wheelset_hunting.fmu import TOLERANCE, start_values
from wheelset_hunting.laws import LAWS
from wheelset_hunting.signals import energy_per_cycle, energy_per_cycle_eq7, prudhomme_limit
from wheelset_hunting.study import analysis as an
from wheelset_hunting.study import figures as fg
from wheelset_hunting.study import paper
from wheelset_hunting.study import report as rp
from wheelset_hunting.study.checks import map_grid
from wheelset_hunting.study.options import DEFAULT_CHI, MAP_CHI, describe, expand
from wheelset_hunting.study.runner import Runner


def axle_load(args) -> float:
    return start_values(args.fmu)["Q"] if args.axle_load is None else args.axle_load


def settings_from(args) -> an.Settings:
    force = args.force_limit if args.force_limit is not None else prudhomme_limit(axle_load(args))
    return an.Settings(amplitude_limit=args.amplitude_limit * 1e-3, force_limit=force,
                       sweep_high=args.top_speed, bisection_high=args.top_speed,
                       sweep_step=args.sweep_step)


def force_how(args):
    if args.force_limit is not None:
        return f"--force-limit {args.force_limit:g} N"
    load = axle_load(args)
    return (f"Prud'homme's criterion 10 kN + P/3 with P = {load / 1e3:g} kN, the axle load, "
            f"taken as the FMU's Q = {load / 1e3:g} kN (the load of the whole axle on the track, the Q of eq. 1)"
            if args.axle_load is None else
            f"Prud'homme's criterion 10 kN + P/3 with P = --axle-load {load / 1e3:g} kN")


def make_runner(args):
    cache = args.cache or args.out / "cache"
    return Runner(args.fmu, cache, args.scheduler, args.workers, not args.no_progress)


# --- the reproduction ---------------------------------------------------------------------------

def critical_cost(spec: dict) -> float:
    """A rough relative cost of a `critical` task: a linear law is one bisection of short runs
    (~0.2 s), a nonlinear law two sweeps and four limit searches that take longer the larger
    chi (~2 s at chi = 50 to ~8 s at 400 for the power law)."""
    values = spec["values"]
    return 0.0 if an.is_linear_law(values) else float(values["chi"])


def map_critical(runner: Runner, specs: list[dict], label: str, method: str = "simulation") -> list:
    """`runner.map` of the critical task of `method` (paper.TASK_OF_METHOD) on `specs`, submitted costliest first, so that no worker is left
    with a long task while the other has nothing to do; the results in the order of `specs`."""
    order = sorted(range(len(specs)), key=lambda i: -critical_cost(specs[i]))
    results = [None] * len(specs)
    kind = paper.TASK_OF_METHOD[method]
    for i, result in zip(order, runner.map(kind, [specs[i] for i in order], label)):
        results[i] = result
    return results


def run_all(runner: Runner, chis, settings: an.Settings, method: str = "simulation"):
    """Every task of the reproduction, in two stages; returns the raw results. The critical
    speeds by `method`; the time histories, cycles and strokes of the figures simulate."""
    fig_chi = sorted(set(chis) | set(paper.FIGURE_CHI) | {200.0})
    keys, specs = paper.critical_specs(fig_chi, settings)
    crit = dict(zip(keys, map_critical(runner, specs, f"critical speeds ({method})", method)))
    histories, cycles = paper.stage_two_specs(crit, chis, settings)
    h_keys = list(histories)
    h_res = dict(zip(h_keys, runner.map("history", [histories[k] for k in h_keys], "time histories")))
    c_keys = list(cycles)
    c_res = dict(zip(c_keys, runner.map("cycle", [cycles[k] for k in c_keys], "steady cycles")))
    harmonic = paper.harmonic_specs()
    m_res = dict(zip(harmonic, runner.map("harmonic", list(harmonic.values()), "harmonic strokes")))
    return {"crit": crit, "histories": histories, "h_res": h_res, "cycles": c_res,
            "harmonic": m_res, "fig_chi": fig_chi}


def harmonic_table(results):
    rows = []
    for name, r in results.items():
        d = paper.HARMONIC_CASES[name]
        st = paper.HARMONIC_STROKE
        closed = energy_per_cycle(**d, y0=st["y0"], omega=st["omega"])
        eq7 = energy_per_cycle_eq7(**d, y0=st["y0"], omega=st["omega"])
        rows.append({"damper": name, "measured_J": r["measured"], "closed_form_J": closed,
                     "eq7_J": eq7, "rel_error_closed_form": abs(r["measured"] - closed) / closed,
                     "eq7_over_closed_form": eq7 / closed})
    return pd.DataFrame(rows)


def write_tables(out, raw, chis, starts):
    """Every table of the reproduction into `out` (CSV and Parquet), from the results `raw`
    of run_all; `starts`: the FMU's start values (runner_starts)."""
    crit = raw["crit"]
    table = paper.critical_table(crit, chis)
    paper.write_critical_csv(table, out / "critical_speed.csv")
    full = paper.critical_table(crit, raw["fig_chi"])
    full["v_python"] = [crit[(r.law, r.chi)]["v_python"] for r in full.itertuples()]
    full.to_parquet(out / "critical_speeds.parquet")
    bif = paper.bifurcation_table(crit)
    bif.to_csv(out / "bifurcation.csv", index=False)
    bif.to_parquet(out / "bifurcation.parquet")
    margins = paper.margins_table(crit, raw["fig_chi"])
    margins.to_csv(out / "margins_300kmh.csv", index=False)
    cycles = paper.cycles_table(raw["cycles"], crit)
    cycles.to_csv(out / "energy_per_cycle.csv", index=False)
    spectra = paper.spectra_table(raw["histories"], raw["h_res"], starts)
    spectra.to_csv(out / "spectra.csv", index=False)
    harmonic = harmonic_table(raw["harmonic"])
    harmonic.to_csv(out / "harmonic_stroke.csv", index=False)
    return table, full, margins, cycles, spectra, harmonic


def make_figures(out, raw, settings, cycles, margins, table, processes=1):
    """Every figure of the reproduction, by kind (the file names, for the report; a list for
    the kinds of several figures), rendered by `processes` processes."""
    crit, hist, res = raw["crit"], raw["histories"], raw["h_res"]
    jobs = []  # (kind, function, args)
    for number, law in zip((4, 5, 6, "6b"), ("none", "linear", "power", "power_alpha0")):
        names = ("below", "at", "above")
        jobs.append(("time", fg.time_histories, (
            out, number, law, {n: res[("time", law, n)] for n in names},
            {n: hist[("time", law, n)] for n in names})))
    jobs.append(("time", fg.displacement_at_300, (
        out, {chi: res[("time", "displacement", chi)] for chi in paper.FIGURE_CHI})))
    for number, law in zip((8, 9, 10, "10b", 11), ("none", "linear", "power", "power_alpha0", "displacement")):
        jobs.append(("spectra", fg.spectra, (
            out, number, law, {c: res[("spectrum", law, c)] for c in paper.FIGURE_CHI},
            {c: hist[("spectrum", law, c)] for c in paper.FIGURE_CHI})))
    jobs.append(("phase", fg.phase_planes, (out, {law: res[("phase", law, paper.HISTORY_CHI)]
                                                  for law in ("linear", "power_alpha0", "displacement")})))
    jobs.append(("loops", fg.loops, (out, raw["cycles"], ["linear", "power", "power_alpha0", "displacement"])))
    jobs.append(("energy", fg.energy, (out, cycles)))
    jobs.append(("critical", fg.critical_speeds, (out, table)))
    jobs.append(("force", fg.forces, (out, cycles, margins)))
    for law in ("power", "power_alpha0", "displacement"):
        jobs.append(("bifurcation", fg.bifurcation, (out, crit, law, settings)))
    figs = {"time": [], "spectra": [], "bifurcation": []}
    for (kind, _, _), name in zip(jobs, render([job[1:] for job in jobs], processes)):
        if isinstance(figs.get(kind), list):
            figs[kind].append(name)
        else:
            figs[kind] = name
    return figs


def render(calls, processes: int) -> list:
    """The results of the (function, args) `calls`, in order, from a pool of `processes`
    forked processes (matplotlib draws one figure at a time, ~1 s each; forked, they start
    with it imported), or in this process if 1."""
    if processes < 2 or "fork" not in multiprocessing.get_all_start_methods():
        return [function(*args) for function, args in calls]
    with ProcessPoolExecutor(processes, mp_context=multiprocessing.get_context("fork")) as pool:
        return [f.result() for f in [pool.submit(function, *args) for function, args in calls]]


def reproduce(args):
    """`wheelset-hunting study --out DIR`: the paper, one command."""
    chis = args.chi or DEFAULT_CHI
    settings = settings_from(args)
    args.out.mkdir(parents=True, exist_ok=True)
    runner = make_runner(args)
    start = time.perf_counter()
    try:
        raw = run_all(runner, chis, settings, args.method)
    finally:
        runner.close()
    table, full, margins, cycles, spectra, harmonic = write_tables(args.out, raw, chis,
                                                                   runner_starts(args))
    figs = make_figures(args.out, raw, settings, cycles, margins, full, max(args.workers, 1))
    wall = time.perf_counter() - start
    crit = raw["crit"]
    lin = [r for r in full.itertuples() if r.law in ("none", "linear") and math.isfinite(r.v_sim)]
    ctx = {
        "settings": settings, "critical_table": full, "margins": margins, "cycles": cycles,
        "spectra": spectra, "harmonic": harmonic, "figs": figs, "laws": LAWS,
        "table_chi": [c for c in (50.0, 100.0, 200.0, 400.0)],
        "out_name": args.out.name, "fmu_name": args.fmu.name, "digest": runner.digest,
        "tolerance": settings.tolerance, "time_history_tolerance": TOLERANCE, "wall": wall,
        "n_runs": runner.computed + runner.from_cache,
        "where": describe(args.scheduler, args.workers) + (f", {runner.from_cache} tasks from the cache" if runner.from_cache else ""),
        "force_how": force_how(args),
        "python_diff": max(abs(crit[k]["v_python"] - crit[k]["v_linear"]) / crit[k]["v_linear"] for k in crit),
        "sim_vs_linear": max(abs(r.v_sim - r.v_linear) / r.v_linear for r in lin),
        "ediss_diff": float(np.nanmax(np.abs(cycles.energy_fmu_all_J - cycles.energy_loops_all_J)
                                      / cycles.energy_fmu_all_J)),
        "alpha_text": rp.alpha_text(full, raw["fig_chi"]),
        "hysteresis_text": rp.hysteresis_text(crit, chis),
        "harmonic_y0": paper.HARMONIC_STROKE["y0"],
        "method": args.method,
    }
    (args.out / "report.md").write_text(rp.report(ctx))
    print(f"wrote {args.out / 'report.md'}, {args.out / 'critical_speed.csv'} and "
          f"{len(list(args.out.glob('*.png')))} figures in {wall:.1f} s "
          f"({runner.computed} tasks computed, {runner.from_cache} from the cache)")
    return raw


def runner_starts(args):
    """The FMU's start values of its parameters, for the Python eigenvalue reference."""
    return start_values(args.fmu)


# --- the map ------------------------------------------------------------------------------------

def parameter_map(args):
    """`wheelset-hunting map`: the critical speed over a grid of parameters, and its heat map."""
    chis = args.chi or MAP_CHI
    names, grids = map_grid(args)
    settings = settings_from(args)
    args.out.mkdir(parents=True, exist_ok=True)
    points = [dict(zip(names, combo)) for combo in _product(grids)]
    specs, rows = [], []
    for chi in chis:
        for point in points:
            values = {**LAWS[args.law], "chi": chi}
            for name, value in point.items():
                values.update(expand(name, value))
            specs.append({"values": values, "settings": settings.as_dict()})
            rows.append({"chi": chi, **point})
    runner = make_runner(args)
    start = time.perf_counter()
    try:
        results = map_critical(runner, specs, f"map ({args.method})", args.method)
    finally:
        runner.close()
    for row, r in zip(rows, results):
        row.update({k: r[k] for k in ("v_linear", "v_sim", "v_amplitude_limit", "v_force_limit")})
        row["method"] = args.method
        row["v_nonlinear"] = r.get("v_nonlinear")
        row["v_limit"] = min(r["v_amplitude_limit"], r["v_force_limit"])
        row["amplitude_y_300_mm"] = r["at_300"]["amplitude_y"] * 1e3
        row["max_Y_300_kN"] = r["at_300"]["max_Y"] / 1e3
    table = pd.DataFrame(rows)
    table.to_csv(args.out / "map.csv", index=False)
    table.to_parquet(args.out / "map.parquet")
    figures = []
    x = names[0]
    y = names[1] if len(names) == 2 else "chi"
    for chi in (chis if len(names) == 2 else [None]):
        t = table if chi is None else table[table.chi == chi]
        title = f"{args.criterion}, base law {args.law}" + (f", chi = {chi:g}" if chi is not None else "")
        name = f"map_{args.criterion}" + (f"_chi{chi:g}" if chi is not None else "") + ".png"
        figures.append(fg.heat_map(args.out, t, x, y, args.criterion, title, name))
    written = [str(args.out / "map.csv"), "map.parquet", *figures]
    print(f"{len(specs)} points in {time.perf_counter() - start:.1f} s; wrote "
          f"{', '.join(written[:-1])} and {written[-1]}")
    return table


def _product(grids):
    import itertools

    return itertools.product(*grids)
