"""The runs that scripts/benchmark.py times side by side: the default case (20 s, chi = 100,
300 km/h, tolerance 1e-8, y read every communication step) through fmpy, and the same
equations written in Python for scipy's solve_ivp, which is what a user would write instead
of the FMU. `python -m wheelset_hunting.benchmark scipy FMU` is the scipy run as a whole
process, for comparing process with process against the C master (benches/c/default_case.c).
"""

from __future__ import annotations

import sys
import time

import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Slave

from wheelset_hunting.fmu import start_values

NOMINALS = np.array([1e-3, 1e-2, 1e-3, 1e-2])
"""The FMU's nominals of y, yd, psi, psid: scipy gets the same absolute tolerances."""


def right_hand_side(fmu):
    """Eq. (3) with the FMU's default parameters (the paper's, both dampers of the default
    law alike), written in Python; and the initial state."""
    p = start_values(fmu)
    m0, i0z, b, e, r, lam, q = (p[n] for n in ("m0", "I0z", "b", "e", "r", "lambda", "Q"))
    chi, kx, ky, v = p["chi"], p["kx"], p["ky"], p["v"]
    c, a, alpha, beta, eps = (p[f"damper_y.{n}"] for n in ("c", "a", "alpha", "beta", "eps"))

    def damper(x, xd):
        return c * xd + a * abs(x) ** alpha * (1 + eps * np.sign(x * xd)) * abs(xd) ** beta * np.sign(xd)

    def rhs(t, s):
        y, yd, psi, psid = s
        ty = chi * q * (yd / v - psi)
        tx = chi * q * (lam / r * y + e / v * psid)
        fy = damper(y, yd)
        fx = damper(b * psi, b * psid)
        return [yd, -(2 * ty + 2 * ky * y + 2 * fy) / m0, psid,
                -(2 * e * tx + 2 * b * (kx * b * psi + fx)) / i0z]

    initial = [p["y0"], p["yd0"], p["psi0"], p["psid0"]]
    return rhs, initial


def scipy_default_case(fmu, method="DOP853", stop=20.0, interval=1e-3):
    """solve_ivp at rtol 1e-8 with output every `interval`; returns the solution."""
    from scipy.integrate import solve_ivp

    rhs, initial = right_hand_side(fmu)
    t_eval = np.linspace(0.0, stop, int(round(stop / interval)) + 1)
    return solve_ivp(rhs, (0.0, stop), initial, method=method, rtol=1e-8, atol=1e-8 * NOMINALS,
                     t_eval=t_eval)


def fmpy_default_case(folder, description, step, stop=20.0):
    """The default case through fmpy's FMU2Slave in the extracted FMU `folder`, from
    instantiate to free, y read after every step; returns y at the end."""
    y_ref = next(v.valueReference for v in description.modelVariables if v.name == "y")
    slave = FMU2Slave(guid=description.guid, unzipDirectory=str(folder),
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="bench")
    slave.instantiate()
    slave.setupExperiment(tolerance=1e-8, startTime=0.0, stopTime=stop)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    refs = [y_ref]
    y = 0.0
    for i in range(int(round(stop / step))):
        slave.doStep(i * step, step)
        y = slave.getReal(refs)[0]
    slave.terminate()
    slave.freeInstance()
    return y


def main(argv):
    if len(argv) != 3 or argv[1] != "scipy":
        sys.exit("usage: python -m wheelset_hunting.benchmark scipy FMU")
    start = time.perf_counter()
    solution = scipy_default_case(argv[2])
    print(f"{solution.y[0][-1]:.17g} {solution.nfev} {time.perf_counter() - start:.6f}")


if __name__ == "__main__":
    main(sys.argv)
