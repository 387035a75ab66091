"""Irregular seas (hullblend.seastate): spectra, encounter transformation, statistics, MSI, slamming.

References: the spectra's defining m0 = Hs^2/16 and peak at Tp (ITTC 1978; Pierson & Moskowitz 1964 with
Pien & Lee's 1972 constants; Hasselmann et al. 1973); the analytic Bretschneider moments; Rice's (1944)
crossing formula checked against a seeded simulation of the Gaussian process; the O'Hanlon & McCauley
(1974) formula's defining points (Lloyd 1989 p. 335) and the ISO 2631-3 MSI-10 % curve
(tests/data/seakeeping_msi_*.csv copied from shared/reference with their headers).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

from hullblend.conventions import GRAVITY
from hullblend.errors import HullInputError
from hullblend.seastate import (
    SeaState,
    bretschneider,
    crossing_rate_per_hour,
    encounter_frequency,
    encounter_spectrum,
    iso2631_msi10_acceleration,
    jonswap,
    motion_sickness_incidence,
    parse_sea,
    pierson_moskowitz,
    pierson_moskowitz_peak_period,
    response_moments,
    sea_statistics,
    slamming_rate_per_hour,
    t1_over_tp,
    tp_from_tz,
    tz_over_tp,
    wave_spectrum,
)

DATA = Path(__file__).parent / "data"
W = np.concatenate([np.linspace(1e-3, 6.0, 60001), np.geomspace(6.0, 400.0, 20001)[1:]])


def _m(s: np.ndarray, n: int = 0) -> float:
    return float(np.trapezoid(s * W**n, W))


def _read_params(name: str) -> dict[str, float]:
    out = {}
    for line in (DATA / name).read_text().splitlines():
        if line.startswith("#") or line.startswith("parameter"):
            continue
        key, val = line.split(",")[:2]
        out[key] = float(val)
    return out


# ----------------------------------------------------------------- spectra
@pytest.mark.parametrize("hs,tp", [(1.0, 6.0), (3.5, 9.0), (0.05, 1.2)])
@pytest.mark.parametrize("kind", ["bretschneider", "jonswap", "jonswap-1", "jonswap-7"])
def test_spectrum_m0_and_peak(kind, hs, tp):
    """m0 = Hs^2/16 within 0.5 % (the spectra's definition) and the peak at 2 pi/Tp within the grid step."""
    if kind == "bretschneider":
        s = bretschneider(W, hs, tp)
    else:
        gam = {"jonswap": 3.3, "jonswap-1": 1.0, "jonswap-7": 7.0}[kind]
        s = jonswap(W, hs, tp, gam)
    assert _m(s) == pytest.approx(hs**2 / 16, rel=5e-3)
    wp = W[np.argmax(s)]
    assert wp == pytest.approx(2 * math.pi / tp, abs=2 * (W[1] - W[0]))


def test_jonswap_gamma_one_is_bretschneider():
    """gamma = 1 removes the peak enhancement (Hasselmann et al. 1973): equal to Bretschneider to 1e-3."""
    np.testing.assert_allclose(jonswap(W, 2.0, 8.0, 1.0), bretschneider(W, 2.0, 8.0), rtol=1e-3, atol=1e-12)


@pytest.mark.parametrize("hs", [1.0, 4.0])
def test_pierson_moskowitz_m0_and_peak(hs):
    """Pien & Lee's constants (c1 = 0.0081 g^2, c2 = 33.56/Hs_ft^2): m0 = Hs^2/15.96, i.e. Hs^2/16 within 0.5 %."""
    s = pierson_moskowitz(W, hs)
    assert _m(s) == pytest.approx(hs**2 / 16, rel=5e-3)
    assert W[np.argmax(s)] == pytest.approx(2 * math.pi / pierson_moskowitz_peak_period(hs), abs=2 * (W[1] - W[0]))


def test_period_conversions_match_moments():
    """Tz = 2 pi sqrt(m0/m2), T1 = 2 pi m0/m1 of the Bretschneider spectrum vs the analytic 0.7104, 0.7718 (0.3 %)."""
    tp = 8.0
    s = bretschneider(W, 2.0, tp)
    # the w^-5 tail makes m2 converge slowly: add the analytic tail beyond the grid
    m0, m1, m2 = _m(s), _m(s, 1), _m(s, 2) + float(s[-1] * W[-1] ** 3)
    assert 2 * math.pi * math.sqrt(m0 / m2) / tp == pytest.approx(tz_over_tp("bretschneider"), rel=3e-3)
    assert 2 * math.pi * m0 / m1 / tp == pytest.approx(t1_over_tp("bretschneider"), rel=3e-3)
    assert tz_over_tp() == pytest.approx(0.7104, abs=1e-4)
    assert tp_from_tz(tz_over_tp() * tp) == pytest.approx(tp)
    assert tz_over_tp("jonswap", 3.3) == pytest.approx(0.7775, abs=3e-3)  # DNV-RP-C205: Tz/Tp = 0.7775 at gamma 3.3


def test_bad_sea_input():
    """Errors name the parameter (``hs``, ``spectrum``, ``sea``), never a command-line flag."""
    with pytest.raises(HullInputError, match="^hs .*Hs") as err:
        bretschneider(W, -1.0, 5.0)
    assert err.value.parameter == "hs"
    with pytest.raises(HullInputError, match="unknown spectrum"):
        wave_spectrum(W, 1.0, 5.0, "nope")
    for text in ("1.0", "1,x", "1,5,nope"):
        with pytest.raises(HullInputError, match=f"^sea '{text}'") as err:
            parse_sea(text)
        assert err.value.parameter == "sea" and "--" not in str(err.value)
    s = parse_sea("2,7,jonswap,2.5")
    assert (s.hs, s.tp, s.spectrum, s.gamma) == (2.0, 7.0, "jonswap", 2.5)
    assert parse_sea("2,7").spectrum == "bretschneider"


# --------------------------------------------------------------- encounter
@pytest.mark.parametrize("speed,heading", [(5.0, 180.0), (8.0, 135.0), (3.0, 90.0), (2.0, 0.0), (6.0, 30.0)])
def test_encounter_spectrum_conserves_m0(speed, heading):
    """integral S_e d|w_e| = integral S d w0 = Hs^2/16 (within 0.5 %), summing every branch in following seas.

    The following-sea spectrum is singular (integrably, as 1/sqrt) at w_e = g/(4 U cos beta): it is
    integrated piecewise by adaptive quadrature with the singular point as a break.
    """
    sea = SeaState(2.0, 7.0)
    spec = sea.density
    c = speed * math.cos(math.radians(heading)) / GRAVITY

    def se(x: float) -> float:
        return float(encounter_spectrum(np.array([x]), spec, speed, heading)[0])

    pieces = [0.0, 0.3, 0.6, 1.0, 1.5, 2.5, 4.0, 8.0, 30.0]
    if c > 0:
        pieces = sorted(set(pieces + [1.0 / (4 * c)]))
    total = sum(quad(se, a, b, limit=400)[0] for a, b in zip(pieces[:-1], pieces[1:]))
    total += quad(se, pieces[-1], np.inf, limit=200)[0]
    assert total == pytest.approx(sea.hs**2 / 16, rel=5e-3)


def test_encounter_frequency_following_sea_sign():
    """w_e = w0 - w0^2 U cos(beta)/g: positive in head seas, negative for short following waves."""
    w = np.array([0.5, 1.0, 3.0])
    assert np.all(encounter_frequency(w, 5.0, 180.0) > w)
    we = encounter_frequency(w, 5.0, 0.0)
    assert we[0] > 0 and we[2] < 0
    np.testing.assert_allclose(encounter_frequency(w, 5.0, 90.0), w, rtol=1e-12)


def test_response_moments_over_wave_frequency_equal_encounter_integral():
    """Head seas: m_n over w0 with |H|^2 S equals the integral over w_e of the encounter spectrum (0.3 %)."""
    speed, heading = 6.0, 180.0
    sea = SeaState(1.5, 6.0)
    w0 = np.linspace(0.2, 6.0, 40001)
    we = encounter_frequency(w0, speed, heading)
    h = 1.0 / (1.0 + 0.3j * we)  # any smooth transfer function
    mom = response_moments(w0, we, h, sea.density(w0))
    wg = np.linspace(we[0], we[-1], 40001)
    se = encounter_spectrum(wg, sea.density, speed, heading)
    he2 = 1.0 / (1.0 + 0.09 * wg**2)
    for n in (0, 2, 4):
        assert mom[n] == pytest.approx(float(np.trapezoid(he2 * se * wg**n, wg)), rel=3e-3)


# ------------------------------------------------------------------- MSI
def test_msi_formula_defining_points():
    """O'Hanlon & McCauley via Lloyd (1989 p. 335): at w = 1 rad/s mu = -0.819, so MSI = 50 % at
    log10(a/g) = -0.819 and 84.13 % one standard deviation (0.4) higher; at 2 rad/s mu = -0.819 + 2.32 * 0.0906."""
    p = _read_params("seakeeping_msi_ohanlon_mccauley_coefficients.csv")
    g = p["g"]
    assert float(motion_sickness_incidence(g * 10 ** p["c0"], 1.0, g)) == pytest.approx(50.0, abs=1e-9)
    assert float(motion_sickness_incidence(g * 10 ** (p["c0"] + p["sigma"]), 1.0, g)) == pytest.approx(84.134, abs=1e-3)
    mu2 = p["c0"] + p["c1"] * math.log10(2.0) ** 2
    assert float(motion_sickness_incidence(g * 10**mu2, 2.0, g)) == pytest.approx(50.0, abs=1e-9)
    assert float(motion_sickness_incidence(0.0, 1.0)) == 0.0
    assert np.isfinite(motion_sickness_incidence(1e3, 1e-9))


def test_msi_version_against_iso2631_curve():
    """The MSI-10 % acceleration of the followed version (rad/s, mean |a|) is within a factor 1.6 of ISO 2631-3's
    curve over 0.1-0.5 Hz (two different fits to the same O'Hanlon & McCauley data, so not closer); the other
    version (Hz inside the log) misses it by more than 10x at 0.16 Hz, which is why it is not followed."""
    iso = _read_params("seakeeping_iso2631_msi10_curve_mss.csv")
    f = np.linspace(iso["f_min_Hz"], 0.5, 30)
    # invert MSI(a, w) = 10 %: log10(a/g) = mu + 0.4 * Phi^-1(0.1)
    z10 = -1.2815516
    w = 2 * np.pi * f
    mu = -0.819 + 2.32 * np.log10(w) ** 2
    a10 = GRAVITY * 10 ** (mu + 0.4 * z10)
    np.testing.assert_allclose(motion_sickness_incidence(a10, w), 10.0, atol=1e-6)
    ratio = a10 / iso2631_msi10_acceleration(f, iso["ref_time_h"])
    assert np.all((ratio > 1 / 1.6) & (ratio < 1.6))
    mu_hz = -0.819 + 2.32 * math.log10(0.16) ** 2
    assert GRAVITY * 10 ** (mu_hz + 0.4 * z10) / float(iso2631_msi10_acceleration(0.16)) > 10


# ------------------------------------------------------- crossings, slams
def _simulate(rng: np.random.Generator, duration: float, dt: float, spectrum) -> tuple[np.ndarray, np.ndarray]:
    """A Gaussian process with one-sided spectrum S(w) by random-phase synthesis (periodic over ``duration``)."""
    n = int(round(duration / dt))
    dw = 2 * np.pi / duration
    w = dw * np.arange(n // 2 + 1)
    amp = np.sqrt(2 * spectrum(w) * dw)
    amp[0] = 0.0
    phase = rng.uniform(0, 2 * np.pi, w.size)
    c = amp * np.exp(1j * phase) * n / 2
    x = np.fft.irfft(c, n)
    v = np.fft.irfft(1j * w * c, n)
    return x, v


def test_crossing_and_slam_rates_against_simulation():
    """Rice's up-crossing rate and Ochi's slam rate vs counts in a 200-hour seeded simulation of the process
    (Bretschneider-shaped relative motion, band-limited): within 4 standard deviations of the Poisson count (about 5 %)."""
    rng = np.random.default_rng(20261213)
    hours = 200.0
    sea = SeaState(2.0, 8.0)
    wp = 2 * np.pi / 8.0

    def band_limited(w: np.ndarray) -> np.ndarray:  # cut at 3 wp: a smooth process, resolved by dt = 0.25 s
        return sea.density(w) * (w < 3 * wp)

    x, v = _simulate(rng, hours * 3600, 0.25, band_limited)
    m0, m2 = float(np.var(x)), float(np.var(v))
    for level in (0.5, 1.0):
        up = np.count_nonzero((x[:-1] < level) & (x[1:] >= level))
        expected = hours * float(crossing_rate_per_hour(m0, m2, level))
        assert abs(up - expected) < 4 * math.sqrt(expected)
    draft, wstar = 0.7, 0.6
    cross = np.flatnonzero((x[:-1] < draft) & (x[1:] >= draft))
    f = (draft - x[cross]) / (x[cross + 1] - x[cross])
    v_cross = v[cross] + f * (v[cross + 1] - v[cross])  # velocity interpolated to the crossing instant
    slams = np.count_nonzero(v_cross > wstar)
    expected = hours * float(slamming_rate_per_hour(m0, m2, draft, wstar))
    assert expected > 100
    assert abs(slams - expected) < 4 * math.sqrt(expected)
    assert float(crossing_rate_per_hour(0.0, 0.0, 1.0)) == 0.0


def test_sea_statistics_of_a_contouring_hull():
    """A hull that contours the wave (heave RAO 1, pitch 0) has heave RMS = Hs/4 (times the captured share of m0),
    zero relative motion at the CG and so no slams there; significant = 2 RMS (Pien & Lee eq. 19)."""
    from hullblend.seakeeping import MotionResponse

    length = 100.0
    w = np.linspace(0.2, 3.0, 300)
    one = np.ones_like(w)
    resp = MotionResponse(
        omega=w, omega_e=w, freq_nd=w * math.sqrt(length / GRAVITY), heave_rao=one, pitch_rao=0 * w,
        heave_phase_deg=0 * w, pitch_phase_deg=0 * w, heave_acc_nd=w**2 * length / GRAVITY, pitch_acc_nd=0 * w,
        heave_complex=one + 0j, pitch_complex=0j * w, coefficients={}, flagged=np.zeros(w.size, bool),
        length=length, speed=0.0, fn=0.0, heading_deg=180.0, s_over_l=None, separation=None, interaction="none",
        lcg=50.0, kg=5.0, zg=0.0, kyy=0.25, mass=1.0, inertia=1.0, draft=6.0, x_aft=0.0, x_fwd=100.0,
        settings={"g": GRAVITY},
    )
    sea = SeaState(3.0, 9.0)
    st = sea_statistics(resp, sea, [50.0, 90.0], clearance=2.0)
    assert st.wave_m0_captured > 0.98
    assert st.heave_rms == pytest.approx(3.0 / 4 * math.sqrt(st.wave_m0_captured), rel=1e-3)
    assert st.heave_significant == pytest.approx(2 * st.heave_rms)
    cg, bow = st.positions
    assert cg.rms_relative_motion == pytest.approx(0.0, abs=1e-12) and cg.slams_per_hour == 0.0
    assert bow.rms_relative_motion > 0 and bow.water_contacts_per_hour > 0
    assert 0.0 <= bow.msi_percent <= 100.0
    d = st.to_dict()
    assert d["spectrum"] == "bretschneider" and len(d["positions"]) == 2


# ------------------------------------------------------- where slams are counted
def _fixed_hull_response(length: float, x_fwd: float, lcg: float, draft: float):
    """A hull that does not move (heave and pitch 0): the relative motion is the incident wave."""
    from hullblend.seakeeping import MotionResponse

    w = np.linspace(0.3, 4.0, 200)
    zero = np.zeros_like(w)
    return MotionResponse(
        omega=w, omega_e=w, freq_nd=w * math.sqrt(length / GRAVITY), heave_rao=zero, pitch_rao=zero,
        heave_phase_deg=zero, pitch_phase_deg=zero, heave_acc_nd=zero, pitch_acc_nd=zero,
        heave_complex=zero + 0j, pitch_complex=zero + 0j, coefficients={}, flagged=np.zeros(w.size, bool),
        length=length, speed=0.0, fn=0.0, heading_deg=180.0, s_over_l=None, separation=None, interaction="none",
        lcg=lcg, kg=1.0, zg=1.0, kyy=0.25, mass=1.0, inertia=1.0, draft=draft, x_aft=x_fwd - length,
        x_fwd=x_fwd, settings={"g": GRAVITY},
    )


def test_slams_are_counted_at_the_keel_of_each_station():
    """Chine-transom (deadrise, keel rising 0 -> 0.15 m towards the bow, stem meeting the waterline at the
    forward end): the default stations' slam points are the keel (z of the keel line at x, y = 0), the slam
    level is the keel's depth below the waterline, and the bow, where the stem is at the waterline (zero
    draft), has no slam count (it had 1710 per hour in Hs 1.5 m, Tp 6 s)."""
    from hullblend.parents import load_parent

    hull = load_parent("chine-transom")
    keel = hull.points[:, hull.keel_index, :]
    resp = _fixed_hull_response(18.5, 18.5, 13.0, hull.draft)
    st = sea_statistics(resp, SeaState(1.5, 6.0), hull=hull)
    bow, ochi, cg = st.positions
    assert (bow.x, ochi.x, cg.x) == pytest.approx((18.5, 18.5 - 0.15 * 18.5, 13.0))
    assert bow.keel_z == pytest.approx(hull.waterline_z) and bow.draft == pytest.approx(0.0, abs=1e-9)
    assert bow.slams_per_hour is None
    wstar = st.settings["threshold_velocity"]
    for p in (ochi, cg):
        assert p.keel_y == 0.0
        assert p.keel_z == pytest.approx(np.interp(p.x, keel[:, 0], keel[:, 2]), abs=1e-9)
        assert p.draft == pytest.approx(hull.waterline_z - p.keel_z) and p.draft < hull.draft - 0.03
        expected = slamming_rate_per_hour(p.rms_relative_motion**2, p.rms_relative_velocity**2, p.draft, wstar)
        assert p.slams_per_hour == pytest.approx(float(expected), rel=1e-12) and p.slams_per_hour > 0
    d = st.to_dict()["positions"][1]
    assert {"x", "keel_y", "keel_z", "draft", "slams_per_hour"} <= set(d)
    # a demihull off the origin: the keel point on its own centreplane
    moved = sea_statistics(resp, SeaState(1.5, 6.0), [12.0], hull=hull.translated(dy=0.4)).positions[0]
    assert moved.keel_y == pytest.approx(0.4) and moved.keel_z == pytest.approx(np.interp(12.0, keel[:, 0], keel[:, 2]))


def test_slam_level_without_a_hull_is_the_hull_draft():
    """No hull: no keel points (None), the slam level is the response's draft."""
    resp = _fixed_hull_response(18.5, 18.5, 8.0, 0.658)
    p = sea_statistics(resp, SeaState(1.5, 6.0), [15.0]).positions[0]
    assert p.keel_y is None and p.keel_z is None and p.draft == 0.658 and p.slams_per_hour > 0
