#!/usr/bin/env python3
"""The generic masters on the units and connections below: the fixed-step Jacobi master
(wheelset_hunting.coupling) or the error-controlled one (wheelset_hunting.adaptive). As
given, the bogie of wheelset_hunting.topology: two wheelsets at 30 m/s, the front one
displaced 5 mm, on the bogie-frame FMU.

    .venv/bin/python scripts/couple_fmus.py            # fixed step, 2 s at h = 1 ms
    .venv/bin/python scripts/couple_fmus.py --h 2e-3 --no-extrapolate
    .venv/bin/python scripts/couple_fmus.py --adaptive --tol 1e-4 --out out/adaptive

With --out DIR both write DIR/result.csv (time and the recorded outputs at every accepted
communication point) and DIR/summary.json (steps, rejected, mean_step_s, wall_s).
"""

import argparse
import time

import numpy as np

from wheelset_hunting import adaptive, coupling, topology

# Your own system: replace these two tables. UNITS: {name: coupling.Unit(FMU file, {start
# value name: value})}; CONNECTIONS: ("unit.output", "unit.input") pairs or
# topology.Connection. RECORDED: the outputs written to result.csv.
UNITS = coupling.bogie_units()
CONNECTIONS = topology.connections()
RECORDED = coupling.RECORDED


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--t-end", type=float, default=2.0)
    parser.add_argument("--h", type=float, default=1e-3, help="fixed communication step [s]")
    parser.add_argument("--no-extrapolate", action="store_true",
                        help="fixed step: hold the inputs over the step")
    parser.add_argument("--adaptive", action="store_true",
                        help="error-controlled communication step (rollback of every unit)")
    parser.add_argument("--tol", type=float, default=1e-4,
                        help="--adaptive: the tolerance of the coupling error estimate")
    parser.add_argument("--out", help="folder for result.csv and summary.json")
    args = parser.parse_args(argv)
    if args.adaptive:
        result = adaptive.cosimulate(UNITS, CONNECTIONS, tol=args.tol, t_end=args.t_end,
                                     recorded=RECORDED)
    else:
        started = time.perf_counter()
        signals = coupling.cosimulate(UNITS, CONNECTIONS, h=args.h, t_end=args.t_end,
                                      extrapolate=not args.no_extrapolate, recorded=RECORDED)
        result = adaptive.Result(signals, 0, 0, time.perf_counter() - started,
                                 np.diff(signals["time"]))
    for q in RECORDED:
        signal = result.signals[q]
        print(f"{q:10s} at {args.t_end:g} s: {signal[-1]: .4e}, "
              f"peak |.| {np.abs(signal).max():.4e}")
    summary = result.summary()
    print(f"{summary['steps']} steps ({summary['rejected']} rejected), mean step "
          f"{summary['mean_step_s']:.3g} s, {summary['wall_s']:.2f} s")
    if args.out:
        print(f"wrote {result.write(args.out)}/result.csv, summary.json")


if __name__ == "__main__":
    main()
