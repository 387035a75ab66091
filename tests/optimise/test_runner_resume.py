"""--resume keeps a run's own settings: a changed study key that changes results is refused naming the key.

Real study files, real run folders and the real command line (in-process through
:func:`hullblend.cli.main`, exit status and the one line on standard error checked).
The GA settings, the vessel, the condition, a constraint and the parents' geometry each
change results; ``ga.generations`` (the run is extended), the study's name and the flags
that are not study keys (``--workers``, ``--no-progress``) do not.
"""

from __future__ import annotations

import shutil
import sqlite3

import pytest

from hullblend.cli import main
from hullblend.errors import HullInputError
from hullblend.geometry import read_hull, write_hull
from hullblend.optimise import RunInterrupted, load_study, run_study
from hullblend.optimise.archive import ARCHIVE_NAME
from hullblend.optimise.registry import load_parents


def _cli(argv, capsys) -> tuple[int, str]:
    capsys.readouterr()
    try:
        rc = main(argv)
    except SystemExit as exc:
        rc = exc.code
    return rc, capsys.readouterr().err


@pytest.fixture
def started(write_study, tmp_path):
    """A run interrupted after 3 evaluations (population 6, seed 7) and its study file."""
    path = write_study()
    with pytest.raises(RunInterrupted):
        run_study(load_study(path), tmp_path / "run", workers=1, progress=False, stop_after=3)
    return path, tmp_path / "run"


def _archive_bytes(rundir):
    con = sqlite3.connect(rundir / ARCHIVE_NAME)
    rows = con.execute("SELECT key FROM evaluations ORDER BY id").fetchall()
    con.close()
    return rows


@pytest.mark.parametrize("change, key, old, new", [
    ({"population": 8}, "ga.population", "6", "8"),
    ({"seed": 9}, "ga.seed", "7", "9"),
    ({"extra": "", "objectives": '[[objectives]]\nkind = "standin_quadratic"\ndirection = "max"\n'},
     "objectives[0].direction", '"min"', '"max"'),
])
def test_resume_refuses_a_changed_study_key(started, write_study, tmp_path, capsys, change, key, old, new):
    path, rundir = started
    before = _archive_bytes(rundir)
    changed = write_study("changed.toml", **change)
    rc, err = _cli(["optimise", str(changed), "-o", str(rundir), "--resume", "--no-progress", "--workers", "1"],
                   capsys)
    lines = err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and "Traceback" not in err, err
    assert f"study key '{key}' changed from {old} to {new}" in lines[0]
    assert "--resume needs the run's own settings" in lines[0]
    assert _archive_bytes(rundir) == before  # nothing evaluated, nothing written


def test_resume_refuses_changed_vessel_condition_constraint(started, write_study):
    path, rundir = started
    text = path.read_text()
    for edit, key in ((("s_over_l = 0.3", "s_over_l = 0.35"), "vessel.s_over_l"),
                      (("[vessel]", '[condition]\nfn = 0.6\n\n[vessel]'), "condition.fn"),
                      (("[ga]", "[constraints]\ngm_t_min = 0.5\n\n[ga]"), "constraints.gm_t_min")):
        path.write_text(text.replace(*edit))
        with pytest.raises(HullInputError, match=rf"study key '{key}' changed from"):
            run_study(load_study(path), rundir, workers=1, progress=False, resume=True)
    path.write_text(text)


def test_resume_refuses_a_changed_parent_file(started, synthetic_parents, tmp_path, write_study):
    """A parent hull file edited in place (same path) changes every evaluation: refused naming its geometry."""
    path, rundir = started
    parent = synthetic_parents[1]
    saved = parent.read_bytes()
    try:
        h = read_hull(parent)
        pts = h.points.copy()
        pts[..., 1] *= 1.05
        write_hull(h.with_points(pts), parent)
        load_parents.cache_clear()  # as a new process reads it
        with pytest.raises(HullInputError, match=r"study key 'hull.parent_geometry.syn-full' changed"):
            run_study(load_study(path), rundir, workers=1, progress=False, resume=True)
    finally:
        parent.write_bytes(saved)
        load_parents.cache_clear()


def test_resume_free_settings_go_on(started, write_study, capsys):
    """More generations, another study name, --workers and --no-progress: the resumed run goes on and ends as
    the uninterrupted run with those generations."""
    path, rundir = started
    text = path.read_text()
    path.write_text(text.replace('name = "tiny"', 'name = "renamed"\ndescription = "same settings"'))
    rc, err = _cli(["optimise", str(path), "-o", str(rundir), "--resume", "--no-progress", "--no-figures",
                    "--workers", "1", "--generations", "4", "--json"], capsys)
    assert rc == 0, err
    ref_dir = rundir.parent / "ref"
    shutil.rmtree(ref_dir, ignore_errors=True)
    ref = run_study(load_study(path, overrides={"generations": 4}), ref_dir, workers=1, progress=False)
    assert _archive_bytes(rundir) and {k for (k,) in _archive_bytes(rundir)} == {k for (k,) in _archive_bytes(ref_dir)}
    assert ref.ga.best is not None
