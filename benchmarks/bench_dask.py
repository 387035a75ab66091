"""Benchmark of a Dask cluster started as docs/cluster.md says, against the process pool and one process.

Run by hand (not a timed test); one run prints everything:

    python benchmarks/bench_dask.py [--study STUDY.toml] [--n 48] [--repeats 2] [--seed 0] [--per-genome] [--quiet]

It draws N distinct genomes uniformly within the study's bounds (seeded numpy
Generator; default the doctors-bulb study's condition, N = 48 candidates) and
evaluates the same N, interleaved and best of ``--repeats``, with

    1 process      :class:`SerialEvaluator` in this process (the single-worker rate r1)
    process pool   :class:`PoolEvaluator`, 2 workers
    Dask           ``dask scheduler --host 127.0.0.1`` and two ``dask worker --nthreads 1`` programs,
                   reached with :func:`hullblend.optimise.cluster.connect` and warmed up by
                   :func:`hullblend.optimise.cluster.prepare` (outside the timing); the genomes go in
                   chunks (:func:`hullblend.optimise.cluster.chunk_bounds`), as ``hullblend optimise`` sends them
    Dask, 1/task   the same cluster, one genome per task (``--per-genome``: the cost of not chunking)

and prints evaluations per second, the efficiency rate / (2 r1) and rate / pool
rate, the per-task overhead (no-op tasks through each evaluator's machinery),
and one generation of small populations on the pool and on Dask (where the
pool becomes the better choice). Per repeat it also prints the evaluations' own
time summed over the workers (so a slower evaluation is told apart from time
between evaluations) and the CPU seconds of this process and all its children
(pool workers, Dask programs), which the load disturbs less than wall time.
``--quiet`` starts the Dask programs with :data:`QUIET` (profiler off, slower
monitors). The load average (``os.getloadavg``) is printed
beside every figure: on a shared machine the figures are only as good as it.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import wait
from pathlib import Path

# one thread per worker everywhere (the pool and Dask's nanny set the BLAS ones; numba's parallel loops too), so the
# single-process rate r1 and every worker use one core: set before numba or hullblend is imported
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from hullblend.optimise import cluster, load_study  # noqa: E402
from hullblend.optimise.parallel import DaskEvaluator, PoolEvaluator, SerialEvaluator  # noqa: E402
from hullblend.optimise.runner import code_fingerprint  # noqa: E402
from hullblend.optimise.study import round_genome  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def _load() -> str:
    one, five, fifteen = os.getloadavg()
    return f"load {one:.1f} {five:.1f} {fifteen:.1f}"


def _draw(study, rng: np.random.Generator, n: int) -> list[np.ndarray]:
    """N genomes drawn uniformly within the study's bounds (rounded as the GA rounds them)."""
    low, high = study.bounds
    return [round_genome(rng.uniform(low, high)) for _ in range(n)]


def _timed(evaluator, study, genomes) -> float:
    return _timed_busy(evaluator, study, genomes)[0]


def _timed_busy(evaluator, study, genomes) -> tuple[float, float]:
    """Wall time of evaluating ``genomes``, and the evaluations' own seconds summed (on whichever worker), s."""
    t0 = time.perf_counter()
    busy = [r["elapsed"] for r in evaluator.imap(study, genomes)]
    assert len(busy) == len(genomes)
    return time.perf_counter() - t0, float(sum(busy))


#: Dask configuration for the scheduler and worker programs on a small machine (``--quiet``): the worker's
#: statistical profiler (every 10 ms), the event-loop tick (20 ms), the system monitor (0.5 s) and the
#: nanny's memory monitor (0.1 s) slowed down or off. Measured here: an idle 2-worker cluster then uses
#: 0.02 cores instead of 0.14-0.16.
QUIET = {"DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED": "False", "DASK_DISTRIBUTED__ADMIN__TICK__INTERVAL": "1s",
         "DASK_DISTRIBUTED__ADMIN__SYSTEM_MONITOR__INTERVAL": "5s",
         "DASK_DISTRIBUTED__WORKER__MEMORY__MONITOR_INTERVAL": "1s"}


def _cpu(pids: list[int]) -> float:
    """CPU seconds (user + system) used so far by these processes and their children (psutil)."""
    import psutil

    total = 0.0
    for pid in pids:
        try:
            proc = psutil.Process(pid)
            for q in [proc] + proc.children(recursive=True):
                t = q.cpu_times()
                total += t.user + t.system
        except psutil.NoSuchProcess:  # pragma: no cover - a process ended
            pass
    return total


def _programs(folder: Path, n_workers: int, cluster_env: dict[str, str] | None = None
              ) -> tuple[list[subprocess.Popen], Path]:
    """The recipe's one-machine commands as separate programs; returns them and the scheduler file."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT)] + ([os.environ["PYTHONPATH"]]
                                                                      if os.environ.get("PYTHONPATH") else [])),
               **(cluster_env or {}))
    dask = str(Path(sys.executable).with_name("dask"))
    sfile = folder / "scheduler.json"
    log = open(folder / "cluster.log", "w")  # noqa: SIM115 - lives as long as the programs
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(sfile)], env=env, cwd=folder, stdout=log, stderr=log)]
    while not sfile.exists():
        time.sleep(0.1)
    for i in range(n_workers):
        procs.append(subprocess.Popen([dask, "worker", "--scheduler-file", str(sfile), "--nthreads", "1",
                                       "--host", "127.0.0.1", "--name", f"w{i}"], env=env,
                                      cwd=folder,
                                      stdout=log, stderr=log))
    return procs, sfile


def _noop_rate_pool(pool: PoolEvaluator, n: int) -> float:
    t0 = time.perf_counter()
    wait([pool._pool.submit(abs, i) for i in range(n)])
    return (time.perf_counter() - t0) / n


def _noop_rate_dask(client, n: int) -> float:
    import distributed

    t0 = time.perf_counter()
    for f in distributed.as_completed([client.submit(abs, i, pure=False) for i in range(n)]):
        f.result()
    return (time.perf_counter() - t0) / n


def _round_trip_dask(client, n: int = 20) -> float:
    """Median wall time of one no-op task submitted and gathered alone: the fixed cost of a generation, s."""
    out = []
    for i in range(n):
        t0 = time.perf_counter()
        client.submit(abs, -i, pure=False).result()
        out.append(time.perf_counter() - t0)
    return float(np.median(out))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", default=None, help="study file (default: the doctors-bulb study)")
    ap.add_argument("--n", type=int, default=48, help="genomes per evaluator (a population)")
    ap.add_argument("--repeats", type=int, default=2, help="interleaved repeats (best is kept)")
    ap.add_argument("--small", default="4,8,16", help="small populations timed for one generation")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--per-genome", action="store_true", help="also time Dask with one genome per task")
    ap.add_argument("--cluster-env", action="append", default=[], metavar="KEY=VALUE",
                    help="environment of the dask scheduler and worker programs (repeatable)")
    ap.add_argument("--quiet", action="store_true", help="the scheduler and workers with QUIET's configuration")
    args = ap.parse_args()
    cluster_env = (dict(QUIET) if args.quiet else {}) | dict(kv.split("=", 1) for kv in args.cluster_env)
    study = load_study(args.study)
    rng = np.random.default_rng(args.seed)
    genomes, warm = _draw(study, rng, args.n), _draw(study, rng, 2)
    print(f"study {study.name}; {args.n} genomes; {os.cpu_count()} cores; {_load()} at start; "
          f"Dask programs' environment {cluster_env or 'default'}")
    serial = SerialEvaluator()
    list(serial.imap(study, warm[:1]))
    pool = PoolEvaluator(2, study.plugins)
    list(pool.imap(study, warm))
    with tempfile.TemporaryDirectory(prefix="bench-dask-") as tmp:
        procs, sfile = _programs(Path(tmp), 2, cluster_env)
        try:
            client = cluster.connect(scheduler_file=sfile, timeout=120)
            client.wait_for_workers(2, timeout=300)
            dk = DaskEvaluator(client=client)
            t0 = time.perf_counter()
            dk.prepare(study, code_fingerprint)
            print(f"Dask warm-up (identity check + one evaluation per worker): {time.perf_counter() - t0:.1f} s")
            chunks = cluster.chunk_bounds(args.n, 2, dk.chunks_per_worker)
            print(f"Dask chunks for {args.n} genomes on 2 workers: {len(chunks)} tasks of "
                  f"{', '.join(str(b - a) for a, b in chunks)} genomes")
            evaluators = [("serial", serial), ("pool", pool), ("dask", dk)]
            if args.per_genome:
                one = DaskEvaluator(client=client, chunks_per_worker=args.n)
                one.prepare(study, code_fingerprint)
                evaluators.append(("dask-1", one))
            times: dict[str, list[tuple[float, str, float]]] = {name: [] for name, _ in evaluators}
            # the CPU seconds of this process and all its children (the pool's workers, the Dask programs:
            # scheduler, nannies, workers) over each timed run: less sensitive to the load than the wall time
            cpu: dict[str, list[float]] = {name: [] for name, _ in evaluators}
            for r in range(args.repeats):
                for name, ev in evaluators:
                    c0 = _cpu([os.getpid()])
                    wall, busy = _timed_busy(ev, study, genomes)
                    cpu[name].append(_cpu([os.getpid()]) - c0)
                    times[name].append((wall, _load(), busy))
                    width = 1 if name == "serial" else 2
                    print(f"  repeat {r + 1} {name:<6} {wall:7.2f} s  ({times[name][-1][1]}); evaluations "
                          f"{busy:6.2f} s, idle or overhead {1e3 * (width * wall - busy) / len(genomes):6.1f} ms "
                          f"per genome per worker; CPU {cpu[name][-1]:6.2f} s", flush=True)
            best = {k: min(v) for k, v in times.items()}
            rate = {k: args.n / t for k, (t, _, _) in best.items()}
            print(f"\n{f'evaluator (N = {args.n})':<46} {'time [s]':>9} {'evals/s':>9}  load when measured")
            for k, label in (("serial", "1 worker in process (r1)"), ("pool", "process pool, 2 workers"),
                             ("dask", "Dask, 2 dask-worker programs x 1 thread"),
                             ("dask-1", "Dask, the same, one genome per task")):
                if k in best:
                    print(f"{label:<46} {best[k][0]:9.2f} {rate[k]:9.3f}  {best[k][1]}")
            print(f"2 x r1 = {2 * rate['serial']:.3f} evals/s")
            for k in ("dask", "dask-1"):
                if k in rate:
                    print(f"efficiency {k} / (2 r1) = {100 * rate[k] / (2 * rate['serial']):.0f} %;  "
                          f"{k} / pool = {100 * rate[k] / rate['pool']:.0f} %")
            print(f"pool / (2 r1) = {100 * rate['pool'] / (2 * rate['serial']):.0f} %")
            print("one evaluation's own time (best repeat, mean over the genomes): "
                  + ", ".join(f"{k} {1e3 * b / args.n:.0f} ms" for k, (_, _, b) in best.items())
                  + " (a Dask worker's evaluations are slower than a pool worker's when the first is above the second)")
            low = {k: min(v) for k, v in cpu.items()}
            print("CPU seconds for the N evaluations (least of the repeats; client, workers and Dask's programs): "
                  + ", ".join(f"{k} {v:.2f}" for k, v in low.items()))
            for k in ("dask", "dask-1"):
                if k in low:
                    print(f"  {k}: {1e3 * (low[k] - low['pool']) / args.n:+.1f} ms CPU per genome beyond the pool's, "
                          f"{1e3 * (low[k] - low['serial']) / args.n:+.1f} ms beyond one process's")
            n_noop = 400
            o_pool, o_dask = _noop_rate_pool(pool, n_noop), _noop_rate_dask(client, n_noop)
            rt = _round_trip_dask(client)
            t_eval = best["serial"][0] / args.n  # one evaluation on one core, s
            print(f"\nper-task overhead ({n_noop} no-op tasks on 2 workers, {_load()}): pool {1e3 * o_pool:.2f} ms, "
                  f"Dask {1e3 * o_dask:.2f} ms = {100 * o_dask / t_eval:.2f} % of one evaluation ({t_eval:.2f} s); "
                  f"Dask round trip of one task {1e3 * rt:.1f} ms")
            # a generation of P candidates on W = 2 workers is P t / W of work; Dask adds about one round trip rt
            # and, per candidate, o_dask x (its tasks / P) beyond the pool's o_pool: relative to the work, a + b / P
            share = len(chunks) / args.n
            per_candidate = max(o_dask * share - o_pool, 0.0) * 2 / t_eval
            per_generation = rt * 2 / t_eval
            p_star = per_generation / 0.1
            print(f"Dask's extra time over the pool, relative to a generation's work on 2 workers: "
                  f"{100 * per_candidate:.1f} % + {100 * per_generation:.1f} % / P ({len(chunks)} tasks for "
                  f"{args.n} genomes); the per-generation part passes 10 % below P = {p_star:.1f}")
            print("\none generation of a small population (1 repeat):")
            for p in (int(x) for x in args.small.split(",") if x):
                small = _draw(study, rng, p)
                tp, td = _timed(pool, study, small), _timed(dk, study, small)
                print(f"  population {p:3d}: pool {tp:6.2f} s, Dask {td:6.2f} s ({100 * (td / tp - 1):+.0f} %)  "
                      f"{_load()}", flush=True)
            print("\nsummary " + json.dumps({k: round(v, 4) for k, v in rate.items()}
                                            | {f"cpu_{k}_s": round(v, 3) for k, v in low.items()}
                                            | {"load_1min": os.getloadavg()[0], "overhead_pool_s": o_pool,
                                               "overhead_dask_s": o_dask,
                                               "round_trip_s": rt, "p_star": p_star,
                                               "cores": os.cpu_count()}))
            client.close()
        finally:
            pool.close()
            for p in reversed(procs):
                p.terminate()
            for p in procs:
                p.wait(timeout=60)


if __name__ == "__main__":
    main()
