#!/usr/bin/env python3
"""Speed figures, measured side by side in one run:

1. native: `cargo bench --bench native` (right-hand side, integrator steps/s, the default case
   through the C API);
2. the default case (20 s, 1 ms communication steps, tolerance 1e-8) through fmpy;
3. the same equations written in Python and integrated by scipy's solve_ivp (RK45, same
   tolerances, output every 1 ms): what a user would write instead of the FMU;
4. the C-ABI fuzzer (tests/fuzz.rs) for --fuzz-calls random calls (default 1,000,000).

Prints medians and the ratio. Usage: scripts/benchmark.py [--repeat N]
"""

import argparse
import os
import re
import statistics
import subprocess
import time
from pathlib import Path

import fmpy
import numpy as np
from scipy.integrate import solve_ivp

from wheelset_hunting.fmu import start_values
from wheelset_hunting.paths import REPO, WHEELSET_FMU
from wheelset_hunting.signals import amplitude

NOMINALS = np.array([1e-3, 1e-2, 1e-3, 1e-2])


def right_hand_side(fmu):
    """Eq. (3) with the FMU's default parameters (the paper's, both dampers of the default
    law alike), written in Python."""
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


def timed(function, repeat):
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=5, help="runs per measurement (default: %(default)s)")
    parser.add_argument("--fmu", type=Path, default=WHEELSET_FMU)
    parser.add_argument("--fuzz-calls", type=int, default=1_000_000, help="0 skips the fuzzer (default: %(default)s)")
    args = parser.parse_args()

    print("== native (cargo bench --bench native)", flush=True)
    native = subprocess.run(["cargo", "bench", "--quiet", "--bench", "native"], cwd=REPO, check=True,
                            capture_output=True, text=True).stdout
    print(native, end="")
    match = re.search(r"0\.001 s communication steps: ([0-9.]+) ms", native)
    native_time = float(match.group(1)) / 1e3

    t_eval = np.linspace(0.0, 20.0, 20001)
    fmpy_time, r = timed(lambda: fmpy.simulate_fmu(str(args.fmu), stop_time=20.0, output_interval=1e-3,
                                                    output=["y"]), args.repeat)
    scipy_repeat = max(1, args.repeat // 2)
    rhs, initial = right_hand_side(args.fmu)
    scipy_time, sol = timed(lambda: solve_ivp(rhs, (0.0, 20.0), initial, method="RK45",
                                              rtol=1e-8, atol=1e-8 * NOMINALS, t_eval=t_eval), scipy_repeat)
    amp_fmu = amplitude(r["y"][r["time"] >= 15.0])
    amp_scipy = amplitude(sol.y[0][t_eval >= 15.0])
    print("== default case: 20 s, 1 ms output, tolerance 1e-8")
    print(f"fmpy simulate_fmu (FMU, Co-Simulation): {fmpy_time * 1e3:8.1f} ms  median of {args.repeat}")
    print(f"scipy solve_ivp RK45 (Python rhs):      {scipy_time * 1e3:8.1f} ms  median of {scipy_repeat}"
          f"  ({sol.nfev} rhs evaluations)")
    print(f"ratio scipy / fmpy+FMU: {scipy_time / fmpy_time:.1f}x;"
          f" scipy / FMU called natively: {scipy_time / native_time:.0f}x")
    print(f"same physics: steady amplitude of y {amp_fmu * 1e3:.6f} mm (FMU) vs {amp_scipy * 1e3:.6f} mm (scipy)")

    if args.fuzz_calls:
        print(f"== fuzzer: {args.fuzz_calls} random C-ABI calls", flush=True)
        run = subprocess.run(["cargo", "test", "--release", "--quiet", "--test", "fuzz", "--", "--nocapture"],
                             cwd=REPO, env={**os.environ, "FUZZ_CALLS": str(args.fuzz_calls)},
                             capture_output=True, text=True)
        print("\n".join(line for line in run.stderr.splitlines() if "calls (seed" in line))
        print("fuzzer:", "passed" if run.returncode == 0 else f"FAILED\n{run.stdout}{run.stderr}")


if __name__ == "__main__":
    main()
