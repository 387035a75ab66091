"""Michell's wave-resistance kernel: the Filon hull amplitude, the wave-angle quadrature, the catamaran factor.

References (each test names its own, with the tolerance):
- Closed-form Michell amplitude of the standard Wigley hull (polynomial offsets: the x and z
  integrals of eq. (2) of hullblend.resistance.amplitude are elementary), and a brute-force Simpson
  rule in theta (400 001 points) on that closed form, with the catamaran factor 4 cos^2(k_y S / 2).
- Superposition of the two demihulls' waves (Tuck & Lazauskas 1998) for the stagger factor.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hulls import standard_wigley_table as wigley_table

from hullblend.conventions import GRAVITY, RHO_SEA_WATER
from hullblend.errors import HullInputError
from hullblend.parents import load_parent
from hullblend.resistance import interference_factor, michell_amplitude, michell_wave_resistance, resistance
from hullblend.resistance.michell import FAR_APART_K0S, MAX_NODES_PER_SPEED, MIN_FROUDE, wave_angle_nodes

G = GRAVITY


def wigley_amplitude_exact(k0, lam, L=1.0, B=0.1, T=0.0625):
    """Closed form of eq. (2) for the Wigley hull: Y_x = -(4B x / L^2)(1 - z^2/T^2), so
    F = -i (4B/L^2) X(b) Z(a), X = int x sin(bx) dx over (-L/2, L/2), Z = int (1 - z^2/T^2) e^{a z} dz."""
    h = L / 2
    b = k0 * lam
    a = k0 * lam * lam
    xint = 2 * (np.sin(b * h) / b**2 - h * np.cos(b * h) / b)
    e = np.exp(-a * T)
    zint = (1 - e) / a - (2 - e * (a * a * T * T + 2 * a * T + 2)) / (a**3 * T * T)
    return -1j * (4 * B / L**2) * xint * zint


def brute_force_rw(U, separation=None, L=1.0, B=0.1, T=0.0625, rho=RHO_SEA_WATER, lambda_max=200.0, n=400_001):
    """Michell's integral in theta by a plain composite Simpson rule on the closed-form amplitude."""
    k0 = G / U**2
    th = np.linspace(0.0, math.acos(1.0 / lambda_max), n)
    lam = 1.0 / np.cos(th)
    f = np.abs(wigley_amplitude_exact(k0, lam, L, B, T)) ** 2 * lam**3
    if separation is not None:
        f = f * 4.0 * np.cos(0.5 * k0 * lam * np.sqrt(lam * lam - 1.0) * separation) ** 2
    w = np.ones(n)
    w[1:-1:2] = 4.0
    w[2:-1:2] = 2.0
    return 4.0 * rho * G * G / (math.pi * U * U) * (th[1] - th[0]) / 3.0 * np.sum(w * f)


# ------------------------------------------------------------- the kernel
def test_amplitude_matches_closed_form_at_low_froude():
    """Filon amplitude vs the closed-form Wigley F(lambda), Fn 0.08-1.0, lambda 1-40 (k0 lambda L up to 6000).

    Reference: elementary integrals of eq. (2). Tolerance 1e-9 relative: the Wigley offsets are
    quadratic in x and z, which the Filon scheme integrates exactly at any wavenumber, however
    coarse the table (61 x 11) and however low the Froude number.
    """
    x, z, y = wigley_table()
    lam = np.array([1.0, 1.001, 1.2, 2.0, 5.0, 12.0, 40.0])
    for fn in (0.08, 0.15, 0.3, 1.0):
        k0 = 1.0 / fn**2
        got = michell_amplitude(x, z, y, np.full(lam.shape, k0), lam)
        want = wigley_amplitude_exact(k0, lam)
        assert np.max(np.abs(got - want) / np.abs(want)) < 1e-9, fn


def test_amplitude_converges_for_non_polynomial_offsets():
    """Y = B/2 cos(pi x / L)(1 - (z/T)^2): the Filon error falls as the table is refined (printed table).

    Reference: closed form i (B pi / 2L) Z(a) int sin(pi x/L) sin(b x) dx. Tolerance: the error
    at least halves per doubling of the stations (third-order scheme: factor ~8 expected) and is
    below 1e-4 relative at 121 stations for b L <= 160.
    """
    L, B, T = 1.0, 0.1, 0.0625
    lam = np.array([1.0, 1.5, 3.0])
    k0 = 1 / 0.25**2
    b = k0 * lam
    a = b * lam
    c = math.pi / L
    h = L / 2
    s_int = (np.sin((c - b) * h) / (c - b) - np.sin((c + b) * h) / (c + b))  # int sin(cx) sin(bx), -h..h
    e = np.exp(-a * T)
    zint = (1 - e) / a - (2 - e * (a * a * T * T + 2 * a * T + 2)) / (a**3 * T * T)
    want = 1j * (-B * c / 2) * s_int * zint
    errors = []
    for nx in (31, 61, 121, 241):
        x = np.linspace(-h, h, nx)
        z = np.linspace(-T, 0, 11)
        X, Z = np.meshgrid(x, z, indexing="ij")
        y = B / 2 * np.cos(c * X) * (1 - (Z / T) ** 2)
        got = michell_amplitude(x, z, y, np.full(3, k0), lam)
        errors.append(float(np.max(np.abs(got - want) / np.abs(want))))
    print("\nFilon amplitude error vs stations (cos hull, Fn 0.25):")
    for nx, err in zip((31, 61, 121, 241), errors):
        print(f"  n_x = {nx:4d}  max rel error = {err:.2e}")
    assert all(e2 < 0.5 * e1 for e1, e2 in zip(errors, errors[1:]))
    assert errors[2] < 1e-4


@pytest.mark.parametrize("separation", [None, 0.2, 0.3, 1.0, pytest.param(8.0, marks=pytest.mark.slow)])
def test_kernel_matches_brute_force_quadrature(separation):
    """Wave-angle quadrature vs a 400 001-point Simpson rule in theta (lambda_max 200) on the closed form.

    Reference: brute-force evaluation of eq. (1) (and (3), factor 4 cos^2(k_y S/2)) for the standard
    Wigley, Fn 0.25-1.0. Tolerance 1e-3 relative (measured <= 3.3e-4: the tail beyond lambda_max).
    """
    x, z, y = wigley_table()
    for fn in (0.25, 0.35, 0.5, 0.7, 1.0):
        U = fn * math.sqrt(G)
        got = michell_wave_resistance(x, z, y, np.array([U]), separation=separation)[0]
        want = brute_force_rw(U, separation, n=400_001 if (separation or 0) <= 1 else 2_000_001)
        assert abs(got / want - 1) < 1e-3, (fn, got, want)


def test_stagger_matches_phase_formula():
    """Stagger d: the factor 2[cos^2(k_x d/2 + k_y S/2) + cos^2(k_x d/2 - k_y S/2)] of eq. (3).

    Reference: superposition of the two demihulls' waves (Tuck & Lazauskas 1998); checks the
    factor's limits: 4 cos^2(k_y S / 2) without stagger, 4 cos^2(k_x d / 2) for hulls in line (S = 0).
    Tolerance 1e-12.
    """
    k0 = np.full(5, 7.0)
    lam = np.array([1.0, 1.1, 1.7, 3.0, 9.0])
    ky = k0 * lam * np.sqrt(lam**2 - 1)
    assert np.allclose(interference_factor(k0, lam, 0.4), 4 * np.cos(0.2 * ky) ** 2, atol=1e-12)
    assert np.allclose(interference_factor(k0, lam, 0.0, stagger=0.6), 4 * np.cos(0.3 * k0 * lam) ** 2, atol=1e-12)
    assert np.allclose(interference_factor(k0, lam, None), 1.0)


def test_isolated_is_the_same_hulls_far_apart():
    """``isolated``: (R_w with the factor (3), R_w with its mean 2); a single hull: its R_w twice. Tolerance 1e-12."""
    x, z, y = wigley_table()
    u = np.array([1.0, 1.5, 2.5])
    cat, iso = michell_wave_resistance(x, z, y, u, separation=0.3, isolated=True)
    assert np.allclose(cat, michell_wave_resistance(x, z, y, u, separation=0.3), rtol=1e-12)
    mono = michell_wave_resistance(x, z, y, u)
    assert np.allclose(iso, 2 * mono, rtol=2e-3)  # the catamaran's denser wave-angle nodes
    assert np.array_equal(michell_wave_resistance(x, z, y, u, isolated=True), np.stack([mono, mono]))


# ------------------------------------------------------------- limits: very low Fn, demihulls far apart
def test_far_apart_criterion_is_twice_the_demihull():
    """Beyond k0 S = FAR_APART_K0S the catamaran's R_w is twice the demihull's, exactly (the factor (3) is 2).

    Reference: the full computation just below the criterion (k0 S = 0.9 FAR_APART_K0S), where the cross term
    of (3) must already have cancelled: |R_w / (2 R_w,demihull) - 1| < 2e-5 (measured <= 4e-6 for
    k0 S >= 300). Above it the node count no longer grows with S (S/L 1e8 takes as many nodes as a monohull).
    """
    x, z, y = wigley_table()
    length = float(x[-1] - x[0])
    for fn in (0.2, 0.35, 0.6):
        U = fn * math.sqrt(G * length)
        k0 = G / U**2
        below = 0.9 * FAR_APART_K0S / k0
        cat, iso = michell_wave_resistance(x, z, y, np.array([U]), separation=below, isolated=True)
        assert abs(cat[0] / iso[0] - 1) < 2e-5, fn
        above = 1.1 * FAR_APART_K0S / k0
        cat, iso = michell_wave_resistance(x, z, y, np.array([U]), separation=above, isolated=True)
        assert cat[0] == iso[0]
        mono = michell_wave_resistance(x, z, y, np.array([U]))[0]
        assert abs(cat[0] / (2 * mono) - 1) < 1e-12
        far = wave_angle_nodes(x, z, np.array([U]), separation=1e8 * length)
        assert far[0] == wave_angle_nodes(x, z, np.array([U]))[0]


def test_low_froude_refused_before_allocation():
    """Fn 1e-4 would take 2.5e8 wave-angle nodes (2.55 / Fn^2): refused naming fn, with the lowest Fn (~0.0036).

    Reference: the node count formula of wave_angle_nodes against the quadrature's own nodes at Fn 0.01
    (exact), and MIN_FROUDE = sqrt(8 / pi / MAX_NODES_PER_SPEED) computed at Fn 0.004 (accepted).
    """
    x, z, y = wigley_table()
    length = float(x[-1] - x[0])
    U = 0.01 * math.sqrt(G * length)
    assert abs(wave_angle_nodes(x, z, np.array([U]))[0] * 0.01**2 - 8 / math.pi) < 0.01
    assert 0.0035 < MIN_FROUDE < 0.0037
    hull = load_parent("wigley")
    for s_over_l in (None, 0.3):
        with pytest.raises(HullInputError, match=r"^fn 0.0001: below the lowest Froude number .* about 0.0036") as exc:
            resistance(hull, [0.3, 1e-4], s_over_l=s_over_l)
        assert exc.value.parameter == "fn"
    assert resistance(hull, [0.004]).cw[0] < 1e-7 * resistance(hull, [0.004]).cf[0]
    with pytest.raises(HullInputError, match="wave-angle nodes"):
        michell_wave_resistance(x, z, y, np.array([1e-4 * math.sqrt(G * length)]))


def test_speeds_in_groups_give_the_speeds_alone():
    """Many speeds are evaluated in groups of at most MAX_NODES_PER_SPEED nodes: each R_w is the one of its
    speed alone (tolerance 1e-12 relative), so memory stays bounded whatever the number of speeds."""
    x, z, y = wigley_table()
    length = float(x[-1] - x[0])
    fn = np.array([0.005, 0.3, 0.006, 0.5, 0.008])
    u = fn * math.sqrt(G * length)
    assert wave_angle_nodes(x, z, u, separation=0.3).sum() > MAX_NODES_PER_SPEED  # more than one group
    together = michell_wave_resistance(x, z, y, u, separation=0.3, isolated=True)
    alone = np.stack([michell_wave_resistance(x, z, y, u[i : i + 1], separation=0.3, isolated=True)[:, 0]
                      for i in range(u.size)], axis=1)
    assert np.allclose(together, alone, rtol=1e-12, atol=0)
