"""The numerical settings of every measurement of the study (and of the bogie's critical
speeds), one frozen dataclass that is part of each cache key."""

from __future__ import annotations

from dataclasses import asdict, dataclass

from wheelset_hunting.fmu import TOLERANCE


@dataclass(frozen=True)
class Settings:
    """Numerical settings of every measurement, for the wheelset study by default (the bogie's
    are `bogie_critical.SETTINGS`). They are part of each cache key of the study, so that a
    changed setting never returns a stale result."""

    sample_step: float = 0.01
    """Communication step where y is recorded [s]: ~9 to 18 samples per hunting cycle (5.5 to
    11 Hz). The Hermite peaks of y, psi and Y (with their rates yd, psid, Y_rate) are then
    within 1e-4 of 0.1 ms sampling on the cycles of tests/python/test_study.py (2e-4 on a
    0.4 m cycle of the power law, chi = 400, at 100 m/s); a parabola through the samples of
    Y alone would overshoot its sharp peaks by up to 2.6% (Y bends where the dampers
    switch). A coarser step would save little: the FMU's own integration is ~70% of a run's
    time (1.8 of 2.55 ms per simulated second, displacement law, chi = 250, 80 m/s; the rest
    is the two ctypes calls of each step, ~2.5 us each), and a run takes 16% less at 20 ms."""
    tolerance: float = TOLERANCE
    """Relative tolerance of the integrator in every run (fmi2SetupExperiment), the FMU's
    default 1e-8. 1e-7 was measured and not taken: on the 60-point map of
    scripts/study_benchmark.py every speed stayed the same and the 300 km/h amplitudes and
    forces within 1.4e-6 of a run at 1e-10, in 0.86 of the serial time; but the paper's
    energy-per-cycle table lost a row (the linear law's neutral cycle at chi = 325), and the
    whole paper was no faster in the one pair of runs made (the machine's speed varied by
    half within the hour). 1e-6 moves a force limit by 0.03 m/s, over the study's 0.01 m/s."""
    window_a: tuple = (2.0, 4.0)
    """First window of the growth-rate measurement [s] (the other modes, damped at more
    than 70 1/s, are gone by then)."""
    window_b: tuple = (12.0, 14.0)
    """Second window [s]."""
    bisection_low: float = 20.0
    bisection_high: float = 150.0
    bisection_tol: float = 0.01
    """Width of the final speed bracket of the bisection [m/s]."""
    bisection_margin: float = 0.05
    """Around an estimate of the critical speed, the half-width [m/s] within which the
    bisection runs its midpoints (`critical_speed_bisection`'s guess); the simulated and the
    eigenvalue critical speeds of the paper's linear laws differ by at most 0.004 m/s."""
    chunk: float = 1.0
    """Length of the chunks whose amplitudes decide that the motion is steady [s]."""
    rtol: float = 1e-3
    """Relative change of amplitude (and extrapolated remaining change) called steady."""
    t_max: float = 60.0
    """Longest settling run [s]; a run still drifting then is marked `unconverged`."""
    floor: float = 1e-6
    """Amplitudes below this [m] are the centred equilibrium."""
    cap: float = 1.0
    """Amplitudes above this [m] are unbounded (the linear creep model means nothing there)."""
    seed: float = 1e-4
    """Small disturbance [m] that starts the upward sweep and restarts it after a decay."""
    sweep_low: float = 50.0
    sweep_high: float = 150.0
    """Top speed of every sweep [m/s]: `inf` in the results means 'not reached up to here'."""
    sweep_step: float = 2.0
    sweep_directions: tuple = ("up", "down")
    """Branches swept by bogie_critical (`--quick`: down only); the study sweeps both."""
    limit_tol: float = 0.02
    """Width of the bracket to which each limit-speed crossing is refined [m/s]."""
    amplitude_limit: float = 0.005
    force_limit: float = 35e3
    force_margin: float = 0.02
    """How far (relative) beyond the force limit a chunk's largest |Y| must lie, with the
    amplitude of y still moving away from the limit, for a run of the force-limit bisection
    to be decided before it settles (`steady_force_exceeds`). On settled cycles the chunks'
    largest |Y| spread by 2.2e-4 (Hermite peaks; 3.0e-3 for a parabola through the samples;
    power law, chi = 250, 70 m/s)."""
    cycle_amplitude: float = 1e-4
    """Smallest amplitude [m] that counts as a hunting limit cycle (v_cycle of the bogie)."""
    trend: float = 1e-4
    """Relative change between chunks taken as a trend (peaks are measured to ~5e-5)."""
    transient_chunks: int = 0
    """Chunks at the start of a run held to be transient, beyond those a decision needs."""
    aitken_spacing: int = 1
    """Chunks between the three amplitudes of the Aitken extrapolation (and of `settled`)."""
    envelope: bool = False
    """A chunk's amplitude of y: its largest peak, or (True) the geometric mean of its peaks,
    the envelope at the peaks' mean time."""
    trend_below_hopf: bool = True
    """Whether, below the Hopf point, a run from the cycle level whose amplitude grows says
    that a cycle over the level exists (`limits.limit_speed`). True where the slow amplitude
    dynamics is one-dimensional (the wheelset, the bogie); False for the whole vehicle, whose
    two bogies' nearly equal hunting modes trade their energy, so that the largest
    wheelset's amplitude rises for a while on a motion that decays: there only a run that
    settles on a cycle over the level says so, for the cycle level and the amplitude limit
    alike (`bogie_critical.simulated_speeds`)."""

    def as_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, data):
        data = dict(data)
        for key in ("window_a", "window_b", "sweep_directions"):
            if key in data:
                data[key] = tuple(data[key])
        return cls(**data)
