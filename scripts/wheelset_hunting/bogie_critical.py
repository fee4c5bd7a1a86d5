#!/usr/bin/env python3
"""Critical speeds of the monolithic bogie against the single wheelset of the paper, for the
linear viscous and the displacement-dependent primary dampers (issue 5).

Everything is computed with the Rust reference `target/release/bogie-reference` (build it with
`cargo build --release --bin bogie-reference`), run through `BogieReference`, the bogie's
`Simulator` for the study's measurements (`wheelset_hunting.study.analysis`, with the bogie's
`SETTINGS`). The single wheelset of the paper (a wheelset on a fixed frame) is the same binary
with an immovable frame (`IMMOVABLE_FRAME`: a frame 1e14 times heavier and stiffer; the Rust
tests show that each wheelset then follows the single wheelset to 1e-8 m and has its linear
critical speed), so that both vehicles go through the same code and the same definitions. The
bogie's frame is the default of src/model/bogie.rs (assumed values, see the README).

Definitions (speeds in m/s; "amplitude" = the larger y amplitude of the front and rear
wheelsets over one chunk of `chunk` s, each the geometric mean of its peaks; "force" = the
largest |Y| of the two wheelsets, with Y = 2*Ty = 2*chi*Q*(yd/v - psi), eq. (1), computed
here from the CSV columns yd and psi since the reference does not print Y):

- v_linear: the eigenvalue critical speed of the linearisation (`bogie-reference critical`),
  the Hopf point where the centred running loses stability.
- v_sim (linear law only): the simulated critical speed, where the growth rate of the front
  wheelset's y peaks between the windows `window_a` and `window_b` of a run from
  y_front(0) = 5 mm changes sign, bisected to `bisection_tol` between 0.5 and 2 v_linear
  (`analysis.critical_speed_bisection`). The motion is linear: below v_sim it decays, above
  it grows without bound, so for the linear law v_cycle = v_amplitude_limit = v_force_limit
  = v_sim.
- For the displacement-dependent law, a bifurcation diagram swept downwards from the top
  speed with continuation (each speed starts from the final state of the speed above; from
  the paper's y(0) = 5 mm at the top and after a decay or a divergence) and upwards from a
  `seed` start (continuation, restarted from the seed after a decay or a divergence); each
  point settles, decays to the centre or diverges (|y| > `cap`, "unbounded")
  (`analysis.sweep`, `analysis.steady_state`). On each branch the lowest grid speed over a
  level is refined by bisection to `limit_tol` between it and the settled grid speed below
  (`analysis.limit_speed`); the result is the lower of the two branches (hysteresis would
  make them differ):
  - v_cycle: the lowest speed at which a hunting limit cycle of amplitude at least
    `cycle_amplitude` = 0.1 mm exists (an unbounded motion counts as over every level).
    Decided by the amplitude trend from a start on that level; below v_linear (where only a
    subcritical branch could hold a cycle) also by continuation from the cycle of the lowest
    sustained grid speed, counted only if it settles on a cycle within t_max (a slow
    exponential decay still going at t_max does not count). For a supercritical
    Hopf bifurcation v_cycle is v_linear plus the small speed step over which the cycle grows
    to 0.1 mm; below v_linear it reveals hysteresis.
  - v_amplitude_limit: the lowest speed at which the steady hunting amplitude exceeds the 5 mm
    amplitude limit (flange clearance), decided by the trend from a start on the 5 mm level.
  - v_force_limit: the lowest speed at which the steady largest |Y| exceeds 35 kN (Prud'homme,
    10 kN + Q/3 for Q = 75 kN), decided by settling from a start scaled to 35 kN.
  - v_nonlinear = min(v_amplitude_limit, v_force_limit): the nonlinear critical speed, the
    speed up to which the hunting stays within both safety limits (the paper's criterion).
  "inf": not reached up to the top speed. hysteresis: whether the two branches differ (by the
  0.1 mm level or by 5% of the amplitude) at a grid speed where both runs settled, decayed or
  diverged within t_max.
- amplitude_300kmh_mm, max_Y_300kmh_kN: the steady motion at 83.33 m/s from the paper's start
  ("unbounded" if it diverges).

Output: out/bogie_critical/bogie_critical.csv and bogie_critical.png (`wheelset-hunting bogie`,
scripts/bogie_critical.py, prints the table).
"""

from __future__ import annotations

import math
import subprocess
import sys
import time
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path

import numpy as np

from wheelset_hunting.errors import UsageError
from wheelset_hunting.fmu import start_values
from wheelset_hunting.laws import PAPER_Y0, V_300, law_values
from wheelset_hunting.paths import OUT, WHEELSET_FMU
from wheelset_hunting.paths import REFERENCE_BINARY as BINARY
from wheelset_hunting.signals import prudhomme_limit
from wheelset_hunting.study import analysis as an

CHIS = (50.0, 100.0, 200.0, 300.0, 400.0)
QUICK_CHIS = (100.0,)
"""`--quick`: chi = 100 only."""
STUDY_LAWS = ("linear", "displacement")
DEFAULT_OUT = OUT / "bogie_critical"
"""Where `wheelset-hunting bogie` writes bogie_critical.csv and bogie_critical.png."""


@cache
def axle_load() -> float:
    """Axle load Q of the model: the wheelset FMU's default, which is the binary's (read when
    first needed, so that importing this module needs no built FMU)."""
    return start_values(WHEELSET_FMU)["Q"]


@cache
def settings() -> an.Settings:
    """The bogie's settings of the study's measurements (`SETTINGS`)."""
    return an.Settings(
        tolerance=1e-8,  # of the reference's integrator
        sample_step=0.005,  # the output interval: ~70 samples per cycle of the ~3 Hz hunting
        # Late windows: at chi = 400 the bogie has a second mode at nearly the hunting frequency
        # (18.5 against 18.6 rad/s) damped at only 0.76 1/s, whose beat biases earlier windows.
        window_a=(10.0, 12.0), window_b=(20.0, 22.0),
        t_max=40.0,
        cap=0.1,  # stops a diverging bogie run sooner: each row of its CSV is parsed in Python
        sweep_high=150.0, sweep_step=2.0, limit_tol=0.05,
        force_limit=prudhomme_limit(axle_load()),
        # The same beat modulates the bogie's chunk amplitudes: read through it by the envelope
        # (geometric mean of the peaks), two chunks more of transient and Aitken over every other
        # chunk (with the study's: v_cycle up to 0.09 m/s and |Y| at 300 km/h 2% off).
        envelope=True, transient_chunks=2, aitken_spacing=2,
    )


@cache
def quick_settings() -> an.Settings:
    """`--quick`: coarse sweeps, downward only, looser bisections (`QUICK`)."""
    return replace(settings(), sweep_step=5.0, limit_tol=0.1, bisection_tol=0.05, t_max=30.0,
                   sweep_directions=("down",))


_LAZY = {"Q": axle_load, "SETTINGS": settings, "QUICK": quick_settings}


def __getattr__(name):
    """`Q`, `SETTINGS` and `QUICK`, computed from the FMU on first use."""
    if name in _LAZY:
        return _LAZY[name]()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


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


def arguments(values: dict) -> list[str]:
    return [f"{k}={v!r}" if isinstance(v, float) else f"{k}={v}" for k, v in values.items()]


def linear_critical(values: dict, vehicle: dict | None = None) -> tuple[float, float]:
    """(bogie, single wheelset) eigenvalue critical speeds from `bogie-reference critical`."""
    args = [str(BINARY), "critical", *arguments({**values, **(vehicle or {})})]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout.split()
    bogie, wheelset = (float(x) for x in out[1].split(","))
    return bogie, wheelset


class BogieReference:
    """The bogie (or, with `IMMOVABLE_FRAME` in the values, the single wheelset) as a
    `Simulator`: `bogie-reference` streams its CSV line by line, read chunk by chunk; the run
    is killed once the caller has decided, or as soon as |y| > `cap`."""

    def lateral_start(self, y0: float) -> dict:
        return {"front_y0": y0}

    def _start(self, values, v, start, t_end, s) -> subprocess.Popen:
        args = {**values, "v": float(v), "t_end": float(t_end), "dt": s.sample_step,
                "tol": s.tolerance, "front_y0": 0.0, **start}
        return subprocess.Popen([str(BINARY), *arguments(args)], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)

    def _rows(self, proc, t_to, cap, iy):
        """Rows up to t_to: (rows, 'ok' | 'ended' | 'over cap')."""
        rows = []
        while True:
            line = proc.stdout.readline()
            if not line:
                return rows, "ended"
            row = [float(x) for x in line.split(",")]
            rows.append(row)
            if max(abs(row[i]) for i in iy) > cap:
                return rows, "over cap"
            if row[0] >= t_to - 1e-9:
                return rows, "ok"

    def chunks(self, values, v, start, t_end, s):
        proc = self._start(values, v, start, t_end, s)
        try:
            index = {n: i for i, n in enumerate(proc.stdout.readline().strip().split(","))}
            iy = [index[f"{w}.y"] for w in WHEELSETS]
            two_chi_q = 2.0 * float(values["chi"]) * axle_load()
            t = 0.0
            while t < t_end - 1e-9:
                t += s.chunk
                rows, how = self._rows(proc, t, s.cap, iy)
                if how == "over cap":
                    yield an.Chunk(t, np.empty(0), [], None, aborted=True)
                    return
                if how == "ended":
                    return
                data = np.array(rows)
                wheelsets = []
                for w in WHEELSETS:
                    signals = {n: data[:, index[f"{w}.{n}"]] for n in an.STATE}
                    signals["Y"] = two_chi_q * (signals["yd"] / v - signals["psi"])
                    wheelsets.append(signals)
                state = {n: rows[-1][index[c]] for n, c in zip(START_NAMES, STATE_COLUMNS)}
                yield an.Chunk(t, data[:, 0], wheelsets, state)
        finally:
            if proc.poll() is None:
                proc.kill()
            proc.communicate()

    def windows(self, values, v, start, s):
        t_end = s.window_b[1]
        proc = self._start(values, v, start, t_end, s)
        try:
            index = {n: i for i, n in enumerate(proc.stdout.readline().strip().split(","))}
            rows, how = self._rows(proc, t_end, s.cap, [index[f"{w}.y"] for w in WHEELSETS])
        finally:
            if proc.poll() is None:
                proc.kill()
            proc.communicate()
        if how == "over cap":
            return None
        data = np.array(rows)
        return an.Record(data[:, 0], data[:, index["front.y"]], data[:, index["front.yd"]])


BOGIE = BogieReference()


# --- the critical speeds of one law, chi and vehicle ---------------------------------------------


@dataclass
class CriticalSpeeds:
    """Every critical speed of one law, chi and vehicle ('bogie' or 'wheelset') [m/s]."""

    law: str
    chi: float
    vehicle: str
    v_linear: float
    v_linear_wheelset_formula: float
    v_sim: float = math.nan
    v_cycle: float = math.nan
    v_amplitude_limit: float = math.nan
    v_force_limit: float = math.nan
    hysteresis: bool | None = None
    status_300kmh: str = ""
    amplitude_300kmh_mm: float = math.nan
    max_Y_300kmh_kN: float = math.nan
    seconds: float = math.nan
    branches: dict = field(default_factory=dict, repr=False)
    """Displacement law: the swept branches {'down': [Point], 'up': [Point]} (by continuation:
    the branch's cycles, {'stable': [...], 'unstable': [...]})."""

    @property
    def v_nonlinear(self) -> float:
        return min(self.v_amplitude_limit, self.v_force_limit)


def sweep_settings(v_linear: float, s: an.Settings) -> an.Settings:
    """The sweep from the top speed down to below 0.8 v_linear (on the sweep step's multiples),
    and the linear law's bisection between 0.5 and 2 v_linear."""
    bottom = s.sweep_step * math.floor(0.8 * v_linear / s.sweep_step)
    return replace(s, sweep_low=bottom, bisection_low=0.5 * v_linear,
                   bisection_high=min(2.0 * v_linear, s.sweep_high))


def hysteresis(branches: dict, s: an.Settings) -> bool:
    """Whether the two branches differ (by the cycle level or by 5% of the amplitude) at a
    grid speed where both runs settled, decayed or diverged."""
    up = {p.v: p for p in branches["up"]}
    for p in branches["down"]:
        q = up[p.v]
        if "unconverged" in (p.status, q.status):
            continue  # still drifting near v_linear from above and from below
        a, b = p.amplitude_y, q.amplitude_y
        if (a > s.cycle_amplitude) != (b > s.cycle_amplitude) or (
            math.isfinite(a) and math.isfinite(b) and abs(a - b) > 0.05 * max(a, b, 1e-3)
        ):
            return True
    return False


def critical_speeds(law: str, chi: float, vehicle: str, s: an.Settings,
                    vehicles_to_run: dict[str, dict]) -> CriticalSpeeds:
    """Every critical speed of one law, chi and vehicle (see the module docstring)."""
    values = {**law_values(law, chi), **vehicles_to_run[vehicle]}
    v_linear, wheelset_lin = linear_critical(values)
    return simulated_speeds(CriticalSpeeds(law, chi, vehicle, v_linear, wheelset_lin), BOGIE,
                            values, s)


def simulated_speeds(row: CriticalSpeeds, sim: an.Simulator, values: dict,
                     s: an.Settings) -> CriticalSpeeds:
    """The simulated columns of `row` (its law, chi and v_linear given) on the vehicle `sim`
    at `values`, by the definitions of the module docstring: the bogie's (`BOGIE`) and the
    whole vehicle's (`vehicle_critical.VehicleFmu`)."""
    s = sweep_settings(row.v_linear, s)
    if an.is_linear_law(values):
        v_sim = an.critical_speed_bisection(sim, values, s).v_sim
        if math.isnan(v_sim):  # it grows already at 0.5 v_linear
            v_sim = s.bisection_low
        row.v_sim = row.v_cycle = row.v_amplitude_limit = row.v_force_limit = v_sim
    else:
        row.branches = {d: an.sweep(sim, values, s, d) for d in s.sweep_directions}
        # Below the Hopf point only a settled cycle counts for the cycle level, and for the
        # amplitude limit too where the trend misleads there (`Settings.trend_below_hopf`).
        for name, key, level, hopf in (
                ("v_cycle", "amplitude_y", s.cycle_amplitude, row.v_linear),
                ("v_amplitude_limit", "amplitude_y", s.amplitude_limit,
                 None if s.trend_below_hopf else row.v_linear),
                ("v_force_limit", "max_Y", s.force_limit, None)):
            setattr(row, name, min(an.limit_speed(sim, values, b, key, level, s, hopf).v
                                   for b in row.branches.values()))
        row.hysteresis = hysteresis(row.branches, s) if "up" in row.branches else None
    at_300 = an.steady_state(sim, values, V_300, sim.lateral_start(PAPER_Y0), s)
    row.status_300kmh = at_300.status
    row.amplitude_300kmh_mm = at_300.amplitude_y * 1e3
    row.max_Y_300kmh_kN = at_300.max_Y / 1e3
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
    lines = [",".join(COLUMNS)] + [",".join(cell(getattr(r, c)) for c in COLUMNS) for r in rows]
    path.write_text("\n".join(lines) + "\n")


def speed(x) -> str:
    return "inf" if math.isinf(x) else ("" if math.isnan(x) else f"{x:.2f}")


def markdown_table(rows) -> str:
    """Bogie / single wheelset side by side, one line per law and chi."""
    by = {(r.law, r.chi, r.vehicle): r for r in rows}
    head = ("| law | chi | v_linear | v_sim | v_cycle | v_amplitude_limit | v_force_limit | "
            "v_nonlinear | y at 300 km/h [mm] |")
    lines = [head, "|" + "---|" * 9]
    for law, chi in sorted({(r.law, r.chi) for r in rows},
                      key=lambda k: (k[0] != "linear", k[1])):
        pair = [by.get((law, chi, v)) for v in ("bogie", "wheelset")]
        cells = [law, f"{chi:g}"]
        for key in ("v_linear", "v_sim", "v_cycle", "v_amplitude_limit", "v_force_limit",
                    "v_nonlinear"):
            cells.append(" / ".join(speed(getattr(p, key)) if p else "-" for p in pair))
        cells.append(" / ".join(
            (p.status_300kmh if p.status_300kmh in ("unbounded", "off the branch")
             else f"{p.amplitude_300kmh_mm:.2f}")
            if p else "-" for p in pair))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot(rows, vehicles_to_run, s: an.Settings, path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8))
    styles = {"bogie": "-", "wheelset": "--"}
    colors = {"linear": "tab:blue", "displacement": "tab:red"}
    for law in STUDY_LAWS:
        for vehicle in vehicles_to_run:
            sel = sorted((r for r in rows if r.law == law and r.vehicle == vehicle),
                         key=lambda r: r.chi)
            if not sel:
                continue
            chi = [r.chi for r in sel]
            lin = [r.v_linear for r in sel]
            nl = [min(r.v_nonlinear, s.sweep_high) for r in sel]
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
    for r in rows:
        for direction, points in r.branches.items():
            pts = [p for p in points if math.isfinite(p.amplitude_y)]
            bx.plot([p.v for p in pts], [p.amplitude_y * 1e3 for p in pts],
                    styles[r.vehicle], marker="." if direction in ("down", "stable") else "x", ms=4,
                    label=f"{r.vehicle}, chi = {r.chi:g}, {direction}")
    bx.axhline(s.amplitude_limit * 1e3, color="grey", lw=0.8, ls=":")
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


def run(s: an.Settings, chis, vehicles_to_run: dict[str, dict], out: Path,
        log=sys.stderr) -> list[CriticalSpeeds]:
    """Every critical speed of both laws for these chi and vehicles; writes
    `out/bogie_critical.csv` and `bogie_critical.png`; returns the rows."""
    if not BINARY.exists():
        raise UsageError(f"{BINARY} is missing: cargo build --release --bin bogie-reference")
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for law in STUDY_LAWS:
        for chi in chis:
            for vehicle in vehicles_to_run:
                t0 = time.perf_counter()
                row = critical_speeds(law, chi, vehicle, s, vehicles_to_run)
                row.seconds = time.perf_counter() - t0
                rows.append(row)
                print(f"{law:12s} chi={chi:5g} {vehicle:8s} v_lin={row.v_linear:.2f} "
                      f"v_nl={speed(row.v_nonlinear)} ({row.seconds:.1f} s)", file=log)
    write_csv(rows, out / "bogie_critical.csv")
    plot(rows, vehicles_to_run, s, out / "bogie_critical.png")
    return rows
