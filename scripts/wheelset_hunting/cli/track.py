"""A lateral alignment irregularity of the track, as a CSV for the wheelset FMU's inputs.

From the ORE/ERRI B176 spectrum (wheelset_hunting.track): the columns time, track_y,
track_yd for the `track_y`/`track_yd` inputs. Example: wheelset-hunting track --level high
--v 83.33 --stop-time 20 --out out/track.csv
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting import track
from wheelset_hunting.cli.common import (UsageError, alias, finite, fmu_file, keyword_default,
                                         positive)
from wheelset_hunting.paths import WHEELSET_FMU


def add_arguments(parser):
    parser.add_argument("--level", choices=sorted(track.LEVELS), default=keyword_default(track.harmonics, "level"),
                        help="the spectrum's level (default: %(default)s)")
    parser.add_argument("--v", type=positive, default=None,
                        help="speed in m/s (default: the FMU's start value of v)")
    parser.add_argument("--fmu", type=Path, default=WHEELSET_FMU, metavar="FILE",
                        help="the wheelset .fmu whose start value of v is the default speed, "
                             "read only without --v (default: %(default)s)")
    parser.add_argument("--stop-time", type=positive, default=20.0,
                        help="end of the signal in s (default: %(default)s)")
    alias(parser, "--duration", dest="stop_time", type=positive)
    parser.add_argument("--step", type=positive, default=1e-3,
                        help="sample interval in s (default: %(default)s)")
    alias(parser, "--dt", dest="step", type=positive)
    parser.add_argument("--delay", type=finite, default=keyword_default(track.time_signal, "delay"),
                        help="time behind the front wheelset in s (the rear one: 2a/v) "
                             "(default: %(default)s)")
    parser.add_argument("--wavelength-min", type=positive,
                        default=keyword_default(track.harmonics, "wavelength_min"),
                        help="shortest wavelength in m (default: %(default)s)")
    parser.add_argument("--wavelength-max", type=positive,
                        default=keyword_default(track.harmonics, "wavelength_max"),
                        help="longest wavelength in m (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=keyword_default(track.harmonics, "seed"),
                        help="seed of the random phases (default: %(default)s)")
    parser.add_argument("--out", type=Path, default=Path("out/track.csv"),
                        help="the CSV to write (default: %(default)s)")


def existing(path):
    """`path` if it is an FMU, else a usage error naming it (checked only when read)."""
    import argparse

    try:
        return fmu_file(str(path))
    except argparse.ArgumentTypeError as error:
        raise UsageError(f"argument --fmu: {error}") from None


def run(args):
    import numpy as np

    if args.wavelength_min >= args.wavelength_max:
        raise UsageError(f"--wavelength-min {args.wavelength_min:g} must be below "
                         f"--wavelength-max {args.wavelength_max:g}")
    if args.step > args.stop_time:
        raise UsageError(f"--step {args.step:g} is longer than the signal, --stop-time {args.stop_time:g}")
    if args.v is None:
        from wheelset_hunting.fmu import start_values

        args.v = start_values(existing(args.fmu))["v"]
    t, y, yd = track.time_signal(args.v, args.stop_time, args.step, args.delay, level=args.level,
                                 wavelength_min=args.wavelength_min,
                                 wavelength_max=args.wavelength_max, seed=args.seed)
    track.write_csv(args.out, t, y, yd)
    print(f"wrote {args.out}: {len(t)} samples, rms {np.std(y) * 1e3:.3f} mm, "
          f"peak {np.abs(y).max() * 1e3:.3f} mm")
