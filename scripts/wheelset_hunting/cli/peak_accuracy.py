"""How well the study measures the largest |Y| of a chunk from its 10 ms samples.

On the settled cycles (from the paper's 5 mm start) of the three nonlinear laws at chi 50,
200, 325, 400 and 80, 110, 124, 140 m/s: one 1 s chunk as the study records it
(Settings.sample_step) against the same second sampled every 0.1 ms. Prints each case and
the median and largest error of the parabola through the samples, of the Hermite peaks with
Y_rate alone, and of the study's chunk_max_Y (Hermite peaks and samples).
"""

from __future__ import annotations

from wheelset_hunting.cli.common import fmu_argument
from wheelset_hunting.paths import WHEELSET_FMU


def add_arguments(parser):
    fmu_argument(parser, WHEELSET_FMU, "the wheelset .fmu")


def run(args):
    import itertools

    import numpy as np

    from wheelset_hunting.fmu import model_from_path
    from wheelset_hunting.signals import peaks, peaks_hermite
    from wheelset_hunting.study import paper
    from wheelset_hunting.study.cycles import chunk_max_Y
    from wheelset_hunting.study.settings import Settings
    from wheelset_hunting.study.settling import steady_state
    from wheelset_hunting.study.simulator import PAPER_IC, WheelsetFmu

    s = Settings()
    model = model_from_path(args.fmu)
    sim = WheelsetFmu(model)
    methods = {"parabola": [], "hermite": [], "chunk_max_Y": []}
    for law, chi, v in itertools.product(["displacement", "power", "power_alpha0"],
                                         [50.0, 200.0, 325.0, 400.0], [80.0, 110.0, 124.0, 140.0]):
        values = paper.law_values(law, chi)
        point = steady_state(sim, values, v, PAPER_IC, s)
        if point.status != "steady":
            continue
        chunk = next(iter(sim.chunks(values, v, point.state, 1.0, s)))
        w = chunk.wheelsets[0]
        model.start({**values, **point.state, "v": v})
        dense = np.abs(model.advance(1.0, 1e-4, ["Y"])["Y"]).max()
        found = {"parabola": peaks(chunk.time, w["Y"])[1].max(),
                 "hermite": peaks_hermite(chunk.time, w["Y"], w["Y_rate"])[1].max(),
                 "chunk_max_Y": chunk_max_Y(chunk)}
        for name, value in found.items():
            methods[name].append(value / dense - 1)
        print(f"{law:13s} chi {chi:3.0f} {v:3.0f} m/s  " +
              "  ".join(f"{name} {value / dense - 1:+.2e}" for name, value in found.items()), flush=True)
    for name, errors in methods.items():
        e = np.abs(errors)
        print(f"{name:12s} {len(e)} cycles: median |error| {np.median(e):.1e}, largest {e.max():.1e}, "
              f"over 1e-3: {(e > 1e-3).sum()}")
