#!/usr/bin/env python3
"""Every master of the bogie (libcosim, fmpy's SSP runner, Ecos, plain, extrapolated and
Gauss-Seidel Jacobi, the adaptive master) against the monolithic bogie: error, steps and
wall time, and the largest step of each that keeps the error under 1%
(wheelset_hunting.master_table). The successor of `scripts/bogie_ssp.py --compare`.

    .venv/bin/python scripts/compare_masters.py                 # the README's table, ~4 min
    .venv/bin/python scripts/compare_masters.py --steps 1e-3 --tols 1e-4 --masters Jacobi
    .venv/bin/python scripts/compare_masters.py --hunting       # 35 m/s, 40 s: cycle amplitude
"""

import argparse
import json

from wheelset_hunting import master_table as mt
from wheelset_hunting.coupling import BOGIE_SPEED


def floats(text):
    return [float(x) for x in text.split(",")]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reference", choices=("auto", "fmu", "binary"), default="auto",
                        help="the monolithic reference: build/BogieHunting.fmu, "
                             "target/release/bogie-reference, or the FMU if it is built")
    parser.add_argument("--t-end", type=float, default=2.0)
    parser.add_argument("--v", type=float, default=BOGIE_SPEED)
    parser.add_argument("--steps", type=floats, default=None,
                        help="communication steps of the fixed-step masters, comma-separated "
                             "(default 1e-4 .. 1e-2)")
    parser.add_argument("--tols", type=floats, default=list(mt.TOLERANCES),
                        help="tolerances of the adaptive master (default 1e-3,1e-4,1e-5)")
    parser.add_argument("--masters", type=lambda s: s.split(","),
                        default=list(mt.FIXED_STEP_MASTERS),
                        help="fixed-step masters, comma-separated: "
                             + ", ".join(mt.FIXED_STEP_MASTERS))
    parser.add_argument("--hunting", action="store_true",
                        help="instead: the adaptive master at 35 m/s over 40 s, the hunting "
                             "cycle's amplitude against the reference's")
    parser.add_argument("--hunting-v", type=float, default=35.0)
    parser.add_argument("--hunting-t-end", type=float, default=40.0)
    parser.add_argument("--tol", type=float, default=1e-4, help="TOL of the --hunting run")
    args = parser.parse_args(argv)
    if args.hunting:
        cycle = mt.hunting_cycle(args.hunting_v, args.hunting_t_end, tol=args.tol,
                                 source=args.reference)
        print(json.dumps(cycle, indent=2))
        return
    unknown = set(args.masters) - set(mt.FIXED_STEP_MASTERS)
    if unknown:
        parser.error(f"unknown masters {sorted(unknown)}")

    def progress(m):
        print(f"  {m.master} at {m.setting:g}: error {m.error:.3g}, {m.steps} steps, "
              f"{m.wall_s:.1f} s", flush=True)

    source, measurements = mt.measure(args.t_end, v=args.v, steps=args.steps,
                                      tolerances=args.tols, masters=args.masters,
                                      source=args.reference, progress=progress)
    print(f"\nreference: {source}\n")
    print(mt.markdown(measurements))


if __name__ == "__main__":
    main()
