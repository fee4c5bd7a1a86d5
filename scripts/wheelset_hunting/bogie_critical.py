#!/usr/bin/env python3
"""Critical speeds of the monolithic bogie against the single wheelset of the paper, for the
linear viscous and the displacement-dependent primary dampers (issue 5).

Everything is computed with the Rust reference `target/release/bogie-reference` (build it with
`cargo build --release --bin bogie-reference`). The single wheelset of the paper (a wheelset on
a fixed frame) is the same binary with an immovable frame (`IMMOVABLE_FRAME`: a frame 1e14
times heavier and stiffer; the Rust tests show that each wheelset then follows the single
wheelset to 1e-8 m and has its linear critical speed), so that both vehicles go through the
same code and the same definitions. The bogie's frame is the default of src/model/bogie.rs
(assumed values, see the README).

Definitions (speeds in m/s; "amplitude" = the largest |y| peak of the front and rear
wheelsets over one chunk of `CHUNK` s; "force" = the largest |Y| of the two wheelsets, with
Y = 2*Ty = 2*chi*Q*(yd/v - psi), eq. (1), computed here from the CSV columns yd and psi since
the reference does not print Y):

- v_linear: the eigenvalue critical speed of the linearisation (`bogie-reference critical`),
  the Hopf point where the centred running loses stability.
- v_sim (linear law only): the simulated critical speed, where the growth rate of the y peaks
  between the windows WINDOW_A and WINDOW_B of a run from y_front(0) = 5 mm changes sign,
  bisected to 0.01 m/s. The motion is linear: below v_sim it decays, above it grows without
  bound, so for the linear law v_cycle = v_amplitude_limit = v_force_limit = v_sim.
- For the displacement-dependent law, a bifurcation diagram swept downwards from the top
  speed with continuation (each speed starts from the final state of the speed above; from
  the paper's y(0) = 5 mm at the top and after a decay or a divergence) and upwards from a
  1e-4 m seed (continuation, restarted from the seed after a decay or a divergence); each point
  settles (amplitude change per chunk under RTOL), decays to the centre or diverges
  (|y| > CAP, "unbounded"). On each branch the lowest grid speed over a level is refined by
  bisection to LIMIT_TOL between it and the grid speed below; the result is the lower of the
  two branches (hysteresis would make them differ):
  - v_cycle: the lowest speed at which a hunting limit cycle of amplitude at least
    A_MIN = 0.1 mm exists (an unbounded motion counts as over every level). Above v_linear
    (centre unstable) decided by the amplitude trend from a start on the A_MIN level; below
    v_linear (where only a subcritical branch could hold a cycle) by that trend or by
    continuation from the cycle of the lowest sustained grid speed, counted only if it
    settles on a cycle within t_max (a slow exponential decay still going at t_max does not
    count). For a supercritical Hopf bifurcation v_cycle is v_linear plus the small speed
    step over which the cycle grows to A_MIN; below v_linear it reveals hysteresis.
  - v_amplitude_limit: the lowest speed at which the steady hunting amplitude exceeds the 5 mm
    amplitude limit (flange clearance), decided by the trend from a start on the 5 mm level.
  - v_force_limit: the lowest speed at which the steady largest |Y| exceeds 35 kN (Prud'homme,
    10 kN + Q/3 for Q = 75 kN), decided by settling from a start scaled to 35 kN.
  - v_nonlinear = min(v_amplitude_limit, v_force_limit): the nonlinear critical speed, the
    speed up to which the hunting stays within both safety limits (the paper's criterion).
  "inf": not reached up to TOP_SPEED. hysteresis: whether the two branches differ (by the
  A_MIN level or by 5% of the amplitude) at a grid speed where both runs settled, decayed or
  diverged within t_max.
- amplitude_300kmh_mm, max_Y_300kmh_kN: the steady motion at 83.33 m/s from the paper's start
  ("unbounded" if it diverges).

Output: out/bogie_critical/bogie_critical.csv and bogie_critical.png (scripts/bogie_critical.py
prints the table).
"""

from __future__ import annotations

import math
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wheelset_hunting.fmu import start_values
from wheelset_hunting.laws import V_300, law_values
from wheelset_hunting.paths import OUT, WHEELSET_FMU
from wheelset_hunting.paths import REFERENCE_BINARY as BINARY
from wheelset_hunting.signals import peaks, peaks_hermite, prudhomme_limit

Q = start_values(WHEELSET_FMU)["Q"]
"""Axle load of the model: the wheelset FMU's default, which is the binary's."""
CHIS = (50.0, 100.0, 200.0, 300.0, 400.0)
STUDY_LAWS = ("linear", "displacement")
TOP_SPEED = 150.0
AMPLITUDE_LIMIT = 0.005
FORCE_LIMIT = prudhomme_limit(Q)
A_MIN = 1e-4
CAP = 0.1
"""|y| above this [m] is unbounded hunting (the run is stopped there)."""
FLOOR = 1e-7
"""Amplitudes below this [m] are the centred equilibrium."""
CHUNK = 1.0
DT = 0.005
"""Output interval [s]: ~70 samples per cycle of the bogie's ~3 Hz hunting."""
TOL = 1e-8
RTOL = 1e-3
TREND = 2e-4
"""Relative change of the amplitude between chunks taken as a trend."""
WINDOW_A = (10.0, 12.0)
WINDOW_B = (20.0, 22.0)
"""Windows of the growth rate: late, because at chi = 400 the bogie has a second mode at
nearly the hunting frequency (18.5 against 18.6 rad/s) damped at only 0.76 1/s, whose beat
biases earlier windows (v_sim 0.3% high with windows at 4-6 and 12-14 s)."""
PAPER_START = {"front_y0": 0.005}
SEED = 1e-4

IMMOVABLE_FRAME = {
    "frame.mass": 1e14,
    "frame.yaw_inertia": 1e14,
    "frame.ky2": 1e14,
    "frame.kx2": 1e14,
    "frame.cy2": 1e14,
    "frame.cx2": 1e14,
}

# Mechanical states in the CSV, and the binary's names of their initial values.
STATE_COLUMNS = [
    f"{body}.{name}" for body in ("front", "rear", "frame") for name in ("y", "yd", "psi", "psid")
]
START_NAMES = [c.replace(".", "_") + "0" for c in STATE_COLUMNS]
WHEELSETS = ("front", "rear")


@dataclass(frozen=True)
class Settings:
    top_speed: float = TOP_SPEED
    sweep_step: float = 2.0
    limit_tol: float = 0.05
    sim_tol: float = 0.01
    t_max: float = 40.0
    directions: tuple = ("down", "up")


QUICK = Settings(sweep_step=5.0, limit_tol=0.1, sim_tol=0.05, t_max=30.0, directions=("down",))


def arguments(values: dict) -> list[str]:
    return [f"{k}={v!r}" if isinstance(v, float) else f"{k}={v}" for k, v in values.items()]


def linear_critical(values: dict, vehicle: dict | None = None) -> tuple[float, float]:
    """(bogie, single wheelset) eigenvalue critical speeds from `bogie-reference critical`."""
    args = [str(BINARY), "critical", *arguments({**values, **(vehicle or {})})]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout.split()
    bogie, wheelset = (float(x) for x in out[1].split(","))
    return bogie, wheelset


def envelope(peak_values: np.ndarray, signal: np.ndarray) -> float:
    positive = peak_values[peak_values > 0]
    if len(positive) == 0:
        return float(np.abs(signal).max())
    return float(np.exp(np.mean(np.log(positive))))


class Run:
    """A run of the reference streamed line by line: read `advance(t)` chunk by chunk and stop
    whenever the caller has decided (the process is killed), or as soon as |y| > CAP."""

    def __init__(self, values: dict, v: float, start: dict, t_end: float, dt: float = DT):
        args = {**values, "v": float(v), "t_end": float(t_end), "dt": dt, "tol": TOL}
        args.update({"front_y0": 0.0, **start})
        self.v, self.chi = float(v), float(values["chi"])
        self.proc = subprocess.Popen(
            [str(BINARY), *arguments(args)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self.header = self.proc.stdout.readline().strip().split(",")
        self.index = {name: i for i, name in enumerate(self.header)}
        self.rows: list[list[float]] = []
        self.aborted = False
        self.finished = False

    def advance(self, t_to: float) -> np.ndarray | None:
        """The rows up to time t_to (None if the run ended or diverged before)."""
        iy = [self.index[f"{w}.y"] for w in WHEELSETS]
        chunk = []
        while True:
            line = self.proc.stdout.readline()
            if not line:
                self.finished = True
                self.close()
                return None
            row = [float(x) for x in line.split(",")]
            chunk.append(row)
            self.rows.append(row)
            if max(abs(row[i]) for i in iy) > CAP:
                self.aborted = True
                self.close()
                return None
            if row[0] >= t_to - 1e-9:
                return np.array(chunk)

    def column(self, data: np.ndarray, name: str) -> np.ndarray:
        return data[:, self.index[name]]

    def state(self) -> dict:
        """Start values that continue from the last row."""
        last = self.rows[-1]
        return {n: last[self.index[c]] for n, c in zip(START_NAMES, STATE_COLUMNS)}

    def amplitudes(self, data: np.ndarray) -> dict:
        """Amplitude of y (peaks by Hermite interpolation with yd) and largest |Y| (peaks by
        parabola) in the rows `data`, each the larger of the two wheelsets'. A chunk's
        amplitude of y is the geometric mean of its peaks: the envelope at the mean time of
        the peaks, smoother from chunk to chunk than the largest peak (which samples a
        drifting envelope at a varying phase); on a steady cycle all peaks are equal and it
        is the peak value. |Y| has lower secondary peaks within a cycle: its largest peak.
        The extreme sample if there is no peak."""
        t = data[:, 0]
        amp_y = max_y = 0.0
        for w in WHEELSETS:
            y, yd, psi = (self.column(data, f"{w}.{n}") for n in ("y", "yd", "psi"))
            force = 2.0 * self.chi * Q * (yd / self.v - psi)
            _, a = peaks_hermite(t, y, yd)
            _, f = peaks(t, force)
            amp_y = max(amp_y, envelope(a, y))
            max_y = max(max_y, float(f.max()) if len(f) else float(np.abs(force).max()))
        return {"amplitude_y": amp_y, "max_Y": max_y}

    def frequency(self, data: np.ndarray) -> float:
        y = self.column(data, "front.y")
        s = np.sign(y)
        ups = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
        if len(ups) < 2:
            return math.nan
        t = data[:, 0]
        return (len(ups) - 1) / (t[ups[-1]] - t[ups[0]])

    def close(self):
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.communicate()


# --- the simulated critical speed of the linear law ---------------------------------------------


def window_log_amplitude(t, y, yd, window) -> float:
    inside = (t >= window[0]) & (t <= window[1])
    _, a = peaks_hermite(t[inside], y[inside], yd[inside])
    return float(np.mean(np.log(a))) if len(a) else -math.inf


def growth_rate(values: dict, v: float) -> float:
    """Growth rate [1/s] of the front wheelset's y peaks between WINDOW_A and WINDOW_B of a run
    from y_front(0) = 5 mm; +inf if it diverged (|y| > CAP) first."""
    run = Run(values, v, PAPER_START, WINDOW_B[1])
    data = run.advance(WINDOW_B[1])
    if data is None:
        return math.inf
    run.close()
    t, y, yd = data[:, 0], run.column(data, "front.y"), run.column(data, "front.yd")
    ts = [0.5 * sum(WINDOW_A), 0.5 * sum(WINDOW_B)]
    logs = [window_log_amplitude(t, y, yd, w) for w in (WINDOW_A, WINDOW_B)]
    return (logs[1] - logs[0]) / (ts[1] - ts[0])


def simulated_critical_speed(values: dict, lo: float, hi: float, tol: float) -> float:
    """Bisection on the sign of the simulated growth rate; inf if it still decays at hi."""
    if growth_rate(values, hi) < 0:
        return math.inf
    if growth_rate(values, lo) > 0:
        return lo
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if growth_rate(values, mid) > 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


# --- steady limit cycles and sweeps ------------------------------------------------------------


def aitken_limit(history, spacing: int = 2):
    """Limit of the chunk amplitudes extrapolated as a geometric sequence from the last value
    and those `spacing` and 2*`spacing` chunks before (None if they are not converging
    geometrically with a ratio clearly under one: near one the extrapolation would only
    amplify the measurement noise)."""
    if len(history) < 2 * spacing + 1:
        return None
    a0, a1, a2 = history[-1 - 2 * spacing], history[-1 - spacing], history[-1]
    d0, d1 = a1 - a0, a2 - a1
    q = d1 / d0 if d0 else 0.0
    if not 0 < q < 0.9:
        return None
    return a2 + d1 * q / (1 - q)


def settle(values: dict, v: float, start: dict, t_max: float) -> dict:
    """Runs at speed v from `start` until the amplitude settles (`steady`), heads for the centre
    (`equilibrium`), diverges (`unbounded`) or t_max passes (`unconverged`)."""
    run = Run(values, v, start, t_max)
    history, last = [], None
    status = "unconverged"
    t = 0.0
    while t < t_max - 1e-9:
        t += CHUNK
        data = run.advance(t)
        if data is None:
            status = "unbounded" if run.aborted else status
            break
        amps = run.amplitudes(data)
        history.append(amps["amplitude_y"])
        last = (data, amps)
        a = history[-1]
        if a < FLOOR:
            status = "equilibrium"
            break
        if len(history) < 5:
            continue  # the first chunks hold the transient from the start
        d1 = history[-1] - history[-2]
        d2 = history[-1] - history[-3]
        limit = aitken_limit(history)
        if d1 < 0 and limit is not None and limit < 0.02 * a:
            status = "equilibrium"
            break
        steady_limit = limit is None or abs(limit - a) <= 2 * RTOL * a
        if abs(d1) <= RTOL * a and abs(d2) <= 2 * RTOL * a and steady_limit:
            status = "steady"
            break
    run.close()
    point = {"v": v, "status": status, "t": t}
    if status == "unbounded":
        point.update(amplitude_y=math.inf, max_Y=math.inf, frequency=math.nan, state=None)
    elif status == "equilibrium" or last is None:
        point.update(amplitude_y=0.0, max_Y=0.0, frequency=math.nan, state=None)
    else:
        data, amps = last
        point.update(**amps, frequency=run.frequency(data), state=run.state())
        limit = aitken_limit(history)
        point["heading"] = limit if limit is not None else amps["amplitude_y"]
    return point


def sweep(values: dict, speeds, direction: str, s: Settings) -> list[dict]:
    """Quasi-static sweep with continuation (see the module docstring)."""
    restart = dict(PAPER_START) if direction == "down" else {"front_y0": SEED}
    start, points = restart, []
    for v in speeds:
        point = settle(values, v, start, s.t_max)
        points.append(point)
        start = point["state"] if point["state"] else restart
    return points


def scaled(state: dict, factor: float) -> dict:
    return {k: x * factor for k, x in state.items()}


def trend_over(values: dict, v: float, start: dict, key: str, level: float, t_max: float) -> bool:
    """Whether the steady value of `key` at v lies over `level`, from a start on the level: the
    amplitude grows there iff it does (slow one-dimensional amplitude dynamics). Decided on the
    trend of the y amplitude after two chunks of transient, or on the settled value."""
    run = Run(values, v, start, t_max)
    history, keyed = [], []
    t = 0.0
    try:
        while t < t_max - 1e-9:
            t += CHUNK
            data = run.advance(t)
            if data is None:
                return run.aborted
            amps = run.amplitudes(data)
            history.append(amps["amplitude_y"])
            keyed.append(amps[key])
            if len(history) < 4:
                continue  # two chunks of transient, then two changes of the same sign
            a, d, d_before = history[-1], history[-1] - history[-2], history[-2] - history[-3]
            if abs(d) > TREND * a and abs(d_before) > TREND * a and (d > 0) == (d_before > 0):
                return d > 0
            if abs(d) <= 0.2 * TREND * a and abs(d_before) <= 0.2 * TREND * a:
                return keyed[-1] > level
        return keyed[-1] > level
    finally:
        run.close()


def over(point: dict, key: str, level: float) -> bool:
    value = point[key]
    if point["status"] == "unconverged" and point["amplitude_y"] > 0:
        value *= point["heading"] / point["amplitude_y"]
    return value > level


def sustained(values: dict, v: float, level_start: dict, branch_start: dict | None,
              v_linear: float, s: Settings) -> bool:
    """Whether a cycle of amplitude >= A_MIN exists at v (see v_cycle in the docstring)."""
    if trend_over(values, v, level_start, "amplitude_y", A_MIN, s.t_max):
        return True
    if v >= v_linear or branch_start is None:
        return False
    return settled_cycle(settle(values, v, branch_start, s.t_max))


def settled_cycle(point: dict) -> bool:
    """Below v_linear only a motion that settled on a cycle over A_MIN within t_max (or
    diverged) counts: a slow exponential decay, still going at t_max, does not."""
    return point["status"] == "unbounded" or (
        point["status"] == "steady" and point["amplitude_y"] > A_MIN
    )


def limit_speed(values: dict, branch: list[dict], key: str, level: float, v_linear: float,
                s: Settings) -> float:
    """The lowest speed of a branch whose steady `key` exceeds `level` (grid, then bisection)."""
    ordered = sorted(branch, key=lambda p: p["v"])

    def over_level(p):
        if level == A_MIN and p["v"] < v_linear:
            return settled_cycle(p)
        return over(p, key, level)

    over_grid = [i for i, p in enumerate(ordered) if over_level(p)]
    if not over_grid:
        return math.inf
    i = over_grid[0]
    if i == 0:
        return ordered[0]["v"]
    lo, hi = ordered[i - 1]["v"], ordered[i]["v"]
    # A start on the level: the nearest cycle's state scaled to it.
    shape = next((p for p in (ordered[i - 1], ordered[i]) if p["state"] and p[key] > 0
                  and math.isfinite(p[key])), None)
    if shape is not None:
        level_start = scaled(shape["state"], level / shape[key])
        branch_start = ordered[i]["state"]
    else:
        level_start = {"front_y0": level if key == "amplitude_y" else AMPLITUDE_LIMIT}
        branch_start = None
    while hi - lo > s.limit_tol:
        mid = 0.5 * (lo + hi)
        if key == "max_Y":
            point = settle(values, mid, level_start, s.t_max)
            is_over = over(point, key, level)
        elif level == A_MIN:
            is_over = sustained(values, mid, level_start, branch_start, v_linear, s)
        else:
            is_over = trend_over(values, mid, level_start, key, level, s.t_max)
        if is_over:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def grid(v_linear: float, s: Settings) -> list[float]:
    """From the top speed down to below 0.8 v_linear (on the sweep step's multiples)."""
    bottom = s.sweep_step * math.floor(0.8 * v_linear / s.sweep_step)
    n = int(round((s.top_speed - bottom) / s.sweep_step))
    return [s.top_speed - k * s.sweep_step for k in range(n + 1)]


def critical_speeds(law: str, chi: float, vehicle: str, s: Settings,
                    vehicles_to_run: dict[str, dict]) -> dict:
    """Every critical speed of one law, chi and vehicle ('bogie' or 'wheelset')."""
    values = {**law_values(law, chi), **vehicles_to_run[vehicle]}
    bogie_lin, wheelset_lin = linear_critical(values)
    v_linear = bogie_lin
    row = {"law": law, "chi": chi, "vehicle": vehicle, "v_linear": v_linear,
           "v_linear_wheelset_formula": wheelset_lin}
    if law == "linear":
        v_sim = simulated_critical_speed(values, 0.5 * v_linear, min(2.0 * v_linear, s.top_speed),
                                         s.sim_tol)
        row.update(v_sim=v_sim, v_cycle=v_sim, v_amplitude_limit=v_sim, v_force_limit=v_sim)
        branches = {}
    else:
        speeds = grid(v_linear, s)
        branches = {"down": sweep(values, speeds, "down", s)}
        if "up" in s.directions:
            branches["up"] = sweep(values, speeds[::-1], "up", s)
        found = {}
        for name, key, level in (("v_cycle", "amplitude_y", A_MIN),
                                 ("v_amplitude_limit", "amplitude_y", AMPLITUDE_LIMIT),
                                 ("v_force_limit", "max_Y", FORCE_LIMIT)):
            found[name] = min(limit_speed(values, b, key, level, v_linear, s)
                              for b in branches.values())
        row.update(v_sim=math.nan, **found)
        hysteresis = False
        if "up" in branches:
            up = {p["v"]: p for p in branches["up"]}
            for p in branches["down"]:
                q = up[p["v"]]
                if "unconverged" in (p["status"], q["status"]):
                    continue  # still drifting near v_linear from above and from below
                a, b = p["amplitude_y"], q["amplitude_y"]
                if (a > A_MIN) != (b > A_MIN) or (
                    math.isfinite(a) and math.isfinite(b) and abs(a - b) > 0.05 * max(a, b, 1e-3)
                ):
                    hysteresis = True
        row["hysteresis"] = hysteresis if "up" in branches else None
    row["v_nonlinear"] = min(row["v_amplitude_limit"], row["v_force_limit"])
    at_300 = settle(values, V_300, PAPER_START, s.t_max)
    row.update(status_300kmh=at_300["status"], amplitude_300kmh_mm=at_300["amplitude_y"] * 1e3,
               max_Y_300kmh_kN=at_300["max_Y"] / 1e3)
    row["branches"] = branches
    return row


# --- output ------------------------------------------------------------------------------------

COLUMNS = ["law", "chi", "vehicle", "v_linear", "v_sim", "v_cycle", "v_amplitude_limit",
           "v_force_limit", "v_nonlinear", "hysteresis", "status_300kmh", "amplitude_300kmh_mm",
           "max_Y_300kmh_kN"]


def cell(x) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:.6g}"
    return str(x)


def write_csv(rows, path: Path):
    lines = [",".join(COLUMNS)] + [",".join(cell(r.get(c)) for c in COLUMNS) for r in rows]
    path.write_text("\n".join(lines) + "\n")


def speed(x) -> str:
    return "inf" if math.isinf(x) else ("" if math.isnan(x) else f"{x:.2f}")


def markdown_table(rows) -> str:
    """Bogie / single wheelset side by side, one line per law and chi."""
    by = {(r["law"], r["chi"], r["vehicle"]): r for r in rows}
    head = ("| law | chi | v_linear | v_sim | v_cycle | v_amplitude_limit | v_force_limit | "
            "v_nonlinear | y at 300 km/h [mm] |")
    lines = [head, "|" + "---|" * 9]
    for law, chi in sorted({(r["law"], r["chi"]) for r in rows}, key=lambda k: (k[0] != "linear", k[1])):
        pair = [by.get((law, chi, v)) for v in ("bogie", "wheelset")]
        cells = [law, f"{chi:g}"]
        for key in ("v_linear", "v_sim", "v_cycle", "v_amplitude_limit", "v_force_limit",
                    "v_nonlinear"):
            cells.append(" / ".join(speed(p[key]) if p else "-" for p in pair))
        cells.append(" / ".join(
            ("unbounded" if p["status_300kmh"] == "unbounded" else f"{p['amplitude_300kmh_mm']:.2f}")
            if p else "-" for p in pair))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot(rows, branches_of, vehicles_to_run, path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8))
    styles = {"bogie": "-", "wheelset": "--"}
    colors = {"linear": "tab:blue", "displacement": "tab:red"}
    for law in STUDY_LAWS:
        for vehicle in vehicles_to_run:
            sel = sorted((r for r in rows if r["law"] == law and r["vehicle"] == vehicle),
                         key=lambda r: r["chi"])
            if not sel:
                continue
            chi = [r["chi"] for r in sel]
            lin = [r["v_linear"] for r in sel]
            nl = [min(r["v_nonlinear"], TOP_SPEED) for r in sel]
            ax.plot(chi, lin, styles[vehicle], color=colors[law], marker="o", ms=4,
                    label=f"{law}, {vehicle}: v_linear")
            if law != "linear":
                ax.plot(chi, nl, styles[vehicle], color="tab:purple" if vehicle == "bogie" else "k",
                        marker="s", ms=4, label=f"{law}, {vehicle}: v_nonlinear")
    ax.axhline(V_300, color="grey", lw=0.8, ls=":", label="300 km/h")
    ax.set_xlabel("chi")
    ax.set_ylabel("critical speed [m/s]")
    ax.set_title("Critical speeds (v_nonlinear at the top speed = not reached)")
    ax.legend(fontsize=7)
    for (law, chi, vehicle), branches in branches_of.items():
        for direction, points in branches.items():
            pts = [p for p in points if math.isfinite(p["amplitude_y"])]
            bx.plot([p["v"] for p in pts], [p["amplitude_y"] * 1e3 for p in pts],
                    styles[vehicle], marker="." if direction == "down" else "x", ms=4,
                    label=f"{vehicle}, chi = {chi:g}, {direction}")
    bx.axhline(AMPLITUDE_LIMIT * 1e3, color="grey", lw=0.8, ls=":")
    bx.set_xlabel("v [m/s]")
    bx.set_ylabel("steady amplitude of y [mm]")
    bx.set_ylim(0, 12)
    bx.set_title("Displacement-dependent law: bifurcation diagram")
    bx.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def vehicles(frame: dict | None = None, with_wheelset: bool = True) -> dict[str, dict]:
    """The vehicles to compare: the bogie (its frame the FMU's defaults with `frame`, by
    frame parameter name, over them) and the single wheelset (the immovable frame)."""
    found = {"bogie": {f"frame.{name}": float(value) for name, value in (frame or {}).items()}}
    if with_wheelset:
        found["wheelset"] = IMMOVABLE_FRAME
    return found


def run(s: Settings, chis, vehicles_to_run: dict[str, dict], out: Path, log=sys.stderr):
    """Every critical speed of both laws for these chi and vehicles; writes
    `out/bogie_critical.csv` and `bogie_critical.png`; returns the rows."""
    if not BINARY.exists():
        sys.exit(f"{BINARY} is missing: cargo build --release --bin bogie-reference")
    out.mkdir(parents=True, exist_ok=True)
    rows, branches_of = [], {}
    for law in STUDY_LAWS:
        for chi in chis:
            for vehicle in vehicles_to_run:
                t0 = time.perf_counter()
                row = critical_speeds(law, chi, vehicle, s, vehicles_to_run)
                row["seconds"] = time.perf_counter() - t0
                if row["branches"]:
                    branches_of[(law, chi, vehicle)] = row.pop("branches")
                rows.append(row)
                print(f"{law:12s} chi={chi:5g} {vehicle:8s} v_lin={row['v_linear']:.2f} "
                      f"v_nl={speed(row['v_nonlinear'])} ({row['seconds']:.1f} s)", file=log)
    write_csv(rows, out / "bogie_critical.csv")
    plot(rows, branches_of, vehicles_to_run, out / "bogie_critical.png")
    return rows
