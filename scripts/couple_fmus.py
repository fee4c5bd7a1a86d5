#!/usr/bin/env python3
"""The generic master (wheelset_hunting.coupling) on the bogie of wheelset_hunting.topology:
two wheelsets at 30 m/s, the front one displaced 5 mm, on the bogie-frame FMU.

    .venv/bin/python scripts/couple_fmus.py            # 2 s at h = 1 ms
    .venv/bin/python scripts/couple_fmus.py --h 2e-3 --no-extrapolate
"""

import argparse

import numpy as np

from wheelset_hunting import coupling


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--h", type=float, default=1e-3, help="communication step [s]")
    parser.add_argument("--t-end", type=float, default=2.0)
    parser.add_argument("--no-extrapolate", action="store_true")
    args = parser.parse_args()
    result = coupling.cosimulate(h=args.h, t_end=args.t_end, extrapolate=not args.no_extrapolate)
    for q in coupling.RECORDED:
        signal = result[q]
        print(f"{q:10s} at {args.t_end:g} s: {signal[-1]: .4e}, peak |.| {np.abs(signal).max():.4e}")


if __name__ == "__main__":
    main()
