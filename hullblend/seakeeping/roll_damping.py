"""Roll damping beyond potential flow: Ikeda's viscous components of a monohull, and a fraction of critical.

Potential-flow (wave) roll damping of a monohull is far too small near roll
resonance; the viscous parts are estimated by Ikeda's component method
(Ikeda, Himeno & Tanaka 1978, "A prediction method for ship roll damping",
Report 00405, Dept. of Naval Architecture, Univ. of Osaka Prefecture; restated
by Himeno 1981, "Prediction of ship roll damping - state of the art", Univ.
of Michigan report 239, and by the ITTC Recommended Procedure 7.5-02-07-04.5,
"Numerical estimation of roll damping", 2011, section 2.2). This module gives
the components *other than* the wave damping, which the strip theory provides:

friction     Kato's formula (Kato 1958, J. SNAJ 102, with his turbulent-flow factor as in Himeno 1981
             and ITTC 2011 section 2.2.3) and Ikeda's forward-speed factor (1 + 4.1 U / (omega L))
eddy         the zero-speed eddy-making coefficient C_R of Ikeda (1978) in the regression of
             Kawahara, Maekawa & Ikeda (2009, "A simple prediction formula of roll damping of
             conventional cargo ships on the basis of Ikeda's method and its limitation",
             STAB 2009; also J. Shipping and Ocean Engineering 2, 2012), times Ikeda, Himeno &
             Tanaka's speed reduction (0.04 K)^2 / (1 + (0.04 K)^2), K = omega L / U
             (ITTC 2011 section 2.2.4)
lift         Ikeda's hull-lift damping (ITTC 2011 section 2.2.2), linear in U
bilge keel   Ikeda's normal force on the keels and the pressure they cause on the hull
             (Ikeda, Komatsu, Himeno & Tanaka 1976; Himeno 1981; ITTC 2011 section 2.2.5.1),
             for the midship section over the keel length; zero without a keel

Every component is an *equivalent linear* coefficient B44 (N m s/rad, about the
centre of gravity, at the roll amplitude phi_a): a quadratic moment
``B2 |phi'| phi'`` dissipates per cycle what ``(8 / (3 pi)) omega phi_a B2 phi'`` does
(ITTC 2011 section 3.2), and that factor is already inside Ikeda's formulas
(the 4/(3 pi) and 8/(3 pi) below). The eddy part is exactly proportional to
phi_a; the bilge-keel normal force is affine in phi_a (its drag coefficient
22.5 / KC + 2.4 falls as the Keulegan-Carpenter number KC grows) and the hull
pressure nearly so; friction depends on phi_a only through Kato's turbulent
factor, lift not at all.

Signs: OG is the distance from the still waterline O down to the roll axis G
(Ikeda's convention, positive downward): ``OG = draft - kg``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..conventions import GRAVITY, NU_SEA_WATER, RHO_SEA_WATER
from ..errors import HullInputError, check_number
from ..geometry import read_only

__all__ = [
    "KAWAHARA_EDDY_RANGES",
    "bilge_radius_from_midship",
    "kawahara_eddy_coefficient",
    "RollDamping",
    "critical_roll_damping",
    "ikeda_roll_damping",
    "non_dimensional_roll_damping",
]

#: Ranges of the Kawahara, Maekawa & Ikeda (2009) regression (their stated limits of application):
#: outside them the eddy coefficient C_R is evaluated at the nearest limit and the result is flagged.
#: (Their omega_hat <= 1 limit concerns the wave part; the eddy part is exactly linear in omega.)
KAWAHARA_EDDY_RANGES: dict[str, tuple[float, float]] = {
    "block_coefficient": (0.5, 0.85),
    "midship_coefficient": (0.9, 0.99),
    "beam/draft": (2.5, 4.5),
    "OG/draft": (-1.5, 0.2),
}

#: the highest midship coefficient of Ikeda's table of the lift factor kappa (ITTC 2011 section 2.2.2)
_KAPPA_TABLE_TOP = 0.99


@dataclass(frozen=True)
class RollDamping:
    """Viscous roll damping of a monohull, equivalent linear coefficients about G, N m s/rad.

    Attributes
    ----------
    omega : ndarray, shape (n_freq,)
        The (encounter) frequencies, rad/s.
    friction, eddy, lift, bilge_keel, total : ndarray, shape (n_freq,)
        The components and their sum (``bilge_keel = bilge_keel_normal + bilge_keel_pressure``);
        wave (potential) damping is *not* included.
    bilge_keel_normal, bilge_keel_pressure : ndarray, shape (n_freq,)
        The two parts of the bilge-keel damping: normal force on the keels, pressure on the hull.
    roll_amplitude : float
        The roll amplitude phi_a at which the quadratic parts were linearised, rad.
    bilge_radius : float
        The midship bilge radius the bilge-keel parts used (given, or from C_M), m.
    speed : float
        Forward speed U, m/s.
    outside_validity : bool
        True when an input lies outside the ranges of the method (see ``validity_notes``).
    validity_notes : tuple of str
        One line per range exceeded (what was clipped or extrapolated).
    """

    omega: np.ndarray
    friction: np.ndarray
    eddy: np.ndarray
    lift: np.ndarray
    bilge_keel_normal: np.ndarray
    bilge_keel_pressure: np.ndarray
    bilge_keel: np.ndarray
    total: np.ndarray
    roll_amplitude: float
    bilge_radius: float
    speed: float
    outside_validity: bool
    validity_notes: tuple[str, ...]

    def non_dimensional(self, mass: float, beam: float, g: float = GRAVITY) -> dict[str, np.ndarray]:
        """The components as B44_hat = B44 / (m B^2) sqrt(B / (2 g)), m = rho V the displaced mass.

        Parameters
        ----------
        mass : float
            Displaced mass rho V, kg.
        beam : float
            Waterline beam B, m.
        g : float
            Acceleration due to gravity, m/s^2.

        Returns
        -------
        dict of str to ndarray, shape (n_freq,)
            Keys ``friction``, ``eddy``, ``lift``, ``bilge_keel``, ``total``.
        """
        names = ("friction", "eddy", "lift", "bilge_keel", "total")
        return {k: non_dimensional_roll_damping(getattr(self, k), mass, beam, g) for k in names}


def non_dimensional_roll_damping(b44: np.ndarray | float, mass: float, beam: float,
                                 g: float = GRAVITY) -> np.ndarray:
    """B44_hat = B44 / (rho V B^2) sqrt(B / (2 g)), the usual non-dimensional roll damping (Himeno 1981).

    Parameters
    ----------
    b44 : array_like
        Roll damping, N m s/rad.
    mass : float
        Displaced mass rho V, kg (> 0).
    beam : float
        Beam B, m (> 0).
    g : float
        Acceleration due to gravity, m/s^2 (> 0).

    Returns
    -------
    ndarray
        B44_hat, the shape of ``b44``.
    """
    mass = check_number(mass, "mass", minimum=0.0, strict=True)
    beam = check_number(beam, "beam", minimum=0.0, strict=True)
    g = check_number(g, "g", minimum=0.0, strict=True)
    return np.asarray(b44, dtype=float) / (mass * beam**2) * math.sqrt(beam / (2.0 * g))


def _checked_array(value: object, parameter: str, *, strict_positive: bool) -> np.ndarray:
    """``value`` as a float array, all finite and >= 0 (> 0 with ``strict_positive``), else a HullInputError."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise HullInputError(f"{parameter} {value!r}: not a number or an array of numbers",
                             parameter=parameter) from None
    bad = ~np.isfinite(arr) | (arr <= 0.0 if strict_positive else arr < 0.0)
    if np.any(bad):
        need = "> 0" if strict_positive else ">= 0"
        raise HullInputError(f"{parameter} {arr[bad].flat[0]!r}: every value must be finite and {need}",
                             parameter=parameter)
    return arr


def critical_roll_damping(fraction: np.ndarray | float, inertia_plus_added: np.ndarray | float,
                          restoring: np.ndarray | float) -> np.ndarray:
    """Roll damping as a fraction of critical: B44 = 2 zeta sqrt((I44 + A44) C44), for any hull.

    zeta is the damping ratio of the linear roll oscillator ``(I44 + A44) phi'' + B44 phi' + C44 phi = M``
    (its relation to the decay coefficients: ITTC 2011 section 3.3). Arguments broadcast against each
    other (e.g. A44 per frequency).

    Parameters
    ----------
    fraction : array_like
        zeta, the fraction of critical damping (>= 0; 0.05-0.1 is typical of a monohull).
    inertia_plus_added : array_like
        I44 + A44, the roll inertia about G plus the roll added inertia, kg m^2 (> 0).
    restoring : array_like
        C44 = rho g V GM, N m/rad (> 0: a negative GM has no critical damping).

    Returns
    -------
    ndarray
        B44, N m s/rad, the broadcast shape of the arguments.
    """
    zeta = _checked_array(fraction, "fraction", strict_positive=False)
    inertia = _checked_array(inertia_plus_added, "inertia_plus_added", strict_positive=True)
    c44 = _checked_array(restoring, "restoring", strict_positive=True)
    return 2.0 * zeta * np.sqrt(inertia * c44)


@dataclass(frozen=True)
class _Ship:
    """The checked main particulars, SI, with OG = draft - kg (positive downward)."""

    length: float
    beam: float
    draft: float
    cb: float
    cm: float
    og: float
    speed: float
    rho: float
    nu: float
    g: float


def _friction_damping(ship: _Ship, omega: np.ndarray, phi_a: float) -> np.ndarray:
    """Kato's frictional roll damping with Ikeda's speed factor, N m s/rad, shape of ``omega``.

    Himeno (1981) and ITTC (2011) section 2.2.3, after Kato (1958) and Ikeda, Himeno & Tanaka (1978)::

        S_f  = L (1.7 d + C_B B)                                   (wetted surface)
        r_f  = [(0.887 + 0.145 C_B) S_f / L - 2 OG] / pi           (mean lever of the surface)
        B_F0 = 0.787 rho S_f r_f^2 sqrt(omega nu) [1 + 0.00814 (r_f^2 phi_a^2 omega / nu)^0.386]
        B_F  = B_F0 (1 + 4.1 U / (omega L))

    The leading term is the laminar (Stokes-layer) result 4/(3 pi) rho S_f r_f^3 phi_a omega C_f with
    C_f = 1.328 (3.22 r_f^2 phi_a^2 / (T nu))^-1/2, T = 2 pi / omega; the bracket is Kato's turbulent factor.
    """
    s_f = ship.length * (1.7 * ship.draft + ship.cb * ship.beam)
    r_f = ((0.887 + 0.145 * ship.cb) * s_f / ship.length - 2.0 * ship.og) / math.pi
    if r_f <= 0.0:
        raise HullInputError(f"kg {ship.draft - ship.og!r}: puts the roll axis so low that Kato's mean lever "
                             f"r_f = {r_f:.3g} m is not positive", parameter="kg")
    turbulent = 1.0 + 0.00814 * (r_f**2 * phi_a**2 * omega / ship.nu) ** 0.386
    b_f0 = 0.787 * ship.rho * s_f * r_f**2 * np.sqrt(omega * ship.nu) * turbulent
    return b_f0 * (1.0 + 4.1 * ship.speed / (omega * ship.length))


def _lift_damping(ship: _Ship) -> float:
    """Ikeda's hull-lift roll damping at speed U, N m s/rad (independent of omega and phi_a).

    ITTC (2011) section 2.2.2, Himeno (1981), after Ikeda, Himeno & Tanaka (1978)::

        B_L = (rho / 2) S_L U k_N l_0 l_R [1 - 1.4 OG / l_R + 0.7 OG^2 / (l_0 l_R)]
        S_L = L d,  l_0 = 0.3 d,  l_R = 0.5 d
        k_N = 2 pi d / L + kappa (4.1 B / L - 0.045),
        kappa = 0 (C_M <= 0.92), 0.1 (0.92 < C_M <= 0.97), 0.3 (0.97 < C_M <= 0.99)
    """
    cm = ship.cm
    kappa = 0.0 if cm <= 0.92 else (0.1 if cm <= 0.97 else 0.3)
    d = ship.draft
    k_n = 2.0 * math.pi * d / ship.length + kappa * (4.1 * ship.beam / ship.length - 0.045)
    l_0, l_r = 0.3 * d, 0.5 * d
    lever = 1.0 - 1.4 * ship.og / l_r + 0.7 * ship.og**2 / (l_0 * l_r)
    return 0.5 * ship.rho * ship.length * d * ship.speed * k_n * l_0 * l_r * lever


def kawahara_eddy_coefficient(cb: float, cm: float, b_over_d: float, og_over_d: float) -> float:
    """Ikeda's zero-speed eddy coefficient C_R of the whole hull, Kawahara, Maekawa & Ikeda's (2009) regression.

    Their eddy component (Kawahara et al. 2009; the 2009-07-08 Osaka Prefecture University program
    ``Roll_Damping.for``), from the ship's coefficients alone::

        A_E  = (-0.0182 C_B + 0.0155)(B/d - 1.8)^3 - 79.414 C_B^4 + 215.695 C_B^3 - 215.883 C_B^2 + 93.894 C_B - 14.848
        B_E1 = (3.98 C_B - 5.1525)(-0.2 B/d + 1.6) OG/d [(0.9717 C_B^2 - 1.55 C_B + 0.723) OG/d + 0.04567 C_B + 0.9408]
        B_E2 = (0.25 OG/d + 0.95) OG/d - 219.2 C_B^3 + 443.7 C_B^2 - 283.3 C_B + 59.6
        B_E3 = -15 C_B B/d + 46.5 C_B + 11.2 B/d - 28.6
        C_R  = A_E exp(B_E1 + B_E2 C_M^B_E3)

    so that B_E0 = 4 rho L d^4 omega phi_a C_R / (3 pi), Ikeda's (1978) eddy damping integrated over the
    length (ITTC 2011 section 2.2.4), i.e. B_E0_hat = 4 omega_hat phi_a C_R / (3 pi C_B (B/d)^3).
    Valid only inside :data:`KAWAHARA_EDDY_RANGES` (the caller clips).
    """
    a_e = ((-0.0182 * cb + 0.0155) * (b_over_d - 1.8) ** 3
           - 79.414 * cb**4 + 215.695 * cb**3 - 215.883 * cb**2 + 93.894 * cb - 14.848)
    b_e1 = ((3.98 * cb - 5.1525) * (-0.2 * b_over_d + 1.6) * og_over_d
            * ((0.9717 * cb**2 - 1.55 * cb + 0.723) * og_over_d + 0.04567 * cb + 0.9408))
    b_e2 = (0.25 * og_over_d + 0.95) * og_over_d - 219.2 * cb**3 + 443.7 * cb**2 - 283.3 * cb + 59.6
    b_e3 = -15.0 * cb * b_over_d + 46.5 * cb + 11.2 * b_over_d - 28.6
    return a_e * math.exp(b_e1 + b_e2 * cm**b_e3)


def _clipped_eddy_inputs(ship: _Ship) -> tuple[dict[str, float], list[str]]:
    """The regression's four inputs clipped to :data:`KAWAHARA_EDDY_RANGES`, and a note per clip."""
    raw = {"block_coefficient": ship.cb, "midship_coefficient": ship.cm,
           "beam/draft": ship.beam / ship.draft, "OG/draft": ship.og / ship.draft}
    clipped, notes = {}, []
    for name, value in raw.items():
        lo, hi = KAWAHARA_EDDY_RANGES[name]
        clipped[name] = min(max(value, lo), hi)
        if clipped[name] != value:
            notes.append(f"eddy: {name} {value:.4g} outside Kawahara et al.'s range [{lo:g}, {hi:g}]; "
                         f"C_R taken at {clipped[name]:g}")
    return clipped, notes


def _eddy_damping(ship: _Ship, omega: np.ndarray, phi_a: float) -> tuple[np.ndarray, list[str]]:
    """Eddy-making roll damping at speed U, N m s/rad, shape of ``omega``; and the clipping notes.

    B_E0 = 4 rho L d^4 omega phi_a C_R / (3 pi) (Ikeda 1978; ITTC 2011 section 2.2.4) with C_R from
    :func:`kawahara_eddy_coefficient` (inputs clipped to its ranges), and Ikeda, Himeno & Tanaka's (1978)
    forward-speed reduction B_E = B_E0 (0.04 K)^2 / (1 + (0.04 K)^2), K = omega L / U (1 at U = 0).
    """
    x, notes = _clipped_eddy_inputs(ship)
    c_r = kawahara_eddy_coefficient(x["block_coefficient"], x["midship_coefficient"], x["beam/draft"],
                                    x["OG/draft"])
    b_e0 = 4.0 * ship.rho * ship.length * ship.draft**4 * omega * phi_a * c_r / (3.0 * math.pi)
    if ship.speed == 0.0:
        return b_e0, notes
    k2 = (0.04 * omega * ship.length / ship.speed) ** 2
    return b_e0 * k2 / (1.0 + k2), notes


def bilge_radius_from_midship(beam: float, draft: float, cm: float) -> float:
    """Bilge radius R of a rectangle B x d with round bilges of area coefficient C_M, m (ITTC 2011 section 2.2.5.1).

    ``C_M B d = B d - (4 - pi) R^2 / 2``, i.e. R = sqrt(2 B d (1 - C_M) / (4 - pi)) (= 2 d sqrt(H0 (1 - C_M)
    / (4 - pi))), at most min(B/2, d).
    """
    return min(math.sqrt(2.0 * beam * draft * (1.0 - cm) / (4.0 - math.pi)), 0.5 * beam, draft)


def _hull_pressure_integral(h0: float, m1: float, m2: float, s0_over_d: float, cp_minus: float) -> float:
    """Ikeda's I = (1/d^2) int C_p l dG over the midship section (Himeno 1981; ITTC 2011 section 2.2.5.1).

    m1 = R/d, m2 = OG/d, H0 = B/(2d); C_p+ = 1.2 rises linearly in girth from the centreline (and from the
    waterline) to the keel, C_p- acts over the girth S0 behind it (S0 along the bilge arc first, pi R / 4 of it)::

        m3 = 1 - m1 - m2,  m4 = H0 - m1
        m5 = [0.414 H0 + 0.0651 m1^2 - (0.382 H0 + 0.0106) m1] / [(H0 - 0.215 m1)(1 - 0.215 m1)]
        m6 = [0.414 H0 + 0.0651 m1^2 - (0.382 + 0.0106 H0) m1] / [(H0 - 0.215 m1)(1 - 0.215 m1)]
        m7 = S0/d - pi m1 / 4,  m8 = m7 + 0.414 m1                  if S0 >= pi R / 4
        m7 = 0,                 m8 = 1.414 m1 (1 - cos(S0 / R))     otherwise
        A  = (m3 + m4) m8 - m7^2
        B  = m4^3 / (3 (H0 - 0.215 m1)) + (1 - m1)^2 (2 m3 - m2) / (6 (1 - 0.215 m1)) + m1 (m3 m5 + m4 m6)
        I  = -A C_p- + B C_p+
    """
    cp_plus = 1.2
    m3, m4 = 1.0 - m1 - m2, h0 - m1
    den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1)
    m5 = (0.414 * h0 + 0.0651 * m1**2 - (0.382 * h0 + 0.0106) * m1) / den
    m6 = (0.414 * h0 + 0.0651 * m1**2 - (0.382 + 0.0106 * h0) * m1) / den
    if s0_over_d >= 0.25 * math.pi * m1:  # (the two branches meet at S0 = pi R / 4)
        m7 = s0_over_d - 0.25 * math.pi * m1
        m8 = m7 + 0.414 * m1
    else:  # S0 ends on the bilge arc (m1 > 0 here)
        m7 = 0.0
        m8 = 1.414 * m1 * (1.0 - math.cos(s0_over_d / m1))
    a = (m3 + m4) * m8 - m7**2
    b = (m4**3 / (3.0 * (h0 - 0.215 * m1)) + (1.0 - m1) ** 2 * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1))
         + m1 * (m3 * m5 + m4 * m6))
    return -a * cp_minus + b * cp_plus


def _bilge_keel_damping(ship: _Ship, omega: np.ndarray, phi_a: float, radius: float, keel_length: float,
                       keel_breadth: float) -> tuple[np.ndarray, np.ndarray]:
    """Bilge-keel roll damping (normal force, hull pressure), N m s/rad, each of the shape of ``omega``.

    Ikeda, Komatsu, Himeno & Tanaka (1976) as in Himeno (1981) and ITTC (2011) section 2.2.5.1, for a pair
    of keels of breadth b_BK at 45 deg on the bilge circle of the midship section (sigma = C_M, H0 = B/(2d)),
    the sectional values times the keel length l_BK::

        r_b  = d sqrt((H0 - 0.293 R/d)^2 + (1 - OG/d - 0.293 R/d)^2)     (roll axis to keel; 0.293 = 1 - 1/sqrt 2)
        f    = 1 + 0.3 exp(-160 (1 - sigma))                            (flow speed-up at the bilge)
        C_D  = 22.5 b_BK / (pi r_b phi_a f) + 2.4
        B_N  = (8 / (3 pi)) rho r_b^3 omega phi_a b_BK f^2 C_D l_BK
        S0   = 0.3 pi f r_b phi_a + 1.95 b_BK,  C_p- = -22.5 b_BK / (pi f r_b phi_a) - 1.2
        B_H  = (4 / (3 pi)) rho r_b^2 d^2 omega phi_a f^2 I l_BK          (I: _hull_pressure_integral)

    No forward-speed correction (Ikeda et al. take the keel damping independent of U) and no keel
    wave damping (small).
    """
    d, h0, m1, m2 = ship.draft, ship.beam / (2.0 * ship.draft), radius / ship.draft, ship.og / ship.draft
    inset = 1.0 - math.sqrt(0.5)  # Ikeda's 0.293: the keel at 45 deg on the bilge circle
    r_b = d * math.hypot(h0 - inset * m1, 1.0 - m2 - inset * m1)
    f = 1.0 + 0.3 * math.exp(-160.0 * (1.0 - ship.cm))
    kc = math.pi * r_b * phi_a * f / keel_breadth  # Keulegan-Carpenter number of the keel
    c_d = 22.5 / kc + 2.4
    common = ship.rho * omega * phi_a * f**2 * keel_length / (3.0 * math.pi)
    normal = 8.0 * common * r_b**3 * keel_breadth * c_d
    s0 = 0.3 * math.pi * f * r_b * phi_a + 1.95 * keel_breadth
    integral = _hull_pressure_integral(h0, m1, m2, s0 / d, -22.5 / kc - 1.2)
    pressure = 4.0 * common * r_b**2 * d**2 * integral
    return normal * np.ones_like(omega), pressure * np.ones_like(omega)


def _checked_ship(length: float, beam: float, draft: float, block_coefficient: float,
                  midship_coefficient: float, kg: float, speed: float, rho: float, nu: float, g: float) -> _Ship:
    """The main particulars checked (HullInputError naming the parameter)."""
    def positive(v: float, name: str) -> float:
        return check_number(v, name, minimum=0.0, strict=True)

    length, beam, draft = positive(length, "length"), positive(beam, "beam"), positive(draft, "draft")
    cb = check_number(block_coefficient, "block_coefficient", minimum=0.0, maximum=1.0, strict=True)
    cm = check_number(midship_coefficient, "midship_coefficient", minimum=0.0, maximum=1.0, strict=True)
    kg = check_number(kg, "kg", minimum=0.0)
    speed = check_number(speed, "speed", minimum=0.0)
    return _Ship(length, beam, draft, cb, cm, draft - kg, speed, positive(rho, "rho"), positive(nu, "nu"),
                 positive(g, "g"))


def _checked_keel(ship: _Ship, bilge_radius: float | None, keel_length: float,
                  keel_breadth: float) -> tuple[float, float, float, list[str]]:
    """Bilge radius (given, or from C_M), keel length and breadth checked; notes on what was assumed."""
    notes: list[str] = []
    lim = min(0.5 * ship.beam, ship.draft)
    if bilge_radius is None:
        radius = bilge_radius_from_midship(ship.beam, ship.draft, ship.cm)
        if radius == lim:
            notes.append(f"bilge keel: C_M {ship.cm:g} is below a round-bilge rectangle's; bilge radius "
                         f"taken as {radius:g} m (min(B/2, d))")
    else:
        radius = check_number(bilge_radius, "bilge_radius", minimum=0.0, maximum=lim)
    keel_length = check_number(keel_length, "bilge_keel_length", minimum=0.0, maximum=ship.length)
    keel_breadth = check_number(keel_breadth, "bilge_keel_breadth", minimum=0.0)
    if (keel_length > 0.0) != (keel_breadth > 0.0):
        name, value = (("bilge_keel_breadth", keel_breadth) if keel_length > 0.0
                       else ("bilge_keel_length", keel_length))
        raise HullInputError(f"{name} {value!r}: must be > 0 when the other bilge-keel dimension is given",
                             parameter=name)
    return radius, keel_length, keel_breadth, notes


def ikeda_roll_damping(
    *,
    length: float,
    beam: float,
    draft: float,
    block_coefficient: float,
    midship_coefficient: float,
    kg: float,
    speed: float,
    omega: np.ndarray,
    roll_amplitude: float,
    bilge_radius: float | None = None,
    bilge_keel_length: float = 0.0,
    bilge_keel_breadth: float = 0.0,
    rho: float = RHO_SEA_WATER,
    nu: float = NU_SEA_WATER,
    g: float = GRAVITY,
) -> RollDamping:
    """The viscous roll damping of a monohull by Ikeda's components (friction, eddy, lift, bilge keel).

    Equivalent linear coefficients about the centre of gravity, N m s/rad, at the roll amplitude
    ``roll_amplitude`` (the quadratic parts linearised with the factor 8 omega phi_a / (3 pi)); wave
    (potential) damping is left to the strip theory. Formulas and references: the module docstring and
    the docstrings of this module's friction, eddy, lift and bilge-keel functions.

    Parameters
    ----------
    length, beam, draft : float
        L (between perpendiculars or waterline), waterline beam B and draft d, m (> 0).
    block_coefficient, midship_coefficient : float
        C_B and C_M, in (0, 1].
    kg : float
        Height of the centre of gravity (the roll axis) above the keel, m (>= 0); OG = d - KG.
    speed : float
        Forward speed U, m/s (>= 0).
    omega : array_like, shape (n_freq,)
        Encounter frequencies, rad/s (> 0).
    roll_amplitude : float
        phi_a, rad, in (0, 0.8].
    bilge_radius : float, optional
        Bilge radius of the midship section, m (default: from C_M, :func:`bilge_radius_from_midship`).
        Used by the bilge-keel parts only.
    bilge_keel_length, bilge_keel_breadth : float
        Length and breadth (depth) of each of the two bilge keels, m; both 0 (default): no keel.
    rho, nu, g : float
        Water density (kg/m^3), kinematic viscosity (m^2/s), gravity (m/s^2).

    Returns
    -------
    RollDamping
        The components, shape (n_freq,); ``outside_validity`` and ``validity_notes`` say where the
        regression of the eddy part (Kawahara et al. 2009, ranges :data:`KAWAHARA_EDDY_RANGES`: C_B
        0.5-0.85, C_M 0.9-0.99, B/d 2.5-4.5, OG/d -1.5-0.2) was clipped, where C_M exceeds the top of
        Ikeda's lift table (0.99) or the bilge radius had to be limited. Ikeda's method was built for
        round-bilge cargo-ship forms; for others, flagged or not, it is an estimate.

    Raises
    ------
    HullInputError
        A bad argument, named at the start of the message.
    """
    ship = _checked_ship(length, beam, draft, block_coefficient, midship_coefficient, kg, speed, rho, nu, g)
    w = _checked_array(omega, "omega", strict_positive=True).reshape(-1)
    phi_a = check_number(roll_amplitude, "roll_amplitude", minimum=0.0, maximum=0.8, strict=True)
    radius, keel_length, keel_breadth, notes = _checked_keel(ship, bilge_radius, bilge_keel_length,
                                                             bilge_keel_breadth)
    friction = _friction_damping(ship, w, phi_a)
    eddy, eddy_notes = _eddy_damping(ship, w, phi_a)
    lift = np.full_like(w, _lift_damping(ship))
    if ship.cm > _KAPPA_TABLE_TOP:
        notes.append(f"lift: midship_coefficient {ship.cm:g} above Ikeda's kappa table (<= 0.99); kappa 0.3 used")
    if keel_length > 0.0:
        normal, pressure = _bilge_keel_damping(ship, w, phi_a, radius, keel_length, keel_breadth)
    else:
        normal = pressure = np.zeros_like(w)
    notes = eddy_notes + notes
    keel = normal + pressure
    return RollDamping(
        omega=read_only(w), friction=read_only(friction), eddy=read_only(eddy), lift=read_only(lift),
        bilge_keel_normal=read_only(normal), bilge_keel_pressure=read_only(pressure),
        bilge_keel=read_only(keel), total=read_only(friction + eddy + lift + keel),
        roll_amplitude=phi_a, bilge_radius=radius, speed=ship.speed, outside_validity=bool(notes), validity_notes=tuple(notes),
    )
