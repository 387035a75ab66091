"""Oblique-sea objectives of a study: peak roll, RMS lateral and vertical acceleration and MSI at a point,
at a heading or the worst over several (hullblend.optimise.objectives), on the synthetic parents."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import study_text

from hullblend.errors import HullInputError
from hullblend.optimise.pipeline import build_candidate, evaluate
from hullblend.optimise.study import load_study

CONDITION = ('[condition]\nfn = 0.5\nsea = {hs = 1.0, tp = 5.0}\ninteraction = "none"\nn_sections = 8\n'
             'n_segments = 6\nfreq_nd = [0.5, 4.0, 10]\n\n[vessel]\nroll_damping = 0.05\nkxx = 0.35')


def _study(tmp_path: Path, parents: list[Path], objectives: str, population: int = 8) -> Path:
    txt = study_text(parents, objectives=objectives, population=population).replace(
        'plugins = ["synthetic"]', "").replace("[vessel]", CONDITION)
    p = tmp_path / "lateral.toml"
    p.write_text(txt)
    return p


OBJECTIVES = '''[[objectives]]
kind = "peak_roll"
name = "roll_both"
heading_deg = [90, 120]

[[objectives]]
kind = "peak_roll"
name = "roll_90"
heading_deg = 90

[[objectives]]
kind = "peak_roll"
name = "roll_120"
heading_deg = 120

[[objectives]]
kind = "rms_lateral_acc"
point = [0.5, 0.0, 0.0]
heading_deg = 120

[[objectives]]
kind = "rms_vertical_acc"
name = "az_edge"
point = [0.5, 1.0, 0.0]
heading_deg = 120

[[objectives]]
kind = "rms_vertical_acc"
name = "az_centre"
point = [0.5, 0.0, 0.0]
heading_deg = 120

[[objectives]]
kind = "rms_vertical_acc"
name = "az_position"
position = 0.5
heading_deg = 120
'''


def test_lateral_objectives_over_headings(tmp_path, synthetic_parents):
    study = load_study(_study(tmp_path, synthetic_parents, OBJECTIVES))
    values = evaluate(study, [0.2, 0.3])["objectives"]
    assert values["roll_both"] == pytest.approx(max(values["roll_90"], values["roll_120"]), rel=1e-12)
    assert values["roll_90"] > 0 and values["rms_lateral_acc"] > 0
    # on the centreline the point statistics are the station's (two routes, one number); off it the roll counts
    assert values["az_centre"] == pytest.approx(values["az_position"], rel=1e-9)
    assert abs(values["az_edge"] - values["az_centre"]) > 1e-3 * values["az_centre"]
    ctx = build_candidate(study, [0.2, 0.3])
    assert sorted(ctx["motions_by_heading"]) == [90.0, 120.0, 180.0]
    assert all(r.lateral for r in ctx["motions_by_heading"].values())


def test_head_seas_study_solves_no_lateral_modes(tmp_path, synthetic_parents):
    study = load_study(_study(tmp_path, synthetic_parents, '[[objectives]]\nkind = "peak_heave_acc"\n', 6))
    ctx = build_candidate(study, [0.2, 0.3])
    assert list(ctx["motions_by_heading"]) == [180.0] and not ctx["motions"].lateral


@pytest.mark.parametrize("objective, key", [
    ('kind = "peak_roll"\nheading_deg = 400', "heading_deg"),
    ('kind = "peak_roll"\nheading_deg = []', "heading_deg"),
    ('kind = "rms_lateral_acc"', "point"),
    ('kind = "rms_lateral_acc"\npoint = [0.5, 0.0]', "point"),
    ('kind = "msi"\npoint = [1.5, 0.0, 0.0]', "point"),
    ('kind = "msi"\npoint = [0.5, 0.0, 0.0]\nposition = 0.5', "point"),
])
def test_bad_lateral_objective_options(tmp_path, synthetic_parents, objective, key):
    with pytest.raises(HullInputError, match=key):
        load_study(_study(tmp_path, synthetic_parents, f"[[objectives]]\n{objective}\n", 6))


def test_bad_vessel_roll_keys(tmp_path, synthetic_parents):
    p = _study(tmp_path, synthetic_parents, '[[objectives]]\nkind = "peak_roll"\nheading_deg = 90\n', 6)
    for bad, key in (("kxx = 0.35", "kxx = -1"), ("roll_damping = 0.05", "roll_damping = 3")):
        p.write_text(p.read_text().replace(bad, key))
        with pytest.raises(HullInputError, match=key.split(" ")[0]):
            load_study(p)
        p.write_text(p.read_text().replace(key, bad))
    p.write_text(p.read_text().replace("fn = 0.5", "fn = 0.5\nheading_deg = 360"))
    with pytest.raises(HullInputError, match="heading_deg"):
        load_study(p)
