"""The ``hullblend seakeeping`` command (contract in shared/contract.md): JSON keys, table, plot, errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from hullblend.cli import main
from hullblend.conventions import GRAVITY

FAST = ["--sections", "8", "--segments", "6", "--freq-nd", "1:3:5"]
CONTRACT_KEYS = ("omega", "omega_e", "freq_nd", "heave_rao", "pitch_rao", "heave_phase_deg", "pitch_phase_deg",
                 "heave_acc_nd", "pitch_acc_nd", "coefficients")
COEFF_KEYS = ("A33", "B33", "A35", "B35", "A53", "B53", "A55", "B55", "F3_abs", "F5_abs")


def _json(capsys, argv):
    assert main(argv) == 0
    out = capsys.readouterr().out
    return json.loads(out)


def test_json_has_the_contract_keys(capsys):
    d = _json(capsys, ["seakeeping", "wigley", "--fn", "0.3", "--json"] + FAST)
    for key in CONTRACT_KEYS:
        assert key in d, key
    for key in COEFF_KEYS:
        assert len(d["coefficients"][key]) == 5, key
    assert len(d["heave_rao"]) == 5
    np.testing.assert_allclose(d["freq_nd"], np.linspace(1, 3, 5))
    # omega_e = omega + omega^2 U / g in head seas
    w = np.array(d["omega"])
    np.testing.assert_allclose(d["omega_e"], w + w**2 * d["speed"] / GRAVITY, rtol=1e-12)


def test_catamaran_sea_and_options(capsys):
    """--s-over-l, --interaction none, --lcg/--kg, --transom-terms, --damping, --no-lid, --sea with positions
    (a grid wide enough for the sea: no warning is logged)."""
    d = _json(capsys, ["seakeeping", "npl-4b", "--fn", "0.5", "--s-over-l", "0.3", "--interaction", "none",
                       "--kyy", "0.26", "--lcg", "0.75", "--kg", "0.1", "--transom-terms", "--damping", "0.05",
                       "--no-lid", "--sea", "0.05,1.2,jonswap", "--positions", "0.2,1.4", "--clearance", "0.05",
                       "--json", "--sections", "8", "--segments", "6", "--freq-nd", "0.3:6:12"])
    assert d["s_over_l"] == 0.3 and d["interaction"] == "none" and d["lcg"] == 0.75
    assert d["kg"] == pytest.approx(0.1)
    assert d["settings"]["transom_terms"] is True and d["settings"]["lid"] is False
    sea = d["sea"]
    assert sea["spectrum"] == "jonswap" and [p["x"] for p in sea["positions"]] == [0.2, 1.4]
    assert sea["heave_rms"] > 0 and sea["positions"][0]["water_contacts_per_hour"] >= 0
    assert sea["wave_m0_captured"] > 0.95


def test_catamaran_default_is_auto_and_reports_the_scheme(capsys, tmp_path):
    """Contract: ``--interaction auto`` is the default for a catamaran (none for a monohull); the JSON has
    ``interaction_used`` (one scheme per frequency) and ``interaction_flagged``; one-way runs; the plot
    with its scheme marks is written."""
    png = tmp_path / "cat.png"
    d = _json(capsys, ["seakeeping", "wigley", "--fn", "0.3", "--s-over-l", "0.3", "--json", "--plot", str(png)]
              + FAST)
    assert d["interaction"] == "auto" and len(d["interaction_used"]) == 5
    assert set(d["interaction_used"]) <= {"2d", "one-way", "none", "mixed"}
    assert len(d["interaction_flagged"]) == 5 and png.stat().st_size > 0
    mono = _json(capsys, ["seakeeping", "wigley", "--fn", "0.3", "--json"] + FAST)
    assert mono["interaction"] == "none" and mono["interaction_used"] == ["none"] * 5
    ow = _json(capsys, ["seakeeping", "wigley", "--fn", "0.3", "--s-over-l", "0.3", "--interaction", "one-way",
                        "--json"] + FAST)
    assert ow["interaction_used"] == ["one-way"] * 5 and np.all(np.isfinite(ow["heave_rao"]))


def test_table_and_plot(capsys, tmp_path):
    png = tmp_path / "rao.png"
    assert main(["seakeeping", "wigley", "--fn", "0.2", "--plot", str(png), "--sea", "0.1,2"] + FAST) == 0
    out = capsys.readouterr().out
    assert "heave" in out and "irregular sea" in out
    assert png.stat().st_size > 1000 and png.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    "argv,needle",
    [
        (["--fn", "-0.2"], "--fn"),
        (["--fn", "0.2", "--freq-nd", "0:2:3"], "--freq-nd"),
        (["--fn", "0.2", "--freq-nd", "-1"], "--freq-nd"),
        (["--fn", "0.2", "--s-over-l", "0.05"], "overlap"),
        (["--fn", "0.2", "--sea", "1"], "--sea"),
        (["--fn", "0.2", "--positions", "a,b"], "--positions"),
        (["--fn", "0.2", "--damping", "-1"], "--damping"),
        (["--fn", "0.2", "--heading", "nan"], "--heading"),
    ],
)
def test_errors_exit_2_with_one_line(capsys, argv, needle):
    assert main(["seakeeping", "wigley"] + argv + FAST[:4]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1


def test_unknown_interaction_exits_2_with_one_line(capsys):
    """``--interaction bogus``: argparse's one line naming the flag and the choices, exit status 2."""
    with pytest.raises(SystemExit) as exc:
        main(["seakeeping", "wigley", "--fn", "0.2", "--s-over-l", "0.3", "--interaction", "bogus"] + FAST)
    err = capsys.readouterr().err
    assert exc.value.code == 2 and "--interaction" in err and "auto" in err and err.count("\n") == 1


def test_unknown_hull_exits_2(capsys):
    assert main(["seakeeping", "no-such-hull", "--fn", "0.2"]) == 2
    assert "HULL" in capsys.readouterr().err


def test_hull_with_no_wetted_section_exits_2(capsys, tmp_path):
    """A hull file whose waterline lies below its keel has no wetted section: one-line error, exit 2."""
    from hullblend.geometry import write_hull
    from hullblend.parents import load_parent

    h = load_parent("wigley")
    path = tmp_path / "dry.hull.json"
    write_hull(h.at_waterline(h.keel_z - 0.01), path)
    assert main(["seakeeping", str(path), "--fn", "0.2"] + FAST[:4]) == 2
    err = capsys.readouterr().err
    assert "waterline" in err and err.count("\n") == 1


def test_sea_prints_the_slam_points(capsys):
    """Issue 14: the default stations' slam points are the keel (x, keel y, keel z in the hull frame) in the
    table and in ``--json`` (``keel_y``, ``keel_z``); the bow of chine-transom, whose stem meets the
    waterline there, has no slam count ('-', null) instead of one at zero draft."""
    argv = ["seakeeping", "chine-transom", "--fn", "0.5", "--sea", "1.5,6", "--sections", "8", "--segments", "6",
            "--freq-nd", "0.5:4:8"]
    d = _json(capsys, argv + ["--json"])
    bow, ochi, _ = d["sea"]["positions"]
    assert bow["keel_z"] == pytest.approx(0.658) and bow["slams_per_hour"] is None
    assert ochi["keel_y"] == 0.0 and 0.05 < ochi["keel_z"] < 0.15 and ochi["slams_per_hour"] > 0
    assert ochi["draft"] == pytest.approx(0.658 - ochi["keel_z"])
    assert main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    head = next(i for i, s in enumerate(lines) if "keel z m" in s)
    assert "keel y m" in lines[head] and lines[head + 1].split()[-1] == "-"
    assert lines[head + 2].split()[2] == f"{ochi['keel_z']:.4g}"
