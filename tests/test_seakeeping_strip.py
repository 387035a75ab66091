"""STF strip integrals (hullblend.seakeeping.strip) against closed forms and the Timman-Newman symmetry.

References: the strip integrals of constant sectional coefficients by hand (Salvesen, Tuck & Faltinsen
1970, Table 1, with the module docstring's transom terms); Timman & Newman (1962) symmetry (STF eq. 33).
"""

from __future__ import annotations

import numpy as np
import pytest

from hullblend.geometry import cut_section
from hullblend.seakeeping import strip_coefficients
from hullblend.seakeeping.strip import transom_section
from hullblend.sections import strip_sections


def test_strip_coefficients_constant_sections_closed_form():
    """Constant a, b over a strip -L/2..L/2 about G: STF Table 1 integrates by hand to
    A33 = aL, A35 = -(U/w^2) bL, A53 = +(U/w^2) bL, A55 = aL^3/12 (1 - 1/N^2) + (U/w)^2 aL, and the B's alike
    (the midpoint rule on N strips gives the factor 1 - 1/N^2 exactly). Tolerance 1e-12 relative."""
    n, length, a, b, u = 50, 3.0, 7.0, 2.0, 1.7
    dx = np.full(n, length / n)
    xi = -length / 2 + dx * (np.arange(n) + 0.5)
    w = np.array([0.7, 2.0, 5.0])
    c = strip_coefficients(xi, dx, np.full((n, 3), a), np.full((n, 3), b), w, u)
    i2 = length**3 / 12 * (1 - 1 / n**2)
    expect = {
        "A33": a * length + 0 * w, "B33": b * length + 0 * w,
        "A35": -u / w**2 * b * length, "B35": u * a * length + 0 * w,
        "A53": u / w**2 * b * length, "B53": -u * a * length + 0 * w,
        "A55": a * i2 + u**2 / w**2 * a * length, "B55": b * i2 + u**2 / w**2 * b * length,
    }
    for key, val in expect.items():
        np.testing.assert_allclose(c[key], val, rtol=1e-12, atol=1e-12 * a * length**3, err_msg=key)


def test_strip_coefficients_transom_terms_by_hand():
    """The transom (end) terms of the module's Table-1 derivation, one section only, evaluated by hand."""
    xa, aa, ba, u, w = -1.2, 3.0, 0.5, 2.0, np.array([1.5])
    c0 = strip_coefficients(np.array([0.3]), np.array([1.0]), np.array([[0.0]]), np.array([[0.0]]), w, u)
    c = strip_coefficients(np.array([0.3]), np.array([1.0]), np.array([[0.0]]), np.array([[0.0]]), w, u,
                           transom=(xa, np.array([aa]), np.array([ba])))
    ww = w[0]
    hand = {
        "A33": -u / ww**2 * ba, "B33": u * aa,
        "A35": u / ww**2 * xa * ba - u**2 / ww**2 * aa, "B35": -u * xa * aa - u**2 / ww**2 * ba,
        "A53": u / ww**2 * xa * ba, "B53": -u * xa * aa,
        "A55": -u / ww**2 * xa**2 * ba + u**2 / ww**2 * xa * aa, "B55": u * xa**2 * aa + u**2 / ww**2 * xa * ba,
    }
    for key, val in hand.items():
        assert c[key][0] - c0[key][0] == pytest.approx(val, rel=1e-12, abs=1e-12), key


def test_zero_speed_symmetry_and_timman_newman():
    """At U = 0, A35 = A53 and B35 = B53; with speed A35 - A53 = -2 (U/w^2) B0 and B35 - B53 = 2 U A0
    (Timman & Newman 1962 symmetry, STF eq. 33) for random sectional coefficients."""
    rng = np.random.default_rng(7)
    n = 17
    xi, dx = np.sort(rng.uniform(-1, 1, n)), rng.uniform(0.05, 0.15, n)
    a, b = rng.uniform(0, 5, (n, 4)), rng.uniform(0, 3, (n, 4))
    w = np.array([0.5, 1.0, 2.0, 4.0])
    c0 = strip_coefficients(xi, dx, a, b, w, 0.0)
    np.testing.assert_allclose(c0["A35"], c0["A53"], rtol=1e-12)
    np.testing.assert_allclose(c0["B35"], c0["B53"], rtol=1e-12)
    u = 3.0
    c = strip_coefficients(xi, dx, a, b, w, u)
    a0, b0 = (a * dx[:, None]).sum(0), (b * dx[:, None]).sum(0)
    np.testing.assert_allclose(c["A35"] - c["A53"], -2 * u / w**2 * b0, rtol=1e-12)
    np.testing.assert_allclose(c["B35"] - c["B53"], 2 * u * a0, rtol=1e-12)


def test_transom_section_scales_the_aftmost_strip_by_the_area_ratio():
    """The transom's sectional values are the aftmost wetted strip's times (transom area / strip area): on the
    box barge (a transom stern of the strip's own section) the ratio is 1 to 1e-9; per quantity, per frequency."""
    from hulls import box

    hull = box()
    secs = strip_sections(hull, 6, 4)
    values = np.arange(12.0).reshape(6, 2) + 1.0
    x_aft, (at_transom, doubled) = transom_section(hull, secs, values, 2 * values)
    idx = int(np.flatnonzero(~secs.empty)[0])
    ratio = cut_section(hull, secs.x_aft).area / secs.area[idx]
    assert x_aft == secs.x_aft and ratio == pytest.approx(1.0, rel=1e-9)
    np.testing.assert_allclose(at_transom, ratio * values[idx], rtol=1e-12)
    np.testing.assert_allclose(doubled, 2 * at_transom, rtol=1e-12)


def test_one_way_lever_is_the_origins_velocity():
    """S3 (van 't Veer & Siregar 1995 eq. 2): the twin wave's part m_tw of section j's force is driven by the
    velocity of its origin section at xi_o, D(xi_o) = i w Q(xi_o) - U q1; radiation_matrix + one_way_lever
    equals the direct sum  sum_j dx P(xi_j) [m_own D(xi_j) + m_tw D(xi_o)]^T  (heave-pitch levers), and the
    correction vanishes where xi_o = xi_j (zero speed) or no wave arrives (NaN)."""
    from hullblend.seakeeping.strip import one_way_lever, radiation_matrix

    rng = np.random.default_rng(3)
    ns, nf, u = 7, 4, 2.5
    xi, dx = np.linspace(-2, 2, ns), np.full(ns, 4 / ns)
    w = np.array([0.8, 1.3, -0.9, 2.0])
    m_own = (rng.uniform(1, 2, (ns, nf)) - 1j * rng.uniform(0, 1, (ns, nf)))[..., None, None]
    m_tw = (rng.uniform(-0.5, 0.5, (ns, nf)) - 1j * rng.uniform(0, 0.3, (ns, nf)))[..., None, None]
    xo = xi[:, None] + rng.uniform(0.1, 1.0, (ns, nf))
    xo[0, 1] = np.nan
    q0, q1 = np.array([[1.0], [0.0]]), np.array([[0.0], [-1.0]])
    total = radiation_matrix(q0, q1, xi, dx, m_own + m_tw, w, u) + one_way_lever(q0, q1, xi, dx, m_tw, xo, w, u)
    direct = np.zeros((nf, 2, 2), complex)
    for j in range(ns):
        for f in range(nf):
            p = -1j * w[f] * (q0 + xi[j] * q1) - u * q1
            d_own = 1j * w[f] * (q0 + xi[j] * q1) - u * q1
            x_o = xi[j] if np.isnan(xo[j, f]) else xo[j, f]
            d_o = 1j * w[f] * (q0 + x_o * q1) - u * q1
            direct[f] += dx[j] * (p @ m_own[j, f] @ d_own.T + p @ m_tw[j, f] @ d_o.T)
    assert np.abs(total - direct).max() <= 1e-12 * np.abs(direct).max()
    assert np.abs(one_way_lever(q0, q1, xi, dx, m_tw, np.broadcast_to(xi[:, None], (ns, nf)), w, u)).max() == 0.0
