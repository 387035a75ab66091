"""The example scripts of ``examples/`` run and write what they promise.

``blend_and_offsets.py``, ``catamaran_seakeeping.py`` and ``optimisation_study.py`` (the three a
designer copies): each runs with its small defaults into a temporary folder, and what it writes is
the library's own answer (a direct call with the same settings) or holds what it claims.

``examples/doctors_mergers.py`` reproduces the layout of Doctors' (1996) Figs 5-7 with
the library's parents. Checked: the outputs exist; each set's first row (chine-transom,
Doctors' Parent 1) is the reduction's reference (0 %); the blends at fixed length and
displacement keep the base's volume (0.1 %, Doctors' "constant length and volume") and
waterline length; the base's peaks equal a direct :func:`hullblend.seakeeping.seakeeping`
call at the default study's condition (the same code path: rtol 1e-9).
"""

from __future__ import annotations

import csv
import importlib.util
import json
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
SCRIPT = EXAMPLES / "doctors_mergers.py"


def _script(name: str = "doctors_mergers") -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # dataclasses resolve their module by name
    spec.loader.exec_module(mod)
    return mod


def _run(tmp_path: Path, capsys: pytest.CaptureFixture[str], *args: str) -> tuple[list[dict[str, str]], str]:
    assert _script().main(["-o", str(tmp_path), *args]) == 0
    out = capsys.readouterr().out
    for name in ("mergers.csv", "mergers.json", "mergers.png"):
        assert (tmp_path / name).stat().st_size > 0, name
    with open(tmp_path / "mergers.csv", newline="") as fh:
        return list(csv.DictReader(fh)), out


def _check_table(rows: list[dict[str, str]]) -> None:
    sets = list(dict.fromkeys(r["set"] for r in rows))
    assert sets == ["fifth", "sixth", "eighth", "eighth'"]
    for key in sets:
        group = [r for r in rows if r["set"] == key]
        assert all(not r["failure"] for r in group), [r["failure"] for r in group]
        base = group[0]
        assert (float(base["a1"]), float(base["a4"]), float(base["a5"])) == (1.0, 0.0, 0.0)
        assert float(base["heave_reduction_pct"]) == 0.0 and float(base["pitch_reduction_pct"]) == 0.0
        if key.startswith("eighth"):  # Doctors: "constant length and volume"
            for r in group:
                assert float(r["volume"]) == pytest.approx(float(base["volume"]), rel=1e-3), r["label"]
                assert float(r["length_wl"]) == pytest.approx(float(base["length_wl"]), rel=1e-3), r["label"]
        assert float(group[-1]["doctors_pitch_pct"]) in (65.0, 57.0)  # quoted beside the most extreme merger
        for r in group:
            assert float(r["wetted_length"]) >= float(r["length_wl"]) - 1e-9  # the bulb adds wetted length


def test_doctors_mergers_quick(tmp_path, capsys):
    from hullblend.hydrostatics import hydrostatics
    from hullblend.optimise import load_study
    from hullblend.parents import load_parent
    from hullblend.seakeeping import seakeeping

    rows, out = _run(tmp_path, capsys, "--quick")
    _check_table(rows)
    assert "58 / 65" in out and "54 / 65" in out and "- / 57" in out
    assert "WATERLINE length" in out  # which length is held is stated
    base = rows[0]
    parent = load_parent("chine-transom")
    assert float(base["volume"]) == pytest.approx(hydrostatics(parent).volume, rel=1e-3)
    st = load_study()
    c = st.condition
    settings = json.loads((tmp_path / "mergers.json").read_text())["settings"]
    m = seakeeping(parent, c["fn"], s_over_l=st.vessel["s_over_l"], heading_deg=c["heading_deg"],
                   freq_nd=np.asarray(settings["freq_nd"]), kyy=st.vessel["kyy"], interaction=c["interaction"],
                   n_sections=c["n_sections"], n_segments=c["n_segments"])
    assert float(base["peak_heave"]) == pytest.approx(float(np.max(m.heave_acc_nd)), rel=1e-9)
    assert float(base["peak_pitch"]) == pytest.approx(float(np.max(m.pitch_acc_nd)), rel=1e-9)


@pytest.mark.slow
def test_doctors_mergers_full(tmp_path, capsys):
    rows, _ = _run(tmp_path, capsys)
    _check_table(rows)
    assert len(rows) == 20  # five curves in each of the four sets
    data = json.loads((tmp_path / "mergers.json").read_text())
    assert len(data["settings"]["freq_nd"]) == 36  # the default study's grid


# ---------------------------------------------------------------- the designer's three examples
def test_blend_and_offsets_example(tmp_path, capsys):
    """The blend holds the parent's wetted length and volume; the files are the blend's; offsets in mm with the DWL."""
    from hullblend.geometry import read_hull
    from hullblend.hydrostatics import hydrostatics

    assert _script("blend_and_offsets").main(["-o", str(tmp_path), "--stations", "11"]) == 0
    assert "written to" in capsys.readouterr().out
    rows = {r["particular"]: r for r in json.loads((tmp_path / "particulars.json").read_text())["particulars"]}
    assert abs(rows["volume"]["change_pct"]) < 0.1 and abs(rows["length_wetted"]["change_pct"]) < 0.1
    assert rows["wetted_surface"]["change_pct"] != 0.0  # the bulb changes the form, not only the scale
    hs = hydrostatics(read_hull(tmp_path / "blend.hull.json"))
    assert rows["volume"]["blend"] == pytest.approx(hs.volume, rel=1e-9)
    assert rows["cb"]["blend"] == pytest.approx(hs.cb, rel=1e-9)
    text = (tmp_path / "offsets.txt").read_text()
    assert text.startswith("Offset table: chine-transom+0.5bulb-deep") and "UNITS: millimetres" in text
    with open(tmp_path / "offsets.csv", newline="") as fh:
        table = list(csv.DictReader(r for r in fh if not r.startswith("#")))
    assert sorted({int(r["station"]) for r in table}) == list(range(11))
    dwl = [r for r in table if r["waterline"] == "DWL"]
    assert len(dwl) == 11 and float(dwl[0]["z"]) == pytest.approx(hs.waterline_z, abs=1e-6)


def test_catamaran_seakeeping_example(tmp_path, capsys):
    """RAOs equal a direct seakeeping call; per sea the statistics equal sea_statistics' (keel points, MSI, slams)."""
    from hullblend.parents import load_parent
    from hullblend.seastate import SeaState, sea_statistics

    mod = _script("catamaran_seakeeping")
    assert mod.main(["-o", str(tmp_path)]) == 0
    assert "bow acceleration" in capsys.readouterr().out
    assert (tmp_path / "raos.png").stat().st_size > 0
    r = mod.response(full=False)
    with open(tmp_path / "raos.csv", newline="") as fh:
        raos = list(csv.DictReader(fh))
    assert len(raos) == 16
    np.testing.assert_allclose([float(x["heave_rao"]) for x in raos], r.heave_rao, rtol=1e-5)
    np.testing.assert_allclose([float(x["pitch_acc_nd"]) for x in raos], r.pitch_acc_nd, rtol=1e-5)
    seas = json.loads((tmp_path / "sea.json").read_text())["seas"]
    assert [s["sea"]["spectrum"] for s in seas] == ["jonswap", "bretschneider"]
    hull = load_parent("chine-transom")
    for s, sea in zip(seas, (SeaState(1.5, 6.0, "jonswap", 3.3), SeaState(1.5, 6.0))):
        ref = sea_statistics(r, sea, hull=hull)
        assert s["heave_significant_m"] == pytest.approx(ref.heave_significant, rel=1e-9)
        bow, ochi, cg = s["stations"]
        assert bow["slams_per_hour"] is None  # the stem meets the waterline at the bow
        assert ochi["slams_per_hour"] > cg["slams_per_hour"] >= 0 and ochi["keel_z"] == ref.positions[1].keel_z
        for p, q in zip(s["stations"], ref.positions):
            assert p["significant_acceleration_m_s2"] == pytest.approx(q.significant_acceleration, rel=1e-9)
            assert 0.0 <= p["msi_percent"] <= 100.0


def test_optimisation_study_example(tmp_path, capsys):
    """The tiny study runs, writes its report, and its best design is no worse than the base (in generation 0)."""
    assert _script("optimisation_study").main(["-o", str(tmp_path)]) == 0
    assert "best of" in capsys.readouterr().out
    summary = json.loads((tmp_path / "summary.json").read_text())
    for name in ("report.html", "history.csv", "best.hull.json", "best-offsets.txt"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert summary["population"] == 4 and summary["generations"] == 2 and summary["evaluations_failed"] == 0
    assert summary["best"]["ok"]
    assert summary["best"]["objectives"]["peak_pitch_acc"] <= summary["reference"]["objectives"]["peak_pitch_acc"]
    # each particular says what it refers to: GM_T is the catamaran's, the volume one demihull's (issue 14)
    of = summary["particulars_of"]
    assert of["gm_t"] == "catamaran" and of["volume"] == "demihull" and of["total_volume"] == "catamaran"
    assert of["kg"] == "vessel"
    report = (tmp_path / "report.html").read_text()
    assert "gm_t (catamaran, m)" in report and "volume (demihull, m^3)" in report
    assert "<td>gm_t</td><td>catamaran</td><td>m</td>" in report and "per demihull" not in report
