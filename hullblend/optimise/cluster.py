"""A Dask cluster for ``hullblend optimise``: connect, check the workers, warm them up.

The study's client (``--scheduler ADDRESS`` or ``--scheduler-file FILE``) calls,
in this order and *before* the run folder or the archive is created:

    connect          open a ``distributed.Client`` within ``timeout`` seconds and wait (the same
                     ``timeout``) for at least one worker; otherwise one :class:`HullInputError` line
    check_workers    every worker reports its hullblend version and code fingerprint
                     (:func:`hullblend.optimise.runner.code_fingerprint`); a worker whose pair differs
                     from the client's is refused, by address
    warm_up          one evaluation of the centre of the study's bounds per worker (result discarded), so
                     imports, parent files and compiled kernels are ready before the GA's clock starts
    dashboard_link   the scheduler's dashboard address, when it runs one (needs ``bokeh`` there)

(:func:`prepare` does the last three). During the run a generation's genomes go
out in chunks (:func:`chunk_bounds`: a few per worker, largest first, so every
worker stays busy to the end at a few scheduler round trips per generation
instead of one per genome), each evaluated by :func:`evaluate_chunk`, which
first checks the hullblend of the worker it landed on: a worker that joined
after the start check with other code evaluates nothing and is named and
refused by the client. :func:`completed` yields the tasks as they finish and
ends the run (one line) when the scheduler has had no worker for ``timeout``
seconds, or is gone. On its first task a worker process also sets glibc's mmap
threshold back to a heap-friendly value (:func:`tune_allocator`: Dask's nanny
environment makes every mid-sized numpy array a fresh mapping).

Addresses and security are Dask's own: ``tcp://host:port`` or ``tls://host:port``
(certificates from the Dask configuration, e.g. ``DASK_DISTRIBUTED__COMM__TLS__CA_FILE``,
``..._CLIENT__CERT``, ``..._CLIENT__KEY``), or a scheduler file written by
``dask scheduler --scheduler-file FILE``. docs/cluster.md is the recipe.
Dask itself retries a task whose worker is lost; the archive is written only
by the client, so a lost worker loses nothing and duplicates nothing.
"""

from __future__ import annotations

import ctypes
import os
import sys
import time
from collections.abc import Callable, Iterator
from concurrent.futures import CancelledError
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import HullInputError

__all__ = ["DEFAULT_TIMEOUT", "POOL_BETTER_BELOW", "CHUNKS_PER_WORKER", "connect", "import_distributed",
           "worker_identity", "check_identities", "identity_mismatch", "check_workers", "chunk_bounds",
           "evaluate_chunk", "tune_allocator", "cluster_gone", "completed", "warm_up", "dashboard_link", "note", "prepare"]

#: Seconds to reach the scheduler, and again to wait for its first worker (``--scheduler-timeout``).
DEFAULT_TIMEOUT = 30.0
#: Population below which a note says the local pool is the better choice (``--scheduler`` is still used).
#: benchmarks/bench_dask.py (2 shared cores, load 2-3): beyond the pool, Dask adds one round trip (12 ms) per
#: generation and 6-11 ms per task (12 tasks for 48 genomes: 1.3 % of the work); against 0.18 s per
#: evaluation the per-generation part passes 10 % of a generation's work on 2 workers below P = 1.4: about
#: three times that. (On one machine the pool stays faster at every population: a Dask worker's evaluation
#: itself is slower, see the benchmark.)
POOL_BETTER_BELOW = 4
#: Chunks per worker thread in a generation's first round (:func:`chunk_bounds`): the first chunk of each
#: worker holds 1 / (CHUNKS_PER_WORKER x workers) of the genomes, the later ones shrink to a single genome.
CHUNKS_PER_WORKER = 2


def note(message: str) -> None:
    """Write one ``hullblend optimise: note:`` line on standard error."""
    sys.stderr.write(f"hullblend optimise: note: {message}\n")
    sys.stderr.flush()


def import_distributed() -> Any:
    """The ``distributed`` module, or a :class:`HullInputError` naming the extra to install."""
    try:
        import distributed
    except ImportError:
        raise HullInputError("--scheduler needs Dask distributed: pip install 'hullblend[dask]'") from None
    return distributed


def _why(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= 160 else text[:157] + "..."


def connect(address: str | None = None, scheduler_file: str | Path | None = None,
            timeout: float | None = None) -> Any:
    """A client on the scheduler, with at least one worker, or one line of error.

    Parameters
    ----------
    address : str, optional
        Scheduler address (``tcp://host:port``, ``tls://host:port``).
    scheduler_file : str or Path, optional
        The JSON file ``dask scheduler --scheduler-file`` writes (used when ``address`` is None).
    timeout : float, optional
        Seconds to connect, then seconds to wait for a first worker (> 0; default :data:`DEFAULT_TIMEOUT`).

    Returns
    -------
    distributed.Client
        The caller closes it.

    Raises
    ------
    HullInputError
        Dask missing, no scheduler reachable in time, or no worker in time.
    """
    distributed = import_distributed()
    if scheduler_file is not None and address is None:
        flag, where = "--scheduler-file", str(scheduler_file)
        if not Path(scheduler_file).is_file():
            raise HullInputError(f"--scheduler-file '{where}': no such file (dask scheduler --scheduler-file writes it)")
    else:
        flag, where, scheduler_file = "--scheduler", str(address), None
    timeout = DEFAULT_TIMEOUT if timeout is None else float(timeout)
    if not timeout > 0:
        raise HullInputError(f"--scheduler-timeout {timeout!r}: must be > 0")
    try:
        client = distributed.Client(address, scheduler_file=None if scheduler_file is None else str(scheduler_file),
                                    timeout=f"{timeout}s")
    except (OSError, TimeoutError, ValueError, TypeError) as exc:
        raise HullInputError(f"{flag} '{where}': cannot reach a Dask scheduler within {timeout:g} s "
                             f"({_why(exc)})") from None
    reached = client.scheduler_info(n_workers=0).get("address") or where
    try:
        client.wait_for_workers(1, timeout=timeout)
    except (OSError, TimeoutError):
        client.close()
        raise HullInputError(f"{flag} '{where}': the scheduler has no workers after {timeout:g} s "
                             f"(start one: dask worker {reached})") from None
    return client


def worker_identity(fingerprint: Callable[[], str]) -> dict[str, str]:
    """This process's hullblend: ``version``, ``code`` (``fingerprint()``) and ``path`` (package folder).

    Parameters
    ----------
    fingerprint : callable
        :func:`hullblend.optimise.runner.code_fingerprint`, passed in by the runner (this module sits
        above the runner); pickled by reference, so a worker calls its *own* hullblend's.
    """
    from .. import __version__

    return {"version": __version__, "code": fingerprint(),
            "path": str(Path(__file__).resolve().parents[1])}


def check_identities(client_id: dict[str, str], workers: dict[str, dict[str, str]]) -> None:
    """Refuse the first worker whose version or code fingerprint differs from the client's.

    Parameters
    ----------
    client_id : dict
        :func:`worker_identity` of the client.
    workers : dict
        Worker address -> its :func:`worker_identity`.

    Raises
    ------
    HullInputError
        One line naming the worker, its version and fingerprint, and the client's.
    """
    for addr, wid in sorted(workers.items()):
        why = identity_mismatch(client_id, addr, wid)
        if why:
            raise HullInputError(f"--scheduler: {why}: start every worker from the same hullblend")


def identity_mismatch(client_id: dict[str, str], addr: str, wid: dict[str, str]) -> str | None:
    """None when worker ``addr``'s identity ``wid`` is the client's, else the words naming both.

    Parameters
    ----------
    client_id, wid : dict
        :func:`worker_identity` of the client and of the worker.
    addr : str
        The worker's address.
    """
    if (wid.get("version"), wid.get("code")) == (client_id["version"], client_id["code"]):
        return None
    return (f"worker {addr} runs hullblend {wid.get('version')} (code {str(wid.get('code'))[:12]}, "
            f"{wid.get('path')}), this client {client_id['version']} (code {client_id['code'][:12]})")


def check_workers(client: Any, fingerprint: Callable[[], str]) -> dict[str, dict[str, str]]:
    """Ask every worker of ``client`` for its :func:`worker_identity` and refuse a mismatch.

    Parameters
    ----------
    client : distributed.Client
    fingerprint : callable
        :func:`hullblend.optimise.runner.code_fingerprint`.

    Returns
    -------
    dict
        Worker address -> identity.
    """
    workers = client.run(worker_identity, fingerprint)
    check_identities(worker_identity(fingerprint), workers)
    return workers


def chunk_bounds(n: int, slots: int, per_slot: int = CHUNKS_PER_WORKER) -> list[tuple[int, int]]:
    """Split ``n`` genomes, in order, into chunks for ``slots`` worker threads: guided self-scheduling.

    Each chunk takes ``ceil(remaining / (per_slot * slots))`` genomes (Polychronopoulos & Kuck 1987), so the
    chunks shrink from ``n / (per_slot slots)`` to one genome: few tasks (about ``per_slot slots ln(n)``), and
    the last ones small enough to keep every worker busy to the end. Dask runs them in submission order.

    Parameters
    ----------
    n : int
        Genomes to evaluate (>= 0).
    slots : int
        Worker threads of the cluster (>= 1; values below are taken as 1).
    per_slot : int
        Chunks per thread in the first round (>= 1).

    Returns
    -------
    list of (int, int)
        ``(start, stop)`` index ranges covering ``range(n)`` in order.
    """
    div, bounds, lo = max(1, per_slot) * max(1, slots), [], 0
    while lo < n:
        size = max(1, -(-(n - lo) // div))
        bounds.append((lo, lo + size))
        lo += size
    return bounds


#: glibc's ``M_MMAP_THRESHOLD`` (``mallopt`` parameter -3, malloc.h) and the value :func:`tune_allocator` sets, bytes.
_M_MMAP_THRESHOLD, MMAP_THRESHOLD = -3, 32 << 20
_TUNED: list[bool] = []


def tune_allocator() -> bool:
    """On a Dask worker, let glibc serve arrays below 32 MB from its heap again (once per process).

    Dask's nanny starts each worker with ``MALLOC_TRIM_THRESHOLD_=65536``; setting it switches off
    glibc's dynamic mmap threshold, so every array above 128 kB is mapped and unmapped afresh (page faults,
    system time). Measured here: a worker's evaluation took 10-30 % longer than in a plain process, with
    0.4 s instead of 0.05-0.1 s of system time per 12 evaluations; with the threshold at 32 MB it is the
    plain process's. Left alone when ``MALLOC_MMAP_THRESHOLD_`` is set, or off glibc.

    Returns
    -------
    bool
        True when the threshold was set (by this call or an earlier one).
    """
    if not _TUNED:
        ok = False
        if "MALLOC_MMAP_THRESHOLD_" not in os.environ and sys.platform.startswith("linux"):
            try:
                ok = bool(ctypes.CDLL("libc.so.6").mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD))
            except (OSError, AttributeError):  # not glibc
                ok = False
        _TUNED.append(ok)
    return _TUNED[0]


#: This process's :func:`worker_identity`, by worker address (computed once: it hashes the package's files).
_IDENTITY: dict[str, dict[str, str]] = {}


def evaluate_chunk(study: Any, genomes: list[list[float]], expected: dict[str, str] | None,
                   fingerprint: Callable[[], str] | None) -> dict[str, Any]:
    """The task a Dask worker runs: evaluate ``genomes`` in order, once its hullblend is the client's.

    Parameters
    ----------
    study : Study
    genomes : list of list of float
        Rounded genomes, shape (n, n_genes).
    expected : dict or None
        The client's :func:`worker_identity`; None skips the check.
    fingerprint : callable or None
        :func:`hullblend.optimise.runner.code_fingerprint` (pickled by reference: the worker's own).

    Returns
    -------
    dict
        ``worker`` (address) and either ``records`` (one evaluation record per genome, in order) or, when
        this worker's hullblend differs, ``refused`` (its identity) and nothing evaluated.
    """
    from distributed import get_worker

    from .pipeline import evaluate

    addr = get_worker().address
    tune_allocator()
    if expected is not None and fingerprint is not None:
        if addr not in _IDENTITY:
            _IDENTITY[addr] = worker_identity(fingerprint)
        if identity_mismatch(expected, addr, _IDENTITY[addr]):
            return {"worker": addr, "refused": _IDENTITY[addr]}
    return {"worker": addr, "records": [evaluate(study, g) for g in genomes]}


def _warm_task(study: Any, genome: list[float]) -> float:
    """One evaluation on a worker (discarded): its wall time, s."""
    from .pipeline import evaluate

    tune_allocator()
    return float(evaluate(study, genome)["elapsed"])


def warm_up(client: Any, study: Any) -> dict[str, float]:
    """One warm-up evaluation (the centre of the bounds) pinned to each worker, before the GA's timing starts.

    Parameters
    ----------
    client : distributed.Client
    study : Study

    Returns
    -------
    dict
        Worker address -> seconds of its warm-up evaluation (compilation included).
    """
    low, high = (np.asarray(b, dtype=float) for b in study.bounds)
    centre = (0.5 * (low + high)).tolist()
    addrs = sorted(client.scheduler_info(n_workers=-1)["workers"])
    note(f"compiling kernels on {len(addrs)} Dask worker(s): one warm-up evaluation each (not archived)")
    futs = {a: client.submit(_warm_task, study, centre, workers=[a], allow_other_workers=False, pure=False)
            for a in addrs}
    return {a: f.result() for a, f in futs.items()}


_RESUME = "the archive keeps the evaluations done: start workers and run again with --resume"


def cluster_gone(why: str) -> HullInputError:
    """The one-line error that ends a run whose scheduler is gone (the archive keeps what was done)."""
    return HullInputError(f"--scheduler: the Dask scheduler is gone ({why}); the archive keeps the evaluations "
                          "done: start the cluster again and run with --resume")


def completed(client: Any, pending: set[Any], timeout: float | None = None) -> Iterator[Any]:
    """Yield the futures of ``pending`` as they finish; give up when the cluster has no worker or is gone.

    Dask moves the tasks of a lost worker to the others by itself; this only ends a
    run whose cluster has lost *every* worker for longer than ``timeout``, or whose
    scheduler is gone (the archive keeps what was done, ``--resume`` continues).

    Parameters
    ----------
    client : distributed.Client
    pending : set of distributed.Future
        Removed from the set as they are yielded; the caller may add futures between yields.
    timeout : float, optional
        Seconds without any worker (default :data:`DEFAULT_TIMEOUT`).

    Raises
    ------
    HullInputError
        No worker for ``timeout`` s, or the scheduler unreachable.
    """
    distributed = import_distributed()
    timeout = DEFAULT_TIMEOUT if timeout is None else float(timeout)
    idle_since = None
    while pending:
        try:
            done, _ = distributed.wait(list(pending), timeout=min(timeout, 5.0), return_when="FIRST_COMPLETED")
        except TimeoutError:
            try:
                if client.nthreads():
                    idle_since = None
                    continue
            except (OSError, TimeoutError) as exc:
                raise cluster_gone(_why(exc)) from None
            idle_since = time.monotonic() if idle_since is None else idle_since
            if time.monotonic() - idle_since >= timeout:
                raise HullInputError(f"--scheduler: the scheduler has had no workers for {timeout:g} s; "
                                     f"{_RESUME}") from None
            continue
        except OSError as exc:  # the connection to the scheduler is lost
            raise cluster_gone(_why(exc)) from None
        except CancelledError:  # the client lost its scheduler and cancelled every task
            raise cluster_gone("it cancelled the tasks") from None
        idle_since = None
        for f in done:
            pending.discard(f)
            yield f


def dashboard_link(client: Any) -> str | None:
    """The dashboard URL of the scheduler, or None when it serves none.

    The scheduler lists an HTTP port even without a dashboard (``--no-dashboard``, or no
    ``bokeh`` there: its ``/status`` is then 404), so the scheduler is asked whether it
    loaded its dashboard module (a lambda, pickled by value: the scheduler needs no hullblend).
    """
    try:
        if "dashboard" not in client.scheduler_info(n_workers=0).get("services", {}):
            return None
        if not client.run_on_scheduler(lambda dask_scheduler: "distributed.dashboard.scheduler"
                                       in __import__("sys").modules):
            return None
        return client.dashboard_link
    except Exception:  # a dashboard note is never worth failing the run for
        return None


def prepare(client: Any, study: Any, fingerprint: Callable[[], str]) -> None:
    """Everything before the first generation: :func:`check_workers`, :func:`warm_up`, the dashboard note,
    and a note when the population is below :data:`POOL_BETTER_BELOW`.

    Parameters
    ----------
    client : distributed.Client
    study : Study
    fingerprint : callable
        :func:`hullblend.optimise.runner.code_fingerprint`.
    """
    n_workers = len(check_workers(client, fingerprint))
    warm_up(client, study)
    link = dashboard_link(client)
    if link:
        note(f"Dask dashboard at {link}")
    pop = study.ga.population
    if pop < POOL_BETTER_BELOW:
        note(f"population {pop} < {POOL_BETTER_BELOW}: a local process pool (--workers) is usually faster for it; "
             "using the Dask scheduler as asked")
    if pop < n_workers:
        note(f"population {pop} < {n_workers} workers: {n_workers - pop} of them stay idle")
