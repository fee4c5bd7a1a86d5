"""Spectra and loops of recorded signals: the amplitude spectrum, whole cycles, the area of
a force-stroke loop."""

from __future__ import annotations

import numpy as np


def spectrum(time, signal):
    """One-sided amplitude spectrum of a uniformly sampled signal (Hann window, amplitude
    corrected) and the dominant frequency refined by a parabola through the log-magnitudes."""
    x = np.asarray(signal) - np.mean(signal)
    n = len(x)
    dt = float(time[1] - time[0])
    window = np.hanning(n)
    spec = np.abs(np.fft.rfft(x * window)) * 2.0 / window.sum()
    freqs = np.fft.rfftfreq(n, dt)
    k = int(np.argmax(spec[1:]) + 1)
    f_peak = freqs[k]
    if 1 <= k < len(spec) - 1 and spec[k - 1] > 0 and spec[k + 1] > 0:
        l, c, r = np.log(spec[k - 1:k + 2])
        f_peak = freqs[k] + 0.5 * (l - r) / (l - 2 * c + r) * (freqs[1] - freqs[0])
    return freqs, spec, float(f_peak)


def whole_cycles(time, y):
    """Start and end times of the whole cycles of y (upward zero crossings, interpolated)."""
    t = np.asarray(time)
    s = np.asarray(y)
    k = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    return t[k] - s[k] * (t[k + 1] - t[k]) / (s[k + 1] - s[k])


def loop_area(x, force):
    """Area of the force-stroke loop, the integral of F dx along the recorded path
    (trapezoidal rule), i.e. the energy one damper dissipates over it."""
    x = np.asarray(x)
    f = np.asarray(force)
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(x)))
