"""The units of work of the study. Each is a pure function of a JSON-able spec (start values,
speed, settings) and a Model, so that a result can be cached under the hash of its spec and
computed anywhere: in this process or on any dask worker.
"""

from __future__ import annotations

import math
from dataclasses import asdict, replace

import numpy as np

from wheelset_hunting.fmu import Fmu as Model
from wheelset_hunting.fmu import Segment, model_from_bytes
from wheelset_hunting.laws import V_300
from wheelset_hunting.study import analysis as an
from wheelset_hunting.study.contact_continuation import contact_continued

CALCULATED = ["v_crit_linear", "omega_c", "v_c_formula8", "v_c_formula8_approx"]


def _linearisation_is_undamped(values: dict) -> bool:
    """Eq. (8) is derived for the wheelset without dampers: it applies to a law whose slope at
    rest is zero (no c, and a nonlinear term of order > 1)."""
    for side in "xy":
        c = float(values.get(f"damper_{side}.c", 0.0))
        a = float(values.get(f"damper_{side}.a", 0.0))
        alpha = float(values.get(f"damper_{side}.alpha", 0.0))
        beta = float(values.get(f"damper_{side}.beta", 1.0))
        if c != 0.0 or (a != 0.0 and alpha == 0.0 and beta == 1.0):
            return False
    return True


def linear_reference(model: Model, values: dict) -> dict:
    """What every method of `critical` starts from: the eigenvalue critical speeds (the FMU's
    and Python's), eq. (8) where it applies, and whether the law is linear."""
    calc = model.calculated(values)
    return {
        "v_linear": calc["v_crit_linear"],
        "v_python": an.python_critical_speed({**model.starts, **values}),
        "omega_c": calc["omega_c"],
        "eq8_applies": _linearisation_is_undamped(values),
        "v_formula8": calc["v_c_formula8"],
        "v_formula8_approx": calc["v_c_formula8_approx"],
        "linear_law": an.is_linear_law(values),
    }


def critical(model: Model, spec: dict) -> dict:
    """Every critical speed of one damper law and creep coefficient.

    - v_linear: the FMU's eigenvalue critical speed of the linearisation (for a nonlinear law:
      where the centred position loses stability, the Hopf point).
    - v_formula8, v_formula8_approx: eq. (8), only where it applies (undamped linearisation).
    - v_python: the same eigenvalue problem solved in Python from eq. (3), as a cross-check.
    - linear laws: v_sim by bisection on the growth rate, guided by v_linear (their growth
      rate is the linear one); the steady amplitude is 0 below it and unbounded above, so the
      amplitude and force limits are reached exactly there.
    - nonlinear laws: the bifurcation diagram swept up and down; the lowest speed on either
      branch where the amplitude of y, or the largest |Y|, exceeds its limit. The up branch
      stops past both limits (all the limit speeds need) unless `spec["bifurcation"]` asks
      for the whole diagram (the paper's figures and bifurcation.csv).
    - the steady motion at 300 km/h from the paper's initial condition (the margins).
    """
    s = an.Settings.from_dict(spec["settings"])
    values = spec["values"]
    sim = an.WheelsetFmu(model)
    params = {**model.starts, **values}
    out = {**linear_reference(model, values), "method": "simulation"}
    if out["linear_law"]:
        bisection = an.critical_speed_bisection(sim, values, s, guess=out["v_linear"])
        v_sim = bisection.v_sim
        out.update(v_sim=v_sim, bisection=asdict(bisection),
                   v_amplitude_limit=v_sim, v_force_limit=v_sim,
                   limit_how="= v_sim (linear law: steady amplitude 0 below, unbounded above)")
        if math.isfinite(v_sim):
            out["frequency_linear_hz"] = an.hunting_mode(params, v_sim)[1]
    else:
        up = an.sweep(sim, values, s, "up",
                      until=None if spec.get("bifurcation") else an.crossed_limits(s))
        down = an.sweep(sim, values, s, "down")
        limits, lowest = {}, {}
        for key, limit, name in (("amplitude_y", s.amplitude_limit, "amplitude"),
                                 ("max_Y", s.force_limit, "force")):
            lowest[name], by_branch = an.lowest_limit_speed(sim, values, {"up": up, "down": down},
                                                            key, limit, s)
            limits.update({f"{name}_{d}": asdict(found) for d, found in by_branch.items()})
        out.update(
            v_sim=None, up=[asdict(p) for p in up], down=[asdict(p) for p in down],
            limits=limits, v_amplitude_limit=lowest["amplitude"], v_force_limit=lowest["force"],
            limit_how="lowest speed over the limit on the up or down branch",
        )
    out["at_300"] = asdict(an.steady_state(sim, values, V_300, an.PAPER_IC, s))
    return out


def history(model: Model, spec: dict) -> dict:
    """A time history from t = 0, recorded every `step`."""
    outputs = spec.get("outputs", ["y", "yd", "psi", "psid", "Y", "Fy", "Fx"])
    run = model.run({**spec["values"], **spec["ic"], "v": spec["v"]},
                    [Segment(spec["t_end"], spec["step"])], outputs,
                    abort_above=spec.get("abort_above"))
    return {k: (np.asarray(v) if k != "aborted" else v) for k, v in run.items()}


def cycle(model: Model, spec: dict) -> dict:
    """The steady regime at one speed, recorded finely over a few whole cycles: force-stroke
    loops of both dampers, the energy each dissipates per cycle (loop area), the increase of
    the FMU's E_diss over the same cycles (all four dampers) as a cross-check, and the
    amplitude and frequency that eq. (7) and the closed form take."""
    s = an.Settings.from_dict(spec["settings"])
    values = spec["values"]
    settled = an.steady_state(an.WheelsetFmu(model), values, spec["v"],
                              spec.get("ic", an.PAPER_IC), s)
    out = {"settled": asdict(settled)}
    if settled.state is None:
        return out
    fine = spec.get("fine_step", 2e-4)
    n_cycles = spec.get("cycles", 3)
    span = (n_cycles + 1.2) / settled.frequency
    names = ["y", "yd", "psi", "psid", "Y", "Fy", "Fx", "E_diss"]
    run = model.run({**values, **settled.state, "v": spec["v"]},
                    [Segment(round(span / fine) * fine, fine)], names, tolerance=s.tolerance)
    t = run["time"]
    starts = an.whole_cycles(t, run["y"])
    if len(starts) < 2:
        return out
    t0, t1 = starts[0], starts[-1]
    cycles = len(starts) - 1
    inside = (t >= t0) & (t <= t1)
    b = float(values.get("b", model.starts["b"]))
    # Close the path at the crossing times by linear interpolation of every signal.
    path = {n: np.concatenate([[np.interp(t0, t, run[n])], run[n][inside], [np.interp(t1, t, run[n])]])
            for n in names}
    e_lat = an.loop_area(path["y"], path["Fy"]) / cycles
    e_long = an.loop_area(b * path["psi"], path["Fx"]) / cycles
    e_diss = (path["E_diss"][-1] - path["E_diss"][0]) / cycles
    out.update(
        energy_lateral=e_lat, energy_longitudinal=e_long, energy_fmu_all=e_diss,
        amplitude_y=float(np.max(np.abs(run["y"][inside]))),
        amplitude_psi=float(np.max(np.abs(run["psi"][inside]))),
        amplitude_stroke_x=float(b * np.max(np.abs(run["psi"][inside]))),
        max_Y=float(np.max(np.abs(run["Y"][inside]))),
        frequency=cycles / (t1 - t0), cycles=cycles,
        loop={n: path[n][::5] for n in ("y", "Fy", "psi", "Fx")},
    )
    return out


def harmonic_stroke(model: Model, spec: dict) -> dict:
    """Energy per cycle of one lateral damper under a harmonic stroke y = y0*cos(w*t),
    measured with the FMU's E_diss.

    The FMU has no stroke input with a prescribed rate (inputs are held over a step), so the
    stroke is made harmonic physically: no creep (chi = 0), a wheelset a billion times heavier
    with the lateral stiffness scaled to keep the frequency. The dampers then take ~1e-6 of the
    energy per cycle, the motion stays harmonic to that order, and the yaw stays at rest.
    """
    damper = spec["damper"]
    y0, omega = spec["y0"], spec["omega"]
    m0 = 1.5e12
    values = {"chi": 0.0, "m0": m0, "ky": 0.5 * m0 * omega**2, "kx": model.starts["kx"],
              "y0": y0, "yd0": 0.0, "psi0": 0.0, "psid0": 0.0, "v": model.starts["v"]}
    values.update({f"damper_{side}.{k}": float(x) for side in "xy" for k, x in damper.items()})
    period = 2 * math.pi / omega
    n = spec.get("cycles", 2)
    step = period / 200
    run = model.run(values, [Segment(n * period, step, True)], ["y", "E_diss"])
    # Two lateral dampers; the longitudinal ones never move.
    measured = run["E_diss"][-1] / (2 * n)
    return {"measured": float(measured), "y_end": float(run["y"][-1]),
            "steps": len(run["time"]) - 1}


def contact_branches(model: Model, spec: dict) -> dict:
    """The stable hunting cycles of one damper law, creep coefficient and contact (creep law,
    friction, flange) over speed, and the nonlinear critical speed.

    - v_linear: the FMU's eigenvalue critical speed of the linearisation about the centre
      (saturation and a flange with clearance do not act there); v_python: the same from
      eq. (3) in Python, as a cross-check.
    - down: the branch of large cycles, continued downward from a `large_start` lateral
      displacement at the top speed until it collapses (`analysis.continue_down`).
    - lowest: its lowest speed, refined by bisection (`analysis.lowest_cycle_speed`): the
      nonlinear critical speed v_nonlinear.
    - up: the branch small disturbances reach, swept upward from the lowest speed of `down`
      (`analysis.sweep`, restarted from `Settings.seed` after a decay).
    """
    s = an.Settings.from_dict(spec["settings"])
    values = spec["values"]
    sim = an.WheelsetFmu(model)
    v_linear = model.calculated(values)["v_crit_linear"]
    down = an.continue_down(sim, values, s, spec["large_start"])
    lowest = an.lowest_cycle_speed(sim, values, down, v_linear, s)
    up = an.sweep(sim, values, replace(s, sweep_low=min(p.v for p in down)), "up")
    return {"v_linear": v_linear, "v_python": an.python_critical_speed({**model.starts, **values}),
            "down": [asdict(p) for p in down], "up": [asdict(p) for p in up],
            "lowest": asdict(lowest)}


def unstable_cycle(model: Model, spec: dict) -> dict | None:
    """The unstable cycle at one speed: the stable cycle there, settled from `cycle_start`
    (a cycle at this or a nearby speed), then the bisection on the starting amplitude between
    it and a lower stable motion of amplitude `lower_amplitude` (0: the centre;
    `analysis.unstable_cycle`). None if no stable cycle settles there."""
    s = an.Settings.from_dict(spec["settings"])
    sim = an.WheelsetFmu(model)
    values, v = spec["values"], spec["v"]
    cycle, history = an.settle(sim, values, v, spec["cycle_start"], s)
    if not an.holds_cycle(cycle, history, s) or cycle.state is None:
        return None
    found = an.unstable_cycle(sim, values, v, cycle.state, cycle.amplitude_y,
                              spec["lower_amplitude"], s, spec.get("rel_tol", 0.02))
    return {**asdict(found), "cycle_amplitude": cycle.amplitude_y, "cycle_state": cycle.state,
            "lower_amplitude": spec["lower_amplitude"]}


def critical_by_continuation(model: Model, spec: dict) -> dict:
    """`critical` by continuation of the hunting branch (`study.branches.critical`)."""
    from wheelset_hunting.study import branches

    return branches.critical(model, spec)


TASKS = {"critical": critical, "branch": critical_by_continuation, "history": history, "cycle": cycle, "harmonic": harmonic_stroke,
         "contact_branches": contact_branches, "unstable_cycle": unstable_cycle}
TASKS["contact_continued"] = contact_continued  # the contact study by continuation (issue 27)


def execute(kind: str, spec: dict, fmu: bytes):
    """Entry point of a worker: the FMU arrives as bytes (scattered once per worker) and is
    extracted and loaded once per process."""
    return TASKS[kind](model_from_bytes(fmu), spec)
