"""wheelset_hunting.coupling, the generic master a user starts from: on the bogie of
wheelset_hunting.topology it is the same master as bogie_cosim's (Jacobi, with or without first-order
extrapolation) and meets the coupling error the README states against the monolithic
reference."""

import numpy as np
import pytest

from wheelset_hunting import bogie_cosim as bc
from wheelset_hunting import coupling as cf
from wheelset_hunting.errors import UsageError

T_END = 2.0


@pytest.fixture(scope="module")
def reference():
    return bc.reference(T_END, 1e-4, v=30.0)


@pytest.mark.parametrize("extrapolate,method,stated", [(True, "jacobi-extrapolated", 5.7e-4),
                                                       (False, "jacobi", 5.3e-2)])
def test_generic_master_is_the_bogie_master(fmu_path, frame_fmu, reference, extrapolate, method,
                                            stated):
    units = cf.bogie_units(fmu_path, frame_fmu, v=30.0, front_y0=0.005)
    assert units["front"].start_values == {"v": 30.0, "y0": 0.005}
    assert units["rear"].start_values == {"v": 30.0, "y0": 0.0}
    generic = cf.cosimulate(units, h=1e-3, t_end=T_END, extrapolate=extrapolate,
                            tolerance=1e-10)
    specific = bc.cosimulate(fmu_path, method, 1e-3, T_END, v=30.0, frame_fmu=frame_fmu)
    for name in cf.RECORDED:
        scale = np.abs(specific[name]).max()
        assert np.abs(generic[name] - specific[name]).max() < 1e-12 * scale, name
    error = bc.coupling_error(generic, reference)
    assert error < 1.1 * stated, error
    assert error > 0.9 * stated, error


def test_an_unknown_connection_name_is_an_error(fmu_path, frame_fmu):
    units = {"front": cf.Unit(fmu_path), "frame": cf.Unit(frame_fmu)}
    with pytest.raises(UsageError, match="front .WheelsetHunting. has no variable 'frame_bogus'"):
        cf.cosimulate(units, [("frame.front_y", "front.frame_bogus")], t_end=0.01,
                      recorded=["front.y"])
