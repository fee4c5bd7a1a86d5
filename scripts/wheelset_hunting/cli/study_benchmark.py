"""Benchmark of the hunting study (issue 13): wall time of the paper and of a damper map.

The whole reproduction of the paper (`wheelset-hunting study --out DIR` as a process of its
own: imports, cluster, tasks, tables, figures, report) and the 60-point damper map (15 chi x
4 damper laws: linear, power alpha=1, power alpha=0, displacement-dependent; the cluster's
start-up included and also stated apart), each from an empty cache, the median of --repeat
runs; and the peak memory (max RSS) of each study worker after the map.

With --out DIR the CSVs of the last runs stay in DIR/paper and DIR/map; --baseline DIR
compares them with those of an earlier --out (critical speeds to 0.01 m/s, amplitudes and
forces to 1e-4 relative: wheelset_hunting.study.compare) and fails if any is over.
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting.cli.common import alias, count, field_default, fmu_argument
from wheelset_hunting.study.options import Options

MAP_LAWS = ["linear", "power", "power_alpha0", "displacement"]


def add_arguments(parser):
    parser.add_argument("--workers", type=count, default=field_default(Options, "workers"),
                        help="dask worker processes (default: %(default)s)")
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
    parser.add_argument("--skip-map", action="store_true", help="do not time the map")


def map_points():
    import numpy as np

    return [(law, float(chi)) for law in MAP_LAWS for chi in np.linspace(50, 400, 15)]


def map_specs():
    from wheelset_hunting.study import paper
    from wheelset_hunting.study.settings import Settings

    s = Settings().as_dict()
    return [{"values": paper.law_values(law, chi), "settings": s} for law, chi in map_points()]


def cpu_seconds() -> float:
    """User + system time of this process and of its children that ended (the study's
    process and the dask workers with it): the work, which a loaded machine spreads over a
    longer wall time."""
    import resource

    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def peak_rss_mb() -> float:
    """This process's peak resident memory [MB] (run on each worker)."""
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def time_map(workers, fmu, keep: Path | None):
    """(wall with the cluster's start-up, wall of the tasks alone, peak RSS of each worker,
    CPU seconds)."""
    import shutil
    import tempfile
    import time

    from wheelset_hunting.study import compare
    from wheelset_hunting.study.reproduction import map_critical
    from wheelset_hunting.study.runner import Runner

    cache = Path(tempfile.mkdtemp())
    cpu = cpu_seconds()
    start = time.perf_counter()
    runner = Runner(fmu, cache, "local", workers, progress=False)
    try:
        runner._connect()
        ready = time.perf_counter()
        results = map_critical(runner, map_specs(), "map")
        done = time.perf_counter()
        memory = sorted(runner.client.run(peak_rss_mb).values())
    finally:
        runner.close()
        shutil.rmtree(cache, ignore_errors=True)
    cpu = cpu_seconds() - cpu
    if keep:
        (keep / "map").mkdir(parents=True, exist_ok=True)
        compare.map_table(map_points(), results).to_csv(keep / "map" / "map.csv", index=False)
    return done - start, done - ready, memory, cpu


def time_paper(workers, fmu, keep: Path | None):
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
                    "--workers", str(workers), "--fmu", str(fmu), "--no-progress"],
                   check=True, stdout=subprocess.DEVNULL)
    wall, cpu = time.perf_counter() - start, cpu_seconds() - cpu
    if keep:
        (keep / "paper").mkdir(parents=True, exist_ok=True)
        for csv in out.glob("*.csv"):
            shutil.copy(csv, keep / "paper" / csv.name)
    shutil.rmtree(out, ignore_errors=True)
    return wall, cpu


def run(args):
    import statistics
    import sys
    import tempfile

    from wheelset_hunting.cli.common import UsageError
    from wheelset_hunting.study import compare

    timed = [kind for kind, skip in (("paper", args.skip_paper), ("map", args.skip_map)) if not skip]
    if not timed:
        raise UsageError("--skip-paper and --skip-map leave nothing to time")
    # Checked before the runs, which take minutes: the comparison comes at the end.
    for kind in timed if args.baseline else []:
        if not (args.baseline / kind).is_dir():
            raise UsageError(f"--baseline {args.baseline}: no folder {kind} of an earlier --out there")
    keep = args.out or (Path(tempfile.mkdtemp()) if args.baseline else None)
    papers, maps, tasks_only, memory, cpu_paper, cpu_map = [], [], [], [], [], []
    for _ in range(args.repeat):  # alternating, so that a change of the machine's load hits both
        if not args.skip_paper:
            wall, cpu = time_paper(args.workers, args.fmu, keep)
            papers.append(wall)
            cpu_paper.append(cpu)
        if not args.skip_map:
            wall, alone, rss, cpu = time_map(args.workers, args.fmu, keep)
            maps.append(wall)
            cpu_map.append(cpu)
            tasks_only.append(alone)
            memory = rss

    def stats(walls):
        return f"median {statistics.median(walls):6.1f} s (runs: {', '.join(f'{w:.1f}' for w in walls)})"

    print(f"{args.workers} dask workers, empty cache, {args.fmu}, load average at the end "
          f"{Path('/proc/loadavg').read_text().split()[0]}")
    if papers:
        print(f"paper (wheelset-hunting study --out DIR, 15 chi): {stats(papers)}; CPU {stats(cpu_paper)}")
    if maps:
        print(f"map ({len(map_specs())} points: 15 chi x {', '.join(MAP_LAWS)}): {stats(maps)}; "
              f"tasks alone (cluster up) {stats(tasks_only)}; CPU {stats(cpu_map)}")
        print("peak memory (max RSS) of each study worker after the map: "
              + ", ".join(f"{m:.0f} MB" for m in memory))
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
