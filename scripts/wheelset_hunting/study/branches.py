"""The study's critical speeds by numerical continuation of the hunting branch on the FMU
(issue 27; `--method continuation`): one branch per damper law and creep coefficient, from
the Hopf point of the centred position to the top speed, with the study's limits and 300 km/h
located on it (`wheelset_hunting.continuation`).

- v_nonlinear: the lowest speed of a stable cycle, the lowest fold, or the Hopf point where
  the bifurcation is supercritical (`Branch.nonlinear_critical`).
- v_amplitude_limit, v_force_limit: the lowest speed where the stable branch crosses the
  amplitude or force limit (`Branch.lowest_stable_crossing`), inf if not up to the top speed.
- a linear law (linear creep and dampers, `none`, `linear`) has no branch of isolated cycles:
  a centre at the Hopf point, where every amplitude is neutral. Its v_sim (the speed of a
  constant amplitude) is the Hopf point itself, and both limits with it, as by simulation.
- at 300 km/h: the attractor reached from the paper's y(0) = 5 mm in the picture of
  amplitudes: the cycles located at 300 km/h (and the centre) ordered by their amplitude of y,
  the unstable ones (and an unstable centre) bounding the basins; the stable one whose basin
  holds 5 mm. Past the branch's end (over `Settings.cap`, or no branch): unbounded.
"""

from __future__ import annotations

import math

from wheelset_hunting.laws import PAPER_Y0, V_300
from wheelset_hunting.study.settings import Settings


SHOOTING_TOLERANCE = 1e-9
"""The FMU's integrator tolerance of the studies' shooting (the package's default is 1e-10),
with Newton to 1e-7 of the scales (`NEWTON`: 1e-10 m of y): 1.8 times faster flow maps.
Against the package's defaults, the paper's 45 branches of the nonlinear laws give the same
critical speeds to 4e-4 m/s and amplitudes at 300 km/h to 1.4e-5 relative, the contact
study's four laws at chi = 100 and 300 the same v_nonlinear to 1e-5 m/s (docs/contact.md)."""
NEWTON = {"newton_tol": 1e-7}
"""Newton's tolerance of the studies."""


def branch_settings(s: Settings):
    """The continuation's settings from the study's: up to the top speed, amplitudes up to
    the cap that the simulation calls unbounded."""
    from wheelset_hunting.continuation import ContinuationSettings

    return ContinuationSettings(p_max=s.sweep_high, max_amplitude=s.cap, **NEWTON)


def limits_of(s: Settings) -> dict:
    return {"amplitude_y": s.amplitude_limit, "max_Y": s.force_limit}


def answers_known(s: Settings, marks):
    """For `continue_branch(enough=...)`: the branch is past every mark (300 km/h) on its way
    up, and the stable branch has crossed both limits, so the table's speeds need no higher
    speed; as the simulation's sweep stops past both limits (`limits.crossed_limits`) unless
    the whole diagram is asked for."""
    def enough(branch) -> str:
        last = branch.points[-1]
        if last.p <= max(marks, default=-math.inf) or last.tangent_p <= 0:
            return ""
        if all(math.isfinite(branch.lowest_stable_crossing(key, limit))
               for key, limit in limits_of(s).items()):
            return (f"the table's answers are known: past {max(marks):g} m/s, the stable "
                    "branch over both limits")
        return ""
    return enough


def continued(model, values: dict, s: Settings, marks=(V_300,), whole: bool = True):
    """The branch of cycles in v of the loaded FMU `model` at `values`: to the top speed if
    `whole` (the bifurcation diagram), else until the table's answers are known."""
    from wheelset_hunting.continuation import FlowMap, continue_branch

    return continue_branch(FlowMap(model, values, tolerance=SHOOTING_TOLERANCE),
                           branch_settings(s), limits_of(s), marks,
                           None if whole else answers_known(s, marks))


def motion_at(branch, v: float, start: float = PAPER_Y0) -> dict:
    """The steady motion at `v` from a lateral start of `start` [m], read on the branch (see
    the module): a dict with the keys of the simulation's `settling.Point` that the tables
    read (status, amplitude_y, amplitude_psi, max_Y, frequency)."""
    hopf = branch.hopf
    unbounded = {"v": v, "status": "unbounded", "amplitude_y": math.inf,
                 "amplitude_psi": math.inf, "max_Y": math.inf, "frequency": math.nan}
    centre = {**unbounded, "status": "equilibrium", "amplitude_y": 0.0, "amplitude_psi": 0.0,
              "max_Y": 0.0}
    centre_stable = hopf is None or v < hopf.p
    if branch.status == "centre" or hopf is None:
        return centre if centre_stable else unbounded
    # (amplitude, stable, motion): the centre, then the cycles at v.
    states = [(0.0, centre_stable, centre)]
    for pt in branch.at(v):
        states.append((pt.amplitude_y, pt.stable,
                       {"v": v, "status": "steady", "amplitude_y": pt.amplitude_y,
                        "amplitude_psi": pt.amplitude_psi, "max_Y": pt.max_Y,
                        "frequency": pt.frequency}))
    states.sort(key=lambda st: st[0])
    below = [st for st in states if st[0] <= start][-1]
    above = next((st for st in states if st[0] > start), None)
    # In amplitude the motion leaves an unstable state for its stable neighbour: from the
    # start, down to the state below if it is stable and the one above is not, else up.
    if below[1] and (above is None or not above[1]):
        return below[2]
    if above is not None and above[1]:
        return above[2]
    return unbounded  # over the largest cycle, which is unstable, or past the branch's end


def critical(model, spec: dict) -> dict:
    """Every critical speed of one damper law and chi by continuation, with the keys of
    `tasks.critical` (the simulation's) that the tables read, and the branch itself."""
    from wheelset_hunting.study import analysis as an
    from wheelset_hunting.study.tasks import linear_reference

    s = Settings.from_dict(spec["settings"])
    values = spec["values"]
    out = linear_reference(model, values)
    branch = continued(model, values, s, whole=bool(spec.get("bifurcation")))
    hopf = branch.hopf
    out["method"] = "continuation"
    out["hopf_type"] = branch.hopf_type
    out["branch_status"], out["branch_reason"] = branch.status, branch.reason
    if branch.status == "centre":
        v = hopf.p
        out.update(v_sim=v, v_nonlinear=None, v_amplitude_limit=v, v_force_limit=v,
                   limit_how="= the Hopf point (a linear law: a centre, no isolated cycles)")
        out["frequency_linear_hz"] = an.hunting_mode({**model.starts, **values}, v)[1]
    else:
        out.update(
            v_sim=None, v_nonlinear=branch.nonlinear_critical(),
            v_amplitude_limit=branch.lowest_stable_crossing("amplitude_y", s.amplitude_limit),
            v_force_limit=branch.lowest_stable_crossing("max_Y", s.force_limit),
            limit_how="lowest speed where the stable branch crosses the limit")
    out["folds"] = [{"v": f.p, "amplitude_y": f.amplitude_y, "max_Y": f.max_Y}
                    for f in branch.folds]
    out["branch"] = [{"v": p.p, "kind": p.kind, "stable": p.stable, "amplitude_y": p.amplitude_y,
                      "amplitude_psi": p.amplitude_psi, "max_Y": p.max_Y,
                      "frequency": p.frequency, "newton_iterations": p.iterations}
                     for p in branch.points]
    newton = [p.iterations for p in branch.points if p.iterations]
    out.update(points=len(branch.points), evaluations=branch.evaluations,
               newton_iterations=sum(newton), newton_mean=sum(newton) / max(len(newton), 1),
               seconds=branch.seconds)
    out["at_300"] = motion_at(branch, V_300)
    return out
