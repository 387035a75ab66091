"""Short-term statistics of a motion response in an irregular sea: RMS values, MSI, water contacts, slams.

Everything below :func:`sea_statistics` works on plain arrays of circular
frequency (rad/s), independent of how the transfer functions were computed;
:func:`sea_statistics` is the glue to a :class:`hullblend.seakeeping.MotionResponse`.

Statistics (St. Denis & Pierson 1953; Pien & Lee 1972 eqs. 9-12, 18-19)
----------------------------------------------------------------------
Response moments are integrated over the wave frequency,
``m_n = integral |H(w0)|^2 |omega_e(w0)|^n S(w0) dw0`` (safe in following seas).
RMS = sqrt(m0); mean amplitude = 1.253 sqrt(m0); significant (one-third
highest) amplitude = 2.0 sqrt(m0), for displacement (m0), velocity (m2) and
acceleration (m4) alike.

Motion sickness (O'Hanlon & McCauley 1974, as given by Lloyd 1989, p. 335)
--------------------------------------------------------------------------
``MSI = 100 Phi((log10(a/g) - mu) / 0.4)``, ``mu = -0.819 + 2.32 (log10 w)^2``.
Of the two implementations recorded in
``msi_ohanlon_mccauley_coefficients.csv`` we follow **version A**: ``w`` the
encounter frequency in **rad/s** and ``a`` the **mean absolute** vertical
acceleration. Reason: with w in rad/s the most provocative frequency
(mu minimal, log10 w = 0) is 1 rad/s = 0.16 Hz, where O'Hanlon & McCauley's
subjects were most susceptible and where ISO 2631-3's MSI-10 % curve is
lowest (0.1 - 0.315 Hz); version B (Hz) would put it at 1 Hz and, at 0.16 Hz,
require ~13 m/s^2 for 10 % MSI, against ISO's 0.5 m/s^2. For an irregular
(Gaussian) acceleration the mean absolute value is sqrt(2/pi) sigma_a =
0.798 sqrt(m4) and the frequency the mean of the acceleration spectrum's
zero crossings of the vertical velocity, sqrt(m4/m2) (our choice of the
characteristic frequency of an irregular acceleration).

Water contact and slamming (Pien & Lee 1972 eqs. 20-24; Ochi 1964)
-------------------------------------------------------------------
For a zero-mean Gaussian relative motion r(t) with variances m0 (motion) and
m2 (velocity), the expected number per hour of up-crossings of a level c
(Rice 1944) is ``N = 3600 / (2 pi) sqrt(m2/m0) exp(-c^2 / (2 m0))``: water
contacts of a cross-deck at clearance c. A slam needs in addition a relative
velocity above the threshold W* at the crossing of the draft T (Ochi 1964):
``N = 3600 / (2 pi) sqrt(m2/m0) exp(-T^2/(2 m0) - W*^2/(2 m2))``, with Ochi's
threshold ``W* = 0.093 sqrt(g L)`` (for a 520 ft ship 12 ft/s, scaled by
Froude) as the default.

Where a slam is counted: the keel point of each station, i.e. the lowest point
of the hull's cut at x on the centreplane of the (demi)hull (the keel line's y),
and T its depth below the waterline (Ochi 1964: bottom emergence at the keel).
A station whose keel is not below the waterline (the stem at the forward end of
the waterline) has no slam count (None). By default the stations are the bow
(the waterline's forward end), Ochi's slamming station 0.15 L aft of it and the
centre of gravity; their keel points are reported (hull frame: the demihull's own
for a catamaran).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy.special import erf

from ..conventions import GRAVITY, TOL
from ..geometry import Hull, cut_contours
from .spectra import SeaState, spectral_moments

if TYPE_CHECKING:  # pragma: no cover
    from ..seakeeping import MotionResponse

__all__ = [
    "response_moments",
    "motion_sickness_incidence",
    "msi_from_moments",
    "iso2631_msi10_acceleration",
    "crossing_rate_per_hour",
    "slamming_rate_per_hour",
    "ochi_threshold_velocity",
    "keel_point",
    "PositionStatistics",
    "SeaStatistics",
    "sea_statistics",
]

log = logging.getLogger("hullblend.seastate")

#: Significant (one-third highest) amplitude over sqrt(m0) (Pien & Lee 1972, eq. 19).
SIGNIFICANT_AMPLITUDE_FACTOR = 2.0


def response_moments(
    omega0: np.ndarray, omega_e: np.ndarray, transfer: np.ndarray, s_wave: np.ndarray, orders: Sequence[int] = (0, 2, 4)
) -> dict[int, float]:
    """Response moments integrated over the WAVE frequency (safe in following seas).

    ``m_n = integral |H(w0)|^2 |w_e(w0)|^n S(w0) d w0`` (St. Denis & Pierson 1953).

    Parameters
    ----------
    omega0 : array_like, shape (n,)
        Wave frequencies (increasing), rad/s.
    omega_e : array_like, shape (n,)
        Encounter frequencies at omega0, rad/s.
    transfer : array_like, shape (n,) or (n, m)
        Complex (or magnitude) transfer function per unit wave amplitude.
    s_wave : array_like, shape (n,)
        Wave spectrum S(omega0), m^2 s/rad.

    Returns
    -------
    dict
        ``{n: m_n}`` (arrays of shape (m,) if ``transfer`` is 2-D).
    """
    w = np.asarray(omega0, float)
    h2 = np.abs(np.asarray(transfer)) ** 2
    we = np.abs(np.asarray(omega_e, float))
    s = np.asarray(s_wave, float)
    if h2.ndim == 2:
        we, s = we[:, None], s[:, None]
    return {n: np.trapezoid(h2 * we**n * s, w, axis=0) for n in orders}


def motion_sickness_incidence(
    mean_abs_acceleration: np.ndarray | float, frequency_rad_s: np.ndarray | float, g: float = GRAVITY
) -> np.ndarray:
    """Motion-sickness incidence after O'Hanlon & McCauley (1974), percent of people in 2 h.

    ``MSI = 100 Phi((log10(a/g) - mu)/0.4)``, ``mu = -0.819 + 2.32 (log10 w)^2``
    (Lloyd 1989 p. 335; version A of the reference CSV: w in rad/s, a the
    mean absolute vertical acceleration).

    Parameters
    ----------
    mean_abs_acceleration : float or array
        Mean absolute vertical acceleration, m/s^2 (sinusoid: 2/pi times the amplitude;
        Gaussian: 0.798 times the RMS).
    frequency_rad_s : float or array
        Frequency, rad/s (> 0).
    g : float
        Gravity normalising the acceleration, m/s^2.

    Returns
    -------
    ndarray
        MSI in percent, finite in [0, 100] (0 for zero acceleration).
    """
    a = np.asarray(mean_abs_acceleration, dtype=float)
    w = np.asarray(frequency_rad_s, dtype=float)
    mu = -0.819 + 2.32 * np.log10(np.where(w > 0, w, np.nan)) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        z = (np.log10(a / g) - mu) / 0.4
    msi = 100.0 * 0.5 * (1.0 + erf(z / math.sqrt(2.0)))
    return np.nan_to_num(msi, nan=0.0, posinf=100.0, neginf=0.0)


def iso2631_msi10_acceleration(frequency_hz: np.ndarray | float, exposure_h: float = 2.0) -> np.ndarray:
    """ISO 2631-3 (1997) vertical acceleration giving MSI 10 % after ``exposure_h`` hours, m/s^2.

    ``a = 0.5 sqrt(2/t)`` for 0.1 <= f < 0.315 Hz, ``0.5 sqrt(2/t) 6.8837 f^1.67`` above
    (constants as in ``iso2631_msi10_curve_mss.csv``).
    """
    f = np.asarray(frequency_hz, dtype=float)
    base = 0.5 * math.sqrt(2.0 / exposure_h)
    return np.where(f < 0.315, base, base * 6.8837 * f**1.67)


def ochi_threshold_velocity(length: float, g: float = GRAVITY) -> float:
    """Ochi's (1964) slamming threshold relative velocity, ``0.093 sqrt(g L)`` m/s."""
    return 0.093 * math.sqrt(g * length)


def msi_from_moments(moments: dict[int, float], g: float = GRAVITY) -> tuple[float, float]:
    """MSI (%, 2 h) of a Gaussian vertical motion from its response moments, and the frequency it takes.

    The mean absolute acceleration of a Gaussian process is sqrt(2/pi) times the RMS, sqrt(m4), and the
    frequency sqrt(m4/m2) rad/s (:func:`motion_sickness_incidence`; Lloyd 1989).

    Parameters
    ----------
    moments : dict
        The displacement's moments ``{2: m2, 4: m4}`` in the encounter frequency (:func:`response_moments`).
    g : float
        Gravity, m/s^2.

    Returns
    -------
    msi_percent, frequency_rad_s : float
        Both 0 when the motion has no velocity (m2 = 0).
    """
    a_mean = math.sqrt(2.0 / math.pi) * math.sqrt(moments[4])
    f_msi = math.sqrt(moments[4] / moments[2]) if moments[2] > 0 else 0.0
    return (float(motion_sickness_incidence(a_mean, f_msi, g)) if f_msi > 0 else 0.0), f_msi


def crossing_rate_per_hour(m0: np.ndarray | float, m2: np.ndarray | float, level: np.ndarray | float) -> np.ndarray:
    """Expected up-crossings per hour of ``level`` by a Gaussian process (Rice 1944).

    ``N = 3600/(2 pi) sqrt(m2/m0) exp(-level^2/(2 m0))``: the probable number of
    water contacts per hour of a structure at clearance ``level`` above the water
    (Pien & Lee 1972, eq. 23). Zero when m0 = 0.
    """
    m0a, m2a, c = (np.asarray(v, dtype=float) for v in (m0, m2, level))
    with np.errstate(divide="ignore", invalid="ignore"):
        rate = 3600.0 / (2.0 * math.pi) * np.sqrt(m2a / m0a) * np.exp(-(c**2) / (2.0 * m0a))
    return np.nan_to_num(np.where(m0a > 0, rate, 0.0), nan=0.0, posinf=0.0)


def slamming_rate_per_hour(
    m0: np.ndarray | float, m2: np.ndarray | float, draft: np.ndarray | float, threshold_velocity: float
) -> np.ndarray:
    """Probable slams per hour (Ochi 1964; Pien & Lee 1972 eq. 24).

    ``N = 3600/(2 pi) sqrt(m2/m0) exp(-T^2/(2 m0) - W*^2/(2 m2))``: relative motion
    exceeding the local draft ``T`` with relative velocity above ``W*``.
    """
    m0a, m2a, t = (np.asarray(v, dtype=float) for v in (m0, m2, draft))
    with np.errstate(divide="ignore", invalid="ignore"):
        rate = (
            3600.0 / (2.0 * math.pi) * np.sqrt(m2a / m0a)
            * np.exp(-(t**2) / (2.0 * m0a) - threshold_velocity**2 / (2.0 * m2a))
        )
    return np.nan_to_num(np.where((m0a > 0) & (m2a > 0), rate, 0.0), nan=0.0, posinf=0.0)

@dataclass(frozen=True)
class PositionStatistics:
    """Short-term statistics at one station x (hull frame), per sea state.

    Displacement, velocity and acceleration of the absolute vertical motion
    (RMS, significant amplitude), the relative motion to the incident wave
    (RMS of motion and velocity), MSI (%), and the probable numbers per hour of
    cross-deck water contacts (at ``clearance``) and slams (at the local draft).

    ``x``, ``keel_y``, ``keel_z`` (m, hull frame) are the point where a slam is counted: the keel at the
    station (None when no hull was given); ``draft`` is its depth below the waterline, m.
    ``slams_per_hour`` is None where the keel is not below the waterline.
    """

    x: float
    keel_y: float | None
    keel_z: float | None
    rms_displacement: float
    rms_velocity: float
    rms_acceleration: float
    significant_displacement: float
    significant_acceleration: float
    rms_relative_motion: float
    rms_relative_velocity: float
    msi_percent: float
    msi_frequency: float
    draft: float
    clearance: float | None
    water_contacts_per_hour: float | None
    slams_per_hour: float | None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary."""
        return dict(self.__dict__)


@dataclass(frozen=True)
class SeaStatistics:
    """Statistics of heave, pitch and vertical motions at positions in one sea state."""

    sea: SeaState
    heave_rms: float
    heave_significant: float
    pitch_rms_deg: float
    pitch_significant_deg: float
    heave_acc_rms: float
    pitch_acc_rms_deg: float
    wave_m0_captured: float
    positions: tuple[PositionStatistics, ...]
    settings: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "settings", MappingProxyType(dict(self.settings)))

    def to_dict(self) -> dict[str, Any]:
        """The ``sea`` object of ``hullblend seakeeping --sea --json``."""
        d = {k: v for k, v in self.__dict__.items() if k not in ("sea", "positions", "settings")}
        d.update(self.sea.to_dict())
        d["positions"] = [p.to_dict() for p in self.positions]
        d["settings"] = dict(self.settings)
        return d


@dataclass(frozen=True, eq=False)
class SeaIntegral:
    """A response's squared transfer functions integrated against a sea over the wave frequency.

    The response's grid (``w_grid``, sorted by ``order``) is interpolated linearly onto the
    integration points ``omega0`` (the same range), with the encounter frequencies ``omega_e``
    and the wave spectrum ``s`` there; ``captured`` is the fraction of the sea's m0 in the range.
    """

    w_grid: np.ndarray
    order: np.ndarray
    omega0: np.ndarray
    omega_e: np.ndarray
    s: np.ndarray
    captured: float

    def moments(self, h_abs2_grid: np.ndarray) -> dict[int, float]:
        """m0, m2, m4 of |H|^2 given on the response's grid (:func:`response_moments`)."""
        h2 = np.interp(self.omega0, self.w_grid, np.asarray(h_abs2_grid)[self.order])
        return response_moments(self.omega0, self.omega_e, np.sqrt(np.maximum(h2, 0.0)), self.s)


def sea_integral(response: MotionResponse, sea: SeaState, n_interp: int, g: float) -> SeaIntegral:
    """The integration over the response's frequency range, with a warning when it misses the sea's energy."""
    w_grid = np.asarray(response.omega)
    order = np.argsort(w_grid)
    w_grid = w_grid[order]
    w = np.linspace(w_grid[0], w_grid[-1], n_interp)
    s = sea.density(w, g)
    captured = spectral_moments(w, s, (0,))[0] / (sea.hs**2 / 16.0)
    if captured < TOL.seakeeping.captured_energy:
        log.warning("the frequency grid captures only %.0f %% of the sea's energy: widen the frequency range "
                    "(freq_nd)", 100 * captured)
    we = np.interp(w, w_grid, np.asarray(response.omega_e)[order])
    return SeaIntegral(w_grid=w_grid, order=order, omega0=w, omega_e=we, s=s, captured=captured)


def keel_point(hull: Hull, x: float) -> tuple[float, float] | None:
    """The keel at station x: (y, z), m, hull frame, or None where the plane misses the hull.

    The lowest point where the hull's cut at x (up to the sheer) meets the (demi)hull's centreplane,
    the plane of its keel line (``y`` of the keel line at x: 0 for a symmetric hull). At a stem or a
    transom the cut's centreplane points are the profile's; a cut that does not reach the centreplane
    gives its lowest point.
    """
    y, z, _ = cut_contours(hull, np.array([float(x)]))[0]
    if y.size == 0:
        return None
    keel = hull.points[:, hull.keel_index, :]
    yc = float(np.interp(x, keel[:, 0], keel[:, 1]))
    d = y - yc
    on = np.abs(d) <= TOL.geometry.coincident * max(float(np.ptp(hull.x)), 1.0)
    cross = np.flatnonzero(d[:-1] * d[1:] < 0)  # the contour passes the centreplane between points i, i+1
    f = d[cross] / (d[cross] - d[cross + 1])
    zc = np.concatenate([z[on], z[cross] + f * (z[cross + 1] - z[cross])])
    if zc.size == 0:
        return yc, float(z.min())
    return yc, float(zc.min())


@dataclass(frozen=True)
class _Station:
    """Where the statistics are taken: x, the keel point (y, z or None) and the slam level (local draft), m."""

    x: float
    keel_y: float | None
    keel_z: float | None
    draft: float


def _stations(
    response: MotionResponse, positions: Sequence[float] | None, drafts: Sequence[float] | None, hull: Hull | None
) -> list[_Station]:
    """Each station's keel point and local draft: by default the bow, Ochi's station 0.15 L aft of it and the CG."""
    if positions is None:
        positions = [response.x_fwd, response.x_fwd - 0.15 * response.length, response.lcg]
    out = []
    for i, x in enumerate(positions):
        kp = keel_point(hull, float(x)) if hull is not None else None
        if drafts is not None:
            draft = float(drafts[i])
        elif hull is not None:
            draft = max(hull.waterline_z - kp[1], 0.0) if kp is not None else 0.0
        else:
            draft = float(response.draft)
        out.append(_Station(float(x), None if kp is None else kp[0], None if kp is None else kp[1], draft))
    return out


def _position_statistics(
    response: MotionResponse, integral: SeaIntegral, station: _Station, clearance: float | None,
    threshold_velocity: float, g: float,
) -> PositionStatistics:
    """Absolute and relative vertical motion at a station, its MSI, water contacts and slams (module docstring)."""
    x, draft = station.x, station.draft
    disp, _, _ = response.vertical_motion(x)
    ma = integral.moments(np.abs(disp) ** 2)
    mr = integral.moments(np.abs(response.relative_motion(x)) ** 2)
    msi, f_msi = msi_from_moments(ma, g)
    submerged = draft > TOL.geometry.coincident * max(response.length, 1.0)
    return PositionStatistics(
        x=x,
        keel_y=station.keel_y,
        keel_z=station.keel_z,
        rms_displacement=math.sqrt(ma[0]),
        rms_velocity=math.sqrt(ma[2]),
        rms_acceleration=math.sqrt(ma[4]),
        significant_displacement=SIGNIFICANT_AMPLITUDE_FACTOR * math.sqrt(ma[0]),
        significant_acceleration=SIGNIFICANT_AMPLITUDE_FACTOR * math.sqrt(ma[4]),
        rms_relative_motion=math.sqrt(mr[0]),
        rms_relative_velocity=math.sqrt(mr[2]),
        msi_percent=msi,
        msi_frequency=f_msi,
        draft=draft,
        clearance=clearance,
        water_contacts_per_hour=None if clearance is None else float(crossing_rate_per_hour(mr[0], mr[2], clearance)),
        slams_per_hour=float(slamming_rate_per_hour(mr[0], mr[2], draft, threshold_velocity)) if submerged else None,
    )


def sea_statistics(
    response: MotionResponse,
    sea: SeaState,
    positions: Sequence[float] | None = None,
    *,
    clearance: float | None = None,
    drafts: Sequence[float] | None = None,
    hull: Hull | None = None,
    threshold_velocity: float | None = None,
    n_interp: int = 600,
    g: float | None = None,
) -> SeaStatistics:
    """Short-term statistics of a motion response in an irregular sea.

    The squared transfer functions are interpolated linearly from the
    response's frequency grid onto ``n_interp`` wave frequencies over the same
    range and integrated against S(omega0) over omega0 (safe in following
    seas). Wave energy outside the response's grid is lost: the captured
    fraction of the wave m0 is returned as ``wave_m0_captured`` (a warning is
    logged below ``TOL.seakeeping.captured_energy``).

    Parameters
    ----------
    response : MotionResponse
        Heave and pitch transfer functions.
    sea : SeaState
        The irregular sea.
    positions : sequence of float, optional
        Stations x (hull frame, m) for local motions; default: the bow (x_fwd), Ochi's (1964) slamming
        station 0.15 L aft of it, and the CG. Slams are counted at the keel point of each station
        (:func:`keel_point`).
    clearance : float, optional
        Cross-deck clearance above the calm water, m, for water contacts.
    drafts : sequence of float, optional
        Local draft at each position, m, for slamming (default: the depth of the keel point below the
        waterline if ``hull`` is given, else the hull draft).
    hull : Hull, optional
        The hull (the demihull of a catamaran) the response belongs to, for the keel points and local drafts.
    threshold_velocity : float, optional
        Slamming threshold velocity W*, m/s (default Ochi's 0.093 sqrt(g L)).
    n_interp : int
        Integration points.
    g : float, optional
        Gravity, m/s^2 (default the response's).

    Returns
    -------
    SeaStatistics
    """
    gg = float(response.settings.get("g", GRAVITY)) if g is None else g
    integral = sea_integral(response, sea, n_interp, gg)
    mh = integral.moments(np.abs(response.heave_complex) ** 2)
    mp = integral.moments(np.abs(response.pitch_complex) ** 2)
    stations = _stations(response, positions, drafts, hull)
    wstar = ochi_threshold_velocity(response.length, gg) if threshold_velocity is None else float(threshold_velocity)
    return SeaStatistics(
        sea=sea,
        heave_rms=math.sqrt(mh[0]),
        heave_significant=SIGNIFICANT_AMPLITUDE_FACTOR * math.sqrt(mh[0]),
        pitch_rms_deg=math.degrees(math.sqrt(mp[0])),
        pitch_significant_deg=math.degrees(SIGNIFICANT_AMPLITUDE_FACTOR * math.sqrt(mp[0])),
        heave_acc_rms=math.sqrt(mh[4]),
        pitch_acc_rms_deg=math.degrees(math.sqrt(mp[4])),
        wave_m0_captured=integral.captured,
        positions=tuple(_position_statistics(response, integral, st, clearance, wstar, gg) for st in stations),
        settings={"threshold_velocity": wstar, "n_interp": n_interp, "msi_version": "A (rad/s, mean |a|)"},
    )
