"""The track irregularity: its spectrum against the ORE/ERRI B176 formula, and fmpy feeding it
to the FMU's track_y/track_yd inputs."""

import math

import numpy as np
from scipy.signal import welch

from wheelset_hunting import track as ti


def test_generated_alignment_has_the_b176_spectrum():
    """Welch estimate of one 16 km realization against the target PSD, in 8 wavelength bands
    from 4 to 100 m (each band averages many Welch bins, so the estimate is good to ~10%)."""
    ds = 0.5
    s = np.arange(0.0, 16384.0, ds)
    omega, amplitude, phase = ti.harmonics(level="high", count=1500, seed=7)
    y, slope = ti.alignment(s, omega, amplitude, phase)
    f, p_f = welch(y, fs=1.0 / ds, nperseg=2048)  # one-sided, m^2 per (1/m)
    omega_bins, p_omega = 2 * math.pi * f, p_f / (2 * math.pi)  # m^2 per (rad/m)
    edges = np.geomspace(2 * math.pi / 100.0, 2 * math.pi / 4.0, 9)
    for lo, hi in zip(edges[:-1], edges[1:]):
        band = (omega_bins >= lo) & (omega_bins < hi)
        estimated = np.trapezoid(p_omega[band], omega_bins[band])
        fine = np.linspace(omega_bins[band][0], omega_bins[band][-1], 2001)
        target = np.trapezoid(ti.psd(fine, "high"), fine)
        assert abs(estimated / target - 1) < 0.15, (lo, hi, estimated, target)
    # The variance of the band-limited spectrum, the slope as the derivative of y.
    band_variance = sum(amplitude**2) / 2
    assert abs(np.var(y) / band_variance - 1) < 0.15
    # The slope (track_yd / v) is the derivative of y: central differences on a fine grid.
    fine_s = np.arange(0.0, 200.0, 0.005)
    fine_y, fine_slope = ti.alignment(fine_s, omega, amplitude, phase)
    assert np.allclose(np.gradient(fine_y, 0.005)[1:-1], fine_slope[1:-1], rtol=0,
                       atol=1e-3 * np.abs(fine_slope).max())
    # High level is the low level scaled by A_high / A_low.
    assert math.isclose(ti.psd(0.3, "high") / ti.psd(0.3, "low"), 1.080e-6 / 4.032e-7)


def test_fmpy_feeds_the_irregularity_to_the_creep_forces(fmu_path, tmp_path):
    """The CSV through fmpy's input: the longitudinal creep force the FMU reports is eq. (1)
    with y - track_y, track_y being the CSV's value applied at the start of each step."""
    import fmpy

    v, h = 83.33, 1e-3
    t, y_track, yd_track = ti.time_signal(v, 2.0, h, level="high", seed=3)
    path = tmp_path / "track.csv"
    np.savetxt(path, np.column_stack([t, y_track, yd_track]), delimiter=",",
               header="time,track_y,track_yd", comments="", fmt="%.17g")
    signal = ti.input_from_csv(path)
    result = fmpy.simulate_fmu(fmu_path, stop_time=2.0, output_interval=h, input=signal,
                               start_values={"y0": 0.0, "v": v},
                               output=["y", "psid", "Tx"])
    chi, q, lam, r, e = 100.0, 75e3, 0.13, 0.46, 0.75
    applied = np.interp(result["time"] - h, t, y_track)
    expected = chi * q * (lam / r * (result["y"] - applied) + e / v * result["psid"])
    later = result["time"] > h / 2
    assert np.allclose(result["Tx"][later], expected[later], rtol=0,
                       atol=1e-9 * np.abs(result["Tx"]).max())
    # Starting centred, the wheelset moves only because of the track.
    assert np.abs(result["y"]).max() > 0.2 * np.abs(y_track).max()
