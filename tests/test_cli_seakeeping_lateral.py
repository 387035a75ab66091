"""``hullblend seakeeping`` in oblique seas: the lateral JSON keys, points, headings sweep, plots and bad input."""

from __future__ import annotations

import json

import pytest

from hullblend.cli import main

FAST = ["--sections", "8", "--segments", "6", "--freq-nd", "1:3:5"]
LATERAL_KEYS = ("sway_rao", "roll_rao", "yaw_rao", "sway_phase_deg", "roll_phase_deg", "yaw_phase_deg")
LATERAL_COEFFS = ("A22", "B22", "A24", "B24", "A26", "B26", "A44", "B44", "A46", "B46", "A66", "B66",
                  "B44_potential", "F2_abs", "F4_abs", "F6_abs")


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_oblique_json_keys_points_and_damping(capsys):
    d = _json(capsys, ["seakeeping", "series64", "--fn", "0.3", "--heading", "120", "--json", "--roll-damping",
                       "0.05", "--point", "1,0.2,0.3"] + FAST)
    for key in LATERAL_KEYS:
        assert len(d[key]) == 5, key
    for key in LATERAL_COEFFS:
        assert len(d["coefficients"][key]) == 5, key
    assert max(d["roll_rao"]) > 0 and d["lateral"] is True and d["gm_t"] > 0
    b44, pot = d["coefficients"]["B44"], d["coefficients"]["B44_potential"]
    assert all(b > p for b, p in zip(b44, pot))  # the added roll damping is in B44, not in B44_potential
    (pt,) = d["points"]
    assert (pt["x"], pt["y"], pt["z"]) == (1.0, 0.2, 0.3)
    assert len(pt["lateral_acceleration_amplitude"]) == 5


def test_head_seas_has_no_lateral_solve_unless_asked(capsys):
    d = _json(capsys, ["seakeeping", "wigley", "--fn", "0.3", "--json"] + FAST)
    assert d["lateral"] is False and max(d["roll_rao"]) == 0.0
    d = _json(capsys, ["seakeeping", "wigley", "--fn", "0.3", "--json", "--lateral"] + FAST)
    assert d["lateral"] is True and max(d["roll_rao"]) < 1e-9  # head seas: no lateral excitation


def test_kxx_absolute_and_relative(capsys):
    a = _json(capsys, ["seakeeping", "series64", "--fn", "0.2", "--heading", "90", "--json", "--kxx", "0.5m"] + FAST)
    assert a["kxx_m"] == pytest.approx(0.5)
    b = _json(capsys, ["seakeeping", "series64", "--fn", "0.2", "--heading", "90", "--json", "--kxx", "0.3"] + FAST)
    assert b["kxx_m"] != pytest.approx(0.5)


def test_headings_sweep_table_and_polar(capsys, tmp_path):
    polar = tmp_path / "polar.png"
    plot = tmp_path / "p.png"
    assert main(["seakeeping", "series64", "--fn", "0.3", "--heading", "120", "--headings", "0:180:4",
                 "--polar", str(polar), "--plot", str(plot), "--sea", "0.3,3", "--point", "1,0.3,0.4"] + FAST) == 0
    out = capsys.readouterr().out
    assert "headings: peak RAOs" in out and "rms ay" in out and "sway RMS" in out
    assert polar.stat().st_size > 0 and (tmp_path / "p-lateral.png").stat().st_size > 0


@pytest.mark.parametrize("argv, flag", [
    (["--heading", "360"], "--heading"),
    (["--heading", "-1"], "--heading"),
    (["--kxx", "0"], "--kxx"),
    (["--kxx", "abc"], "--kxx"),
    (["--kzz", "-1"], "--kzz"),
    (["--heading", "90", "--kg", "30"], "--kg"),
    (["--point", "1,2"], "--point"),
    (["--headings", "0,400"], "--heading"),
    (["--roll-damping", "-0.1", "--heading", "90"], "--roll-damping"),
])
def test_bad_lateral_input_is_one_line_exit_2(capsys, argv, flag):
    try:
        code = main(["seakeeping", "series64", "--fn", "0.3"] + FAST + argv)
    except SystemExit as e:  # argparse's own converters exit
        code = e.code
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and flag in err[0] and "Traceback" not in err[0]


def test_negative_gm_allowed_is_flagged(capsys):
    d = _json(capsys, ["seakeeping", "series64", "--fn", "0.3", "--heading", "90", "--kg", "30",
                       "--allow-negative-gm", "--json"] + FAST)
    assert d["gm_t"] < 0 and all(d["lateral_flagged"]) and all(d["flagged"])


@pytest.mark.parametrize("argv, named", [
    (["--freq-nd", "0.5:4:1000", "--sections", "200"], "--freq-nd N x --sections x --segments^2"),
    (["--sections", "200", "--segments", "100"], "--sections x --segments^2"),
    (["--freq-nd", "0.5:4:700", "--sections", "100", "--headings", "0:180:4"], "--freq-nd N x --sections"),
])
def test_the_command_checks_the_section_solver_size(capsys, argv, named):
    """The combined size check (hullblend.hydrodynamics.check_strip_size) runs before anything is solved; a
    sweep counts up to twice the frequencies (its shared solve)."""
    assert main(["seakeeping", "wigley", "--fn", "0.3"] + argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and named in err[0]
