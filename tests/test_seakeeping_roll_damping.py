"""Viscous roll damping (hullblend.seakeeping.roll_damping): Ikeda's components and a fraction of critical.

References: the S175 values of C.-J. Soder's Matlab Ikeda implementation (hull lift per speed, bilge-keel
normal force), stored in tests/data/seakeeping_roll_damping_s175_soder_matlab.csv with their source;
Kawahara, Maekawa & Ikeda's (2009) regression of Ikeda's bilge-keel damping at their base ship; a numerical
quadrature of Ikeda's assumed bilge-keel hull pressure; Kato's friction formula, Ikeda's speed factors and
the non-dimensional form, by hand (Himeno 1981; ITTC 2011 7.5-02-07-04.5).
"""

from __future__ import annotations

import csv
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from hullblend.errors import HullInputError
from hullblend.seakeeping.roll_damping import (
    KAWAHARA_EDDY_RANGES,
    critical_roll_damping,
    ikeda_roll_damping,
    kawahara_eddy_coefficient,
    non_dimensional_roll_damping,
)

DATA = Path(__file__).parent / "data"
RHO, NU, G = 1025.0, 1.15e-6, 9.81

#: S175 container ship, as in the reference file
S175 = dict(length=175.0, beam=25.4, draft=9.5, block_coefficient=0.58, midship_coefficient=0.95,
            rho=RHO, nu=NU, g=G)
#: Kawahara et al.'s (2009) base ship, inside their ranges: L/B 6, B/d 4, C_B 0.65, C_M 0.98, OG/d -0.2
BASE = dict(length=300.0, beam=50.0, draft=12.5, block_coefficient=0.65, midship_coefficient=0.98,
            kg=12.5 * 1.2, rho=RHO, nu=NU, g=G)
OMEGA = np.array([0.2, 0.4, 0.6, 0.8])


def reference_rows() -> list[dict[str, str]]:
    with open(DATA / "seakeeping_roll_damping_s175_soder_matlab.csv") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def damping(speed: float = 0.0, roll_amplitude: float = 0.1, omega: np.ndarray = OMEGA, **kw):
    args = {**BASE, **kw}
    return ikeda_roll_damping(speed=speed, omega=omega, roll_amplitude=roll_amplitude, **args)


# --------------------------------------------------------------- outside numbers
def test_lift_matches_the_s175_reference_at_every_speed():
    """Ikeda's hull lift of the S175 at 1-17 m/s: the reference's values (same closed formula) to 1e-9.

    The tolerance is round-off: the reference evaluates the same formula (kappa 0.1 for C_M 0.95).
    """
    rows = [r for r in reference_rows() if r["component"] == "lift"]
    assert len(rows) == 17
    for r in rows:
        res = ikeda_roll_damping(**S175, kg=float(r["kg"]), speed=float(r["speed"]),
                                 omega=np.array([float(r["omega"])]),
                                 roll_amplitude=math.radians(float(r["roll_amplitude_deg"])))
        assert res.lift[0] == pytest.approx(float(r["value"]), rel=1e-9)


def test_bilge_keel_normal_force_matches_the_s175_reference():
    """Bilge-keel normal-force damping per metre of keel: the reference's value times f (Ikeda's f^2), to 1e-9.

    The reference writes f where Ikeda's B_BKN has f^2 (f = 1.0001 for C_M 0.95): dividing ours by f must
    give its value to round-off; undivided the two agree to 1.1e-4.
    """
    (r,) = [r for r in reference_rows() if r["component"] == "bilge_keel_normal_per_metre"]
    res = ikeda_roll_damping(**S175, kg=float(r["kg"]), speed=0.0, omega=np.array([float(r["omega"])]),
                             roll_amplitude=math.radians(float(r["roll_amplitude_deg"])), bilge_radius=3.0,
                             bilge_keel_length=1.0, bilge_keel_breadth=0.4)
    f = 1.0 + 0.3 * math.exp(-160.0 * (1.0 - 0.95))
    assert res.bilge_keel_normal[0] / f == pytest.approx(float(r["value"]), rel=1e-9)
    assert res.bilge_keel_normal[0] == pytest.approx(float(r["value"]), rel=1.1e-4)


# --------------------------------------------------------------- friction
def test_friction_at_zero_speed_is_katos_formula_by_hand():
    """B_F0 = 0.787 rho S_f r_f^2 sqrt(omega nu) [1 + 0.00814 (r_f^2 phi_a^2 omega / nu)^0.386] (Kato; Himeno 1981)."""
    phi = 0.1
    res = damping(roll_amplitude=phi)
    L, B, d, cb = 300.0, 50.0, 12.5, 0.65
    og = d - 1.2 * d
    s_f = L * (1.7 * d + cb * B)
    r_f = ((0.887 + 0.145 * cb) * (1.7 * d + cb * B) - 2 * og) / math.pi
    for w, bf in zip(OMEGA, res.friction):
        laminar = 0.787 * RHO * s_f * r_f**2 * math.sqrt(w * NU)
        assert bf == pytest.approx(laminar * (1 + 0.00814 * (r_f**2 * phi**2 * w / NU) ** 0.386), rel=1e-12)
        # 0.787 is Kato's laminar 4/(3 pi) rho S_f r_f^3 phi_a omega C_f, C_f = 1.328 (3.22 r_f^2 phi_a^2 / (T nu))^-1/2
        c_f = 1.328 * (3.22 * r_f**2 * phi**2 / (2 * math.pi / w * NU)) ** -0.5
        assert laminar == pytest.approx(4 / (3 * math.pi) * RHO * s_f * r_f**3 * phi * w * c_f, rel=1e-3)


def test_friction_grows_with_speed_as_ikedas_factor():
    """B_F(U) / B_F(0) = 1 + 4.1 U / (omega L) (Ikeda, Himeno & Tanaka 1978)."""
    ratio = damping(speed=7.0).friction / damping(speed=0.0).friction
    np.testing.assert_allclose(ratio, 1 + 4.1 * 7.0 / (OMEGA * 300.0), rtol=1e-12)


# --------------------------------------------------------------- lift
def test_lift_is_zero_at_rest_linear_in_speed_and_independent_of_omega_and_amplitude():
    assert np.all(damping(speed=0.0).lift == 0.0)
    one, two = damping(speed=3.0), damping(speed=6.0, roll_amplitude=0.3)
    np.testing.assert_allclose(two.lift, 2 * one.lift, rtol=1e-12)
    assert one.lift[0] > 0 and np.all(one.lift == one.lift[0])


# --------------------------------------------------------------- eddy
def test_eddy_falls_with_speed_as_ikedas_factor():
    """B_E / B_E0 = (0.04 K)^2 / (1 + (0.04 K)^2), K = omega L / U (Ikeda, Himeno & Tanaka 1978)."""
    k = 0.04 * OMEGA * 300.0 / 10.0
    ratio = damping(speed=10.0).eddy / damping(speed=0.0).eddy
    np.testing.assert_allclose(ratio, k**2 / (1 + k**2), rtol=1e-12)
    assert np.all(np.diff(damping(speed=20.0).eddy / damping(speed=0.0).eddy) > 0)  # less reduction at high omega


def test_eddy_is_proportional_to_amplitude_and_frequency():
    """Equivalent linearisation of a quadratic moment: B_E0 ∝ omega phi_a exactly."""
    a, b = damping(roll_amplitude=0.05), damping(roll_amplitude=0.2)
    np.testing.assert_allclose(b.eddy, 4 * a.eddy, rtol=1e-12)
    np.testing.assert_allclose(a.eddy / OMEGA, a.eddy[0] / OMEGA[0], rtol=1e-12)


def test_eddy_non_dimensional_is_kawaharas_form():
    """B_E0_hat = 4 omega_hat phi_a C_R / (3 pi C_B (B/d)^3) with the displacement rho L B d C_B."""
    phi = 0.15
    res = damping(roll_amplitude=phi)
    mass = RHO * 300.0 * 50.0 * 12.5 * 0.65
    hat = res.non_dimensional(mass, 50.0, G)["eddy"]
    c_r = kawahara_eddy_coefficient(0.65, 0.98, 4.0, -0.2)
    w_hat = OMEGA * math.sqrt(50.0 / (2 * G))
    np.testing.assert_allclose(hat, 4 * w_hat * phi * c_r / (3 * math.pi * 0.65 * 4.0**3), rtol=1e-12)
    assert 0 < c_r and not res.outside_validity and res.validity_notes == ()


def test_eddy_outside_kawaharas_ranges_is_clipped_and_flagged():
    """C_B 0.45 < 0.5: C_R is taken at 0.5 (same eddy damping), the result says so."""
    low, edge = damping(block_coefficient=0.45), damping(block_coefficient=0.5)
    assert low.outside_validity and not edge.outside_validity
    assert any(n.startswith("eddy: block_coefficient 0.45") for n in low.validity_notes)
    np.testing.assert_array_equal(low.eddy, edge.eddy)
    assert set(KAWAHARA_EDDY_RANGES) == {"block_coefficient", "midship_coefficient", "beam/draft", "OG/draft"}


# --------------------------------------------------------------- bilge keel
def test_no_bilge_keel_gives_zero_and_a_keel_adds_damping():
    bare = damping()
    assert np.all(bare.bilge_keel == 0.0) and np.all(bare.bilge_keel_normal == 0.0)
    keel = damping(bilge_keel_length=75.0, bilge_keel_breadth=1.0)
    assert np.all(keel.bilge_keel_normal > 0) and np.all(keel.bilge_keel_pressure > 0)
    np.testing.assert_allclose(keel.bilge_keel, keel.bilge_keel_normal + keel.bilge_keel_pressure, rtol=1e-15)
    np.testing.assert_array_equal(keel.friction, bare.friction)


def _gauss(f, a: float, b: float, n: int = 48) -> float:
    x, w = np.polynomial.legendre.leggauss(n)
    t = 0.5 * (b - a) * x + 0.5 * (b + a)
    return 0.5 * (b - a) * float(np.sum(w * f(t)))


def _pressure_integral_by_quadrature(h0: float, m1: float, m2: float, s0: float, cp_minus: float) -> float:
    """(1/d^2) int C_p l dG of Ikeda's assumed keel pressure, integrated numerically (lengths over d).

    Keels at 45 deg on the bilge circle; rolling starboard up, the starboard keel moves up and out, the port
    keel down and in. C_p+ (1.2 at the keel, rising linearly in girth from 0 at the centreline and at the
    waterline) acts on the port bottom and lower bilge and the starboard side and upper bilge; C_p- over
    the girth s0 behind each keel. Lever of a pressure on the bilge arc at angle t: m4 cos t - m3 sin t.
    """
    m3, m4 = 1 - m1 - m2, h0 - m1
    yb, ys = m4 + m1 * math.pi / 4, 1 - m1 + m1 * math.pi / 4  # girth to the keel
    lower = lambda t: m4 * np.cos(t) - m3 * np.sin(t)  # noqa: E731
    b = (_gauss(lambda y: y / yb * y, 0, m4)
         + _gauss(lambda t: (m4 + m1 * t) / yb * lower(t) * m1, 0, math.pi / 4)
         + _gauss(lambda s: s / ys * (s - m2), 0, 1 - m1)
         + _gauss(lambda t: (1 - m1 + m1 * (math.pi / 2 - t)) / ys * -lower(t) * m1, math.pi / 4, math.pi / 2))
    arc = min(s0, m1 * math.pi / 4)
    flat = s0 - arc
    a = (_gauss(lambda t: lower(t) * m1, math.pi / 4 - arc / m1, math.pi / 4)
         + _gauss(lambda t: -lower(t) * m1, math.pi / 4, math.pi / 4 + arc / m1)
         + _gauss(lambda y: y, m4 - flat, m4) + _gauss(lambda s: s - m2, 1 - m1 - flat, 1 - m1))
    return 1.2 * b - cp_minus * a


@pytest.mark.parametrize("radius, breadth, phi", [(3.0, 1.0, 0.1), (6.0, 0.3, 0.03)])
def test_bilge_keel_hull_pressure_is_the_quadrature_of_ikedas_pressure_distribution(radius, breadth, phi):
    """B_BKH = (4/(3 pi)) rho r_b^2 d^2 omega phi_a f^2 l_BK I, with I integrated numerically, to 1e-3.

    The second case ends the suction region on the bilge arc (S0 < pi R / 4). The tolerance covers
    Ikeda's rounded closed forms of the arc integrals (m5, m6, 0.215 = 1 - pi/4, 0.414 = sqrt 2 - 1):
    they agree to about 1.5e-4.
    """
    res = damping(roll_amplitude=phi, bilge_radius=radius, bilge_keel_length=75.0, bilge_keel_breadth=breadth)
    d, h0, og = 12.5, 2.0, 12.5 - 15.0
    m1, m2 = radius / d, og / d
    inset = 1 - math.sqrt(0.5)
    r_b = d * math.hypot(h0 - inset * m1, 1 - m2 - inset * m1)
    f = 1 + 0.3 * math.exp(-160 * (1 - 0.98))
    s0 = 0.3 * math.pi * f * r_b * phi + 1.95 * breadth
    assert (s0 < math.pi * radius / 4) == (radius == 6.0)
    cp_minus = -22.5 * breadth / (math.pi * f * r_b * phi) - 1.2
    integral = _pressure_integral_by_quadrature(h0, m1, m2, s0 / d, cp_minus)
    expected = 4 / (3 * math.pi) * RHO * r_b**2 * d**2 * OMEGA * phi * f**2 * 75.0 * integral
    np.testing.assert_allclose(res.bilge_keel_pressure, expected, rtol=1e-3)
    assert res.bilge_radius == radius


def _kawahara_bilge_keel_hat(cb, cm, og_d, b_d, bbk_b, lbk_l, phi_deg, omega_hat):
    """Kawahara, Maekawa & Ikeda's (2009) regression of Ikeda's bilge-keel damping, B_BK_hat (phi in degrees)."""
    f1 = (-0.3651 * cb + 0.3907) * (b_d - 2.83) ** 2 - 2.21 * cb + 2.632
    f2 = 0.00255 * phi_deg**2 + 0.122 * phi_deg + 0.4794
    f3 = (-0.8913 * bbk_b**2 - 0.0733 * bbk_b) * lbk_l**2 + (5.2857 * bbk_b**2 - 0.01185 * bbk_b + 0.00189) * lbk_l
    b1 = (5.0 * bbk_b + 0.3 * b_d - 0.2 * lbk_l + 0.00125 * phi_deg**2 - 0.0425 * phi_deg - 1.86) * og_d
    b2 = -15.0 * bbk_b + 1.2 * cb - 0.1 * b_d - 0.0657 * og_d**2 + 0.0586 * og_d + 1.6164
    return f1 * f2 * f3 * np.exp(b1 + b2 * cm ** (2.5 * og_d + 15.75)) * omega_hat


def test_bilge_keel_agrees_with_kawaharas_regression_at_their_base_ship():
    """Their base ship (b_BK/B 0.025, l_BK/L 0.2, phi_a 10 deg): ours (midship section, R from C_M) within 10 %.

    Kawahara et al. fitted Ikeda's sectional program; we apply the midship section over the keel length
    with the bilge radius of a round-bilge rectangle of the same C_M. Measured: +6.6 %.
    """
    phi = 10.0
    res = damping(roll_amplitude=math.radians(phi), bilge_keel_length=60.0, bilge_keel_breadth=1.25)
    hat = res.non_dimensional(RHO * 300.0 * 50.0 * 12.5 * 0.65, 50.0, G)["bilge_keel"]
    ref = _kawahara_bilge_keel_hat(0.65, 0.98, -0.2, 4.0, 0.025, 0.2, phi, OMEGA * math.sqrt(50.0 / (2 * G)))
    np.testing.assert_allclose(hat, ref, rtol=0.10)


def test_bilge_keel_normal_force_is_affine_in_amplitude_and_linear_in_length():
    """B_BKN = (8/(3 pi)) rho r_b^3 omega b f^2 l [22.5 b / (pi r_b f) + 2.4 phi_a]: affine in phi_a, ∝ l_BK."""
    b = [damping(roll_amplitude=p, bilge_keel_length=75.0, bilge_keel_breadth=1.0).bilge_keel_normal
         for p in (0.05, 0.1, 0.2)]
    np.testing.assert_allclose(b[2] - b[1], 2 * (b[1] - b[0]), rtol=1e-10)
    half = damping(bilge_keel_length=37.5, bilge_keel_breadth=1.0)
    full = damping(bilge_keel_length=75.0, bilge_keel_breadth=1.0)
    np.testing.assert_allclose(full.bilge_keel, 2 * half.bilge_keel, rtol=1e-12)


# --------------------------------------------------------------- result, non-dimensional form, critical
def test_result_is_frozen_read_only_and_totals_the_components():
    res = damping(speed=5.0, bilge_keel_length=75.0, bilge_keel_breadth=1.0)
    np.testing.assert_allclose(res.total, res.friction + res.eddy + res.lift + res.bilge_keel, rtol=1e-15)
    assert res.total.shape == OMEGA.shape and res.roll_amplitude == 0.1 and res.speed == 5.0
    with pytest.raises(ValueError):
        res.total[0] = 0.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.speed = 1.0  # type: ignore[misc]


def test_non_dimensional_form_by_hand():
    assert non_dimensional_roll_damping(2.0e6, 1.0e6, 10.0, 9.81) == pytest.approx(
        2.0e6 / (1.0e6 * 100.0) * math.sqrt(10.0 / (2 * 9.81)), rel=1e-15)


def test_critical_roll_damping_broadcasts():
    b = critical_roll_damping(np.array([[0.05], [0.1]]), np.array([4.0, 9.0, 16.0]), 1.0)
    np.testing.assert_allclose(b, [[0.2, 0.3, 0.4], [0.4, 0.6, 0.8]], rtol=1e-15)
    assert critical_roll_damping(0.0, 1.0, 1.0) == 0.0


@pytest.mark.parametrize("name, value", [("fraction", -0.1), ("inertia_plus_added", 0.0),
                                         ("restoring", -5.0), ("restoring", float("nan"))])
def test_critical_roll_damping_rejects_bad_input(name, value):
    args = {"fraction": 0.1, "inertia_plus_added": 1.0, "restoring": 1.0, name: value}
    with pytest.raises(HullInputError) as err:
        critical_roll_damping(**args)
    assert err.value.parameter == name and str(err.value).startswith(name)


@pytest.mark.parametrize("name, value", [
    ("length", -1.0), ("beam", float("nan")), ("draft", 0.0), ("block_coefficient", 0.0),
    ("block_coefficient", 1.2), ("midship_coefficient", 0.0), ("midship_coefficient", 1.01),
    ("kg", float("nan")), ("speed", -1.0), ("roll_amplitude", 0.0), ("roll_amplitude", 0.81),
    ("omega", np.array([0.5, -0.1])), ("omega", np.array([0.5, np.nan])), ("rho", 0.0),
    ("bilge_radius", -0.1), ("bilge_keel_length", 400.0),
])
def test_bad_input_names_the_parameter(name, value):
    args = {**BASE, "speed": 2.0, "omega": OMEGA, "roll_amplitude": 0.1, name: value}
    with pytest.raises(HullInputError) as err:
        ikeda_roll_damping(**args)
    assert err.value.parameter == name and str(err.value).startswith(name)


def test_half_given_bilge_keel_names_the_missing_dimension():
    with pytest.raises(HullInputError) as err:
        damping(bilge_keel_length=50.0)
    assert err.value.parameter == "bilge_keel_breadth"
