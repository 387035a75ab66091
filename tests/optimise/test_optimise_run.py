"""The GA loop: determinism, resume after a crash or SIGKILL, invalid candidates, cache, pool and Dask.

Reference for every check here is the uninterrupted serial run of the same
study and seed: the runs must agree *exactly* (same archive rows: genome keys,
validity, failure reasons and objective values; same best genome), because the
GA is a deterministic function of the seed and the evaluations (see
hullblend/optimise/algorithms.py). The objective is the analytic stand-in of
tests/optimise/synthetic.py, whose optimum (0.3, 0.6) is known.
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

import hullblend
from hullblend.errors import HullInputError
from hullblend.optimise import RunInterrupted, load_study, run_study, write_outputs
from hullblend.optimise.archive import ARCHIVE_NAME
from hullblend.optimise.runner import code_fingerprint, fingerprint_files


def rows(rundir: Path) -> dict[str, tuple]:
    """Archive rows keyed by genome: (ok, failure, objectives)."""
    con = sqlite3.connect(rundir / ARCHIVE_NAME)
    out = {k: (ok, f, obj) for k, ok, f, obj in con.execute("SELECT key, ok, failure, objectives FROM evaluations")}
    con.close()
    return out


def test_same_seed_same_result_and_seed_matters(write_study, tmp_path):
    st = load_study(write_study())
    a = run_study(st, tmp_path / "a", workers=1, progress=False)
    b = run_study(st, tmp_path / "b", workers=1, progress=False)
    assert rows(tmp_path / "a") == rows(tmp_path / "b")
    assert a.ga.best["key"] == b.ga.best["key"]
    assert [h["best"] for h in a.history] == [h["best"] for h in b.history]
    c = run_study(load_study(write_study("other.toml", seed=8)), tmp_path / "c", workers=1, progress=False)
    assert set(rows(tmp_path / "c")) != set(rows(tmp_path / "a"))
    # the GA improves on its random start (elitism: the best never gets worse) and ends with the best of the archive
    best = [h["best"] for h in a.history]
    assert all(y <= x for x, y in zip(best, best[1:]))
    valid = {k: json.loads(obj)["standin_quadratic"] for k, (ok, _, obj) in rows(tmp_path / "a").items() if ok}
    assert a.ga.best["key"] == min(valid, key=lambda k: (valid[k], k))
    assert c.ga.best["ok"]


def test_injected_crash_then_resume_matches_uninterrupted(write_study, tmp_path):
    st = load_study(write_study())
    ref = run_study(st, tmp_path / "ref", workers=1, progress=False)
    n_ref = len(rows(tmp_path / "ref"))
    with pytest.raises(RunInterrupted):
        run_study(st, tmp_path / "crash", workers=1, progress=False, stop_after=8)  # mid-generation 1
    assert len(rows(tmp_path / "crash")) == 8
    res = run_study(st, tmp_path / "crash", workers=1, progress=False, resume=True)
    assert rows(tmp_path / "crash") == rows(tmp_path / "ref")
    assert res.n_new == n_ref - 8  # nothing evaluated twice, nothing lost
    assert res.ga.best["key"] == ref.ga.best["key"]
    assert res.history == ref.history  # history.csv is the run's, not the session's


def test_sigkill_mid_run_then_resume_matches_uninterrupted(write_study, tmp_path):
    """A real `hullblend optimise` subprocess (2 pool workers) killed with SIGKILL, then resumed."""
    study = write_study(population=6, generations=4)
    ref = run_study(load_study(study), tmp_path / "ref", workers=1, progress=False)
    run = tmp_path / "killed"
    env = dict(os.environ, HB_STANDIN_SLEEP="0.3")
    cmd = [sys.executable, "-m", "hullblend.cli", "optimise", str(study), "-o", str(run), "--workers", "2",
           "--no-progress", "--no-figures"]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    n = 0
    while time.time() < deadline and proc.poll() is None:
        if (run / ARCHIVE_NAME).exists():
            try:
                n = len(rows(run))
            except sqlite3.Error:
                n = 0
            if n >= 9:
                break
        time.sleep(0.05)
    assert proc.poll() is None, "the run ended before it could be killed"
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    killed_rows = rows(run)
    assert 9 <= len(killed_rows) < len(rows(tmp_path / "ref"))
    r = subprocess.run(cmd + ["--resume", "--json"], env=dict(os.environ), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert rows(run) == rows(tmp_path / "ref")
    summary = json.loads(r.stdout)
    assert summary["best"]["key"] == ref.ga.best["key"]
    assert summary["evaluations_new"] == len(rows(run)) - len(killed_rows)


def test_invalid_candidates_recorded_and_penalised(write_study, tmp_path):
    p = write_study()
    p.write_text(p.read_text().replace("min = 0.0\nmax = 1.0", "min = 0.5\nmax = 1.5"))
    st = load_study(p)
    res = run_study(st, tmp_path / "r", workers=1, progress=False)
    r = rows(tmp_path / "r")
    failed = {k: v for k, v in r.items() if not v[0]}
    assert failed, "the bounds were chosen so that some candidates fail"
    assert all("standin" in v[1] and "0.95" in v[1] for v in failed.values())
    assert res.ga.best["ok"]
    assert max(res.ga.best["genome"]) <= 0.95


def test_no_valid_design_fails_before_the_first_generation(write_study, tmp_path):
    """L/B of these hulls is about 11: with L/B <= 5 nothing is feasible, and the screen says so at once."""
    st = load_study(write_study(extra="", objectives='[[objectives]]\nkind = "standin_quadratic"\n\n'
                                '[constraints]\nl_over_b_max = 5.0\n'))
    with pytest.raises(HullInputError) as exc:
        run_study(st, tmp_path / "r", workers=1, progress=False)
    msg = str(exc.value)
    assert "\n" not in msg and "blend.syn-full in [0, 1]" in msg and "l_over_b_max" in msg
    assert not (tmp_path / "r").exists()  # nothing evaluated, and a failed fresh run leaves no run folder


def test_constraint_violation_is_recorded(write_study):
    """evaluate() (which the screen does not short-cut) records a violated constraint with its value."""
    from hullblend.optimise import evaluate

    st = load_study(write_study(extra="", objectives='[[objectives]]\nkind = "standin_quadratic"\n\n'
                                '[constraints]\ngm_t_min = 1000.0\n'))
    rec = evaluate(st, [0.5, 0.5])
    assert not rec["ok"] and rec["failure"].startswith("constraint: gm_t_min")
    assert rec["constraints"]["gm_t_min"]["violation"] > 0


def test_cache_identical_genomes_evaluated_once(write_study, tmp_path):
    p = write_study(population=6, generations=3)
    p.write_text(p.read_text().replace("seed = 7", "seed = 7\ncrossover_prob = 0.0\nmutation_prob = 0.0"))
    res = run_study(load_study(p), tmp_path / "r", workers=1, progress=False)
    # without variation every offspring is a copy of a parent: only generation 0 is evaluated
    assert len(rows(tmp_path / "r")) == 6
    assert res.n_new == 6
    assert sum(h["n_cached"] for h in res.history) == 2 * (6 - 1)  # 5 offspring + 1 elite per generation


def test_pool_and_dask_match_serial(write_study, tmp_path):
    st = load_study(write_study())
    ref = run_study(st, tmp_path / "serial", workers=1, progress=False)
    pool = run_study(st, tmp_path / "pool", workers=2, progress=False)
    assert pool.evaluator == "pool"
    assert rows(tmp_path / "pool") == rows(tmp_path / "serial")
    assert pool.ga.best["key"] == ref.ga.best["key"]
    distributed = pytest.importorskip("distributed")
    # a real LocalCluster on loopback, reached through its scheduler address (the --scheduler path);
    # the worker runs in this process (processes=False) so it sees the test plugin module
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, protocol="tcp://",
                                  host="127.0.0.1", dashboard_address=None) as cluster:
        dask = run_study(st, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False)
    assert dask.evaluator == "dask"
    assert rows(tmp_path / "dask") == rows(tmp_path / "serial")
    assert dask.ga.best["key"] == ref.ga.best["key"]


def test_archive_guards(write_study, tmp_path):
    st = load_study(write_study(generations=1, population=4))
    run_study(st, tmp_path / "r", workers=1, progress=False)
    with pytest.raises(HullInputError, match="already exists"):
        run_study(st, tmp_path / "r", workers=1, progress=False)
    other = load_study(write_study("other.toml", generations=1, population=4,
                                   objectives='[[objectives]]\nkind = "wetted_surface"\n'))
    with pytest.raises(HullInputError, match=r"study key 'objectives\[0\].kind' changed"):
        run_study(other, tmp_path / "r", workers=1, progress=False, resume=True)
    bad = tmp_path / "bad"
    bad.mkdir()
    blob = b"this is not an sqlite file" * 100
    (bad / ARCHIVE_NAME).write_bytes(blob)
    with pytest.raises(HullInputError, match="corrupt"):
        run_study(st, bad, workers=1, progress=False, resume=True)
    assert (bad / ARCHIVE_NAME).read_bytes() == blob  # reported, not overwritten
    r = subprocess.run([sys.executable, "-m", "hullblend.cli", "optimise", str(write_study("s3.toml")), "-o", str(bad),
                        "--resume", "--no-progress"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "corrupt" in r.stderr and r.stderr.count("\n") == 1


def test_nsga2_front_and_report(write_study, tmp_path):
    st = load_study(write_study(population=8, generations=3, objectives=(
        '[[objectives]]\nkind = "standin_quadratic"\n\n[[objectives]]\nkind = "standin_spread"\n')))
    res = run_study(st, tmp_path / "r", workers=1, progress=False)
    front = res.ga.front
    assert len(front) >= 1
    assert len(front) >= 2  # the two objectives conflict
    vals = [(f["objectives"]["standin_quadratic"], f["objectives"]["standin_spread"]) for f in front]
    for a in vals:  # no member dominates another
        assert not any(b != a and b[0] <= a[0] and b[1] <= a[1] for b in vals)
    summary = write_outputs(res)
    for f in ("best.hull.json", "best-offsets.txt", "history.csv", "report.html", "pareto.png", "convergence.png",
              "body-plans.png", "summary.json"):
        assert (tmp_path / "r" / f).is_file(), f
    html = (tmp_path / "r" / "report.html").read_text()
    assert html.count("data:image/png;base64,") >= 3
    assert summary["reference"]["parent"] == "syn-base"
    lines = (tmp_path / "r" / "history.csv").read_text().splitlines()
    assert len(lines) == 1 + 3 and lines[0].startswith("generation,")


def test_single_objective_ga_finds_the_known_optimum(write_study, tmp_path):
    """Reference: the stand-in objective's analytic minimum, 0 at blend factors (0.3, 0.6) (synthetic.py).

    Tolerance: after 12 generations of 12 the best must be within 0.02 of it on each gene (seeds 1-8
    all end within 0.011; the best of the random initial population is typically 0.05-0.15 away).
    """
    import synthetic

    st = load_study(write_study(population=12, generations=12, seed=3))
    res = run_study(st, tmp_path / "r", workers=1, progress=False)
    assert abs(res.ga.best["genome"][0] - synthetic.STANDIN_OPTIMUM[0]) < 0.02
    assert abs(res.ga.best["genome"][1] - synthetic.STANDIN_OPTIMUM[1]) < 0.02
    assert res.history[-1]["best"] < res.history[0]["best"]


def test_resume_with_more_generations_extends_the_run(write_study, tmp_path):
    """A finished 2-generation run resumed with 4 generations equals a 4-generation run from scratch."""
    ref = run_study(load_study(write_study("four.toml", generations=4)), tmp_path / "ref", workers=1, progress=False)
    run_study(load_study(write_study("two.toml", generations=2)), tmp_path / "r", workers=1, progress=False)
    more = run_study(load_study(write_study("two.toml", generations=2), overrides={"generations": 4}), tmp_path / "r",
                     workers=1, progress=False, resume=True)
    assert rows(tmp_path / "r") == rows(tmp_path / "ref")
    assert more.ga.best["key"] == ref.ga.best["key"]
    assert len(more.history) == 4


def test_code_fingerprint_covers_every_evaluating_source_file(tmp_path):
    """A change to any module an evaluation runs (pipeline, a stage, a physics package's submodule) changes the
    code fingerprint the archive stores; a change to the CLI, the plotting or the report does not."""
    pkg = tmp_path / "hullblend"
    shutil.copytree(Path(hullblend.__file__).parent, pkg, ignore=shutil.ignore_patterns("__pycache__"))
    ref = code_fingerprint(pkg)
    assert ref == code_fingerprint()  # the copy hashes as the package itself
    rel = {f.relative_to(pkg).as_posix() for f in fingerprint_files(pkg)}
    assert {"optimise/pipeline.py", "optimise/stages.py", "optimise/objectives.py", "conventions.py"} <= rel
    assert not any(r.startswith(("cli/", "plotting/")) or r == "optimise/report.py" for r in rel)

    def changed(relpath: str) -> bool:
        f = pkg / relpath
        f.parent.mkdir(parents=True, exist_ok=True)
        old = f.read_bytes() if f.exists() else None
        f.write_bytes((old or b"") + b"\n# edited\n")
        new = code_fingerprint(pkg)
        if old is None:
            f.unlink()
        else:
            f.write_bytes(old)
        assert code_fingerprint(pkg) == ref
        return new != ref

    assert changed("optimise/pipeline.py")
    assert changed("optimise/objectives.py")
    assert changed("hydrodynamics/kernel.py")  # a module of a physics package, found by walking
    assert not changed("cli/optimise_command.py")
    assert not changed("plotting/optimise.py")
    assert not changed("optimise/report.py")


def test_one_writer_per_run_folder(write_study, tmp_path):
    """A live holder of RUNDIR's lock (a real other process) refuses a second run with one line naming its pid;
    a stale lock (its holder has exited, as after a SIGKILL) is taken over, and a finished run leaves no lock."""
    from hullblend.optimise.runner import LOCK_NAME

    st = load_study(write_study())
    rundir = tmp_path / "r"
    rundir.mkdir()
    holder = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        (rundir / LOCK_NAME).write_text(f"{holder.pid}\n")
        with pytest.raises(HullInputError, match=f"pid {holder.pid}") as exc:
            run_study(st, rundir, workers=1, progress=False)
        assert "\n" not in str(exc.value) and not (rundir / ARCHIVE_NAME).exists()
    finally:
        holder.kill()
        holder.wait()
    # the holder is gone: its lock is stale
    res = run_study(st, rundir, workers=1, progress=False)
    assert res.n_new > 0 and not (rundir / LOCK_NAME).exists()


def test_resume_needs_a_run_and_the_same_seed(write_study, tmp_path):
    """--resume of a folder with no archive is refused (it used to start a fresh run silently); --resume with
    another [ga] seed is refused naming the key (it used to mix two runs' evaluations)."""
    st = load_study(write_study())
    with pytest.raises(HullInputError, match="no run to resume"):
        run_study(st, tmp_path / "none", workers=1, progress=False, resume=True)
    assert not (tmp_path / "none").exists()
    with pytest.raises(RunInterrupted):
        run_study(st, tmp_path / "r", workers=1, progress=False, stop_after=3)
    other = dataclasses.replace(st, ga=dataclasses.replace(st.ga, seed=st.ga.seed + 1))
    with pytest.raises(HullInputError, match="ga.seed"):
        run_study(other, tmp_path / "r", workers=1, progress=False, resume=True)
    res = run_study(st, tmp_path / "r", workers=1, progress=False, resume=True)  # the same seed goes on
    assert res.ga.best["ok"]
