"""Runs study tasks serially, on a pool of worker processes of this machine, or on
dask.distributed, with every finished result cached on disk under the hash of its spec, so
that an interrupted sweep resumes where it stopped.

On dask the FMU travels to the workers as bytes (scattered once, broadcast), so any cluster
works, also one whose workers cannot see this machine's files; on a remote cluster the
study's own code is uploaded as a zip.
"""

from __future__ import annotations

import hashlib
import json
import logging
import multiprocessing
import os
import pickle
import sys
import tempfile
import time
import zipfile
from pathlib import Path

from wheelset_hunting.errors import UsageError
from wheelset_hunting.fmu import fmu_digest, model_from_bytes
from wheelset_hunting.study.tasks import TASKS, execute

CODE_VERSION = "13"
"""Bumped whenever a task's algorithm changes, so that old cache entries are not reused."""

PACKAGE = Path(__file__).resolve().parent.parent
"""The wheelset_hunting package (installed editable; a remote cluster gets it as a zip)."""


def task_key(kind: str, spec: dict, digest: str) -> str:
    text = json.dumps([CODE_VERSION, kind, digest, spec], sort_keys=True, default=float)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


class Progress:
    """A one-line progress bar on stderr (a log line per 10% when stderr is not a terminal)."""

    def __init__(self, total: int, label: str, enabled: bool = True):
        self.total, self.label, self.done = total, label, 0
        self.enabled = enabled and total > 0
        self.tty = sys.stderr.isatty()
        self.start = time.perf_counter()
        self._last_decile = -1

    def step(self, n=1):
        self.done += n
        if not self.enabled:
            return
        frac = self.done / self.total
        elapsed = time.perf_counter() - self.start
        line = f"{self.label}: {self.done}/{self.total} [{'#' * int(30 * frac):<30}] {elapsed:5.1f} s"
        if self.tty:
            print("\r" + line, end="" if self.done < self.total else "\n", file=sys.stderr, flush=True)
        elif int(10 * frac) > self._last_decile or self.done == self.total:
            self._last_decile = int(10 * frac)
            print(line, file=sys.stderr, flush=True)


# -- the local pool's workers -----------------------------------------------------------------
_POOL_FMU: bytes | None = None
_POOL_BARRIER = None


def _pool_worker_start(data: bytes, barrier):
    """A worker process of the local pool keeps the FMU's bytes (its model is loaded on first
    use and freed when it ends: `fmu.model_from_bytes`)."""
    global _POOL_FMU, _POOL_BARRIER
    _POOL_FMU, _POOL_BARRIER = data, barrier


def _pool_execute(kind: str, spec: dict):
    return execute(kind, spec, _POOL_FMU)


def _pool_peak_rss_mb() -> tuple[int, float]:
    """(pid, peak RSS [MB]) of the worker that runs it, once all workers hold one (the
    barrier), so that each worker answers exactly once."""
    import resource

    _POOL_BARRIER.wait(timeout=60)
    return os.getpid(), resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


class Runner:
    """Executes lists of (kind, spec) with a cache.

    scheduler (`SCHEDULERS`): "local" (a pool of `workers` processes, forked on Linux, so
    that they start in milliseconds with the study's modules already imported: a dask
    LocalCluster took 1.4 s to start on a 2-core machine, and the continuation's table 5.3 s
    and 12.4 CPU s on it against 3.6 s and 7.1 CPU s on the pool, its scheduler and event
    loops competing with the tasks), "dask" (a dask LocalCluster of `workers` processes,
    one thread each, with its dashboard), "serial" (in this process), or the address of an
    existing dask scheduler.
    """

    def __init__(self, fmu_path, cache_dir=None, scheduler="local", workers=2, progress=True):
        self.fmu = Path(fmu_path).read_bytes()
        self.digest = fmu_digest(self.fmu)
        self.cache = Path(cache_dir) if cache_dir else None
        if self.cache:
            self.cache.mkdir(parents=True, exist_ok=True)
        self.scheduler = scheduler
        self.workers = workers
        self.progress = progress
        self.client = None
        self.cluster = None
        self.pool = None
        self._fmu_future = None
        self.computed = 0
        self.from_cache = 0

    # -- dask ---------------------------------------------------------------------------------
    def _connect(self):
        if self.client is not None:
            return
        from dask.distributed import Client, LocalCluster

        if self.scheduler == "dask":
            # Workers are new processes of this Python, where the package is installed.
            self.cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1,
                                        processes=True, dashboard_address=":0",
                                        silence_logs=logging.ERROR)
            self.client = Client(self.cluster)
        else:
            try:
                self.client = Client(self.scheduler)
            except (ValueError, OSError) as error:  # a bad address, or nobody answers there
                raise UsageError(f"--scheduler {self.scheduler}: {error}") from None
            with tempfile.TemporaryDirectory() as folder:  # uploaded at once, then removed
                self.client.upload_file(str(self._code_zip(Path(folder))))
        self._fmu_future = self.client.scatter(self.fmu, broadcast=True, hash=False)

    def _code_zip(self, folder: Path) -> Path:
        """The package as a zip in `folder`, for workers that do not share this file system."""
        target = folder / "wheelset_hunting_code.zip"
        with zipfile.ZipFile(target, "w") as z:
            for f in sorted(PACKAGE.rglob("*.py")):
                z.write(f, f"{PACKAGE.name}/{f.relative_to(PACKAGE)}")
        return target

    def _start_pool(self):
        if self.pool is not None:
            return
        from concurrent.futures import ProcessPoolExecutor

        # fork where it is safe (Linux: no Objective-C runtime, the study starts no threads
        # of its own before its tasks); spawn elsewhere.
        context = multiprocessing.get_context("fork" if sys.platform == "linux" else "spawn")
        self.pool = ProcessPoolExecutor(self.workers, mp_context=context,
                                        initializer=_pool_worker_start,
                                        initargs=(self.fmu, context.Barrier(self.workers)))

    def start(self):
        """Starts the workers now (else on the first map that computes)."""
        if self.scheduler == "local":
            self._start_pool()
        elif self.scheduler != "serial":
            self._connect()

    def worker_peak_memory_mb(self) -> list[float]:
        """The peak resident memory of each worker process [MB], sorted."""
        if self.scheduler == "serial":
            import resource

            return [resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024]
        if self.scheduler == "local":
            self._start_pool()
            answers = dict(f.result() for f in [self.pool.submit(_pool_peak_rss_mb)
                                               for _ in range(self.workers)])
            return sorted(answers.values())
        self._connect()

        def peak():
            import resource

            return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024

        return sorted(self.client.run(peak).values())

    def close(self):
        if self.pool is not None:
            self.pool.shutdown()
            self.pool = None
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()
        self.client = self.cluster = None

    # -- cache --------------------------------------------------------------------------------
    def _path(self, key):
        return self.cache / f"{key}.pkl" if self.cache else None

    def _load(self, key):
        path = self._path(key)
        if path and path.exists():
            try:
                return True, pickle.loads(path.read_bytes())
            except Exception:
                path.unlink()  # a half-written entry from an interrupted run
        return False, None

    def _store(self, key, result):
        path = self._path(key)
        if path:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_bytes(pickle.dumps(result))
            tmp.replace(path)  # atomic: an interruption never leaves a truncated entry

    # -- running ------------------------------------------------------------------------------
    def map(self, kind: str, specs: list[dict], label: str | None = None) -> list:
        """Results of TASKS[kind] for each spec, in order: cached ones loaded, the others
        computed (and cached as each one finishes)."""
        assert kind in TASKS, kind
        keys = [task_key(kind, spec, self.digest) for spec in specs]
        results, todo, first = [None] * len(specs), [], {}
        for i, key in enumerate(keys):
            if key in first:
                continue  # the same spec twice: computed once, copied below
            first[key] = i
            hit, value = self._load(key)
            if hit:
                results[i] = value
                self.from_cache += 1
            else:
                todo.append(i)
        progress = Progress(len(todo), label or kind, self.progress)
        if self.scheduler == "serial":
            model = model_from_bytes(self.fmu)
            for i in todo:
                results[i] = TASKS[kind](model, specs[i])
                self._store(keys[i], results[i])
                progress.step()
        elif todo and self.scheduler == "local":
            from concurrent.futures import as_completed

            self._start_pool()
            futures = {self.pool.submit(_pool_execute, kind, specs[i]): i for i in todo}
            try:
                for future in as_completed(futures):
                    i = futures[future]
                    results[i] = future.result()
                    self._store(keys[i], results[i])
                    progress.step()
            except BaseException:
                for future in futures:
                    future.cancel()  # a refusal (or ^C) ends the map, not only its wait
                raise
        elif todo:
            from dask.distributed import as_completed

            self._connect()
            futures = self.client.map(execute, [kind] * len(todo), [specs[i] for i in todo],
                                      fmu=self._fmu_future, key=[f"{kind}-{keys[i]}" for i in todo])
            index = {f.key: i for f, i in zip(futures, todo)}
            for future in as_completed(futures):
                i = index[future.key]
                results[i] = future.result()
                self._store(keys[i], results[i])
                progress.step()
        self.computed += len(todo)
        return [results[first[key]] for key in keys]
