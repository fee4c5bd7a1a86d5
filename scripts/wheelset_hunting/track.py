"""Lateral alignment irregularity of the track from the ORE/ERRI B176 spectrum, as the
`track_y`/`track_yd` input of the wheelset FMU.

The ORE B176 (ERRI) one-sided spatial PSD of the lateral alignment, as it is usually quoted:

    S(Omega) = A * Omega_c^2 / ((Omega^2 + Omega_r^2) * (Omega^2 + Omega_c^2))   [m^2/(rad/m)]

with Omega the spatial angular frequency [rad/m], Omega_c = 0.8246 rad/m, Omega_r = 0.0206 rad/m,
and A = 4.032e-7 m rad for the low level (good track) and 1.080e-6 m rad for the high level.
Its variance is the integral of S over Omega >= 0.

The signal is the usual sum of harmonics with random phases (spectral representation):
    y(s) = sum_k sqrt(2 * S(Omega_k) * dOmega) * cos(Omega_k * s + phi_k),
Omega_k equally spaced over [omega_min, omega_max] (default wavelengths 3 to 120 m; the
wheelset's kinematic (Klingel) wavelength 2 pi sqrt(e r / lambda) = 10.2 m lies inside), phi_k uniform in [0, 2 pi), a fixed seed. At speed v
the wheelset at the front sees y(v t); its rate is v * y'(v t). A wheelset 2a behind sees the
same signal 2a/v later (`--delay`).

`write_csv` writes `time,track_y,track_yd` (s, m, m/s). Feed it to fmpy with `input_from_csv` below:
    fmpy.simulate_fmu(fmu, input=input_from_csv("out/track.csv"), ...)
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

OMEGA_C = 0.8246  # rad/m
OMEGA_R = 0.0206  # rad/m
LEVELS = {"low": 4.032e-7, "high": 1.080e-6}  # A, m rad


def psd(omega, level="low"):
    """ORE/ERRI B176 lateral alignment PSD, one-sided, m^2/(rad/m), at omega in rad/m."""
    a = LEVELS[level]
    omega = np.asarray(omega, dtype=float)
    return a * OMEGA_C**2 / ((omega**2 + OMEGA_R**2) * (omega**2 + OMEGA_C**2))


def harmonics(level="low", wavelength_min=3.0, wavelength_max=120.0, count=2000, seed=1):
    """Frequencies (rad/m), amplitudes (m) and phases of the sum of harmonics."""
    omega_min = 2 * math.pi / wavelength_max
    omega_max = 2 * math.pi / wavelength_min
    d_omega = (omega_max - omega_min) / count
    omega = omega_min + (np.arange(count) + 0.5) * d_omega
    amplitude = np.sqrt(2.0 * psd(omega, level) * d_omega)
    phase = np.random.default_rng(seed).uniform(0.0, 2 * math.pi, count)
    return omega, amplitude, phase


def alignment(s, omega, amplitude, phase):
    """Lateral alignment y(s) and its slope dy/ds at distances s (m)."""
    s = np.asarray(s, dtype=float)
    y = np.empty_like(s)
    slope = np.empty_like(s)
    for start in range(0, len(s), 2048):  # bounded memory: 2048 x harmonics at a time
        chunk = slice(start, start + 2048)
        arg = omega * s[chunk, None] + phase
        y[chunk] = (amplitude * np.cos(arg)).sum(axis=1)
        slope[chunk] = (-amplitude * omega * np.sin(arg)).sum(axis=1)
    return y, slope


def time_signal(v, duration, dt, delay=0.0, **spectrum):
    """`time, track_y, track_yd` at speed v (m/s) for a wheelset `delay` seconds behind."""
    t = np.arange(0.0, duration + 0.5 * dt, dt)
    omega, amplitude, phase = harmonics(**spectrum)
    y, slope = alignment(v * (t - delay), omega, amplitude, phase)
    return t, y, v * slope


def input_from_csv(path):
    """The CSV as the structured array fmpy's simulate_fmu(input=...) takes."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    return np.array(list(zip(data["time"], data["track_y"], data["track_yd"])),
                    dtype=[("time", float), ("track_y", float), ("track_yd", float)])


def write_csv(path, t, y, yd):
    """`time,track_y,track_yd` to a CSV, the file `input_from_csv` and bogie-reference read."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(path, np.column_stack([t, y, yd]), delimiter=",",
               header="time,track_y,track_yd", comments="", fmt="%.9g")
