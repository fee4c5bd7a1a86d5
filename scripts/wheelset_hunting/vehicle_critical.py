"""The whole vehicle's critical speeds (issue 28, part 5), on `VehicleHunting.fmu`: the carbody
on two bogies of two wheelsets each, 30 mechanical states.

- linear: `v_crit_linear`, the FMU's eigenvalue critical speed of the centred vehicle, for
  every chi and damper law of the paper, with and without secondary yaw dampers (200 kN s/m
  per side, as the bogie's study: `carbody.cx2`, which both bogies' secondary suspension
  use);
- nonlinear: the hunting branch by continuation (`bogie_continuation.critical_speeds`, the
  vehicle as a third kind of row beside the bogie and the single wheelset): the Hopf point,
  where the stable branch crosses 0.1 mm, 5 mm and 35 kN, its folds, and where its stable
  part ends otherwise (a torus: the motion beyond is not periodic);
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
