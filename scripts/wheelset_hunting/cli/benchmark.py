"""Speed figures of the default case, measured side by side in one run.

The default case: 20 s, 300 km/h, chi = 100, tolerance 1e-8, y read at every communication
step; each figure the median of --repeat runs:

1. native: `cargo bench --bench native` (right-hand side, both integrator pairs against the
   tolerance, the default case through the C API inside one process);
2. whole process against whole process: the C master benches/c/default_case.c (dlopen, 20,000
   fmi2DoStep of 1 ms) against scipy's solve_ivp DOP853 at rtol 1e-8 with the same equations in
   Python (`python -m wheelset_hunting.benchmark scipy`), the runs interleaved; and the floor
   of the C master: the same process with no step;
3. in one process: fmpy's FMU2Slave at 10 ms communication steps (instantiate to free) beside
   the same scipy run;
4. the C-ABI fuzzer (tests/fuzz.rs) for --fuzz-calls random calls.
"""

from __future__ import annotations

from pathlib import Path

from wheelset_hunting.cli.common import count, fmu_argument, number
from wheelset_hunting.paths import WHEELSET_FMU


def add_arguments(parser):
    parser.add_argument("--repeat", type=count, default=5,
                        help="runs per measurement (default: %(default)s)")
    fmu_argument(parser, WHEELSET_FMU, "the wheelset .fmu")
    parser.add_argument("--fuzz-calls", type=number(int, at_least=0), default=1_000_000,
                        help="random C-ABI calls of the fuzzer, 0 skips it (default: %(default)s)")


def timed(function, repeat):
    """(median wall time over `repeat` calls, the last result)."""
    import statistics
    import time

    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def c_master(folder: Path) -> Path:
    """benches/c/default_case.c compiled (gcc -O2) into `folder`."""
    import subprocess

    from wheelset_hunting.paths import REPO

    exe = folder / "default_case"
    subprocess.run(["cc", "-O2", "-I", str(REPO / "include"), str(REPO / "benches/c/default_case.c"),
                    "-o", str(exe), "-ldl"], check=True)
    return exe


def run(args):
    import os
    import statistics
    import subprocess
    import sys
    import tempfile
    import time

    import fmpy

    from wheelset_hunting.benchmark import fmpy_default_case, scipy_default_case
    from wheelset_hunting.paths import REPO

    import shutil

    from wheelset_hunting.cli.common import UsageError

    if shutil.which("cargo") is None:
        raise UsageError("cargo is not on PATH: the native figures and the fuzzer are Rust's")
    print("== native (cargo bench --bench native)", flush=True)
    native = subprocess.run(["cargo", "bench", "--quiet", "--bench", "native"], cwd=REPO, check=True,
                            capture_output=True, text=True).stdout
    print(native, end="")

    description = fmpy.read_model_description(str(args.fmu))
    y_ref = next(v.valueReference for v in description.modelVariables if v.name == "y")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(fmpy.extract(str(args.fmu), unzipdir=os.path.join(tmp, "fmu")))
        library = folder / "binaries" / "linux64" / f"{description.coSimulation.modelIdentifier}.so"
        exe = c_master(Path(tmp))
        master = [str(exe), str(library), description.guid, str(y_ref), "20"]
        python = [sys.executable, "-m", "wheelset_hunting.benchmark", "scipy", str(args.fmu)]
        runs = {"c": [], "floor": [], "scipy": []}
        outputs = {}
        for _ in range(args.repeat):  # interleaved, so that a load on the machine hits both
            for key, command in (("c", master + ["20000"]), ("floor", master + ["0"]), ("scipy", python)):
                start = time.perf_counter()
                outputs[key] = subprocess.run(command, check=True, capture_output=True, text=True).stdout
                runs[key].append(time.perf_counter() - start)
        c_time, floor, scipy_time = (statistics.median(runs[k]) for k in ("c", "floor", "scipy"))
        y_c = float(outputs["c"])
        y_scipy, nfev = float(outputs["scipy"].split()[0]), int(outputs["scipy"].split()[1])
        print(f"== whole process, default case at 1 ms communication steps, medians of {args.repeat}")
        print(f"C master through the C API (20,000 fmi2DoStep): {c_time * 1e3:9.1f} ms")
        print(f"  of which process, dlopen, instantiate, free:  {floor * 1e3:9.1f} ms")
        print(f"scipy solve_ivp DOP853 rtol 1e-8 (Python rhs): {scipy_time * 1e3:9.1f} ms ({nfev} evaluations)")
        print(f"ratio C master / scipy: {c_time / scipy_time:.5f} (1/{scipy_time / c_time:.0f}; target 1/1000)")
        print(f"same physics: y(20) = {y_c:.9e} m (FMU) and {y_scipy:.9e} m (scipy)")

        scipy_in_process, _ = timed(lambda: scipy_default_case(args.fmu), max(1, args.repeat // 2))
        fmpy_time, y_fmpy = timed(lambda: fmpy_default_case(folder, description, 1e-2), args.repeat)
        print("== in one process: fmpy FMU2Slave at 10 ms steps, instantiate to free, y read every step")
        print(f"fmpy + FMU:  {fmpy_time * 1e3:9.2f} ms, {fmpy_time / 2000 * 1e6:.1f} us per step and read")
        print(f"scipy:       {scipy_in_process * 1e3:9.1f} ms")
        print(f"ratio fmpy / scipy: {fmpy_time / scipy_in_process:.5f} "
              f"(1/{scipy_in_process / fmpy_time:.0f}; target 1/250)")

    if args.fuzz_calls:
        print(f"== fuzzer: {args.fuzz_calls} random C-ABI calls", flush=True)
        fuzz = subprocess.run(["cargo", "test", "--release", "--quiet", "--test", "fuzz", "--", "--nocapture"],
                              cwd=REPO, env={**os.environ, "FUZZ_CALLS": str(args.fuzz_calls)},
                              capture_output=True, text=True)
        print("\n".join(line for line in fuzz.stderr.splitlines() if "calls (seed" in line))
        print("fuzzer:", "passed" if fuzz.returncode == 0 else f"FAILED\n{fuzz.stdout}{fuzz.stderr}")
