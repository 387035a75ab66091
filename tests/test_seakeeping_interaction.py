"""The twin-interaction schemes of the seakeeping, and ``auto``'s limits (issue 11).

``auto`` blends S2, S3 and S0 per frequency and section by where the waves go
(:mod:`hullblend.interaction`; van 't Veer & Siregar 1995 §§2.2, 6). Its limits: S2 at zero speed
(to round-off), S0 at wide spacing (within 1 % of the peak RAOs at S/L 10, approached monotonically from S/L 1),
no unflagged jump of a response between two nearly equal spacings; study files accept the schemes and
refuse an unknown one at load time.
"""

from __future__ import annotations

import hulls
import numpy as np
import pytest

from hullblend.errors import HullInputError
from hullblend.hydrodynamics import INTERACTIONS as HYDRO_INTERACTIONS
from hullblend.seakeeping import INTERACTIONS, seakeeping

FAST = dict(n_sections=16, n_segments=10)


@pytest.fixture(scope="module")
def wigley():
    return hulls.wigley()


def test_the_schemes_are_the_solvers():
    assert INTERACTIONS == HYDRO_INTERACTIONS == ("none", "2d", "one-way", "auto")


def test_auto_is_2d_at_zero_speed(wigley):
    """Fn 0: every wave returns to its own section (tau = 0), the weights are S2's alone: auto = 2d to
    round-off (measured: identical), and it reports "2d" at every frequency."""
    a = seakeeping(wigley, 0.0, s_over_l=0.3, interaction="auto", **FAST)
    b = seakeeping(wigley, 0.0, s_over_l=0.3, interaction="2d", **FAST)
    np.testing.assert_allclose(a.heave_complex, b.heave_complex, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(a.pitch_complex, b.pitch_complex, rtol=1e-12, atol=1e-14)
    assert a.interaction_used == ("2d",) * a.omega.size
    assert np.array_equal(a.flagged, b.flagged)


@pytest.mark.parametrize("fn", [0.2, 0.3, 0.5])
def test_auto_tends_to_none_at_wide_spacing(wigley, fn):
    """Fn >= 0.2: auto's peak heave and pitch RAOs approach none's monotonically from S/L 1 on (the deviation
    never grows from one spacing to the next wider one), within 5 % from S/L 2 and 1 % at S/L 10.

    Measured at Fn 0.2 (heave / pitch deviation, %): S/L 1: 27.3 / 81.4, 1.25: 7.4 / 45.9, 1.5: 4.0 / 20.7,
    2: 1.5 / 3.8, 3: 0.07 / 0, 5 and 10: 0 / 0; at Fn 0.3 and 0.5 zero from S/L 1. Closer than S/L 1 the
    deviation is not monotonic: the twin's wave interferes with the section's own as the crossing phase
    nu S turns (Fn 0.2: 67 / 50 % at S/L 0.3, 79 / 28 % at 0.5, 27 / 69 % at 0.75). 2d does not approach
    none: its peaks stay off none's at S/L 10 (issue 11: 1.79 against 1.64)."""
    ref = seakeeping(wigley, fn, s_over_l=10.0, interaction="none", **FAST)
    spacings = (1.0, 1.25, 1.5, 2.0, 3.0, 5.0, 10.0)
    dev = []
    for sl in spacings:
        r = seakeeping(wigley, fn, s_over_l=sl, interaction="auto", **FAST)
        dev.append((abs(r.heave_rao.max() / ref.heave_rao.max() - 1), abs(r.pitch_rao.max() / ref.pitch_rao.max() - 1)))
    dev = np.array(dev)
    assert np.all(np.diff(dev, axis=0) <= 1e-9), dev  # monotonic approach
    assert np.all(dev[-1] < 0.01), dev
    assert np.all(dev[spacings.index(2.0):] < 0.05), dev


@pytest.mark.parametrize("fn", [0.2, 0.5])
def test_no_unflagged_jump_between_nearly_equal_spacings(wigley, fn):
    """S/L 0.1405 and 0.141 (the demihulls 0.25 and 1.5 mm apart): no heave or pitch RAO moves by more than
    10 % of its peak at a frequency flagged in neither; the peaks move by < 1 % (issue 11: 2d gives 1.12
    against 3.02). Measured: the moves above 10 % (heave 28 % at Fn 0.2, 22 % at Fn 0.5) are all at
    frequencies flagged as two-way twin-gap resonances (interaction_flagged)."""
    r1 = seakeeping(wigley, fn, s_over_l=0.1405, interaction="auto", **FAST)
    r2 = seakeeping(wigley, fn, s_over_l=0.141, interaction="auto", **FAST)
    flagged = r1.flagged | r2.flagged
    for q in ("heave_rao", "pitch_rao"):
        a, b = getattr(r1, q), getattr(r2, q)
        move = np.abs(b - a) / a.max()
        assert np.all(move[~flagged] <= 0.10), (q, np.flatnonzero(move > 0.1))
        assert abs(b.max() / a.max() - 1) < 0.01
    assert np.any(r1.interaction_flagged) and np.all(r1.flagged[r1.interaction_flagged])


def test_one_way_differs_from_both_and_reports_itself(wigley):
    """S3 at Fn 0.3, S/L 0.3: a distinct scheme (not S0, not S2), reported per frequency."""
    r = {s: seakeeping(wigley, 0.3, s_over_l=0.3, interaction=s, **FAST) for s in ("none", "2d", "one-way")}
    assert r["one-way"].interaction_used == ("one-way",) * r["one-way"].omega.size
    for other in ("none", "2d"):
        assert np.abs(r["one-way"].heave_rao - r[other].heave_rao).max() > 1e-3


def test_unknown_scheme_refused(wigley):
    with pytest.raises(HullInputError, match="interaction") as exc:
        seakeeping(wigley, 0.3, s_over_l=0.3, interaction="3d", **FAST)
    assert exc.value.parameter == "interaction"


def _study(scheme: str):
    """The default study file with its ``[condition] interaction`` set to ``scheme``, loaded."""
    import tomllib

    from hullblend.optimise.study import default_study_path, study_from_dict

    path = default_study_path()
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    data.setdefault("condition", {})["interaction"] = scheme
    return study_from_dict(data, source=str(path), base_dir=path.parent)


@pytest.mark.parametrize("scheme", ["one-way", "auto", "none", "2d"])
def test_study_accepts_the_schemes(scheme):
    """A study's ``[condition] interaction`` takes every scheme the seakeeping computes, at load time."""
    assert _study(scheme).condition["interaction"] == scheme


def test_study_refuses_an_unknown_scheme_at_load():
    """A made-up scheme is refused when the study is loaded (no evaluation runs), the message naming the key."""
    with pytest.raises(HullInputError, match="interaction"):
        _study("made-up")


# ============================================================ validation (reported, not fitted)
# Southampton SSR 93, Tables 2 and 3: NPL 4b catamaran, S/L 0.2, regular head waves: T0 (s), RMS wave (mm),
# RMS heave (mm), RMS pitch (deg), measured (the rows of tests/test_seakeeping_validation.py).
NPL_MEASURED = {
    0.2: [(0.962, 10.56, 1.45, 1.19), (0.841, 13.43, 3.46, 0.88)],
    0.53: [(1.285, 6.20, 6.19, 0.83), (1.141, 7.85, 8.19, 0.83), (1.033, 9.38, 5.54, 0.88)],
}
# predicted / measured heave and pitch RAO per scheme at those rows (this code, 20 x 20, measured once):
# the report's figures, held to 5 % so that a change of any scheme shows
NPL_RATIOS = {
    (0.2, "none"): ([1.63, 0.62], [1.10, 0.54]), (0.2, "2d"): ([1.65, 0.94], [1.15, 1.36]),
    (0.2, "one-way"): ([1.16, 0.70], [1.02, 1.34]), (0.2, "auto"): ([1.16, 0.70], [1.02, 1.34]),
    (0.53, "none"): ([1.24, 1.30, 0.96], [1.34, 2.16, 1.37]), (0.53, "2d"): ([1.06, 2.30, 1.15], [1.34, 3.43, 1.52]),
    (0.53, "one-way"): ([0.90, 1.09, 1.43], [1.48, 2.62, 1.32]), (0.53, "auto"): ([0.90, 1.09, 1.43], [1.48, 2.62, 1.32]),
}


def test_npl4b_per_scheme_vs_southampton_measurements():
    """NPL 4b, S/L 0.2, heave and pitch RAO (RMS response / RMS wave at that omega_e) per scheme against the tank.

    At the Fn 0.53, omega_e = 12 rad/s resonance the factor predicted/measured is, heave/pitch: none
    1.30/2.16, 2d 2.30/3.43, one-way and auto 1.09/2.62 (S3 at every row here, the twin's wave moving
    with the pitch lever of the section where it starts): auto cuts S2's over-prediction of the standing
    wave between the hulls (Southampton SSR 93) by 93 % (heave) and 33 % (pitch) of its excess over 1.
    At Fn 0.2 it is the closest in heave at both rows (1.16 and 0.70 against S2's 1.65 and 0.94, S0's
    1.63 and 0.62); its pitch is 1.02 and 1.34 (S0 1.10, 0.54; S2 1.15, 1.36)."""
    import math

    from hullblend.conventions import GRAVITY as G
    from hullblend.hydrostatics import hydrostatics
    from hullblend.parents import load_parent

    hull = load_parent("npl-4b")
    length = hydrostatics(hull).length_wl
    for fn, rows in NPL_MEASURED.items():
        w0 = 2 * np.pi / np.array([r[0] for r in rows])
        k = w0**2 / G
        heave = np.array([r[2] / r[1] for r in rows])
        pitch = np.array([math.radians(r[3]) / (k[i] * r[1] / 1000) for i, r in enumerate(rows)])
        for scheme in ("none", "2d", "one-way", "auto"):
            r = seakeeping(hull, fn, s_over_l=0.2, freq_nd=w0 * math.sqrt(length / G), interaction=scheme)
            h_ref, p_ref = NPL_RATIOS[(fn, scheme)]
            np.testing.assert_allclose(r.heave_rao / heave, h_ref, rtol=0.05, atol=0.01, err_msg=f"{fn} {scheme}")
            np.testing.assert_allclose(r.pitch_rao / pitch, p_ref, rtol=0.05, atol=0.01, err_msg=f"{fn} {scheme}")
    res = 1  # the omega_e = 12 rad/s row of Fn 0.53
    for q in (0, 1):
        assert 1.0 < NPL_RATIOS[(0.53, "auto")][q][res] < NPL_RATIOS[(0.53, "2d")][q][res]


def test_zero_speed_auto_no_worse_than_2d_vs_capytaine(wigley):
    """Fn 0 (Capytaine, 3D BEM, tests/data/seakeeping_capytaine_wigley.csv): auto is 2d to round-off, so
    it is trivially no worse (the same misses: within 0.11 absolute of Capytaine's RAOs)."""
    from test_seakeeping_validation import WIGLEY_S_OVER_L, read_capytaine_cache

    c = read_capytaine_cache("catamaran")
    a = seakeeping(wigley, 0.0, freq_nd=c["freq_nd"], s_over_l=WIGLEY_S_OVER_L, interaction="auto")
    b = seakeeping(wigley, 0.0, freq_nd=c["freq_nd"], s_over_l=WIGLEY_S_OVER_L, interaction="2d")
    for q in ("heave_rao", "pitch_rao"):
        err_a = np.abs(getattr(a, q) - c[q])
        err_b = np.abs(getattr(b, q) - c[q])
        assert np.all(err_a <= err_b + 1e-12) and err_a.max() < 0.11


def _wigley_schemes(wigley, hb: float, fn: float) -> dict:
    """The Wigley catamaran of van 't Veer & Siregar (1995) at H/B ``hb`` and ``fn``, every scheme."""
    fnd = np.linspace(0.5, 4.0, 36)
    sl = hb * 0.351 / 2.5
    return {s: seakeeping(wigley, fn, s_over_l=sl, freq_nd=fnd, interaction=s) for s in INTERACTIONS}


@pytest.mark.slow
def test_wigley_catamaran_schemes_vs_van_t_veer_siregar(wigley):
    """The Wigley catamaran of van 't Veer & Siregar (1995; L 2.5 m, B 0.351 m, T 0.139 m), 20 x 20, 36 freq.

    Fn 0.30, H/B 2.10 (their Figs 11, 14: "with 2D interaction the results show high peaks", S3 and S0
    lower): peak heave none 1.64 < auto 2.11 <= one-way 2.20 < 2d 3.76 (pitch 1.61, 2.20, 2.25, 3.01), with the
    twin's wave driven by the motion of the section where it starts.
    Fn 0.45, H/B 3.14 (Figs 12, 15: S3 converges to S0 above omega_e ~7.4): auto's A33 and B33 equal S0's above
    omega_e sqrt(L/g) 7.4 (all interaction waves behind the stern), and its heave peak stays below 2d's
    (3.81 vs 4.28; none 2.57). The seed's other finding there, that S0 predicts the motions, is the
    next test (not met)."""
    import math

    from hullblend.conventions import GRAVITY as G

    for hb, fn in ((2.10, 0.30), (3.14, 0.45)):
        r = _wigley_schemes(wigley, hb, fn)
        peak = {s: r[s].heave_rao.max() for s in r}
        assert peak["auto"] < peak["2d"] and peak["one-way"] < peak["2d"]
        if fn == 0.30:
            assert peak["none"] < peak["auto"]
        else:
            high = r["none"].omega_e * math.sqrt(2.5 / G) > 7.4
            for key in ("A33", "B33"):
                a0 = r["none"].coefficients[key]
                np.testing.assert_allclose(r["auto"].coefficients[key][high], a0[high], atol=1e-3 * np.abs(a0).max())


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="known model gap: with the twin's wave driven by its origin section's "
                   "motion, auto's heave peak at Fn 0.45, H/B 3.14 is 3.81 against S0's 2.57 (+48 %), its pitch "
                   "4.87 against 2.38 (S2 3.73); with the receiving section's lever it was 2.43 / 2.94")
def test_wigley_fn045_auto_motions_near_s0(wigley):
    """van 't Veer & Siregar (1995), Figs 12 and 15: at Fn 0.45, H/B 3.14 S0 predicts the measured motions, so
    auto's heave peak should lie within 6 % of S0's. It does not: the one-way wave over-predicts the motions at
    the resonance, which the seed's conclusions say of every interaction scheme ("if interaction is taken into
    account the motions are overpredicted around the resonance peak"). Strict: a change that closes the gap
    shows here."""
    r = _wigley_schemes(wigley, 3.14, 0.45)
    assert abs(r["auto"].heave_rao.max() / r["none"].heave_rao.max() - 1) < 0.06


def test_a_bulb_hulls_own_steps_are_no_scheme_boundary(tmp_path):
    """A bulb blend (bulb-wide 1.92 + bulb-deep 1.70 on chine-transom, the default study's corner) at Fn 0.5,
    S/L 0.3, auto: its bulb and neck sections differ by more than half the largest sectional heave
    coefficient under every scheme. The scheme-step flag measures the step of what the interaction adds
    (q - q_S0), so those low frequencies (0.55-0.91, S2 and S3 sections side by side) are not flagged;
    measured on q itself they were 4 flagged frequencies. A true boundary still flags (the test above)."""
    from hullblend.blending import blend
    from hullblend.parents import load_parent

    parents = [load_parent(n) for n in ("chine-transom", "bulb-wide", "bulb-deep")]
    hull = blend(parents, [1 - 1.923314 - 1.699289, 1.923314, 1.699289], fix="length-displacement")
    r = seakeeping(hull, 0.5, s_over_l=0.3, interaction="auto")
    assert not np.any(r.interaction_flagged)
