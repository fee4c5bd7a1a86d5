"""The study's sweeps across hosts (issue 13, part 4): a dask scheduler and two workers, each
on a host of its own, compute the same study as a local run, to the last bit.

The hosts are network namespaces on this machine, made here with `ip netns` (so the test
needs root; where that is not permitted it fails, it does not skip):

    root namespace: the client (this test)    bridge whc<pid>b              10.213.K.254/24
      |-- veth -- netns whc-<pid>-sched       eth0 10.213.K.1   dask scheduler, port 8786
      |-- veth -- netns whc-<pid>-w1          eth0 10.213.K.2   dask worker, 1 thread
      `-- veth -- netns whc-<pid>-w2          eth0 10.213.K.3   dask worker, 1 thread

K is the first 10.213.K.0/24 that no interface or route of this machine uses. Every packet
between client, scheduler and workers crosses a veth pair and the bridge; the test asserts
that the workers the scheduler knows are exactly the two namespaces' addresses.

Like a machine of a real cluster, each host has the Python environment and nothing else of
this project: scheduler and workers (`dask scheduler`, `dask worker`) run in a mount
namespace of their own, where the checkout is covered by an empty tmpfs with only the
virtualenv bound back at its path (it lives inside the checkout here; on a cluster it is any
Python with requirements.txt), and where /tmp is the host's own folder. So a worker cannot
import the study's code from scripts/ (the folder the editable install puts on the import path does
not exist there), nor read build/, the client's FMU or any file of this test: the code can
only come from the zip the Runner uploads (client.upload_file), the FMU only from the bytes
it scatters. The test asserts this on the workers themselves (client.run):
`wheelset_hunting.__file__` lies in the uploaded zip in the worker's local directory; the
one FMU the worker's tasks ran was extracted by model_from_bytes into the host's own /tmp,
under the digest of the client's FMU; the checkout's scripts/ and build/, the client's FMU
and the test's folder do not exist there; and each worker executed tasks.

The study is the reproduction as `wheelset-hunting study --chi 50,100 --sweep-step 10 --top-speed
100 --scheduler ADDRESS` runs it (reproduction.run_all through the Runner, which study.py
hands --scheduler unchanged; every kind of task, 10 rows of critical speeds), and the tables
study.py writes from its results, without the figures and the report (their rendering would
cost as much time as the tasks, and they hold no number of the tables). It runs once on the
namespaces and once on a 2-worker LocalCluster, each from nothing (no cache). Every task's
whole result must be equal (np.testing.assert_equal: bit for bit, time histories included),
every CSV byte for byte, critical_speeds.parquet exactly: the same FMU bytes compute the same
numbers on any host. The exceptions are the two numbers the study computes with numpy's
eigenvalues, which go through LAPACK (`LAPACK_FIELDS`): OpenBLAS picks its kernel by the CPU,
or by OPENBLAS_CORETYPE where that is set, and kernels differ in the last bits. Those are
compared at `LAPACK_RTOL`; the local run's workers are given another kernel on purpose
(`OTHER_KERNEL`), so that the test sees a heterogeneous cluster on every machine, whatever
the calling environment sets.

Both runs use a copy of build/WheelsetHunting.fmu taken at the start, so that a rebuild during
the test cannot make them differ. Teardown, after a failure too, kills the process groups of
scheduler and workers, deletes the namespaces (and so their veths) and the bridge; leftovers
of an earlier run that was killed (names carrying the pid of a pytest no longer running) are
removed first.
"""

from __future__ import annotations

import contextlib
import ipaddress
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from wheelset_hunting.fmu import fmu_digest
from wheelset_hunting.paths import REPO

PREFIX = "whc"
"""Names of this test's namespaces (whc-<pid>-<host>) and links (whc<pid><letter>)."""
PORT = 8786
"""The scheduler's port: dask's default, free since the scheduler has a namespace to itself."""
VENV = Path(sys.prefix)
"""The Python environment the hosts run (this test's own)."""
CHI = [50.0, 100.0]  # the cheapest two: the power law costs more with chi
SWEEP_STEP = 10.0
TOP_SPEED = 100.0
"""A small but whole reproduction (every kind of task, 10 rows of critical speeds): the
options given to study.py."""
LAPACK_FIELDS = {"frequency_linear_hz", "v_python"}
"""Results of numpy's eig (analysis.hunting_mode, the Python cross-check of the FMU's
eigenvalues). The FMU has no output for them: its omega_c is eq. (8)'s undamped pulsation,
not the hunting frequency of a damped law at v_sim."""
LAPACK_RTOL = 1e-11
"""Two OpenBLAS kernels give eigenvalues a few ulp apart (7e-16 relative seen on the
frequency); v_python's bisection stops at a bracket of 1e-12 of the speed, and a last-bit
difference can flip the sign test at one midpoint next to the root, which moves the result
by up to about that bracket."""
OTHER_KERNEL = "Prescott"
"""OPENBLAS_CORETYPE of the local run's workers: the oldest x86-64 kernel, which differs from
what OpenBLAS picks on any AVX machine (the hosts run with a clean environment). Ignored where
numpy's BLAS is not a DYNAMIC_ARCH OpenBLAS: the runs then agree exactly."""


def run(*args, check=True):
    result = subprocess.run(list(args), capture_output=True, text=True)
    if check and result.returncode != 0:
        raise RuntimeError(f"{shlex.join(args)} failed ({result.returncode}): {result.stderr.strip()}")
    return result


def alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    return True


def remove_leftovers():
    """Namespaces, their processes and the bridge of runs whose pytest has gone (SIGKILL)."""
    for line in run("ip", "netns", "list").stdout.splitlines():
        name = line.split()[0] if line.split() else ""
        m = re.fullmatch(rf"{PREFIX}-(\d+)-\w+", name)
        if m and not alive(int(m.group(1))):
            for pid in run("ip", "netns", "pids", name, check=False).stdout.split():
                try:
                    os.kill(int(pid), signal.SIGKILL)  # a dask process of that run
                except ProcessLookupError:
                    pass
            run("ip", "netns", "del", name, check=False)
    for line in run("ip", "-o", "link", "show").stdout.splitlines():
        m = re.match(rf"\d+: ({PREFIX}(\d+)[a-z0-9]+)[@:]", line)
        if m and not alive(int(m.group(2))):
            run("ip", "link", "del", m.group(1), check=False)


def free_subnet() -> ipaddress.IPv4Network:
    used = run("ip", "-o", "-4", "addr", "show").stdout + run("ip", "-4", "route").stdout
    for k in range(256):
        net = ipaddress.IPv4Network(f"10.213.{k}.0/24")
        if f"10.213.{k}." not in used:
            return net
    raise RuntimeError("no free 10.213.K.0/24 on this machine")


def kill_groups(procs: list[subprocess.Popen], grace: float = 5.0):
    """SIGTERM to the process groups these processes lead (the dask processes and their
    children), SIGKILL to those left after `grace` seconds."""
    for p in procs:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(p.pid, signal.SIGTERM)
    deadline = time.monotonic() + grace
    for p in procs:
        with contextlib.suppress(subprocess.TimeoutExpired):
            p.wait(max(0.0, deadline - time.monotonic()))
    for p in procs:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(p.pid, signal.SIGKILL)  # the leader gone, children may remain
        p.wait()


def host_script(host_dir: Path) -> str:
    """Shell lines run inside a host's own mount namespace before its dask process: the
    checkout covered, /tmp the host's own, the venv bound back at its path. The venv and the
    host's /tmp are first held on a tmpfs at /mnt (private to the namespace, like every mount
    here), so that the order works wherever the checkout is, also under /tmp."""
    q = shlex.quote
    return "\n".join([
        "set -e",
        "mount -t tmpfs -o mode=755,size=1m hold /mnt",
        "mkdir /mnt/venv /mnt/tmp",
        f"mount --bind {q(str(VENV))} /mnt/venv",
        f"mount --bind {q(str(host_dir / 'tmp'))} /mnt/tmp",
        f"mount -t tmpfs -o mode=755,size=1m no-checkout {q(str(REPO))}",
        "mount --bind /mnt/tmp /tmp",
        f"mkdir -p {q(str(VENV))}",
        f"mount --bind /mnt/venv {q(str(VENV))}",
        "cd /tmp",
        'exec "$@"',
    ])


@dataclass
class Host:
    name: str
    ns: str
    ip: str
    dir: Path
    log: Path
    proc: subprocess.Popen | None = None


@dataclass
class Cluster:
    subnet: ipaddress.IPv4Network
    scheduler: Host
    workers: list[Host]
    hosts: list[Host] = field(default_factory=list)

    @property
    def address(self):
        return f"tcp://{self.scheduler.ip}:{PORT}"

    def logs(self):
        return "\n".join(f"--- {h.name} ({h.ns}, {h.ip}):\n" + h.log.read_text()[-3000:]
                         for h in self.hosts if h.log.exists())


def start(host: Host, *command):
    """`command` on `host`: in its network namespace and in a mount namespace of its own, in a
    new session (its process group is killed at the end), with a clean environment."""
    env = {"PATH": f"{VENV / 'bin'}:/usr/sbin:/usr/bin:/sbin:/bin", "HOME": "/tmp",
           "LANG": "C.UTF-8"}
    log = host.log.open("w")
    host.proc = subprocess.Popen(
        ["ip", "netns", "exec", host.ns, "unshare", "--mount", "--propagation", "private",
         "sh", "-c", host_script(host.dir), host.name, *command],
        stdout=log, stderr=subprocess.STDOUT, env=env, cwd=host.dir, start_new_session=True)
    log.close()


def wait_for_port(cluster: Cluster, timeout=60.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cluster.scheduler.proc.poll() is not None:
            pytest.fail("the scheduler exited:\n" + cluster.logs())
        try:
            socket.create_connection((cluster.scheduler.ip, PORT), timeout=1).close()
            return
        except OSError:
            time.sleep(0.2)
    pytest.fail(f"no scheduler at {cluster.address} after {timeout} s:\n" + cluster.logs())


@pytest.fixture
def cluster(tmp_path):
    """Three hosts on a bridge (see the module's docstring); torn down whatever happens."""
    if os.geteuid() != 0 or shutil.which("ip") is None or shutil.which("unshare") is None:
        pytest.fail("test_cluster needs root, iproute2's `ip` and util-linux's `unshare`: it "
                    "makes network and mount namespaces (CI runs it as root)")
    remove_leftovers()
    pid = os.getpid()
    subnet = free_subnet()
    addresses = list(subnet.hosts())
    bridge = f"{PREFIX}{pid}b"
    hosts = []
    for i, name in enumerate(("sched", "w1", "w2")):
        d = tmp_path / "hosts" / name
        (d / "tmp").mkdir(parents=True)
        (d / "venv").mkdir()
        hosts.append(Host(name, f"{PREFIX}-{pid}-{name}", str(addresses[i]), d,
                          tmp_path / "hosts" / f"{name}.log"))
    c = Cluster(subnet, hosts[0], hosts[1:], hosts)
    made_bridge, made_ns = False, []
    try:
        try:
            run("ip", "link", "add", bridge, "type", "bridge")
            made_bridge = True
            run("ip", "addr", "add", f"{addresses[-1]}/{subnet.prefixlen}", "dev", bridge)
            run("ip", "link", "set", bridge, "up")
            for i, h in enumerate(hosts):
                run("ip", "netns", "add", h.ns)
                made_ns.append(h.ns)
                outer, inner = f"{PREFIX}{pid}{'sxy'[i]}", f"{PREFIX}{pid}{'sxy'[i]}p"
                run("ip", "link", "add", outer, "type", "veth", "peer", "name", inner)
                run("ip", "link", "set", inner, "netns", h.ns)
                run("ip", "link", "set", outer, "master", bridge, "up")
                run("ip", "-n", h.ns, "link", "set", inner, "name", "eth0")
                run("ip", "-n", h.ns, "addr", "add", f"{h.ip}/{subnet.prefixlen}", "dev", "eth0")
                run("ip", "-n", h.ns, "link", "set", "eth0", "up")
                run("ip", "-n", h.ns, "link", "set", "lo", "up")
        except RuntimeError as e:
            pytest.fail(f"could not make the test's hosts with `ip netns` and veth pairs: {e}")
        dask = str(VENV / "bin" / "dask")
        start(c.scheduler, dask, "scheduler", "--host", c.scheduler.ip, "--port", str(PORT),
              "--no-dashboard", "--idle-timeout", "600")
        wait_for_port(c)
        for w in c.workers:
            start(w, dask, "worker", c.address, "--host", w.ip, "--name", w.name,
                  "--nthreads", "1", "--local-directory", "/tmp/dask", "--no-dashboard",
                  "--death-timeout", "60")
        yield c
    finally:
        kill_groups([h.proc for h in hosts if h.proc is not None])
        for ns in made_ns:
            run("ip", "netns", "del", ns, check=False)
        if made_bridge:
            run("ip", "link", "del", bridge, check=False)


def study_tables(scheduler: str, out: Path, fmu: Path):
    """What `scripts/study.py --out OUT --scheduler SCHEDULER` with the test's options computes
    (reproduction.run_all through the Runner), and the tables it writes from that: its CSVs
    and critical_speeds.parquet. Not the figures and the report, whose rendering would cost
    as much time as the tasks and holds no number of the tables."""
    from wheelset_hunting.study import reproduction
    from wheelset_hunting.study.options import Options
    from wheelset_hunting.study.runner import Runner

    options = Options(out=out, chi=CHI, fmu=fmu, sweep_step=SWEEP_STEP,
                                   top_speed=TOP_SPEED, scheduler=scheduler)
    runner = Runner(fmu, None, scheduler, workers=2, progress=False)
    try:
        raw = reproduction.run_all(runner, CHI, reproduction.settings_from(options))
    finally:
        runner.close()
    out.mkdir(parents=True)
    reproduction.write_tables(out, raw, CHI, reproduction.runner_starts(options))
    return raw, runner


def split_lapack(result, path=()):
    """`result` without the LAPACK_FIELDS, and those by their path of keys."""
    if not isinstance(result, dict):
        return result, {}
    kept, taken = {}, {}
    for key, value in result.items():
        if key in LAPACK_FIELDS:
            taken[path + (key,)] = value
        else:
            kept[key], inner = split_lapack(value, path + (key,))
            taken.update(inner)
    return kept, taken


def test_study_on_a_cluster_of_namespaces_equals_a_local_run(cluster, tmp_path, fmu_path, monkeypatch):
    from dask.distributed import Client

    fmu = tmp_path / "client" / "WheelsetHunting.fmu"
    fmu.parent.mkdir()
    shutil.copyfile(fmu_path, fmu)
    assert zipfile.is_zipfile(fmu), f"{fmu_path} was being rebuilt: run the test again"
    digest = fmu_digest(fmu.read_bytes())
    # What the client's side writes to its temporary folder (the Runner's zip of the code,
    # the FMUs the LocalCluster's workers extract) goes to this test's folder.
    client_tmp = tmp_path / "client" / "tmp"
    client_tmp.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(client_tmp))
    monkeypatch.setenv("TMPDIR", str(client_tmp))

    def probe(dask_worker, hidden):
        """On each worker (client.run; a local function, so it travels by value: this module
        cannot be imported there): where its code and its FMU came from."""
        import tempfile

        import wheelset_hunting
        import wheelset_hunting.fmu

        return {"code": wheelset_hunting.__file__,
                "local_directory": dask_worker.local_directory,
                "tmp": tempfile.gettempdir(),
                "models": {k: str(m.folder) for k, m in wheelset_hunting.fmu._MODELS.items()},
                "visible": [p for p in hidden if os.path.exists(p)],
                "executed": dask_worker.state.executed_count}

    with Client(cluster.address, timeout="30s") as client:
        try:
            client.wait_for_workers(2, timeout=60)
        except TimeoutError:
            pytest.fail("the workers did not join:\n" + cluster.logs())
        workers = client.scheduler_info()["workers"]
        hosts = sorted(addr.removeprefix("tcp://").rsplit(":", 1)[0] for addr in workers)
        assert hosts == sorted(w.ip for w in cluster.workers), workers
        assert all(ipaddress.IPv4Address(h) in cluster.subnet for h in hosts)

        # The client of the study is this process, in the root namespace (a fourth host).
        remote = tmp_path / "remote"
        raw_remote, runner = study_tables(cluster.address, remote, fmu)
        computed = runner.computed
        hidden = [str(REPO / "scripts"), str(REPO / "build"), str(fmu), str(tmp_path)]
        seen = client.run(probe, hidden=hidden)

    assert sorted(seen) == sorted(workers)
    executed = 0
    for address, s in seen.items():
        host = next(w for w in cluster.workers if f"//{w.ip}:" in address)
        # The study's code: imported from the zip the client uploaded into the worker's dir.
        zip_path = Path(s["local_directory"]) / "wheelset_hunting_code.zip"
        assert s["code"] == str(zip_path / "wheelset_hunting" / "__init__.py"), s
        assert s["local_directory"].startswith("/tmp/dask/"), s
        assert (host.dir / "tmp" / zip_path.relative_to("/tmp")).is_file()
        # The FMU: extracted by model_from_bytes into the host's own /tmp, from bytes of the
        # client's FMU (its digest is the key of the extracted folder).
        assert s["tmp"] == "/tmp" and list(s["models"]) == [digest], s
        folder = Path(s["models"][digest])
        assert folder.parent == Path("/tmp") and folder.name.startswith(f"wheelset-fmu-{digest}-"), s
        assert (host.dir / "tmp" / folder.name / "modelDescription.xml").is_file()
        # Nothing of the checkout or of the client's files exists on the worker.
        assert s["visible"] == [], s
        assert s["executed"] > 0, f"{host.name} ran no task: {s}"
        executed += s["executed"]
    assert executed >= computed > 0

    # The local run: a LocalCluster of 2 workers in this namespace, from nothing (no cache).
    # (A dask LocalCluster, not the local pool: its workers are new processes, which load
    # OpenBLAS anew with the kernel below; the pool's forked workers keep this process's.)
    local = tmp_path / "local"
    monkeypatch.setenv("OPENBLAS_CORETYPE", OTHER_KERNEL)  # the LocalCluster's workers inherit it
    raw_local, runner = study_tables("dask", local, fmu)
    assert runner.computed == computed
    # Every task's whole result (sweeps, time histories, cycles), not only what the tables
    # keep: exactly, but for what went through LAPACK.
    (exact_remote, lapack_remote), (exact_local, lapack_local) = map(split_lapack, (raw_remote,
                                                                                    raw_local))
    np.testing.assert_equal(exact_remote, exact_local)
    assert sorted(lapack_remote) == sorted(lapack_local) and lapack_remote
    for path, value in lapack_remote.items():
        np.testing.assert_allclose(value, lapack_local[path], rtol=LAPACK_RTOL, atol=0,
                                   err_msg=str(path))

    csvs = sorted(p.name for p in local.glob("*.csv"))
    assert {"critical_speed.csv", "bifurcation.csv", "spectra.csv"} <= set(csvs)
    for name in csvs:
        assert (remote / name).read_bytes() == (local / name).read_bytes(), name
    rows = (remote / "critical_speed.csv").read_text().splitlines()
    assert len(rows) == 1 + len(CHI) * 5, rows  # 5 laws
    tables = [pd.read_parquet(d / "critical_speeds.parquet") for d in (remote, local)]
    lapack = sorted(LAPACK_FIELDS & set(tables[0].columns))
    assert lapack == ["v_python"], tables[0].columns
    pd.testing.assert_frame_equal(*(t.drop(columns=lapack) for t in tables), check_exact=True)
    np.testing.assert_allclose(*(t[lapack].to_numpy() for t in tables), rtol=LAPACK_RTOL, atol=0)
