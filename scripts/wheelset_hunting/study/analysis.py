"""Measurements on simulated hunting motion, gathered under one name (`an.` in the study's
code): each comes from the module of its concern.

- `settings`: `Settings`, the numerical settings of every measurement;
- `simulator`: the `Simulator` protocol, `Chunk`, `Record`, the wheelset FMU as one
  (`WheelsetFmu`), the paper's initial conditions (`PAPER_IC`, `SECOND_IC`);
- `growth`: growth rates and the simulated critical speed of linear laws (bisection);
- `cycles`: the amplitudes of one chunk (peaks of y, psi, Y);
- `settling`: runs until the motion settles, decays or diverges (`settle`, `Point`);
- `limits`: bifurcation sweeps and the limit speeds over an amplitude or force limit;
- `coexisting`: the nonlinear critical speed and the unstable cycle;
- `linear`: the linearised model in Python, an independent reference;
- `spectra`: spectra, whole cycles and loop areas.

Every measurement takes a `Simulator`: the wheelset FMU (`WheelsetFmu`, the paper study) or
the monolithic bogie (`wheelset_hunting.bogie_critical.BogieReference`), with one `Settings`
and plain dicts of start values, and returns dataclasses (the study's tasks store them as
dicts, so that the same code runs serially and on dask workers).
"""

from wheelset_hunting.study.coexisting import (LowestCycle, UnstableCycle, continue_down,  # noqa: F401
                                               holds_cycle, lowest_cycle_speed, unstable_cycle)
from wheelset_hunting.study.cycles import (Amplitudes, chunk_amplitude_y,  # noqa: F401
                                           chunk_amplitudes, chunk_max_Y)
from wheelset_hunting.study.growth import (NOISE_FLOOR, Bisection,  # noqa: F401
                                           critical_speed_bisection, growth_rate, window_amplitude)
from wheelset_hunting.study.limits import (LimitSpeed, crossed_limits, exceeds,  # noqa: F401
                                           limit_speed, lowest_limit_speed, past_transient,
                                           start_on_limit, steady_force_exceeds, sweep,
                                           sweep_speeds)
from wheelset_hunting.study.linear import (hunting_mode, linear_eigenvalues,  # noqa: F401
                                           python_critical_speed)
from wheelset_hunting.study.settings import Settings  # noqa: F401
from wheelset_hunting.study.settling import (Point, aitken_ratio, classify, settle,  # noqa: F401
                                             settled, steady_state)
from wheelset_hunting.study.simulator import (PAPER_IC, SECOND_IC, STATE,  # noqa: F401
                                              STEADY_OUTPUTS, Chunk, Record, Simulator,
                                              WheelsetFmu, is_linear_law, seed_ic, state_ic)
from wheelset_hunting.study.spectra import loop_area, spectrum, whole_cycles  # noqa: F401
