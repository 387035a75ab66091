"""The sway-roll-yaw set of modes (2, 4, 6): from the section hydrodynamics to the lateral motions of the vessel.

One step of :func:`hullblend.seakeeping.seakeeping`, beside :mod:`.heave_pitch` (the two
sets uncouple for a vessel symmetric about its centreplane: a monohull, or a catamaran
of mirror-image demihulls whatever their own shape). Salvesen, Tuck & Faltinsen (1970,
"STF") strip theory with forward speed, as used for catamarans by Pien & Lee (1972):

- **Section terms** (:func:`lateral_sections`): the section solver's sway and roll
  added mass, damping and potentials (roll about the configuration's point y = 0, z = 0:
  the centreline at the waterline), doubled for a catamaran (its antisymmetric twin
  problem: the demihulls sway together and, in roll about the centreline, heave in
  opposite phase), then moved to the centre of gravity G: with ``R = [[1, z_G], [0, 1]]``
  (sway of the waterline point = sway of G + z_G roll) ``m_G = R^T m_O R`` and
  ``f_G = R^T f_O`` (z_G above the waterline).
- **Strip integrals** (:func:`hullblend.seakeeping.strip.radiation_matrix` with the levers of
  :func:`~.strip.lateral_levers`): A22, A24, A26, A44, A46, A66 and the B's, with STF's
  forward-speed terms and, when asked, the transom terms.
- **Excitation** (:func:`hullblend.seakeeping.excitation.mode_excitation` of every solved mode, once per
  heading for both sets, :func:`~.excitation.solved_excitation`; then
  :func:`~.excitation.exciting_force`): Froude-Krylov and diffraction (Haskind) sway force,
  roll and yaw moments at any heading; the yaw moment also takes the Froude-Krylov surge
  forces' lever y (:func:`~.excitation.surge_yaw_sectional`: for a catamaran, at +-S/2, it
  cancels much of the sway forces' yaw moment).
- **Equations** (:func:`hullblend.seakeeping.equations.solve_heave_pitch`, which solves any set):
  ``M = diag(m, I_xx, I_zz)``, restoring only in roll, ``C44 = rho g V GM_T`` with
  ``GM_T = KB + BM_T - KG`` of the whole vessel (BM_T about the centreline, parallel axes
  for a catamaran); roll damping beyond potential flow added to B44 (:func:`extra_roll_damping`).

Yaw eta6 is the rotation about +z (bow to port positive) and roll eta4 about +x (port side
up, starboard down): a point (x, y, z) moves sideways by ``eta2 - (z - z_G) eta4 + xi eta6``
and up by ``eta3 + y eta4 - xi eta5`` (xi = x - x_G; ``docs/conventions.md``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .condition import EncounterFrequencies, Vessel
from .equations import solve_heave_pitch
from .excitation import surge_yaw_sectional
from .roll_damping import critical_roll_damping
from .strip import coefficient_table, lateral_levers, strip_terms

if TYPE_CHECKING:  # pragma: no cover
    from ..hydrodynamics import SectionHydrodynamics

__all__ = ["LATERAL_MODES", "LateralSections", "lateral_sections", "LateralMotions", "lateral_motions",
           "roll_restoring", "extra_roll_damping"]

#: The section modes of the lateral set, in the order of the section terms.
LATERAL_MODES = ("sway", "roll")


@dataclass(frozen=True, eq=False)
class LateralSections:
    """The sway and roll terms of every section, whole vessel, about the centre of gravity.

    Attributes
    ----------
    added_mass, damping : (n_sec, n_freq, 2, 2) sectional (sway, roll) added mass (kg/m, kg m/m, kg m^2/m)
        and damping at |omega_e|, roll about G.
    force_fk, force_h : (n_sec, n_freq, 2) the sectional Froude-Krylov force and diffraction term (sway, roll
        about G), without the factor e^{-ik xi cos beta}.
    flagged : (n_freq,) a section the solver flagged at that frequency.
    one_way : (added mass, damping) of the twin wave's part (one-way scheme), each (n_sec, n_freq, 2, 2), or None.
    origin_x : (n_sec, n_freq) x of that wave's origin on the twin (NaN: none), or None.
    yaw_fk : (n_sec, n_freq) the sectional yaw moment of the Froude-Krylov surge force (N m/m), without the
        factor e^{-ik xi cos beta} (:func:`~.excitation.surge_yaw_sectional`).
    """

    added_mass: np.ndarray
    damping: np.ndarray
    force_fk: np.ndarray
    force_h: np.ndarray
    flagged: np.ndarray
    one_way: tuple[np.ndarray, np.ndarray] | None = None
    origin_x: np.ndarray | None = None
    yaw_fk: np.ndarray | None = None


def _about_g(z_g: float) -> np.ndarray:
    """``R``: the section modes' (sway, roll) velocities about the waterline point from those about G."""
    return np.array([[1.0, z_g], [0.0, 1.0]])


def lateral_sections(
    hyd: SectionHydrodynamics, vessel: Vessel, freq: EncounterFrequencies, excitation: tuple[np.ndarray, np.ndarray],
    *, rho: float, g: float,
) -> LateralSections:
    """The sway and roll terms of the section solver's result, for the whole vessel, about G (module docstring).

    Parameters
    ----------
    hyd : SectionHydrodynamics
        The section solver's result at ``freq.omega_solve`` with the modes "sway" and "roll".
    vessel : Vessel
        The vessel (its G, hydrostatics and the twin's spacing).
    freq : EncounterFrequencies
        The evaluation's frequencies.
    excitation : (fk, h), each (n_sec, n_freq, n_modes)
        The sections' excitation of every solved mode at this heading (:func:`~.excitation.solved_excitation`),
        about the configuration's centreline at the waterline.
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).

    Returns
    -------
    LateralSections
    """
    idx = [list(hyd.modes).index(m) for m in LATERAL_MODES]
    ix = np.ix_(idx, idx)
    a = vessel.n_hulls * np.asarray(hyd.added_mass)[:, :, ix[0], ix[1]]
    b = vessel.n_hulls * np.asarray(hyd.damping)[:, :, ix[0], ix[1]]
    fk, h = (np.asarray(e)[..., idx] for e in excitation)
    r = _about_g(vessel.body.zg - vessel.hydrostatics.waterline_z)
    to_g = lambda m: np.einsum("ji,sfjk,kl->sfil", r, m, r)  # noqa: E731
    one_way = None
    if hyd.one_way_added_mass is not None:
        one_way = tuple(to_g(vessel.n_hulls * np.asarray(q)[:, :, ix[0], ix[1]])
                        for q in (hyd.one_way_added_mass, hyd.one_way_damping))
    return LateralSections(
        added_mass=to_g(a), damping=to_g(b),
        force_fk=np.einsum("ji,sfj->sfi", r, fk), force_h=np.einsum("ji,sfj->sfi", r, h),
        flagged=np.any(np.asarray(hyd.flagged), axis=0), one_way=one_way, origin_x=hyd.origin_x,
        yaw_fk=surge_yaw_sectional(vessel.sections.y_nodes, vessel.sections.z_nodes, freq.k, freq.heading_deg,
                                   rho, g, vessel.separation),
    )


def roll_restoring(vessel: Vessel, rho: float, g: float) -> tuple[float, float]:
    """Roll restoring coefficient C44 (N m/rad) and the transverse metacentric height GM_T (m) of the whole vessel.

    ``C44 = rho g [I_T + V (z_B - z_G)]``, I_T the waterplane's transverse second moment about the
    centreline (a catamaran's: ``2 [I_T,demi + A_wp,demi (S/2 + y_F)^2]``, the parallel-axis theorem),
    V the whole displaced volume; ``GM_T = C44 / (rho g V)`` (STF; any naval-architecture text).

    Parameters
    ----------
    vessel : Vessel
        The vessel (hydrostatics of one (demi)hull, its G and spacing).
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).

    Returns
    -------
    c44 : float
    gm_t : float
    """
    hs, n = vessel.hydrostatics, vessel.n_hulls
    offset = hs.tcf + (0.0 if vessel.separation is None else 0.5 * vessel.separation)
    i_t = n * (hs.bm_t * hs.volume + hs.waterplane_area * offset**2)
    volume = n * hs.volume
    c44 = rho * g * (i_t + volume * (hs.vcb - vessel.body.zg))
    return float(c44), float(c44 / (rho * g * volume))


def extra_roll_damping(
    fraction: float | None, roll_inertia: float, a44: np.ndarray, c44: float, viscous: np.ndarray | None = None
) -> np.ndarray:
    """Roll damping beyond potential flow added to B44, kg m^2/s per frequency.

    A fraction ``zeta`` of critical, ``2 zeta sqrt((I44 + A44) C44)`` (Pien & Lee's supplemental
    damping; :func:`~.roll_damping.critical_roll_damping`; zero where I44 + A44 <= 0), plus a viscous estimate when given
    (:mod:`.roll_damping`, Ikeda's components for a monohull).

    Parameters
    ----------
    fraction : float or None
        zeta, fraction of critical roll damping.
    roll_inertia : float
        I44 about G, kg m^2.
    a44 : (n_freq,)
        Roll added mass about G, kg m^2.
    c44 : float
        Roll restoring, N m/rad.
    viscous : (n_freq,), optional
        A viscous roll damping to add, kg m^2/s.

    Returns
    -------
    ndarray, shape (n_freq,)
    """
    inertia = roll_inertia + np.asarray(a44, float)
    positive = inertia > 0  # I44 + A44 may dip below 0 at a twin-gap resonance: no critical damping there
    extra = np.zeros(np.shape(a44))
    if fraction and c44 > 0:
        extra = np.where(positive, critical_roll_damping(fraction, np.where(positive, inertia, 1.0), c44), 0.0)
    return extra if viscous is None else extra + np.asarray(viscous, float)


@dataclass(frozen=True, eq=False)
class LateralMotions:
    """Sway, roll and yaw of the vessel per unit wave amplitude.

    Attributes
    ----------
    eta : (n_freq, 3) complex sway (m/m), roll (rad/m) and yaw (rad/m) about G.
    coefficients : A22 B22 ... A66 B66 about G (B44 includes the extra roll damping), B44_potential,
        B44_extra, F2_abs (N/m), F4_abs and F6_abs (N m/m), SI.
    c44, gm_t : roll restoring (N m/rad) and transverse metacentric height (m).
    flagged : (n_freq,) ill-conditioned system or a flagged section.
    """

    eta: np.ndarray
    coefficients: dict[str, np.ndarray]
    c44: float
    gm_t: float
    flagged: np.ndarray


def lateral_motions(
    vessel: Vessel, lateral: LateralSections, freq: EncounterFrequencies, *, transom_terms: bool,
    roll_damping_fraction: float | None, viscous_roll_damping: np.ndarray | None = None, rho: float,
    g: float,
) -> LateralMotions:
    """Strip integrals, exciting force and equations of motion of sway, roll and yaw (module docstring).

    Parameters
    ----------
    vessel : Vessel
        The (demi)hull, its hydrostatics and sections, the twin's spacing and the mass properties about G.
    lateral : LateralSections
        The sections' sway and roll terms (:func:`lateral_sections`).
    freq : EncounterFrequencies
        Wave and encounter frequencies.
    transom_terms : bool
        Include STF's transom (end) terms.
    roll_damping_fraction : float or None
        Extra roll damping, fraction of critical.
    viscous_roll_damping : (n_freq,), optional
        A viscous roll damping (kg m^2/s) added to B44.
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).

    Returns
    -------
    LateralMotions
    """
    sections, body = vessel.sections, vessel.body
    w = freq.omega_signed
    cm = lambda a, b: a - 1j * b / w[None, :, None, None]  # noqa: E731
    t, force = strip_terms(
        vessel, freq, lateral_levers(), cm(lateral.added_mass, lateral.damping), lateral.force_fk, lateral.force_h,
        one_way=None if lateral.one_way is None else cm(*lateral.one_way), origin_x=lateral.origin_x,
        transom_terms=transom_terms, rho=rho)
    if lateral.yaw_fk is not None:
        xi = np.asarray(sections.x) - body.lcg
        phase = np.exp(-1j * freq.k[None, :] * xi[:, None] * freq.cos_beta)
        yaw = np.where(np.asarray(sections.empty)[:, None], 0.0, lateral.yaw_fk * phase)
        force[:, 2] += np.einsum("s,sf->f", sections.dx, yaw)

    mass = np.diag([body.mass, body.roll_inertia, body.yaw_inertia])
    c44, gm_t = roll_restoring(vessel, rho, g)
    restoring = np.zeros((3, 3))
    restoring[1, 1] = c44
    coef = coefficient_table(t, w, (2, 4, 6))
    b44_extra = extra_roll_damping(roll_damping_fraction, body.roll_inertia, coef["A44"], c44, viscous_roll_damping)
    extra = np.zeros((w.size, 3, 3))
    extra[:, 1, 1] = b44_extra
    eta, ill = solve_heave_pitch(w, mass, t, extra, restoring, force)

    coef["B44_potential"] = coef["B44"]
    coef["B44_extra"] = b44_extra
    coef["B44"] = coef["B44"] + b44_extra
    for j, name in enumerate(("F2_abs", "F4_abs", "F6_abs")):
        coef[name] = np.abs(force[:, j])
    return LateralMotions(eta=eta, coefficients=coef, c44=c44, gm_t=gm_t, flagged=ill | lateral.flagged)
