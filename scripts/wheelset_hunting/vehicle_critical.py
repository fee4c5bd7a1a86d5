"""The whole vehicle's critical speeds (issue 28, part 5), on `VehicleHunting.fmu`: the carbody
on two bogies of two wheelsets each, 30 mechanical states.

- linear: `v_crit_linear`, the FMU's eigenvalue critical speed of the centred vehicle, for
  every chi and damper law of the paper, with and without secondary yaw dampers (200 kN s/m
  per side, as the bogie's study: `carbody.cx2`, which both bogies' secondary suspension
  use);
- nonlinear, by the study's simulation (`simulated_row`: the bogie's definitions of
  `bogie_critical` on `VehicleFmu`) for the paper's four laws, since the continuation cannot
  follow the vehicle's hunting past its nearly double Hopf point; and by continuation
  (`nonlinear_row`, `bogie_continuation.critical_speeds`, the vehicle as a third kind of row
  beside the bogie and the single wheelset): the Hopf point, where the stable branch crosses
  0.1 mm, 5 mm and 35 kN, its folds, and where its stable part ends otherwise (a torus: the
  motion beyond is not periodic);
- the unstable mode at the linear critical speed: the critical eigenvector of the FMU's
  Jacobian (directional derivatives) at the Hopf point, each body's lateral displacement
  (and the carbody's yaw and roll as the lateral motion they give at the pivots and the
  secondary springs) as an amplitude relative to the largest and a phase.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from wheelset_hunting.laws import LAWS
from wheelset_hunting.study.simulator import is_linear_law
from wheelset_hunting.paths import VEHICLE_FMU

PAPER_LAWS = ("none", "linear", "power", "displacement")
NONLINEAR_LAWS = ("linear", "displacement")
"""The laws continued, as in the bogie's study. The power law (no linear damping) is left
out: on the vehicle its cycles next to the Hopf point move the speed so little (it grows
with the square of the amplitude) that the two starting cycles cannot tell it from a linear
centre at the bogie's tolerances."""
YAW_DAMPERS = {"carbody.cx2": 2e5}
"""Secondary yaw dampers, 200 kN s/m per side at b2 (the bogie study's `--frame cx2=2e5`)."""
BODIES = [("front.lead", "y"), ("front.trail", "y"), ("rear.lead", "y"), ("rear.trail", "y"),
          ("front.frame", "y"), ("rear.frame", "y"), ("carbody", "y"), ("carbody", "psi"),
          ("carbody", "phi")]
"""The coordinates the mode shape shows, each as a lateral displacement."""


def values(law: str, chi: float, yaw_dampers: bool) -> dict:
    """The case by short name (every wheelset's chi and damper law)."""
    return {"chi": float(chi), **LAWS[law], **(YAW_DAMPERS if yaw_dampers else {})}


def linear_critical(law: str, chi: float, yaw_dampers: bool, fmu=VEHICLE_FMU) -> float:
    """The FMU's `v_crit_linear` for the case."""
    from wheelset_hunting.continuation.flow import spread
    from wheelset_hunting.fmu import model_description, model_from_path

    model = model_from_path(fmu)
    model.start(spread(model_description(fmu), values(law, chi, yaw_dampers)))
    return float(model.get(["v_crit_linear"])[0])


def linear_table(chis, laws=PAPER_LAWS, fmu=VEHICLE_FMU) -> list[dict]:
    """v_crit_linear for every law and chi, without and with yaw dampers."""
    return [{"law": law, "chi": float(chi), "v_linear": linear_critical(law, chi, False, fmu),
             "v_linear_yaw_dampers": linear_critical(law, chi, True, fmu)}
            for law in laws for chi in chis]


def nonlinear_row(law: str, chi: float, yaw_dampers: bool, settings):
    """The continuation's row (`bogie_critical.CriticalSpeeds`) of the vehicle."""
    from wheelset_hunting import bogie_continuation as bk

    return bk.critical_speeds(law, chi, "vehicle", YAW_DAMPERS if yaw_dampers else {}, settings)


WHEELSETS = ("front.lead", "front.trail", "rear.lead", "rear.trail")
SIGNALS = ("y", "yd", "psi", "psid", "Y")
"""What each wheelset gives the study's measurements (`study.cycles`)."""


class VehicleFmu:
    """The whole vehicle (`VehicleHunting.fmu`) as a `Simulator` of the study's measurements
    (`study.analysis`, as `bogie_critical.BogieReference` is the bogie): each chunk holds the
    four wheelsets' y, yd, psi, psid and Y (the front bogie's leading wheelset first, which
    the growth-rate windows read), and the 30 states' start values that continue the run from
    its end. `values` by short name (`chi` is every wheelset's). A run stops once the front
    leading wheelset's |y| passes `Settings.cap`."""

    def __init__(self, fmu=VEHICLE_FMU):
        from wheelset_hunting.continuation.flow import orbit_states
        from wheelset_hunting.fmu import model_description, model_from_path

        self.model = model_from_path(fmu)
        self.description = model_description(fmu)
        orbit = orbit_states(self.description)
        self.continues = dict(zip(orbit.states, orbit.starts))
        self.signals = [f"{w}.{n}" for w in WHEELSETS for n in SIGNALS]
        self.recorded = self.signals + [x for x in orbit.states if x not in self.signals]

    def lateral_start(self, y0: float) -> dict:
        return {"front.lead.y0": y0}

    def _values(self, values, v, start):
        from wheelset_hunting.continuation.flow import spread

        return {**spread(self.description, values), **start, "v": float(v)}

    def chunks(self, values, v, start, t_end, s):
        from wheelset_hunting.study.simulator import Chunk

        model = self.model
        model.start(self._values(values, v, start), s.tolerance)
        while model.time < t_end - 1e-9:
            part = model.advance(model.time + s.chunk, s.sample_step, self.recorded, True,
                                 s.cap, abort_on="front.lead.y")
            if part["aborted"]:
                yield Chunk(model.time, part["time"], [], None, aborted=True)
                return
            wheelsets = [{n: part[f"{w}.{n}"] for n in SIGNALS} for w in WHEELSETS]
            state = {start: float(part[x][-1]) for x, start in self.continues.items()}
            yield Chunk(model.time, part["time"], wheelsets, state)

    def windows(self, values, v, start, s):
        from wheelset_hunting.fmu import Segment
        from wheelset_hunting.study.simulator import Record

        (a0, a1), (b0, b1) = s.window_a, s.window_b
        h = s.sample_step
        segments = [Segment(a0, a0, False), Segment(a1, h), Segment(b0, b0 - a1, False),
                    Segment(b1, h)]
        names = ["front.lead.y", "front.lead.yd"]
        run = self.model.run(self._values(values, v, start), segments, names,
                             abort_above=s.cap, tolerance=s.tolerance, abort_on=names[0])
        return None if run["aborted"] else Record(run["time"], run[names[0]], run[names[1]])


def settings():
    """The vehicle's settings of the simulated critical speeds: the bogie's
    (`bogie_critical.SETTINGS`: its late growth-rate windows, the envelope of the beat of two
    nearly alike modes, which the vehicle's two bogies have too), swept from 100 m/s, above
    300 km/h, down in steps of 2 m/s; below the Hopf point a cycle is only one a run settles
    on (`Settings.trend_below_hopf`)."""
    from dataclasses import replace

    from wheelset_hunting import bogie_critical as bc

    return replace(bc.SETTINGS, sweep_high=100.0, trend_below_hopf=False)


def simulated_row(law: str, chi: float, yaw_dampers: bool, s=None):
    """The simulation study's row (`bogie_critical.CriticalSpeeds`) of the vehicle, by the
    bogie's definitions (`bogie_critical`'s docstring) on `VehicleFmu`: where the
    continuation cannot answer (the two bogies' nearly double Hopf point)."""
    from wheelset_hunting import bogie_critical as bc

    v_linear = linear_critical(law, chi, yaw_dampers)
    if not math.isfinite(v_linear):  # the FMU's eigenvalue scan gave up: the Hopf point
        v_linear = mode_shape(law, chi, yaw_dampers)["speed"]
    row = bc.CriticalSpeeds(law, chi, "vehicle", v_linear, math.nan)
    case = values(law, chi, yaw_dampers)
    row = bc.simulated_speeds(row, VehicleFmu(), case, s if s is not None else settings())
    if is_linear_law(case):
        # A linear motion grows above the eigenvalue critical speed and decays below it, so
        # that is the answer; the growth-rate bisection (v_sim) stays as the cross-check. It
        # misses by up to 0.8 m/s: the second bogie's mode decays at ~0.002 1/s next to the
        # first, and windows 10 s apart cannot tell the two apart.
        row.v_cycle = row.v_amplitude_limit = row.v_force_limit = v_linear
    return row


SIMULATED_COLUMNS = ("v_linear", "v_sim", "v_cycle", "v_amplitude_limit", "v_force_limit",
                     "v_nonlinear", "hysteresis", "status_300kmh", "amplitude_300kmh_mm",
                     "max_Y_300kmh_kN")


def _simulated(job) -> dict:
    import time

    law, chi, yaw_dampers, s = job
    started = time.perf_counter()
    row = simulated_row(law, chi, yaw_dampers, s)
    return {"law": law, "chi": float(chi), "yaw_dampers": int(yaw_dampers),
            **{k: getattr(row, k) for k in SIMULATED_COLUMNS},
            "seconds": time.perf_counter() - started}


def simulated_table(chis, laws=PAPER_LAWS, workers: int = 2, s=None) -> list[dict]:
    """`simulated_row` for every law and chi, without and with yaw dampers, as dicts (with
    each row's wall time), on `workers` processes."""
    jobs = [(law, float(chi), yaw, s) for law in laws for chi in chis for yaw in (False, True)]
    if workers <= 1 or len(jobs) <= 1:
        return [_simulated(job) for job in jobs]
    from concurrent.futures import ProcessPoolExecutor

    # The nonlinear laws' rows are the dear ones (sweeps): first, so that the workers end
    # together.
    order = sorted(range(len(jobs)), key=lambda k: is_linear_law(LAWS[jobs[k][0]]))
    with ProcessPoolExecutor(min(workers, len(jobs))) as pool:
        done = dict(zip(order, pool.map(_simulated, [jobs[k] for k in order])))
    return [done[k] for k in range(len(jobs))]


def mode_shape(law: str, chi: float, yaw_dampers: bool = False, fmu=VEHICLE_FMU) -> dict:
    """The critical mode at the Hopf point of the centred vehicle: {speed, frequency_hz,
    coordinates: [(label, amplitude relative to the largest, phase in degrees relative to
    the front leading wheelset)]}. The carbody's yaw is shown as L psi (the lateral motion
    at a pivot), its roll as h2 phi (at the secondary springs)."""
    from wheelset_hunting.continuation import FlowMap
    from wheelset_hunting.continuation.hopf import hopf_point
    from wheelset_hunting.fmu import physical_parameters

    flow = FlowMap(fmu, values(law, chi, yaw_dampers))
    hopf = hopf_point(flow, *flow.parameter_range)
    carbody = physical_parameters(fmu)
    lever = {"psi": carbody["carbody.L"], "phi": carbody["carbody.h2"], "y": 1.0}
    q = hopf.eigenvector
    index = {s: k for k, s in enumerate(flow.orbit.states)}
    picked = [q[index[f"{body}.{coordinate}"]] * lever[coordinate] for body, coordinate in BODIES]
    largest = max(abs(z) for z in picked)
    reference = picked[0]
    rows = []
    for (body, coordinate), z in zip(BODIES, picked):
        label = {"y": f"{body}.y", "psi": "carbody L psi", "phi": "carbody h2 phi"}[coordinate]
        phase = math.degrees(np.angle(z / reference)) if abs(z) > 1e-12 * largest else 0.0
        rows.append((label, float(abs(z) / largest), float(phase)))
    return {"speed": hopf.p, "frequency_hz": hopf.omega / (2 * math.pi), "coordinates": rows}


def plot_mode(shape: dict, title: str, path: Path) -> Path:
    """Bars of each coordinate's amplitude, its phase written on it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = [r[0] for r in shape["coordinates"]]
    amplitude = [r[1] for r in shape["coordinates"]]
    phase = [r[2] for r in shape["coordinates"]]
    fig, ax = plt.subplots(figsize=(9, 4.2))
    bars = ax.bar(range(len(labels)), amplitude, color=["#3b6ea5"] * 4 + ["#c0792b"] * 2
                  + ["#5a8f3c"] * 3)
    for bar, p in zip(bars, phase):
        ax.text(bar.get_x() + bar.get_width() / 2, bar.get_height() + 0.02, f"{p:+.0f} deg",
                ha="center", fontsize=8)
    ax.set_xticks(range(len(labels)), labels, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("amplitude / largest")
    ax.set_ylim(0, 1.15)
    ax.set_title(f"{title}: {shape['speed']:.2f} m/s, {shape['frequency_hz']:.2f} Hz "
                 "(phase against the front leading wheelset)", fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
