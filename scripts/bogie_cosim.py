#!/usr/bin/env python3
"""The bogie co-simulated with fmpy (two wheelset FMUs and the frame FMU, the masters of
wheelset_hunting.bogie_cosim): the coupling error of each master against the monolithic
reference for h = 1e-4 .. 1e-2 s.

    .venv/bin/python scripts/bogie_cosim.py [--v 30] [--t-end 2]
"""

import argparse
from itertools import takewhile

from wheelset_hunting import bogie_cosim as bc
from wheelset_hunting.coupling import BOGIE_SPEED
from wheelset_hunting.paths import FRAME_FMU, WHEELSET_FMU


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default=str(WHEELSET_FMU))
    parser.add_argument("--frame-fmu", default=str(FRAME_FMU))
    parser.add_argument("--v", type=float, default=BOGIE_SPEED,
                        help="m/s; the default frame has no yaw damper: linear critical speed 31.5 m/s")
    parser.add_argument("--t-end", type=float, default=2.0)
    args = parser.parse_args()
    ref = bc.reference(args.t_end, 1e-4, v=args.v)
    print(f"v = {args.v} m/s, {args.t_end} s, paper's displacement-dependent dampers, "
          "front y0 = 5 mm")
    print("| h [s] | " + " | ".join(bc.METHODS) + " |")
    print("|---" * (len(bc.METHODS) + 1) + "|")
    table = {method: [] for method in bc.METHODS}
    for h in bc.STEPS:
        for method in bc.METHODS:
            try:
                run = bc.cosimulate(args.fmu, method, h, args.t_end, v=args.v,
                                    frame_fmu=args.frame_fmu)
                error = bc.coupling_error(run, ref)
            except Exception as failure:  # noqa: BLE001 - a diverging master is a result too
                error = float("inf")
                print(f"  {method} at h = {h}: {failure}")
            table[method].append(error)
        print(f"| {h:g} | " + " | ".join(f"{table[m][-1]:.2e}" for m in bc.METHODS) + " |")
    for method in bc.METHODS:
        # The largest step such that it and every smaller tested step stay under 1%.
        under = [h for h, _ in zip(bc.STEPS, takewhile(lambda e: e < 0.01, table[method]))]
        print(f"largest tested step with error < 1%, {method}: {under[-1] if under else 'none'}")


if __name__ == "__main__":
    main()
