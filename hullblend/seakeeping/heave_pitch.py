"""The heave-pitch set of modes (3, 5): from the section hydrodynamics to the motions of the vessel.

One step of :func:`hullblend.seakeeping.seakeeping`, on the condition it shares
with any other set of modes (:mod:`.condition`) and the sections' coefficients
of the section solver: the heave coefficients of the whole vessel's
cross-section (:func:`heave_sections`), the STF strip integrals
(:mod:`.strip`; with the one-way scheme S3 the twin wave's part of a section's
coefficients moves with the pitch lever of the section where that wave starts,
:func:`~.strip.one_way_lever`), the exciting force (:mod:`.excitation`) and the
equations of motion (:mod:`.equations`) -- Salvesen, Tuck & Faltinsen (1970), as used for
catamarans by Pien & Lee (1972, Table 1) and Doctors (1996).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .condition import EncounterFrequencies, Vessel
from .equations import restoring_coefficients, solve_heave_pitch, supplemental_damping
from .strip import COEFF_KEYS, HEAVE_PITCH_LEVERS, coefficient_table, strip_terms

if TYPE_CHECKING:  # pragma: no cover
    from ..hydrodynamics import SectionHydrodynamics

__all__ = ["HeaveSections", "heave_sections", "HeavePitchMotions", "heave_pitch_motions"]


@dataclass(frozen=True, eq=False)
class HeaveSections:
    """The heave terms of every section, whole vessel (both demihulls of a catamaran).

    Attributes
    ----------
    a33, b33 : (n_sec, n_freq) sectional added mass (kg/m) and damping (kg/(m s)) at |omega_e|.
    fk, h3 : (n_sec, n_freq) complex sectional Froude-Krylov heave force (N/m^2) and STF/Haskind diffraction
        term (m^2/s) per m of wave amplitude, without the factor e^{-ik xi cos beta}
        (:func:`~.excitation.solved_excitation`).
    flagged : (n_freq,) a section the solver flagged at that frequency.
    one_way : (a33, b33) of the twin wave's part of a33, b33 (one-way scheme), or None.
    origin_x : (n_sec, n_freq) x of that wave's origin on the twin (NaN: none), or None.
    """

    a33: np.ndarray
    b33: np.ndarray
    fk: np.ndarray
    h3: np.ndarray
    flagged: np.ndarray
    one_way: tuple[np.ndarray, np.ndarray] | None = None
    origin_x: np.ndarray | None = None


def heave_sections(
    hyd: SectionHydrodynamics, n_hulls: int, excitation: tuple[np.ndarray, np.ndarray]
) -> HeaveSections:
    """The heave terms of the section solver's result, for the whole vessel.

    Parameters
    ----------
    hyd : SectionHydrodynamics
        The section solver's coefficients, with the mode "heave" among its modes.
    n_hulls : int
        1 (monohull) or 2 (catamaran: the per-demihull coefficients doubled).
    excitation : (fk, h), each (n_sec, n_freq, n_modes)
        The sections' excitation of every solved mode at this heading (:func:`~.excitation.solved_excitation`).

    Returns
    -------
    HeaveSections
    """
    j = list(hyd.modes).index("heave")
    one_way = None
    if hyd.one_way_added_mass is not None:
        one_way = (n_hulls * np.asarray(hyd.one_way_added_mass)[:, :, j, j],
                   n_hulls * np.asarray(hyd.one_way_damping)[:, :, j, j])
    return HeaveSections(
        a33=n_hulls * np.asarray(hyd.added_mass)[:, :, j, j],
        b33=n_hulls * np.asarray(hyd.damping)[:, :, j, j],
        fk=excitation[0][..., j], h3=excitation[1][..., j],
        flagged=np.any(np.asarray(hyd.flagged), axis=0), one_way=one_way, origin_x=hyd.origin_x,
    )


@dataclass(frozen=True, eq=False)
class HeavePitchMotions:
    """Heave and pitch of the vessel per unit wave amplitude.

    Attributes
    ----------
    eta : (n_freq, 2) complex heave (m/m) and pitch (rad/m), about G, pitch bow down.
    coefficients : A33 B33 A35 B35 A53 B53 A55 B55 (supplemental damping included), F3_abs, F5_abs; SI.
    flagged : (n_freq,) ill-conditioned system or a flagged section.
    """

    eta: np.ndarray
    coefficients: dict[str, np.ndarray]
    flagged: np.ndarray


def heave_pitch_motions(
    vessel: Vessel, heave: HeaveSections, freq: EncounterFrequencies, *, transom_terms: bool,
    damping_fraction: float | None, rho: float, g: float,
) -> HeavePitchMotions:
    """Strip integrals, exciting force and equations of motion of heave and pitch (module docstring).

    Parameters
    ----------
    vessel : Vessel
        The (demi)hull, its hydrostatics and sections, the twin's spacing and the mass properties about G.
    heave : HeaveSections
        The sections' heave terms (:func:`heave_sections`).
    freq : EncounterFrequencies
        Wave and encounter frequencies.
    transom_terms : bool
        Include STF's transom (end) terms.
    damping_fraction : float or None
        Supplemental damping, fraction of critical.
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).

    Returns
    -------
    HeavePitchMotions
    """
    hs, body = vessel.hydrostatics, vessel.body
    w = freq.omega_signed
    cm = lambda a, b: (a - 1j * b / w[None, :])[..., None, None]  # noqa: E731
    t, force = strip_terms(
        vessel, freq, HEAVE_PITCH_LEVERS, cm(heave.a33, heave.b33), heave.fk[..., None], heave.h3[..., None],
        one_way=None if heave.one_way is None else cm(*heave.one_way), origin_x=heave.origin_x,
        transom_terms=transom_terms, rho=rho)
    coef = {"T": t, **coefficient_table(t, w, (3, 5))}

    mass = np.diag([body.mass, body.inertia])
    restoring = vessel.n_hulls * restoring_coefficients(
        rho, g, hs.waterplane_area, hs.lcf, hs.bm_l * hs.volume, hs.volume, body.lcg, hs.vcb, body.zg
    )
    extra = supplemental_damping(damping_fraction, mass, np.stack([coef["A33"], coef["A55"]], axis=1), restoring)
    eta, ill = solve_heave_pitch(freq.omega_signed, mass, coef["T"], extra, restoring, force)

    coefficients = {key: np.asarray(coef[key]) for key in COEFF_KEYS}
    coefficients["B33"] = coefficients["B33"] + extra[:, 0, 0]
    coefficients["B55"] = coefficients["B55"] + extra[:, 1, 1]
    coefficients["F3_abs"] = np.abs(force[:, 0])
    coefficients["F5_abs"] = np.abs(force[:, 1])
    return HeavePitchMotions(eta=eta, coefficients=coefficients, flagged=ill | heave.flagged)
