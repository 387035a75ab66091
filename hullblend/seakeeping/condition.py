"""The condition of one strip-theory evaluation, shared by every set of modes: the vessel and the frequencies.

Encounter frequency ``omega_e = omega0 - k U cos beta``, k = omega0^2/g (deep
water; Salvesen, Tuck & Faltinsen 1970). Frequencies of (near) zero encounter
frequency (``|omega_e| sqrt(L/g)`` below ``TOL.seakeeping.zero_encounter_nd``,
possible in following seas) are flagged; the section solver then sees that
floor and the strip integrals a signed stand-in of it, so that values stay
finite. Negative encounter frequencies are handled by the symmetry of real
signals: sectional coefficients of |omega_e|, complex potentials conjugated.

The rigid body: mass ``m = rho V`` (two demihulls for a catamaran), pitch
inertia ``m (kyy L)^2``, roll inertia ``m (kxx B)^2`` (B the overall waterline
beam: the demihull's beam plus the spacing for a catamaran; or an absolute
radius of gyration) and yaw inertia ``m (kzz L)^2`` about the centre of gravity
G (x_G default the LCB, z_G default the VCB, G on the centreline); the principal
axes are those of the vessel (no products of inertia).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..conventions import TOL
from ..geometry import Hull
from ..hydrostatics import Hydrostatics
from ..sections import StripSections

__all__ = ["EncounterFrequencies", "encounter_frequencies", "RigidBody", "rigid_body", "Vessel"]


@dataclass(frozen=True, eq=False)
class EncounterFrequencies:
    """The frequency grid of an evaluation, each array of shape (n_freq,).

    Attributes
    ----------
    freq_nd : omega0 sqrt(L/g).
    omega0, k : wave frequency (rad/s) and wave number omega0^2/g (rad/m).
    omega_e : encounter frequency, rad/s (may be <= 0).
    omega_solve : what the section solver sees, max(|omega_e|, floor) > 0, rad/s.
    omega_signed : the finite signed stand-in for omega_e in the strip integrals, rad/s.
    negative : omega_e < 0 (potentials to conjugate).
    near_zero : |omega_e| below the floor (flagged).
    speed : forward speed U, m/s.
    heading_deg : wave heading beta, deg.
    """

    freq_nd: np.ndarray
    omega0: np.ndarray
    k: np.ndarray
    omega_e: np.ndarray
    omega_solve: np.ndarray
    omega_signed: np.ndarray
    negative: np.ndarray
    near_zero: np.ndarray
    speed: float
    heading_deg: float

    @property
    def cos_beta(self) -> float:
        """cos of the heading."""
        return math.cos(math.radians(self.heading_deg))


def encounter_frequencies(
    freq_nd: np.ndarray, length: float, speed: float, heading_deg: float, g: float
) -> EncounterFrequencies:
    """Wave and encounter frequencies of the grid ``freq_nd`` = omega0 sqrt(L/g) (module docstring).

    Parameters
    ----------
    freq_nd : (n_freq,)
        Non-dimensional wave frequencies, > 0.
    length : float
        Waterline length L, m.
    speed : float
        Forward speed U, m/s.
    heading_deg : float
        Wave heading, deg (180 head seas).
    g : float
        Gravity, m/s^2.

    Returns
    -------
    EncounterFrequencies
    """
    beta = math.radians(heading_deg)
    omega0 = freq_nd * math.sqrt(g / length)
    k = omega0**2 / g
    omega_e = omega0 - k * speed * math.cos(beta)
    w_min = TOL.seakeeping.zero_encounter_nd * math.sqrt(g / length)
    sign = np.where(omega_e < 0, -1.0, 1.0)
    w_solve = np.maximum(np.abs(omega_e), w_min)
    return EncounterFrequencies(
        freq_nd=freq_nd, omega0=omega0, k=k, omega_e=omega_e, omega_solve=w_solve, omega_signed=sign * w_solve,
        negative=sign < 0, near_zero=np.abs(omega_e) < w_min, speed=speed, heading_deg=heading_deg,
    )


@dataclass(frozen=True)
class RigidBody:
    """Mass properties of the vessel about its centre of gravity G.

    Attributes
    ----------
    lcg, zg : x and z of G (hull frame), m.
    kg : height of G above the keel, m.
    mass : kg (whole vessel).
    inertia : pitch moment of inertia about G, kg m^2.
    roll_inertia, yaw_inertia : roll and yaw moments of inertia about G, kg m^2.
    kxx_m : roll radius of gyration, m.
    beam_overall : overall waterline beam B of the vessel, m.
    """

    lcg: float
    zg: float
    kg: float
    mass: float
    inertia: float
    roll_inertia: float = 0.0
    yaw_inertia: float = 0.0
    kxx_m: float = 0.0
    beam_overall: float = 0.0


def rigid_body(
    hull: Hull, hs: Hydrostatics, n_hulls: int, kyy: float, lcg: float | None, kg: float | None, rho: float,
    *, separation: float | None = None, kxx: float = 0.4, kxx_m: float | None = None, kzz: float | None = None,
) -> RigidBody:
    """The vessel's mass properties (module docstring).

    Parameters
    ----------
    hull : Hull
        The (demi)hull, for its keel height.
    hs : Hydrostatics
        Its hydrostatics (volume, LCB, VCB, waterline length).
    n_hulls : int
        1 (monohull) or 2 (catamaran).
    kyy : float
        Pitch radius of gyration over L.
    lcg, kg : float or None
        x of G (m; default the LCB) and its height above the keel (m; default at the VCB).
    rho : float
        Water density, kg/m^3.
    separation : float, optional
        Demihull centre spacing, m (catamaran: the overall beam is ``separation + beam_wl``).
    kxx : float
        Roll radius of gyration over the overall waterline beam.
    kxx_m : float, optional
        Roll radius of gyration, m (overrides ``kxx``).
    kzz : float, optional
        Yaw radius of gyration over L (default ``kyy``).

    Returns
    -------
    RigidBody
    """
    lcg_x = hs.lcb if lcg is None else float(lcg)
    zg = hs.vcb if kg is None else hull.keel_z + float(kg)
    mass = n_hulls * rho * hs.volume
    beam = hs.beam_wl + (0.0 if separation is None else float(separation))
    rxx = float(kxx) * beam if kxx_m is None else float(kxx_m)
    rzz = (kyy if kzz is None else float(kzz)) * hs.length_wl
    return RigidBody(lcg=lcg_x, zg=zg, kg=zg - hull.keel_z, mass=mass, inertia=mass * (kyy * hs.length_wl) ** 2,
                     roll_inertia=mass * rxx**2, yaw_inertia=mass * rzz**2, kxx_m=rxx, beam_overall=beam)


@dataclass(frozen=True, eq=False)
class Vessel:
    """The vessel of one evaluation.

    Attributes
    ----------
    hull : the monohull, or the port demihull in its own frame.
    hydrostatics : its hydrostatics (one demihull for a catamaran).
    sections : its strip sections.
    separation : demihull centre spacing S, m (None: a monohull).
    body : mass properties of the whole vessel about G.
    """

    hull: Hull
    hydrostatics: Hydrostatics
    sections: StripSections
    separation: float | None
    body: RigidBody

    @property
    def n_hulls(self) -> int:
        """1 for a monohull, 2 for a catamaran."""
        return 1 if self.separation is None else 2
