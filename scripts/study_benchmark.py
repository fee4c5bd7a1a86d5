#!/usr/bin/env python3
"""Benchmark of the hunting study: wall time of the full reproduction of the paper and of the
critical-speed map (15 chi x 4 damper laws: linear, power alpha=1, power alpha=0,
displacement-dependent), serially in this process and on a dask LocalCluster, with the
number of simulations per second. Every run starts from an empty cache, so nothing is reused.

  .venv/bin/python scripts/study_benchmark.py [--workers 2] [--skip-serial]
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

import wheelset_hunting.fmu as fmu_module
from wheelset_hunting.paths import WHEELSET_FMU
from wheelset_hunting.study import analysis as an
from wheelset_hunting.study import paper
from wheelset_hunting.study import reproduction
from wheelset_hunting.study.runner import Runner

MAP_LAWS = ["linear", "power", "power_alpha0", "displacement"]


class CountingModel(fmu_module.Fmu):
    """Counts the simulations (every start of the FMU instance is one run) of the serial
    runs, which use this process's instance; the dask runs execute the same tasks."""

    runs = 0

    def start(self, values, tolerance=fmu_module.TOLERANCE):
        CountingModel.runs += 1
        super().start(values, tolerance)


fmu_module.Fmu = CountingModel


def map_specs():
    chis = np.linspace(50, 400, 15)
    s = an.Settings().as_dict()
    return [{"values": paper.law_values(law, chi), "settings": s} for law in MAP_LAWS for chi in chis]


def time_map(scheduler, workers, fmu):
    cache = Path(tempfile.mkdtemp())
    runner = Runner(fmu, cache, scheduler, workers, progress=False)
    try:
        if scheduler != "serial":
            runner.map("history", [{"values": paper.law_values("linear", 100), "v": 60.0,
                                    "ic": an.PAPER_IC, "t_end": 0.1, "step": 0.01}])  # start-up
        start = time.perf_counter()
        runner.map("critical", map_specs())
        return time.perf_counter() - start
    finally:
        runner.close()
        shutil.rmtree(cache, ignore_errors=True)


def time_reproduction(scheduler, workers, fmu):
    """The whole of `study.py --out DIR` (cluster start-up included), empty cache."""
    out = Path(tempfile.mkdtemp())
    options = reproduction.Options(out=out, scheduler=scheduler, workers=workers,
                                   no_progress=True, fmu=fmu)
    start = time.perf_counter()
    reproduction.reproduce(options)
    wall = time.perf_counter() - start
    shutil.rmtree(out, ignore_errors=True)
    return wall


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--fmu", type=Path, default=WHEELSET_FMU)
    args = parser.parse_args()
    results = {}
    for scheduler, workers in (("serial", 1), ("local", args.workers)):
        CountingModel.runs = 0
        t_map = time_map(scheduler, workers, args.fmu)
        runs_map = CountingModel.runs
        CountingModel.runs = 0
        t_all = time_reproduction(scheduler, workers, args.fmu)
        runs_all = CountingModel.runs
        results[scheduler] = (t_all, t_map, runs_all, runs_map)
    n_all, n_map = results["serial"][2], results["serial"][3]
    print(f"map: {len(map_specs())} points (15 chi x {len(MAP_LAWS)} laws: {', '.join(MAP_LAWS)}), "
          f"{n_map} simulations; reproduction: {n_all} simulations")
    for scheduler, (t_all, t_map, _, _) in results.items():
        label = "serial" if scheduler == "serial" else f"dask, {args.workers} workers"
        print(f"{label:>16}: reproduction {t_all:6.1f} s ({n_all / t_all:5.0f} sim/s) | "
              f"map {t_map:6.1f} s ({n_map / t_map:5.0f} sim/s)")
    s, d = results["serial"], results["local"]
    print(f"speed-up with {args.workers} workers: reproduction x{s[0] / d[0]:.2f}, map x{s[1] / d[1]:.2f}")


if __name__ == "__main__":
    main()
