"""Where candidates are evaluated: in this process, a local process pool, or a Dask cluster.

Every evaluator has one method, ``imap(study, genomes)``, yielding the
evaluation records (:func:`hullblend.optimise.pipeline.evaluate`) *as they
complete* (any order), so the runner archives each at once. The evaluation is a
pure function of (study, genome), so the GA's result does not depend on the
evaluator or on the order of completion.

Dask (``--scheduler ADDRESS``, or a ``distributed.Client`` passed in) is
imported lazily; without it the error names the extra ``hullblend[dask]``.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, Protocol

from ..errors import HullInputError
from . import cluster
from .pipeline import evaluate
from .registry import import_plugins
from .study import Study, genome_key, round_genome

log = logging.getLogger(__name__)

__all__ = ["Evaluator", "SerialEvaluator", "PoolEvaluator", "DaskEvaluator", "make_evaluator", "default_workers"]


def default_workers() -> int:
    """Number of cores available to this process."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


class Evaluator(Protocol):
    """Evaluates genomes, yielding records as they complete."""

    name: str

    def imap(self, study: Study, genomes: Sequence[Sequence[float]]) -> Iterator[dict[str, Any]]: ...

    def close(self) -> None: ...


class SerialEvaluator:
    """Evaluate in this process, one after the other."""

    name = "serial"

    def imap(self, study: Study, genomes: Sequence[Sequence[float]]) -> Iterator[dict[str, Any]]:
        """Yield the records in order."""
        for g in genomes:
            yield evaluate(study, g)

    def close(self) -> None:
        """Nothing to release."""


def _watch_parent(pid: int, period: float = 1.0) -> None:
    """Exit this worker when the process that made the pool is gone (e.g. killed with SIGKILL)."""
    while True:
        time.sleep(period)
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            os._exit(0)
        except PermissionError:  # pragma: no cover - pid reused by another user's process
            os._exit(0)


def _warm(plugins: tuple[str, ...], parent_pid: int) -> None:
    """Worker initialiser: import the study's plugins (they register stages); exit with the parent."""
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")  # before numba is first imported in this worker
    threading.Thread(target=_watch_parent, args=(parent_pid,), daemon=True, name="hullblend-parent-watch").start()
    import_plugins(plugins)


class PoolEvaluator:
    """A local process pool (``concurrent.futures``, forkserver start so no thread state is inherited).

    Parameters
    ----------
    workers : int
        Number of worker processes (>= 1).
    plugins : tuple of str
        Modules each worker imports first.
    """

    name = "pool"

    def __init__(self, workers: int, plugins: tuple[str, ...] = ()) -> None:
        # one BLAS/OpenMP thread per worker process (as Dask's nanny does): the workers are the parallelism;
        # the forkserver (started lazily, after this) and its children inherit these. NUMBA_NUM_THREADS is
        # set in the workers only (_warm): numba re-reads it at every compilation and refuses a value other
        # than its running thread pool's, so setting it here broke later compilations in this process
        for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ.setdefault(var, "1")
        methods = multiprocessing.get_all_start_methods()
        ctx = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
        self.workers = int(workers)
        self._pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=ctx, initializer=_warm,
                                         initargs=(tuple(plugins), os.getpid()))

    def imap(self, study: Study, genomes: Sequence[Sequence[float]]) -> Iterator[dict[str, Any]]:
        """Submit every genome and yield records as the workers finish them."""
        pending = {self._pool.submit(evaluate, study, list(g)) for g in genomes}
        try:
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for f in done:
                    yield f.result()
        finally:
            for f in pending:
                f.cancel()

    def close(self) -> None:
        """Shut the pool down."""
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskEvaluator:
    """Dask distributed: a scheduler address, or a ``distributed.Client`` made by the caller.

    A generation's genomes go out in chunks (:func:`hullblend.optimise.cluster.chunk_bounds`), each
    one task; the records of a chunk come back together, in genome order. Faults:

    - a worker lost mid-task: Dask runs the task again elsewhere (its records arrive once);
    - a chunk whose workers keep dying (Dask's ``KilledWorker``): its genomes go again one per task, and a
      genome that kills its workers when it runs alone is recorded as invalid, with one warning line naming
      it and the last worker (one bad candidate never stops an optimisation);
    - a worker that joined after :meth:`prepare` with other hullblend code evaluates nothing: one warning
      line names it, it is retired from the cluster and its chunk goes to the others;
    - no worker for ``timeout`` s, or the scheduler gone: one-line :class:`HullInputError` (exit 2 in the
      CLI); the archive keeps every record received, ``--resume`` continues.

    Parameters
    ----------
    address : str, optional
        Scheduler address (``tcp://host:8786``); a client is opened and closed here.
    client : distributed.Client, optional
        An existing client (e.g. on a ``LocalCluster``); left open by :meth:`close`.
    scheduler_file : str, optional
        A scheduler file (``dask scheduler --scheduler-file``), used when ``address`` is None.
    timeout : float, optional
        Seconds to reach the scheduler, then to wait for a first worker, and the longest time
        without any worker during the run (default ``cluster.DEFAULT_TIMEOUT``).
    chunks_per_worker : int, optional
        Chunks per worker thread in a generation's first round (default ``cluster.CHUNKS_PER_WORKER``;
        a value >= the population sends one genome per task).
    """

    name = "dask"

    def __init__(self, address: str | None = None, client: Any = None, *, scheduler_file: str | None = None,
                 timeout: float | None = None, chunks_per_worker: int | None = None) -> None:
        self.chunks_per_worker = cluster.CHUNKS_PER_WORKER if chunks_per_worker is None else int(chunks_per_worker)
        self._own = client is None
        self.client = cluster.connect(address, scheduler_file, timeout) if client is None else client
        self._timeout = timeout
        self._identity: dict[str, str] | None = None
        self._fingerprint: Callable[[], str] | None = None
        self.refused: set[str] = set()

    def prepare(self, study: Study, fingerprint: Callable[[], str]) -> None:
        """Before the first generation: :func:`hullblend.optimise.cluster.prepare` (check, warm up, notes).

        From then on every task checks its worker's hullblend against this client's (late joiners too).
        """
        cluster.prepare(self.client, study, fingerprint)
        self._identity, self._fingerprint = cluster.worker_identity(fingerprint), fingerprint

    def imap(self, study: Study, genomes: Sequence[Sequence[float]]) -> Iterator[dict[str, Any]]:
        """Submit the genomes in chunks and yield the records as the chunks complete (in order within one).

        The study (a few kB) travels with each chunk: no scattered data that a lost worker could take along.
        A chunk whose workers keep dying goes again one genome per task; a single genome whose workers keep
        dying is a *suspect* (Dask also blames every task queued on a dying worker), evaluated once more
        when nothing else of the generation is in flight: dying alone, it is recorded as invalid.
        """
        todo = [[float(x) for x in g] for g in genomes]
        try:
            slots = sum(self.client.nthreads().values())
        except (OSError, TimeoutError) as exc:
            raise cluster.cluster_gone(str(exc)) from None
        tasks: dict[Any, tuple[list[list[float]], bool]] = {}
        pending: set[Any] = set()

        def submit(part: list[list[float]], alone: bool = False) -> None:
            f = self.client.submit(cluster.evaluate_chunk, study, part, self._identity, self._fingerprint, pure=False)
            tasks[f] = (part, alone)
            pending.add(f)

        for lo, hi in cluster.chunk_bounds(len(todo), slots, self.chunks_per_worker):
            submit(todo[lo:hi])
        suspects: list[list[float]] = []
        try:
            while pending or suspects:
                if not pending:
                    submit([suspects.pop(0)], alone=True)
                for f in cluster.completed(self.client, pending, self._timeout):
                    chunk, alone = tasks.pop(f)
                    if f.status == "finished":
                        out = f.result()
                        if "refused" not in out:
                            yield from out["records"]
                            continue
                        self._refuse(out["worker"], out["refused"])
                        submit(chunk, alone)
                    elif f.status == "cancelled":
                        raise cluster.cluster_gone("its tasks were cancelled")
                    elif self._killed(f, chunk):
                        for g in chunk:
                            submit([g])
                    elif alone:  # its workers died with nothing else on them: the candidate kills them
                        yield _killed_record(chunk[0], f.exception())
                    else:
                        suspects.append(chunk[0])
        finally:
            for f in tasks:
                if not f.done():
                    f.cancel()

    def _killed(self, future: Any, chunk: list[list[float]]) -> bool:
        """A chunk whose workers kept dying: True to split it (several genomes); other task errors raise."""
        distributed = cluster.import_distributed()
        exc = future.exception()
        if not isinstance(exc, distributed.KilledWorker):
            raise HullInputError(f"--scheduler: a task failed on the cluster ({type(exc).__name__}: "
                                 f"{' '.join(str(exc).split())[:200]})")
        if len(chunk) == 1:
            return False
        log.info("a chunk of %d genomes kept killing its Dask workers: evaluating them one per task", len(chunk))
        return True

    def _refuse(self, addr: str, identity: dict[str, str]) -> None:
        """A worker with other hullblend code: one warning line naming it, and retire it from the cluster."""
        if addr not in self.refused:
            self.refused.add(addr)
            why = cluster.identity_mismatch(self._identity or {}, addr, identity)
            log.warning("--scheduler: refused %s (it joined after the start); its tasks go to the other workers: "
                        "start every worker from the same hullblend", why)
        try:
            self.client.retire_workers([addr], close_workers=True)
        except Exception as exc:  # noqa: BLE001 - its chunk goes again either way
            log.debug("retiring %s failed: %s", addr, exc)

    def close(self) -> None:
        """Close the client if it was opened here."""
        if self._own:
            self.client.close()


def _killed_record(genome: list[float], exc: BaseException) -> dict[str, Any]:
    """The record of a genome whose evaluation kept killing its Dask workers: invalid, never fatal."""
    last = getattr(getattr(exc, "last_worker", None), "address", "?")
    n = getattr(exc, "allowed_failures", 0) + 1
    g = round_genome(genome)
    reason = f"evaluation: its Dask worker died {n} time(s) while evaluating it (KilledWorker, last worker {last})"
    log.warning("candidate %s recorded as invalid: %s", genome_key(g), reason)
    return {"key": genome_key(g), "genome": g.tolist(), "ok": False, "failure": reason, "objectives": {},
            "constraints": {}, "particulars": {}, "stage_times": {}, "curves": None, "elapsed": 0.0}


def make_evaluator(workers: int | None = None, scheduler: str | None = None, client: Any = None,
                   plugins: tuple[str, ...] = (), *, scheduler_file: str | None = None,
                   scheduler_timeout: float | None = None) -> Evaluator:
    """The evaluator the CLI flags ask for.

    Parameters
    ----------
    workers : int, optional
        Local processes; default :func:`default_workers`; 1 evaluates in this process.
    scheduler : str, optional
        Dask scheduler address (takes precedence over ``workers``).
    client : distributed.Client, optional
        Use this Dask client.
    plugins : tuple of str
        Modules the pool workers import first.
    scheduler_file : str, optional
        Dask scheduler file (used when ``scheduler`` is None).
    scheduler_timeout : float, optional
        Seconds to reach the scheduler and to wait for a first worker (default ``cluster.DEFAULT_TIMEOUT``).
    """
    if client is not None or scheduler is not None or scheduler_file is not None:
        return DaskEvaluator(scheduler, client, scheduler_file=scheduler_file, timeout=scheduler_timeout)
    n = default_workers() if workers is None else int(workers)
    if n < 1:
        raise HullInputError(f"--workers {n}: must be >= 1")
    return SerialEvaluator() if n == 1 else PoolEvaluator(n, plugins)
