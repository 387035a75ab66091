"""Run a study: the GA, the evaluator, the archive and the progress bar, tied together.

:func:`run_study` opens (or, with ``resume``, re-opens) the archive in RUNDIR,
replays the GA from the study's seed and evaluates only the genomes the archive
does not hold, archiving each record the moment it arrives. Because the GA is
a deterministic function of the seed and the evaluations, a resumed run ends
with exactly the archive and the best hull of an uninterrupted one.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import __version__
from ..errors import HullInputError
from .algorithms import GAResult, run_ga
from .archive import ARCHIVE_NAME, Archive, as_archived, to_json
from .front import Convergence, archive_result
from .parallel import make_evaluator
from .pipeline import screen
from .study import Study, genome_key, round_genome
from .warmup import warm_kernels

log = logging.getLogger(__name__)

__all__ = ["run_study", "RunResult", "RunInterrupted", "code_fingerprint", "fingerprint_files", "FINGERPRINT_EXCLUDES"]


class RunInterrupted(RuntimeError):
    """Raised by :func:`run_study` after ``stop_after`` new evaluations (a crash injected by the tests)."""


@dataclass(frozen=True)
class RunResult:
    """A finished run.

    Attributes
    ----------
    study : Study
    rundir : Path
    ga : GAResult
    history : list of dict
        One row per generation (see ``history.csv``).
    n_new, n_cached : int
        Evaluations done in this session, and genomes found in the archive or already evaluated.
    elapsed : float
        Wall time of the GA, s.
    evaluator : str
    stage_time_totals : dict
        Seconds spent in each stage over this session's evaluations.
    """

    study: Study
    rundir: Path
    ga: GAResult
    history: list[dict[str, Any]]
    n_new: int
    n_cached: int
    elapsed: float
    evaluator: str
    stage_time_totals: dict[str, float] = field(default_factory=dict)


#: Parts of the hullblend package (paths relative to it) that do not change an evaluation record.
FINGERPRINT_EXCLUDES = ("cli", "plotting", "optimise/report.py")


def fingerprint_files(package: Path | None = None) -> list[Path]:
    """The source files of hullblend that affect an evaluation: every ``*.py`` of the package but the excluded.

    Parameters
    ----------
    package : Path, optional
        The package folder to walk (default: this hullblend's); modules and subpackages alike.

    Returns
    -------
    list of Path
        Sorted by their path relative to ``package``; :data:`FINGERPRINT_EXCLUDES` left out.
    """
    root = Path(__file__).resolve().parents[1] if package is None else Path(package)
    files = []
    for f in sorted(root.rglob("*.py"), key=lambda f: f.relative_to(root).as_posix()):
        rel = f.relative_to(root).as_posix()
        if not any(rel == e or rel.startswith(f"{e}/") for e in FINGERPRINT_EXCLUDES):
            files.append(f)
    return files


def code_fingerprint(package: Path | None = None) -> str:
    """SHA-256 of the hullblend version and of every source file that affects an evaluation (archive meta 'code').

    Parameters
    ----------
    package : Path, optional
        The package folder (default: this hullblend's); see :func:`fingerprint_files`.
    """
    root = Path(__file__).resolve().parents[1] if package is None else Path(package)
    h = hashlib.sha256(__version__.encode())
    for f in fingerprint_files(root):
        h.update(f.relative_to(root).as_posix().encode() + b"\0")
        h.update(f.read_bytes())
    return h.hexdigest()


#: The lock file of a run folder: one writer at a time (it holds the writer's pid).
LOCK_NAME = "run.lock"


def _pid_alive(pid: int) -> bool:
    """Whether a process with this pid runs on this machine."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # it exists, owned by someone else
        return True
    return True


class RunLock:
    """An exclusive lock on a run folder: ``RUNDIR/run.lock`` created atomically with the holder's pid.

    A lock whose holder no longer runs (a killed run) is stale and is taken over; a live holder makes
    a second ``optimise`` on the same folder fail with one line naming its pid.
    """

    def __init__(self, rundir: Path) -> None:
        self.path = Path(rundir) / LOCK_NAME
        self.held = False

    def acquire(self) -> RunLock:
        for _ in range(3):
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                try:
                    holder = int(self.path.read_text().split()[0])
                except (OSError, ValueError, IndexError):
                    holder = None
                if holder is not None and holder != os.getpid() and _pid_alive(holder):
                    raise HullInputError(f"-o '{self.path.parent}': another hullblend optimise (pid {holder}) is "
                                         f"writing this run folder; wait for it or remove {self.path} if it is gone") from None
                self.path.unlink(missing_ok=True)  # stale: its holder is gone
                continue
            with os.fdopen(fd, "w") as fh:
                fh.write(f"{os.getpid()}\n")
            self.held = True
            return self
        raise HullInputError(f"-o '{self.path.parent}': could not take the run folder's lock {self.path}")

    def release(self) -> None:
        if self.held:
            self.path.unlink(missing_ok=True)
            self.held = False


def _check_rundir(rundir: Path, resume: bool) -> None:
    """RUNDIR must be a folder (or not exist), and hold a run's archive to ``--resume`` it."""
    if rundir.exists() and not rundir.is_dir():
        raise HullInputError(f"-o '{rundir}': exists and is not a folder")
    path = rundir / ARCHIVE_NAME
    if resume and not (path.exists() and path.stat().st_size > 0):
        raise HullInputError(f"--resume: there is no run to resume in '{rundir}' (no {ARCHIVE_NAME}); "
                             "start it without --resume")


def _open_archive(study: Study, rundir: Path, resume: bool, lock: RunLock | None = None) -> Archive:
    """Create RUNDIR, take its lock and open its archive (new, or the one to resume).

    ``--resume`` needs an archive and the run's own settings: every study key that changes results
    (:meth:`Study.settings`, the seed among them) must be as stored, or the first changed key is named
    (another seed or population would mix two runs); ``ga.generations`` may grow (the run is extended), and
    what is not a study key (workers, scheduler, progress) is free. A changed evaluating code is warned about.
    """
    _check_rundir(rundir, resume)
    path = rundir / ARCHIVE_NAME
    rundir.mkdir(parents=True, exist_ok=True)
    if lock is not None:
        lock.acquire()
    code = code_fingerprint()
    archive = Archive(path, study.fingerprint(), resume=resume, settings=study.settings(),
                      meta={"study": study.name, "source": study.source, "seed": str(study.ga.seed), "code": code})
    seed = archive.meta().get("seed")
    if resume and seed is not None and seed != str(study.ga.seed):
        archive.close()
        raise HullInputError(f"ga.seed {study.ga.seed}: the run in '{rundir}' was started with seed {seed}; "
                             "--resume needs the same seed (another seed would mix two runs)")
    if resume and archive.meta().get("code", code) != code:
        log.warning("the hullblend code that evaluates a candidate changed since %s was written: its evaluations "
                    "are reused as they are (start a new RUNDIR to re-evaluate with this code)", rundir / ARCHIVE_NAME)
    return archive


def _trusted_records(archive: Archive, study: Study, resume: bool) -> dict[str, dict[str, Any]]:
    """The archive's records by key, every row checked first (a resumed run trusts what the archive holds)."""
    if resume:  # the GA's generation 0 starts from numpy's generator of the seed (algorithms.run_ga)
        archive.check_generations(json.loads(to_json(np.random.default_rng(study.ga.seed).bit_generator.state)))
    return {r["key"]: r for r in archive.checked_evaluations(study.n_genes, genome_key)}


def _remove_run(rundir: Path, made_dir: bool) -> None:
    """Remove a failed fresh run's empty archive (with SQLite's side files), and RUNDIR if this run made it."""
    for suffix in ("", "-wal", "-shm", "-journal"):
        (rundir / (ARCHIVE_NAME + suffix)).unlink(missing_ok=True)
    if made_dir:
        try:
            rundir.rmdir()
        except OSError:  # something else was put there meanwhile: keep it
            pass


def run_study(study: Study, rundir: str | Path, *, resume: bool = False, workers: int | None = None,
              scheduler: str | None = None, client: Any = None, progress: bool = True,
              stop_after: int | None = None, scheduler_file: str | None = None,
              scheduler_timeout: float | None = None) -> RunResult:
    """Run (or resume) a study's GA into RUNDIR.

    Parameters
    ----------
    study : Study
    rundir : str or Path
        Output folder (created); holds the archive ``archive.sqlite``.
    resume : bool
        Continue the run whose archive is in RUNDIR.
    workers : int, optional
        Local worker processes (default: the number of cores; 1 = in this process).
    scheduler : str, optional
        Dask scheduler address.
    client : distributed.Client, optional
        Evaluate on this Dask client.
    progress : bool
        Show the tqdm progress bar on standard error.
    stop_after : int, optional
        Raise :class:`RunInterrupted` after this many new evaluations (testing a crash).
    scheduler_file : str, optional
        Dask scheduler file (instead of ``scheduler``).
    scheduler_timeout : float, optional
        Seconds to reach the Dask scheduler and to wait for a first worker (default
        :data:`hullblend.optimise.cluster.DEFAULT_TIMEOUT`).

    Returns
    -------
    RunResult
    """
    from tqdm import tqdm

    rundir = Path(rundir)
    _check_rundir(rundir, resume)  # before a cluster is reached or a kernel compiled
    # the evaluator first (a Dask cluster is reached, checked and warmed up): a failure leaves no run folder
    evaluator = make_evaluator(workers, scheduler, client, study.plugins, scheduler_file=scheduler_file,
                               scheduler_timeout=scheduler_timeout)
    lock = RunLock(rundir)
    made_dir = not rundir.exists()
    archive: Archive | None = None
    try:
        if hasattr(evaluator, "prepare"):
            evaluator.prepare(study, code_fingerprint)  # a Dask cluster warms the kernels on each worker
        else:
            warm_kernels(study, heartbeat=progress)  # compile once here; the pool's workers (started on the first
            # task) then load the on-disk cache
        archive = _open_archive(study, rundir, resume, lock)
        cache = _trusted_records(archive, study, resume)
    except BaseException:
        if archive is not None:
            archive.close()
        lock.release()
        evaluator.close()
        raise
    if resume:
        log.info("resuming: %d evaluations in the archive", len(cache))
    counts = {"new": 0, "cached": 0}
    stage_totals: dict[str, float] = {}
    history: list[dict[str, Any]] = []
    bar = tqdm(total=study.ga.generations, desc=f"{study.name}", unit="gen", file=sys.stderr, disable=not progress,
               dynamic_ncols=True)
    gen_counts = {"new": 0, "cached": 0, "asked": 0}

    def evaluate_population(genomes: list[np.ndarray], gen: int) -> list[dict[str, Any]]:
        keys = [genome_key(g) for g in genomes]
        todo: dict[str, np.ndarray] = {}
        gen_counts["asked"] += len(keys)
        for k, g in zip(keys, genomes):
            if k in cache or k in todo:
                gen_counts["cached"] += 1
            else:
                todo[k] = round_genome(g)
        for done, rec in enumerate(evaluator.imap(study, list(todo.values())), 1):
            archive.add_evaluation(rec, gen)
            cache[rec["key"]] = dict(as_archived(rec), generation=gen)
            gen_counts["new"] += 1
            counts["new"] += 1
            for st, t in rec["stage_times"].items():
                stage_totals[st] = stage_totals.get(st, 0.0) + t
            bar.set_postfix_str(f"generation {gen}: {done}/{len(todo)} evaluated, {counts['new']} new", refresh=True)
            if stop_after is not None and counts["new"] >= stop_after:
                raise RunInterrupted(f"stopped after {counts['new']} new evaluations (stop_after)")
        return [cache[k] for k in keys]

    def on_generation(gen: int, state: dict[str, Any], recs: list[dict[str, Any]], stats: dict[str, Any]) -> None:
        # history.csv is the run's, not this session's: a record counts in the generation that first asked for
        # it (kept in the archive), so a resumed run writes the same rows as an uninterrupted one
        upto = [r for r in cache.values() if r["generation"] <= gen]
        first = sum(r["generation"] == gen for r in upto)
        stats = dict(stats, n_new=first, n_cached=gen_counts["asked"] - first)
        counts["cached"] += gen_counts["cached"]
        gen_counts.update(new=0, cached=0, asked=0)
        archive.add_generation(gen, state, [r["key"] for r in recs], stats)
        row = {"generation": gen, "evaluations": len(upto), **stats, **convergence.update(upto)}
        history.append(row)
        fmt = (lambda v: "-" if v is None else f"{v:.4g}")  # noqa: E731
        bar.set_postfix_str(f"best {fmt(stats['best'])} mean {fmt(stats['mean'])} evals {len(cache)}", refresh=False)
        bar.update(1)

    convergence = Convergence(study)
    t0 = time.perf_counter()
    done = False
    try:
        # a genome in the archive passed the screen when it was first asked for (a resume replays it)
        result = run_ga(study, evaluate_population, on_generation,
                        screen=lambda g: None if genome_key(g) in cache else screen(study, g))
        result = archive_result(result, cache.values(), study)  # the answer from every evaluation
        done = True
    finally:
        bar.close()
        evaluator.close()
        nothing = not done and not resume and archive.count() == 0
        archive.close()
        lock.release()
        if nothing:  # a fresh run that failed before its first evaluation leaves nothing behind
            _remove_run(rundir, made_dir)
    return RunResult(study=study, rundir=rundir, ga=result, history=history, n_new=counts["new"],
                     n_cached=counts["cached"], elapsed=time.perf_counter() - t0, evaluator=evaluator.name,
                     stage_time_totals=stage_totals)
