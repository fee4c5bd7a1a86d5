"""The amplitudes of one chunk of a run: the peaks of y, psi and Y (Hermite, with their
rates), the largest over the wheelsets."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wheelset_hunting.signals import peaks, peaks_hermite
from wheelset_hunting.study.settings import Settings
from wheelset_hunting.study.simulator import Chunk


@dataclass
class Amplitudes:
    """A chunk's amplitudes, each the largest over the wheelsets."""

    y: float
    psi: float
    Y: float


def _amplitude(time, signal, rate, mean_of_peaks: bool) -> float:
    if rate is not None:
        _, a = peaks_hermite(time, signal, rate)
    else:
        _, a = peaks(time, signal)
    if mean_of_peaks:
        a = a[a > 0]
    if len(a) == 0:
        return float(np.abs(signal).max())
    return float(np.exp(np.mean(np.log(a)))) if mean_of_peaks else float(a.max())


def chunk_amplitudes(chunk: Chunk, s: Settings) -> Amplitudes:
    """|peak| of y, psi and Y (Hermite, with their rates) in one chunk, the largest
    over the wheelsets (the extreme sample if there is no peak, as in a monotonic decay). Of
    psi and Y the largest peak; of y the largest or, with `s.envelope`, the geometric mean."""
    return Amplitudes(chunk_amplitude_y(chunk, s),
                      max(_amplitude(chunk.time, w["psi"], w["psid"], False) for w in chunk.wheelsets),
                      chunk_max_Y(chunk))


def chunk_max_Y(chunk: Chunk) -> float:
    """The largest |Y| of `chunk_amplitudes` alone (what the force-limit runs read on every
    chunk): the larger of the Hermite peaks (with `Y_rate`) and the samples. At high speed Y
    can spike between two samples whose rates have one sign, a peak the cubic misses but
    the samples bound from below (displacement law, chi = 200, 124 m/s: the cubic alone
    1.5e-3 low, with the samples 1.5e-4). A simulator that records no `Y_rate` (the bogie
    reference of bogie_critical) gets the parabola through the samples."""
    def largest(w):
        rate = w.get("Y_rate")
        refined = _amplitude(chunk.time, w["Y"], rate, False)
        return refined if rate is None else max(refined, float(np.abs(w["Y"]).max()))
    return max(largest(w) for w in chunk.wheelsets)


def chunk_amplitude_y(chunk: Chunk, s: Settings) -> float:
    """The amplitude of y of `chunk_amplitudes` alone: what the decisions read on every
    chunk (psi and Y are wanted of the last chunk only)."""
    return max(_amplitude(chunk.time, w["y"], w["yd"], s.envelope) for w in chunk.wheelsets)
