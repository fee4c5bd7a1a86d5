"""The monolithic bogie FMU (build/BogieHunting.fmu, issue 15): valid, and equal to the Rust
reference `bogie-reference` (an independent program over the same model: its own driver
of the integrator and its own CSV output), and Model Exchange agrees with Co-Simulation."""

import io
import subprocess

import fmpy
import numpy as np
from fmpy.validation import validate_fmu

from wheelset_hunting.paths import REFERENCE_BINARY, REPO

FMU = REPO / "build" / "BogieHunting.fmu"
OUTPUTS = ["front.y", "rear.y", "frame.y", "frame.psi"]


def reference(**arguments):
    run = subprocess.run([str(REFERENCE_BINARY), *(f"{k}={v}" for k, v in arguments.items())],
                         capture_output=True, text=True, check=True)
    return np.genfromtxt(io.StringIO(run.stdout), delimiter=",", names=True)


def test_the_description_validates():
    assert validate_fmu(str(FMU)) == []
    names = {v.name for v in fmpy.read_model_description(str(FMU)).modelVariables}
    assert {"front.chi", "rear.chi", "frame.mass", "front.y0", "frame.y0", "v",
            "front.track_y", "rear.track_y", "front.creep_law"} <= names


def test_co_simulation_equals_the_reference_to_1e_10():
    # 30 m/s, front y0 = 5 mm, and different wheelsets (chi) to see that each gets its own.
    start = {"v": 30.0, "front.y0": 0.005, "rear.chi": 200.0}
    fmu = fmpy.simulate_fmu(str(FMU), stop_time=2.0, output_interval=1e-3, relative_tolerance=1e-10,
                            start_values=start, output=OUTPUTS)
    # bogie-reference sets both wheelsets alike: compare the equal-wheelset case with it.
    equal = fmpy.simulate_fmu(str(FMU), stop_time=2.0, output_interval=1e-3, relative_tolerance=1e-10,
                              start_values={"v": 30.0, "front.y0": 0.005}, output=OUTPUTS)
    ref = reference(v=30, front_y0=0.005, t_end=2, dt=1e-3, tol=1e-10)
    for name in OUTPUTS:
        column = ref[name.replace(".", "")]
        assert np.abs(column).max() > 1e-4, name
        assert np.abs(equal[name] - column).max() <= 1e-10 * np.abs(column).max(), name
    # The rear's own chi changes the motion.
    assert np.abs(fmu["rear.y"] - equal["rear.y"]).max() > 1e-5


def test_model_exchange_with_cvode_matches_co_simulation():
    common = dict(stop_time=2.0, output_interval=1e-3, start_values={"v": 30.0, "front.y0": 0.005},
                  output=OUTPUTS)
    cs = fmpy.simulate_fmu(str(FMU), relative_tolerance=1e-10, **common)
    me = fmpy.simulate_fmu(str(FMU), fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                           **common)
    for name in OUTPUTS:
        deviation = np.abs(np.interp(cs["time"], me["time"], me[name]) - cs[name]).max()
        assert deviation < 1e-6 * np.abs(cs[name]).max(), (name, deviation)


def test_on_an_immovable_frame_each_wheelset_is_the_single_wheelset_fmu(fmu_path):
    """A frame so heavy and so stiffly held that it does not move: each wheelset of the
    bogie FMU follows the wheelset FMU on its fixed frame (a different FMU, the paper's
    unit), from 5 mm at the front and -3 mm at the rear, at 300 km/h."""
    immovable = {f"frame.{k}": 1e14 for k in ("mass", "yaw_inertia", "ky2", "kx2", "cy2", "cx2")}
    common = dict(stop_time=3.0, output_interval=1e-2, relative_tolerance=1e-10)
    bogie = fmpy.simulate_fmu(str(FMU), start_values={"v": 83.33, "front.y0": 0.005, "rear.y0": -0.003,
                                                      **immovable},
                              output=["front.y", "rear.y"], **common)
    for name, y0 in (("front.y", 0.005), ("rear.y", -0.003)):
        alone = fmpy.simulate_fmu(fmu_path, start_values={"v": 83.33, "y0": y0}, output=["y"], **common)
        assert np.abs(alone["y"]).max() > 1e-3
        assert np.abs(bogie[name] - alone["y"]).max() < 1e-8, name


def test_over_a_track_fed_two_semi_wheelbases_apart_it_equals_the_reference(tmp_path):
    """The track inputs: an alignment sampled every 1 ms (a 4 m wave of 1 mm) fed to the front wheelset and, 2a/v later, to the rear one, each as a ramp
    over every 1 ms step (fmi2SetRealInputDerivatives: the linear interpolation of the
    samples); `bogie-reference` reads the same samples and delays them itself. At 25 m/s,
    2a/v = 0.1 s is a whole number of steps, so the ramps are exactly its interpolation."""
    from wheelset_hunting.fmu import instantiate

    h, t_end, v = 1e-3, 1.0, 25.0
    time = np.arange(0.0, t_end + h / 2, h)
    omega = 2 * np.pi * v / 4.0
    track_y = 1e-3 * np.sin(omega * time)  # from 0: the rear's track starts without a jump
    track_yd = 1e-3 * omega * np.cos(omega * time)
    csv = tmp_path / "track.csv"
    np.savetxt(csv, np.column_stack([time, track_y, track_yd]), delimiter=",",
               header="time,track_y,track_yd", comments="")
    ref = reference(v=v, front_y0=0.0, t_end=t_end, dt=h, tol=1e-10, track=csv)
    a = float(next(var.start for var in fmpy.read_model_description(str(FMU)).modelVariables
                   if var.name == "frame.a"))
    delay = int(round(2 * a / v / h))
    assert abs(delay * h - 2 * a / v) < 1e-12

    def sample(values, k):  # zero before the track begins, held after its end
        return 0.0 if k < 0 else values[min(k, len(values) - 1)]

    fmu = instantiate(FMU, "track", {"v": v, "front.y0": 0.0}, tolerance=1e-10)
    names = ["front.track_y", "front.track_yd", "rear.track_y", "rear.track_yd"]
    got = [fmu.get(OUTPUTS)]
    try:
        for k in range(len(time) - 1):
            now = [sample(track_y, k), sample(track_yd, k),
                   sample(track_y, k - delay), sample(track_yd, k - delay)]
            then = [sample(track_y, k + 1), sample(track_yd, k + 1),
                    sample(track_y, k + 1 - delay), sample(track_yd, k + 1 - delay)]
            fmu.set(names, now, rates=[(b - c) / h for b, c in zip(then, now)])
            fmu.step(k * h, h)
            got.append(fmu.get(OUTPUTS))
    finally:
        fmu.free()
    got = np.array(got)
    for i, name in enumerate(OUTPUTS):
        column = ref[name.replace(".", "")]
        assert np.abs(column).max() > 1e-4, name
        assert np.abs(got[:, i] - column).max() <= 1e-8 * np.abs(column).max(), name
