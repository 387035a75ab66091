"""Study-file validation: every error is one HullInputError naming the key, raised before any evaluation."""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from hullblend.errors import HullInputError
from hullblend.optimise import load_study, registry
from hullblend.optimise import study as study_module
from hullblend.optimise.pipeline import evaluate, stages_for
from hullblend.optimise.study import default_study_path


def test_valid_study_decodes_base_as_complement(write_study):
    st = load_study(write_study())
    assert [g.name for g in st.genes] == ["blend.syn-full", "blend.syn-deep"]
    dec = st.decode([0.25, 0.5])
    # Doctors' merger: base factor = 1 - sum of the others, on every axis
    np.testing.assert_allclose(dec["alpha"], [[0.25] * 3, [0.25] * 3, [0.5] * 3])
    assert dec["s_over_l"] == 0.3


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda t: t.replace('name = "tiny"', 'name = "tiny"\ncolour = "red"'), "'colour'"),
        (lambda t: t.replace("min = 0.0\nmax = 1.0\n\n[blend.syn-deep]", "min = 1.0\nmax = 0.0\n\n[blend.syn-deep]"),
         "'blend.syn-full'"),
        (lambda t: t.replace('base = "', 'base = "nope'), "'hull.base'"),
        (lambda t: t.replace('kind = "standin_quadratic"', 'kind = "lift_to_drag"'), "'objectives[0].kind'"),
        (lambda t: t.replace("population = 6", "population = 1"), "'ga.population'"),
        (lambda t: t.replace("population = 6", "population = 6\nmutation_prob = 1.5"), "'ga.mutation_prob'"),
        (lambda t: t.replace('s_over_l = 0.3', 's_over_l = -0.3'), "'vessel.s_over_l'"),
        (lambda t: t.replace('[vessel]', '[vessel]\nhull_count = 2'), "'vessel.hull_count'"),
        (lambda t: t.replace('[ga]', '[condition]\nfreq_nd = [4.0, 0.5, 36]\n\n[ga]'), "'condition.freq_nd'"),
        (lambda t: t.replace('[ga]', '[constraints]\ngm_t_min = "big"\n\n[ga]'), "'constraints.gm_t_min'"),
        (lambda t: t.replace('[ga]', '[constraints]\nl_over_b_min = 12\nl_over_b_max = 8\n\n[ga]'),
         "'constraints.l_over_b_min'"),
        (lambda t: t.replace('plugins = ["synthetic"]', 'plugins = ["no_such_plugin_module"]'), "'plugins[0]'"),
        (lambda t: t.replace('kind = "standin_quadratic"', 'kind = "msi"'), "'objectives[0].kind'"),
        (lambda t: t.replace('kind = "standin_quadratic"', 'kind = "peak_pitch_acc"\nband = [3.0, 1.0]'),
         "'objectives[0]"),
    ],
)
def test_invalid_study_names_the_key(write_study, tmp_path, edit, key):
    p = write_study()
    p.write_text(edit(p.read_text()))
    with pytest.raises(HullInputError) as err:
        load_study(p)
    msg = str(err.value)
    assert key in msg, msg
    assert "\n" not in msg


def test_missing_parent_is_named(write_study, tmp_path):
    p = write_study()
    p.write_text(p.read_text().replace("syn-deep.hull.json", "syn-gone.hull.json", 1))
    with pytest.raises(HullInputError, match=r"hull\.parents\[2\].*syn-gone"):
        load_study(p)


def test_library_parent_unknown(write_study):
    p = write_study()
    text = p.read_text()
    start = text.index("parents = [") + len("parents = [")
    p.write_text(text[:start] + '"no-such-parent", ' + text[start:])
    with pytest.raises(HullInputError, match=r"hull\.parents\[0\].*no-such-parent"):
        load_study(p)


def test_bad_toml_and_missing_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("name = \n")
    with pytest.raises(HullInputError, match="not valid TOML"):
        load_study(bad)
    with pytest.raises(HullInputError, match="no such file"):
        load_study(tmp_path / "absent.toml")


def test_cli_reports_bad_study_exit_2_before_any_evaluation(write_study, tmp_path):
    p = write_study()
    p.write_text(p.read_text().replace("max = 1.0", "max = -1.0", 1))
    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "hullblend.cli", "optimise", str(p), "-o", str(out), "--no-progress"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "blend.syn-full" in r.stderr
    assert not (out / "archive.sqlite").exists()


def test_cli_unknown_flag_exit_2(tmp_path):
    r = subprocess.run([sys.executable, "-m", "hullblend.cli", "optimise", "-o", str(tmp_path / "r"), "--speed", "3"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2


def test_default_study_is_valid():
    """The packaged default study loads (the chine-transom and bulb parents, the seakeeping stage): a broken
    default study fails here, it is not skipped."""
    st = load_study(default_study_path())
    assert st.parent_labels == ("chine-transom", "bulb-wide", "bulb-deep")
    assert [o.kind for o in st.objectives] == ["peak_heave_acc", "peak_pitch_acc"]  # Doctors: both motions
    assert st.multi_objective and st.condition["interaction"] == "auto"  # issue 12: the scheme issue 11 provides
    assert load_study(None).fingerprint() == st.fingerprint()  # no study given: the same default


def test_studies_found_in_a_checkout_and_in_an_install(tmp_path, monkeypatch):
    """studies_dir() finds optimise/studies beside the package (checkout) and hullblend/_studies inside it (wheel),
    and pyproject.toml's wheel force-include maps the one to the other."""
    repo = Path(study_module.__file__).resolve().parents[2]
    include = tomllib.loads((repo / "pyproject.toml").read_text())["tool"]["hatch"]["build"]["targets"]["wheel"]
    assert include["force-include"]["optimise/studies"] == "hullblend/_studies"
    assert study_module.studies_dir() == repo / "optimise" / "studies"
    for layout in ("optimise/studies", "hullblend/_studies"):
        root = tmp_path / layout.split("/")[0]
        (tmp_path / layout).mkdir(parents=True)
        (tmp_path / layout / "doctors-bulb.toml").write_text((repo / "optimise/studies/doctors-bulb.toml").read_text())
        monkeypatch.setattr(study_module, "__file__", str(tmp_path / "hullblend" / "optimise" / "study.py"))
        assert study_module.default_study_path() == tmp_path / layout / "doctors-bulb.toml"
        shutil.rmtree(root)
    with pytest.raises(HullInputError, match="studies were not found"):
        study_module.studies_dir()


def test_flagged_frequencies_constraint_rejects_untrusted_designs(write_study, monkeypatch):
    """`flagged_frequencies_max` bounds how many seakeeping frequencies the evaluator itself flagged.

    Reference: a stand-in seakeeping stage that flags k = round(10 a) frequencies for the blend factor a of
    syn-full, so the count is known: the constraint's value is k, its violation max(0, k - limit), and the
    candidate is feasible exactly when k <= limit.
    """
    def flag_some(ctx, study):
        ctx["particulars"]["n_flagged_frequencies"] = int(round(10 * ctx["decoded"]["alpha"][1, 0]))

    monkeypatch.setitem(registry.STAGES, "seakeeping", registry.Stage("seakeeping", flag_some, after=("hydrostatics",)))
    base = load_study(write_study())
    for genome, limit in (([0.3, 0.6], 0), ([0.3, 0.6], 2), ([0.3, 0.6], 3), ([0.3, 0.6], 36), ([0.0, 0.6], 0)):
        st = dataclasses.replace(base, constraints={"flagged_frequencies_max": limit})
        assert "seakeeping" in stages_for(st)
        rec = evaluate(st, genome)
        k = round(10 * genome[0])
        c = rec["constraints"]["flagged_frequencies_max"]
        assert rec["particulars"]["n_flagged_frequencies"] == c["value"] == k
        assert c["violation"] == max(0, k - limit)
        assert rec["ok"] == (k <= limit), rec["failure"]
        if k > limit:
            assert rec["failure"].startswith("constraint: flagged_frequencies_max")


def test_interaction_not_implemented_is_refused_at_load(write_study, monkeypatch):
    """A scheme the seakeeping does not compute (or does not know) is refused when the study is loaded, not at
    evaluation (every scheme the seakeeping names is implemented today, so one is marked not implemented here)."""
    from hullblend.optimise import tables

    monkeypatch.setitem(tables.NOT_IMPLEMENTED_INTERACTIONS, "one-way", "scheme S3 is switched off in this test")
    for scheme, words in (("one-way", "switched off"), ("bogus", "must be one of")):
        p = write_study()
        p.write_text(p.read_text().replace("[vessel]", f'[condition]\ninteraction = "{scheme}"\n\n[vessel]'))
        with pytest.raises(HullInputError, match=words) as exc:
            load_study(p)
        assert "condition.interaction" in str(exc.value) and "\n" not in str(exc.value)
