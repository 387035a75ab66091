"""Tests of the generic strip integrals and excitation, the sweep over headings and the point statistics.

References: the generic radiation matrix and exciting force against the heave-pitch table already
validated (Salvesen, Tuck & Faltinsen 1970, Table 1 as coded in :func:`strip_coefficients`); STF's
sway-roll-yaw table written out by hand; the sweep against single evaluations; the point statistics
against the heave statistics (a point at G on the centreline moves with G).
"""

from __future__ import annotations

import numpy as np
import pytest

from hullblend.errors import HullInputError
from hullblend.seakeeping import seakeeping, seakeeping_headings
from hullblend.seakeeping.excitation import heave_pitch_force, mode_excitation, sectional_excitation
from hullblend.seakeeping.strip import coefficient_table, lateral_levers, radiation_matrix, strip_coefficients
from hullblend.seastate import SeaState, lateral_statistics, sea_statistics

RNG = np.random.default_rng(7)
NS, NF = 9, 5
XI = RNG.normal(size=NS)
DX = RNG.uniform(0.5, 1.0, NS)
W = RNG.uniform(0.3, 2.0, NF) * np.array([1, -1, 1, 1, -1])
U = 3.0


def test_heave_pitch_table_is_stf_with_transom():
    """The heave-pitch table of hullblend.seakeeping.strip's docstring (STF 1970 Table 1 with the transom terms),
    written out by hand, against the generic radiation matrix with the levers q0 = (1, 0), q1 = (0, -1)."""
    a, b = RNG.uniform(1, 2, (NS, NF)), RNG.uniform(0, 1, (NS, NF))
    c = strip_coefficients(XI, DX, a, b, W, U, (XI[0], a[0], b[0]))
    integ = lambda f: np.einsum("s,sf->f", DX, f)  # noqa: E731
    a0, b0, w2, xa, aa, ba = integ(a), integ(b), W**2, XI[0], a[0], b[0]
    xi = XI[:, None]
    expect = {
        "A33": a0 - U / w2 * ba, "B33": b0 + U * aa,
        "A35": -integ(xi * a) - U / w2 * b0 + U / w2 * xa * ba - U**2 / w2 * aa,
        "B35": -integ(xi * b) + U * a0 - U * xa * aa - U**2 / w2 * ba,
        "A53": -integ(xi * a) + U / w2 * b0 + U / w2 * xa * ba, "B53": -integ(xi * b) - U * a0 - U * xa * aa,
        "A55": integ(xi**2 * a) + U**2 / w2 * a0 - U / w2 * xa**2 * ba + U**2 / w2 * xa * aa,
        "B55": integ(xi**2 * b) + U**2 / w2 * b0 + U * xa**2 * aa + U**2 / w2 * xa * ba,
    }
    for key, value in expect.items():
        np.testing.assert_allclose(c[key], value, rtol=1e-12, atol=1e-12 * np.abs(value).max(), err_msg=key)


def test_lateral_table_is_stf():
    """STF's sway-yaw coefficients: A26 = int xi a22 + U/w^2 B22^0, A62 = int xi a22 - U/w^2 B22^0,
    A66 = int xi^2 a22 + U^2/w^2 A22^0, B26 = int xi b22 - U A22^0, B66 = int xi^2 b22 + U^2/w^2 B22^0;
    roll: A44 = int a44, A46 = int xi a24 + U/w^2 B24^0 (no transom terms)."""
    a = RNG.uniform(1, 2, (NS, NF, 2, 2))
    b = RNG.uniform(0, 1, (NS, NF, 2, 2))
    a[..., 1, 0], b[..., 1, 0] = a[..., 0, 1], b[..., 0, 1]
    m = a - 1j * b / W[None, :, None, None]
    q0, q1 = lateral_levers()
    c = coefficient_table(radiation_matrix(q0, q1, XI, DX, m, W, U), W, (2, 4, 6))
    integ = lambda f: np.einsum("s,sf->f", DX, f)  # noqa: E731
    a22, b22, a24, b24, a44 = a[..., 0, 0], b[..., 0, 0], a[..., 0, 1], b[..., 0, 1], a[..., 1, 1]
    xi = XI[:, None]
    expect = {
        "A22": integ(a22), "B22": integ(b22), "A24": integ(a24), "A44": integ(a44),
        "A26": integ(xi * a22) + U / W**2 * integ(b22), "A62": integ(xi * a22) - U / W**2 * integ(b22),
        "B26": integ(xi * b22) - U * integ(a22), "B62": integ(xi * b22) + U * integ(a22),
        "A66": integ(xi**2 * a22) + U**2 / W**2 * integ(a22), "B66": integ(xi**2 * b22) + U**2 / W**2 * integ(b22),
        "A46": integ(xi * a24) + U / W**2 * integ(b24), "B46": integ(xi * b24) - U * integ(a24),
    }
    for key, value in expect.items():
        np.testing.assert_allclose(c[key], value, rtol=1e-12, err_msg=key)


def test_generic_excitation_is_the_heave_excitation():
    """mode_excitation with the heave mode alone reproduces sectional_excitation, and heave_pitch_force (the
    generic exciting_force) is STF's F3 = int fk dx - rho [i w int h dx + U h_A],
    F5 = -int xi fk dx + rho [int (i w xi + U) h dx + U xi_A h_A], written out by hand."""
    npn = 8
    th = np.linspace(-0.45 * np.pi, 0.45 * np.pi, npn)
    mid = np.broadcast_to(np.stack([np.sin(th), -np.cos(th)], -1), (4, npn, 2)).copy()
    nrm = mid.copy()
    lengths = np.full((4, npn), 0.2)
    psi = RNG.normal(size=(4, 3, npn)) + 1j * RNG.normal(size=(4, 3, npn))
    w0 = np.array([0.5, 1.0, 2.0])
    for sep in (None, 5.0):
        fk, h = sectional_excitation(psi, mid, nrm, lengths, w0, w0**2 / 9.81, 135.0, 1025.0, 9.81, sep)
        fk2, h2 = mode_excitation(psi[:, :, None], mid, nrm, lengths, w0, w0**2 / 9.81, 135.0, 1025.0, 9.81,
                                  ("heave",), sep)
        assert np.abs(fk - fk2[..., 0]).max() <= 1e-12 * np.abs(fk).max()
        assert np.abs(h - h2[..., 0]).max() <= 1e-12 * np.abs(h).max()
        xi, we, rho = XI[:4], np.array([0.7, -1.0, 2.0]), 1025.0
        f = heave_pitch_force(fk, h, xi, np.ones(4), we, U, rho, (xi[0], h[0]))
        f3 = fk.sum(0) - rho * (1j * we * h.sum(0) + U * h[0])
        f5 = -(xi[:, None] * fk).sum(0) + rho * (((1j * we[None] * xi[:, None] + U) * h).sum(0) + U * xi[0] * h[0])
        assert np.abs(f - np.stack([f3, f5], 1)).max() <= 1e-12 * np.abs(f).max()


@pytest.fixture(scope="module")
def hull():
    from hullblend.parents import load_parent

    return load_parent("series64")


HEADINGS = (0.0, 60.0, 120.0, 180.0)
FREQ = np.linspace(0.5, 4.0, 10)


@pytest.mark.parametrize("lid", [False, "always"])
def test_sweep_exact_equals_single_evaluations(hull, lid):
    """reuse="exact": each heading's result is that of its own evaluation, to round-off. (With the default
    lid policy the lid goes on a section when any frequency of its solve reaches 0.6 of its first irregular
    frequency, and the sweep's solve holds every heading's frequencies: measured 1.7e-3 of the peak apart.)"""
    sweep = seakeeping_headings(hull, 0.3, HEADINGS, freq_nd=FREQ, interaction="none", lateral=True,
                                roll_damping=0.05, reuse="exact", n_sections=12, lid=lid)
    for h, r in zip(HEADINGS, sweep):
        one = seakeeping(hull, 0.3, heading_deg=h, freq_nd=FREQ, interaction="none", lateral=True,
                         roll_damping=0.05, n_sections=12, lid=lid)
        for mode in ("heave", "pitch", "sway", "roll", "yaw"):
            a, b = getattr(one, f"{mode}_complex"), getattr(r, f"{mode}_complex")
            assert np.abs(a - b).max() <= 1e-12 * max(np.abs(a).max(), 1e-12), (h, mode)


def test_sweep_interpolated_close_to_exact(hull):
    """reuse="interpolate" (spline in omega_e on REUSE_GRID x the grid): within 3 % of each mode's peak
    (monohull, 5 % of critical roll damping), and zero speed needs no interpolation (exact)."""
    exact = seakeeping_headings(hull, 0.3, HEADINGS, freq_nd=FREQ, interaction="none", roll_damping=0.05,
                                reuse="exact", n_sections=12)
    interp = seakeeping_headings(hull, 0.3, HEADINGS, freq_nd=FREQ, interaction="none", roll_damping=0.05,
                                 n_sections=12)
    assert interp[0].settings["section_reuse"] == "interpolated"
    for a, b in zip(exact, interp):
        for mode in ("heave", "pitch", "sway", "roll", "yaw"):
            x, y = getattr(a, f"{mode}_complex"), getattr(b, f"{mode}_complex")
            if np.abs(x).max() > 1e-9:
                assert np.abs(x - y).max() <= 0.03 * np.abs(x).max(), (a.heading_deg, mode)
    still = seakeeping_headings(hull, 0.0, HEADINGS, freq_nd=FREQ, interaction="none", n_sections=12)
    assert still[0].settings["section_reuse"] == "exact"


def test_sweep_bad_input(hull):
    with pytest.raises(HullInputError, match="heading_deg"):
        seakeeping_headings(hull, 0.3, (90.0, 360.0))
    with pytest.raises(HullInputError, match="headings_deg"):
        seakeeping_headings(hull, 0.3, ())
    with pytest.raises(HullInputError, match="reuse"):
        seakeeping_headings(hull, 0.3, (90.0,), reuse="never")


def test_point_statistics_at_g_are_the_heave_statistics(hull):
    """A point at G on the centreline moves with heave alone (no sway-roll-yaw lever): its RMS
    vertical motion and acceleration are the heave statistics, and at (x, 0, .) the station's."""
    r = seakeeping(hull, 0.3, heading_deg=120.0, freq_nd=np.linspace(0.3, 5, 30), roll_damping=0.05, n_sections=12)
    sea = SeaState(hs=0.3, tp=3.0)
    base = sea_statistics(r, sea, positions=[r.lcg + 1.0])
    lat = lateral_statistics(r, sea, [(r.lcg, 0.0, r.zg), (r.lcg + 1.0, 0.0, r.zg), (r.lcg, 0.5, r.zg)])
    assert lat.points[0].rms_vertical == pytest.approx(base.heave_rms, rel=1e-12)
    assert lat.points[0].rms_vertical_acceleration == pytest.approx(base.heave_acc_rms, rel=1e-12)
    assert lat.points[0].rms_lateral == pytest.approx(lat.sway_rms, rel=1e-12)
    assert lat.points[1].rms_vertical == pytest.approx(base.positions[0].rms_displacement, rel=1e-12)
    assert lat.points[1].msi_percent == pytest.approx(base.positions[0].msi_percent, rel=1e-9)
    assert lat.points[2].rms_vertical > lat.points[0].rms_vertical  # the roll lever off the centreline
    assert lat.roll_rms_deg > 0 and lat.sway_rms > 0
