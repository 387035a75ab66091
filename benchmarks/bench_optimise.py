"""Benchmark of the optimiser's evaluation: evaluations per second for 1 and 2 local workers and a
Dask LocalCluster, and the time share of each pipeline stage.

Run by hand (not a timed test):

    python benchmarks/bench_optimise.py [--study STUDY.toml] [--n 48] [--seed 0]
    python benchmarks/bench_optimise.py --first-run     # cold and warm `hullblend optimise -o DIR --no-figures`

``--first-run`` clears the numba cache of hullblend's kernel modules (their
``__pycache__/*.nbi``, ``*.nbc``: :func:`hullblend.optimise.warmup.kernel_modules`)
and times the whole default run twice, cold then warm, with the load average.

It draws N distinct genomes uniformly within the study's bounds (seeded numpy
Generator) and evaluates the same N with each evaluator (no archive, no
cache), so the figures are the raw throughput of the pipeline. It prints the
three rates, the efficiency of the 2 Dask workers against 2 x the in-process
rate and against the pool, and the load average with the core count (the
figures mean little on a loaded machine). benchmarks/bench_dask.py does the
same with the ``dask scheduler`` / ``dask worker`` programs, interleaved and
best of several repeats, with the per-task overhead.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from hullblend.optimise import load_study
from hullblend.optimise.parallel import DaskEvaluator, PoolEvaluator, SerialEvaluator
from hullblend.optimise.pipeline import stages_for
from hullblend.optimise.runner import code_fingerprint
from hullblend.optimise.study import round_genome


def _throughput(evaluator, study, genomes, warm) -> tuple[float, list[dict]]:
    # warm every worker (imports, numba kernels, parent cache) on other genomes first, outside the timing
    list(evaluator.imap(study, warm))
    t0 = time.perf_counter()
    recs = list(evaluator.imap(study, genomes))
    return time.perf_counter() - t0, recs


def first_run(study: str | None) -> None:
    """Wall time of ``hullblend optimise -o DIR --no-figures`` with a cold numba cache, then a warm one."""
    from hullblend.optimise.warmup import kernel_modules

    for src in kernel_modules():
        for f in (src.parent / "__pycache__").glob(f"{src.stem}.*.nb[ic]"):
            f.unlink()
    cmd = [sys.executable, "-c", "from hullblend.cli import main; raise SystemExit(main())", "optimise"]
    cmd += [study] if study else []
    for label in ("cold", "warm"):
        with tempfile.TemporaryDirectory() as tmp:
            load = os.getloadavg()[0]
            t0 = time.perf_counter()
            subprocess.run(cmd + ["-o", str(Path(tmp) / "run"), "--no-figures", "--no-progress"], check=True,
                           stdout=subprocess.DEVNULL)
            print(f"{label:<5} first run: {time.perf_counter() - t0:7.1f} s wall (load average {load:.1f} at start)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", default=None, help="study file (default: the doctors-bulb study)")
    ap.add_argument("--n", type=int, default=48, help="genomes per evaluator (a population)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--first-run", action="store_true", help="time a cold and a warm `hullblend optimise` instead")
    args = ap.parse_args()
    if args.first_run:
        first_run(args.study)
        return
    study = load_study(args.study)
    rng = np.random.default_rng(args.seed)
    low, high = study.bounds
    genomes = [round_genome(rng.uniform(low, high)) for _ in range(args.n)]
    warm = [round_genome(rng.uniform(low, high)) for _ in range(4)]
    print(f"study {study.name}: stages {', '.join(stages_for(study))}; {args.n} genomes; "
          f"{os.cpu_count()} cores; load average {os.getloadavg()[0]:.1f}")
    rows = []
    ev = SerialEvaluator()
    dt, recs = _throughput(ev, study, genomes, warm[:1])
    rows.append(("1 worker (in process)", dt))
    pool = PoolEvaluator(2, study.plugins)
    try:
        dt2, _ = _throughput(pool, study, genomes, warm)
    finally:
        pool.close()
    rows.append(("2 workers (process pool)", dt2))
    try:
        import distributed

        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                      host="127.0.0.1") as cluster, distributed.Client(cluster) as client:
            client.wait_for_workers(2)
            dk = DaskEvaluator(client=client)
            dk.prepare(study, code_fingerprint)  # identity check, one warm-up evaluation per worker
            dt3, _ = _throughput(dk, study, genomes, warm)
        rows.append(("Dask LocalCluster (2 processes x 1 thread)", dt3))
    except ImportError:
        print("Dask distributed not installed (hullblend[dask]): skipped")
    print(f"\n{'evaluator':<44} {'time [s]':>9} {'evals/s':>9}")
    for name, t in rows:
        print(f"{name:<44} {t:9.2f} {args.n / t:9.3f}")
    if len(rows) == 3:
        r1, pool_rate, dask_rate = (args.n / t for _, t in rows)
        print(f"efficiency: Dask / (2 x 1 worker) = {100 * dask_rate / (2 * r1):.0f} %, Dask / pool = "
              f"{100 * dask_rate / pool_rate:.0f} %, pool / (2 x 1 worker) = {100 * pool_rate / (2 * r1):.0f} % "
              f"({os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f} at the end)")
    totals: dict[str, float] = {}
    for r in recs:
        for st, t in r["stage_times"].items():
            totals[st] = totals.get(st, 0.0) + t
    whole = sum(r["elapsed"] for r in recs)
    print(f"\nstage time share (1 worker, {args.n} evaluations, {whole / args.n:.3f} s per evaluation):")
    for st, t in totals.items():
        print(f"  {st:<14} {t / args.n:8.3f} s  {100 * t / whole:5.1f} %")
    other = whole - sum(totals.values())
    print(f"  {'objectives+io':<14} {other / args.n:8.3f} s  {100 * other / whole:5.1f} %")
    n_bad = sum(1 for r in recs if not r["ok"])
    print(f"\n{n_bad} of {args.n} candidates invalid (recorded with their reasons, not fatal)")


if __name__ == "__main__":
    main()
