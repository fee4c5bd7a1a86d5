"""Benchmark of the hunting study (issues 13 and 27): wall time of the paper, of its
critical-speed table, of a damper map, of the contact study and of the bogie's table, by each
method (`--method continuation` and `--method simulation`) side by side in one run.

- the whole reproduction of the paper (`wheelset-hunting study --out DIR` as a process of its
  own: imports, workers, tasks, tables, figures, report);
- the paper's critical-speed table (critical_speed.csv: 15 chi x the study's five laws) and
  the 60-point damper map (15 chi x 4 damper laws: linear, power alpha=1, power alpha=0,
  displacement-dependent): their tasks on the workers already up (the study's local pool), and with their start-up; the
  peak memory (max RSS) of each worker after them;
- the contact study for 15 chi (`wheelset-hunting contact`) and the bogie's table
  (`wheelset-hunting bogie`), each as a process of its own, with where the continuation's
  time goes (branches, cycles, flow maps, Newton iterations) and how far the two methods'
  critical speeds differ.

Each from an empty cache, the median of --repeat runs, alternating; the ratio simulation /
continuation of the medians. With --out DIR the CSVs of the last runs stay in DIR (paper,
map and the simulation's; `*_continuation` for the continuation's); --baseline DIR compares
the simulation's paper and map with those of an earlier --out (critical speeds to 0.01 m/s,
amplitudes and forces to 1e-4 relative: wheelset_hunting.study.compare) and fails if any is
over.
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting.cli.common import alias, count, field_default, fmu_argument, name_list
from wheelset_hunting.study.options import METHODS, Options

MAP_LAWS = ["linear", "power", "power_alpha0", "displacement"]
METHODS_OF = {"paper": METHODS, "table": METHODS, "map": METHODS, "contact": METHODS,
              "bogie": METHODS}
"""The methods each study is timed by."""


def add_arguments(parser):
    parser.add_argument("--workers", type=count, default=field_default(Options, "workers"),
                        help="worker processes (default: %(default)s)")
    parser.add_argument("--repeat", type=count, default=1,
                        help="runs of each, alternating; the median is reported (default: %(default)s)")
    fmu_argument(parser, field_default(Options, "fmu"), "the wheelset .fmu")
    parser.add_argument("--out", type=Path, default=None,
                        help="keep the CSVs of the last runs in OUT/paper and OUT/map "
                             "(default: not kept)")
    alias(parser, "--keep", dest="out", type=Path)
    parser.add_argument("--baseline", type=Path, default=None,
                        help="the --out folder of an earlier run to compare with (default: none)")
    parser.add_argument("--skip-paper", action="store_true", help="do not time the paper")
    parser.add_argument("--skip-table", action="store_true",
                        help="do not time the paper's critical-speed table alone")
    parser.add_argument("--skip-map", action="store_true", help="do not time the map")
    parser.add_argument("--skip-contact", action="store_true",
                        help="do not time the contact study (15 chi)")
    parser.add_argument("--skip-bogie", action="store_true", help="do not time the bogie's table")
    parser.add_argument("--methods", type=name_list, default=list(METHODS),
                        help="the methods to time side by side, where a study has them "
                             "(default: " + ",".join(METHODS) + ")")


def map_points():
    import numpy as np

    return [(law, float(chi)) for law in MAP_LAWS for chi in np.linspace(50, 400, 15)]


def table_points():
    """The paper's critical-speed table (critical_speed.csv): its 15 chi x the five laws of
    the study (the paper's four and the power law with alpha = 0 of eq. 6)."""
    from wheelset_hunting.study import paper
    from wheelset_hunting.study.reproduction import DEFAULT_CHI

    return [(law, float(chi)) for law in paper.LAW_ORDER for chi in DEFAULT_CHI]


def specs_of(points):
    from wheelset_hunting.study import paper
    from wheelset_hunting.study.settings import Settings

    s = Settings().as_dict()
    return [{"values": paper.law_values(law, chi), "settings": s} for law, chi in points]


def cpu_seconds() -> float:
    """User + system time of this process and of its children that ended (the study's
    process and the worker processes with it): the work, which a loaded machine spreads over a
    longer wall time."""
    import resource

    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def time_tasks(workers, fmu, keep: Path | None, method: str, kind: str):
    """The critical speeds of the points of `kind` ('map': `map_points`, 'table':
    `table_points`) by `method` on a new pool of workers, empty cache: (wall with the
    workers' start-up, wall of the tasks alone, peak RSS of each worker, CPU seconds)."""
    import shutil
    import tempfile
    import time

    from wheelset_hunting.study import compare
    from wheelset_hunting.study.reproduction import map_critical
    from wheelset_hunting.study.runner import Runner

    points = map_points() if kind == "map" else table_points()
    cache = Path(tempfile.mkdtemp())
    cpu = cpu_seconds()
    start = time.perf_counter()
    runner = Runner(fmu, cache, "local", workers, progress=False)
    try:
        runner.start()
        ready = time.perf_counter()
        results = map_critical(runner, specs_of(points), kind, method)
        done = time.perf_counter()
        memory = runner.worker_peak_memory_mb()
    finally:
        runner.close()
        shutil.rmtree(cache, ignore_errors=True)
    cpu = cpu_seconds() - cpu
    if keep:
        # The baseline comparison (--baseline) reads the simulation's map, as before.
        folder = keep / kind if method == "simulation" else keep / f"{kind}_{method}"
        folder.mkdir(parents=True, exist_ok=True)
        compare.map_table(points, results).to_csv(folder / f"{kind}.csv", index=False)
    return done - start, done - ready, memory, cpu


def time_paper(workers, fmu, keep: Path | None, method: str = "simulation"):
    """`wheelset-hunting study --out DIR` as a new process, empty cache: its wall time and
    CPU seconds."""
    import shutil
    import subprocess
    import sys
    import tempfile
    import time

    out = Path(tempfile.mkdtemp())
    cpu = cpu_seconds()
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "wheelset_hunting.cli", "study", "--out", str(out),
                    "--workers", str(workers), "--fmu", str(fmu), "--no-progress",
                    "--method", method], check=True, stdout=subprocess.DEVNULL)
    wall, cpu = time.perf_counter() - start, cpu_seconds() - cpu
    if keep:
        # The baseline comparison (--baseline) reads the simulation's tables, as before.
        folder = keep / "paper" if method == "simulation" else keep / f"paper_{method}"
        folder.mkdir(parents=True, exist_ok=True)
        for csv in out.glob("*.csv"):
            shutil.copy(csv, folder / csv.name)
    shutil.rmtree(out, ignore_errors=True)
    return wall, cpu


def time_subcommand(argv: list[str], keep: Path | None, name: str):
    """`wheelset-hunting ARGV --out DIR` as a new process (imports, cluster or pool, tasks,
    tables, figures, report), empty cache: (wall, CPU seconds, the output folder's CSVs as
    {name: DataFrame}); the CSVs also copied to keep/NAME."""
    import shutil
    import subprocess
    import sys
    import tempfile
    import time

    import pandas as pd

    out = Path(tempfile.mkdtemp())
    cpu = cpu_seconds()
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "wheelset_hunting.cli", *argv, "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall, cpu = time.perf_counter() - start, cpu_seconds() - cpu
    tables = {csv.name: pd.read_csv(csv) for csv in out.glob("*.csv")}
    if keep:
        (keep / name).mkdir(parents=True, exist_ok=True)
        for csv in out.glob("*.csv"):
            shutil.copy(csv, keep / name / csv.name)
    shutil.rmtree(out, ignore_errors=True)
    return wall, cpu, tables


def time_contact(workers, fmu, keep, method):
    return time_subcommand(["contact", "--workers", str(workers), "--fmu", str(fmu),
                            "--no-progress", "--method", method], keep, f"contact-{method}")


def time_bogie(workers, fmu, keep, method):
    extra = ["--workers", str(workers)] if method == "continuation" else []  # the reference: serial
    return time_subcommand(["bogie", "--method", method, *extra], keep, f"bogie-{method}")


def where_the_time_goes(costs) -> str:
    """One line from branches_contact.csv or branches_bogie.csv of a continuation run."""
    its = (costs.newton_mean * costs.points).sum() / costs.points.sum()
    return (f"{len(costs)} branches, {costs.points.sum()} cycles ({costs.points.mean():.0f} a "
            f"branch), {costs.evaluations.sum()} flow maps ({costs.evaluations.sum() / costs.points.sum():.0f} "
            f"a cycle, with the Jacobian's 2n + 3 a Newton iteration and the points solved on "
            f"the branch), {its:.2f} Newton iterations a cycle; {costs.seconds.sum():.1f} s in "
            f"the branches' tasks (CPU, all workers), the slowest {costs.seconds.max():.1f} s")


def agreement(kind, tables: dict) -> list[str]:
    """How far the methods' critical speeds differ (continuation against simulation)."""
    if not {"continuation", "simulation"} <= set(tables):
        return []
    if kind == "contact":
        from wheelset_hunting.study.contact_continuation import compare_tables

        name = "critical_speed_contact.csv"
        both = compare_tables(tables["continuation"][name], tables["simulation"][name])
        columns = {"v_nonlinear": both.dv_nonlinear, "v_linear": both.dv_linear}
        where = both
    else:
        from wheelset_hunting.bogie_continuation import compare_tables

        name = "bogie_critical.csv"
        both = compare_tables(tables["continuation"][name], tables["simulation"][name])
        columns = {c: both[f"d{c}"] for c in ("v_linear", "v_cycle", "v_amplitude_limit",
                                               "v_force_limit", "v_nonlinear")}
        where = both
    lines = []
    for column, diff in columns.items():
        finite = diff.replace([float("inf"), -float("inf")], float("nan"))
        both_inf = diff.isna() & where[f"{column}_continued"].eq(where[f"{column}_simulated"])
        ok = finite.abs().le(0.01) | both_inf
        near = finite.abs().le(0.05) | both_inf
        k = finite.abs().idxmax() if finite.notna().any() else None
        worst = (f"; largest {finite.abs().max():.3f} m/s ({where.law[k]}, chi {where.chi[k]:g}"
                 + (f", {where.vehicle[k]}" if "vehicle" in where else "") + ")") if k is not None else ""
        lines.append(f"  {column}: within 0.01 m/s for {int(ok.sum())} of {len(diff)}, within "
                     f"0.05 for {int(near.sum())}{worst}")
    return lines


def run(args):
    import statistics
    import sys
    import tempfile

    from wheelset_hunting.cli.common import UsageError
    from wheelset_hunting.study import compare

    for method in args.methods:
        if method not in METHODS:
            raise UsageError(f"--methods: unknown method {method!r}; the methods are {', '.join(METHODS)}")
    skips = (("paper", args.skip_paper), ("table", args.skip_table), ("map", args.skip_map),
             ("contact", args.skip_contact), ("bogie", args.skip_bogie))
    studies = [kind for kind, skip in skips if not skip]
    if not studies:
        raise UsageError("--skip-paper, --skip-table, --skip-map, --skip-contact and --skip-bogie "
                         "leave nothing to time")
    # The baseline's folders: the simulation's paper and map.
    timed = [kind for kind in studies if kind in ("paper", "map") and "simulation" in args.methods]
    # Checked before the runs, which take minutes: the comparison comes at the end.
    for kind in timed if args.baseline else []:
        if not (args.baseline / kind).is_dir():
            raise UsageError(f"--baseline {args.baseline}: no folder {kind} of an earlier --out there")
    keep = args.out or (Path(tempfile.mkdtemp()) if args.baseline else None)
    load_at_start = Path("/proc/loadavg").read_text().split()[:3]
    papers = {m: [] for m in args.methods if m in METHODS_OF["paper"]}
    grids = {kind: {m: [] for m in args.methods if m in METHODS_OF[kind]}
             for kind in ("table", "map") if kind in studies}
    memory = {}
    by_method = {kind: {m: [] for m in args.methods if m in METHODS_OF[kind]}
                 for kind in ("contact", "bogie") if kind in studies}
    tables = {kind: {} for kind in by_method}
    timers = {"contact": time_contact, "bogie": time_bogie}
    for _ in range(args.repeat):  # alternating, so that a change of the machine's load hits both
        for method in papers if not args.skip_paper else ():
            papers[method].append(time_paper(args.workers, args.fmu, keep, method))
        for kind, runs in grids.items():
            for method in runs:
                wall, alone, rss, cpu = time_tasks(args.workers, args.fmu, keep, method, kind)
                runs[method].append((wall, alone, cpu))
                memory[(kind, method)] = rss
        for kind, runs in by_method.items():
            for method in runs:
                wall, cpu, found = timers[kind](args.workers, args.fmu, keep, method)
                runs[method].append((wall, cpu))
                tables[kind][method] = found

    def stats(walls):
        return f"median {statistics.median(walls):6.1f} s (runs: {', '.join(f'{w:.1f}' for w in walls)})"

    print(f"{args.workers} worker processes, empty cache, {args.fmu}, load average at the start "
          f"{' '.join(load_at_start)}")
    def side_by_side(label, runs):
        """Each method's medians of (wall, CPU) runs, and their ratio where both ran."""
        print(f"{label}:")
        for method, walls in runs.items():
            print(f"  {method:12s}: {stats([w for w, _ in walls])}; CPU {stats([c for _, c in walls])}")
        if {"continuation", "simulation"} <= set(runs):
            ratio = (statistics.median(w for w, _ in runs["simulation"])
                     / statistics.median(w for w, _ in runs["continuation"]))
            print(f"  simulation / continuation: {ratio:.1f} times the wall time")

    if not args.skip_paper and papers:
        side_by_side("paper (wheelset-hunting study --out DIR, 15 chi, with its figures)", papers)
    for kind, runs in grids.items():
        points = map_points() if kind == "map" else table_points()
        laws = MAP_LAWS if kind == "map" else sorted({law for law, _ in points}, key=[p[0] for p in points].index)
        print(f"{kind} ({len(points)} points: 15 chi x {', '.join(laws)}), the tasks alone on the "
              "workers up (their start-up apart):")
        for method, walls in runs.items():
            print(f"  {method:12s}: tasks {stats([a for _, a, _ in walls])}; with the start-up "
                  f"{stats([w for w, _, _ in walls])}; CPU {stats([c for _, _, c in walls])}")
        if {"continuation", "simulation"} <= set(runs):
            ratio = (statistics.median(a for _, a, _ in runs["simulation"])
                     / statistics.median(a for _, a, _ in runs["continuation"]))
            print(f"  simulation / continuation: {ratio:.1f} times the tasks' wall time")
        for method in runs:
            print(f"  peak memory (max RSS) of each worker after the {method}: "
                  + ", ".join(f"{m:.0f} MB" for m in memory[(kind, method)]))
    for kind, runs in by_method.items():
        label = ("contact study (wheelset-hunting contact, 15 chi x 4 laws)" if kind == "contact"
                 else "bogie's table (wheelset-hunting bogie, 5 chi x 2 laws x bogie and wheelset)")
        side_by_side(label, runs)
        costs = tables[kind].get("continuation", {}).get(f"branches_{kind}.csv")
        if costs is not None:
            print("  where the continuation's time goes: " + where_the_time_goes(costs))
        for line in agreement(kind, tables[kind]):
            print(line)
    print(f"load average at the end: {' '.join(Path('/proc/loadavg').read_text().split()[:3])}")
    if args.baseline:
        deviations = [d for kind in timed
                      for d in compare.compare_dirs(keep / kind, args.baseline / kind)]
        for d in deviations:
            print(d)
        for kind in ("speed", "amplitude"):
            worst = max((d for d in deviations if d.kind == kind), key=lambda d: d.worst, default=None)
            if worst:
                print(f"worst {kind}: {worst}")
        if not all(d.ok for d in deviations):
            sys.exit("deviations over the tolerance")
