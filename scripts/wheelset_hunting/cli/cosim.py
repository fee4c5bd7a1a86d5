"""The bogie co-simulated with fmpy: each master's coupling error against the reference.

Two wheelset FMUs and the frame FMU, coupled by the masters of wheelset_hunting.bogie_cosim
(Jacobi, Jacobi with outputs first, extrapolated Jacobi, Gauss-Seidel), each against the
monolithic Rust reference (run at 1e-4 s) for communication steps h = 1e-4 .. 1e-2 s.
"""

from __future__ import annotations

from wheelset_hunting.cli.common import (FmuRefused, UsageError, alias, finite, fmu_argument,
                                         positive)
from wheelset_hunting.coupling import BOGIE_SPEED
from wheelset_hunting.paths import FRAME_FMU, WHEELSET_FMU

REFERENCE_STEP = 1e-4
"""The step of the monolithic reference; each master's points are compared at its samples."""


def add_arguments(parser):
    fmu_argument(parser, WHEELSET_FMU, "the wheelset .fmu (front and rear)")
    fmu_argument(parser, FRAME_FMU, "the bogie-frame .fmu", flag="--frame-fmu")
    parser.add_argument("--v", type=finite, default=BOGIE_SPEED,
                        help="speed in m/s; the default frame has no yaw damper: linear critical "
                             "speed 31.5 m/s (default: %(default)s)")
    parser.add_argument("--stop-time", type=positive, default=2.0,
                        help="end of each run in s, a multiple of the reference's step "
                             f"{REFERENCE_STEP:g} s (default: %(default)s)")
    alias(parser, "--t-end", dest="stop_time", type=positive)


def run(args):
    from itertools import takewhile

    from wheelset_hunting import bogie_cosim as bc

    samples = args.stop_time / REFERENCE_STEP
    if abs(samples - round(samples)) > 1e-6:
        raise UsageError(f"--stop-time {args.stop_time:g} is not a multiple of the reference's "
                         f"step {REFERENCE_STEP:g} s")
    bc.check(str(args.fmu), v=args.v, frame_fmu=str(args.frame_fmu))
    ref = bc.reference(args.stop_time, REFERENCE_STEP, v=args.v)
    print(f"v = {args.v} m/s, {args.stop_time} s, paper's displacement-dependent dampers, "
          "front y0 = 5 mm")
    print("| h [s] | " + " | ".join(bc.METHODS) + " |")
    print("|---" * (len(bc.METHODS) + 1) + "|")
    table = {method: [] for method in bc.METHODS}
    for h in bc.STEPS:
        for method in bc.METHODS:
            try:
                result = bc.cosimulate(str(args.fmu), method, h, args.stop_time, v=args.v,
                                       frame_fmu=str(args.frame_fmu))
                error = bc.coupling_error(result, ref)
            except FmuRefused as failure:  # a diverging master (a refused step) is a result too
                error = float("inf")
                print(f"  {method} at h = {h}: {failure}")
            table[method].append(error)
        print(f"| {h:g} | " + " | ".join(f"{table[m][-1]:.2e}" for m in bc.METHODS) + " |")
    for method in bc.METHODS:
        # The largest step such that it and every smaller tested step stay under 1%.
        under = [h for h, _ in zip(bc.STEPS, takewhile(lambda e: e < 0.01, table[method]))]
        print(f"largest tested step with error < 1%, {method}: {under[-1] if under else 'none'}")
