"""The generic masters on a system of FMUs: fixed-step Jacobi or error-controlled.

The fixed-step Jacobi master (wheelset_hunting.coupling) or, with --adaptive, the
error-controlled one (wheelset_hunting.adaptive), on the system of `system()`: the bogie of
wheelset_hunting.topology, two wheelsets at 30 m/s, the front one displaced 5 mm, on the
bogie-frame FMU (for your own system, call coupling.cosimulate or adaptive.cosimulate with
your units and connections). With --out DIR both write DIR/result.csv (time and the recorded
outputs at every accepted communication point) and DIR/summary.json (steps, rejected,
mean_step_s, wall_s).
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting import adaptive, coupling
from wheelset_hunting.cli.common import alias, keyword_default, positive


def add_arguments(parser):
    parser.add_argument("--stop-time", type=positive,
                        default=keyword_default(coupling.cosimulate, "t_end"),
                        help="end of the run in s (default: %(default)s)")
    alias(parser, "--t-end", dest="stop_time", type=positive)
    parser.add_argument("--step", type=positive,
                        default=keyword_default(coupling.cosimulate, "h"),
                        help="fixed communication step in s; where it does not divide the end "
                             "time, the last step is shorter (default: %(default)s)")
    alias(parser, "--h", dest="step", type=positive)
    parser.add_argument("--no-extrapolate", action="store_true",
                        help="fixed step: hold the inputs over the step instead of ramping them "
                             "with the output derivatives")
    parser.add_argument("--adaptive", action="store_true",
                        help="error-controlled communication step (rollback of every unit) "
                             "instead of the fixed step")
    parser.add_argument("--tolerance", type=positive,
                        default=keyword_default(adaptive.cosimulate, "tol"),
                        help="with --adaptive: the tolerance of the coupling error estimate "
                             "(default: %(default)s)")
    alias(parser, "--tol", dest="tolerance", type=positive)
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for result.csv and summary.json (default: none written)")


def system():
    """The units, connections and recorded outputs to couple: the bogie."""
    from wheelset_hunting import topology

    return coupling.bogie_units(), topology.connections(), coupling.RECORDED


def run(args):
    import time

    import numpy as np

    units, connections, recorded = system()
    if args.adaptive:
        result = adaptive.cosimulate(units, connections, tol=args.tolerance, t_end=args.stop_time,
                                     recorded=recorded)
    else:
        started = time.perf_counter()
        signals = coupling.cosimulate(units, connections, h=args.step, t_end=args.stop_time,
                                      extrapolate=not args.no_extrapolate, recorded=recorded)
        result = adaptive.Result(signals, 0, 0, time.perf_counter() - started,
                                 np.diff(signals["time"]))
    reached = result.signals["time"][-1]  # the time of the last point, not the one asked for
    for q in recorded:
        signal = result.signals[q]
        print(f"{q:10s} at {reached:g} s: {signal[-1]: .4e}, "
              f"peak |.| {np.abs(signal).max():.4e}")
    summary = result.summary()
    print(f"{summary['steps']} steps ({summary['rejected']} rejected), mean step "
          f"{summary['mean_step_s']:.3g} s, {summary['wall_s']:.2f} s")
    if args.out:
        print(f"wrote {result.write(args.out)}/result.csv, summary.json")
