#!/usr/bin/env python3
"""Lateral alignment irregularity of the track from the ORE/ERRI B176 spectrum
(wheelset_hunting.track), as a CSV for the `track_y`/`track_yd` inputs of the wheelset FMU.

    .venv/bin/python scripts/track_irregularity.py --level high --v 83.33 --duration 20 \\
        --out out/track.csv
"""

import argparse

import numpy as np

from wheelset_hunting import track
from wheelset_hunting.fmu import start_values
from wheelset_hunting.paths import WHEELSET_FMU


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--level", choices=sorted(track.LEVELS), default="low")
    parser.add_argument("--v", type=float, default=None,
                        help="speed, m/s (default: the wheelset FMU's start value of v)")
    parser.add_argument("--duration", type=float, default=20.0, help="s")
    parser.add_argument("--dt", type=float, default=1e-3, help="sample interval, s")
    parser.add_argument("--delay", type=float, default=0.0,
                        help="s behind the front wheelset (rear: 2a/v)")
    parser.add_argument("--wavelength-min", type=float, default=3.0, help="m")
    parser.add_argument("--wavelength-max", type=float, default=120.0, help="m")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default="out/track.csv")
    args = parser.parse_args()
    if args.v is None:
        args.v = start_values(WHEELSET_FMU)["v"]
    t, y, yd = track.time_signal(args.v, args.duration, args.dt, args.delay, level=args.level,
                                 wavelength_min=args.wavelength_min,
                                 wavelength_max=args.wavelength_max, seed=args.seed)
    track.write_csv(args.out, t, y, yd)
    print(f"wrote {args.out}: {len(t)} samples, rms {np.std(y) * 1e3:.3f} mm, "
          f"peak {np.abs(y).max() * 1e3:.3f} mm")


if __name__ == "__main__":
    main()
