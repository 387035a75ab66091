"""STF strip integrals: whole-vessel heave and pitch added mass and damping from the sectional coefficients.

Salvesen, Tuck & Faltinsen (1970, "Ship motions and sea loads", Trans. SNAME 78;
"STF"), table of heave/pitch coefficients, as used by Pien & Lee (1972, Table 1).
With the sectional complex added mass ``m(x) = a33(x) - i b33(x)/omega_e``
(per unit length, whole vessel), the section's vertical velocity
``V = i omega_e eta3 + (U - i omega_e xi) eta5`` (xi = x - x_G; the U eta5 term
is the steady stream seen by the pitched hull, STF's m_j term of the body
condition), and the pressure ``-rho (i omega_e - U d/dx) phi``, the radiation
force is ``F3 = -i omega_e int m V dx - U m_A V_A`` and the pitch moment
``F5 = i omega_e int xi m V dx + U int m V dx + U xi_A m_A V_A`` (integration by
parts along x; subscript A: the aftmost section, the transom). Writing
``F = T eta`` and ``T = omega_e^2 A - i omega_e B`` gives

    A33 = int a - (U/w^2) b_A                    B33 = int b + U a_A
    A35 = -int xi a - (U/w^2) B0 + (U/w^2) xi_A b_A - (U^2/w^2) a_A
    B35 = -int xi b + U A0 - U xi_A a_A - (U^2/w^2) b_A
    A53 = -int xi a + (U/w^2) B0 + (U/w^2) xi_A b_A
    B53 = -int xi b - U A0 - U xi_A a_A
    A55 = int xi^2 a + (U^2/w^2) A0 - (U/w^2) xi_A^2 b_A + (U^2/w^2) xi_A a_A
    B55 = int xi^2 b + (U^2/w^2) B0 + U xi_A^2 a_A + (U^2/w^2) xi_A b_A

(A0 = int a, B0 = int b, w = omega_e), STF's Table 1 with the transom ("end")
terms in the pitch-heave couplings evaluated consistently with the derivation
above. The terms with subscript A are the transom terms (STF, "transom
stern"), used only when asked for; the transom section's coefficients are
those of the aftmost strip scaled by the ratio of the transom area (the hull
cut at ``x_aft``) to that strip's area (:func:`transom_section`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..errors import HullInputError
from ..geometry import Hull, cut_section
from ..sections import StripSections

if TYPE_CHECKING:  # pragma: no cover
    from .condition import EncounterFrequencies, Vessel

__all__ = ["COEFF_KEYS", "LATERAL_KEYS", "strip_coefficients", "radiation_matrix", "one_way_lever",
           "coefficient_table", "lateral_levers", "transom_section",
           "HEAVE_PITCH_LEVERS", "strip_terms"]

#: The heave-pitch added-mass and damping coefficients, in the order A33 B33 A35 B35 A53 B53 A55 B55.
COEFF_KEYS = ("A33", "B33", "A35", "B35", "A53", "B53", "A55", "B55")
#: The levers ``(q0, q1)`` of heave and pitch (bow down) on the section's heave: 1 and -xi
#: (:func:`radiation_matrix`).
HEAVE_PITCH_LEVERS = (np.array([[1.0], [0.0]]), np.array([[0.0], [-1.0]]))
#: The sway-roll-yaw added-mass and damping coefficients about G, rows and columns in the order 2, 4, 6.
LATERAL_KEYS = tuple(f"{c}{i}{j}" for i in (2, 4, 6) for j in (2, 4, 6) for c in "AB")


def strip_coefficients(
    xi: np.ndarray,
    dx: np.ndarray,
    a33: np.ndarray,
    b33: np.ndarray,
    omega_e: np.ndarray,
    speed: float,
    transom: tuple[float, np.ndarray, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """Whole-vessel heave/pitch added mass and damping by STF strip theory (module docstring's table).

    Parameters
    ----------
    xi : array_like, shape (n_sec,)
        Section positions relative to the centre of gravity, x - x_G, m.
    dx : array_like, shape (n_sec,)
        Strip lengths, m (midpoint rule).
    a33, b33 : array_like, shape (n_sec, n_freq)
        Sectional heave added mass (kg/m) and damping (kg/(m s)) of the whole
        vessel's cross-section (both demihulls for a catamaran), at |omega_e|.
    omega_e : array_like, shape (n_freq,)
        Encounter frequency, rad/s (nonzero; may be negative).
    speed : float
        Forward speed U, m/s.
    transom : (xi_A, a_A, b_A), optional
        Transom position relative to G (m) and its sectional a33, b33, shape (n_freq,)
        (STF's end terms); None drops them.

    Returns
    -------
    dict
        ``A33 B33 A35 B35 A53 B53 A55 B55`` (each shape (n_freq,)), SI, about G,
        and ``T`` the complex (n_freq, 2, 2) matrix with F_rad = T eta,
        T = omega_e^2 A - i omega_e B.
    """
    w = np.asarray(omega_e, float)
    m = (np.asarray(a33, float) - 1j * np.asarray(b33, float) / w[None, :])[..., None, None]
    end = None
    if transom is not None:
        xa, aa, ba = transom
        end = (xa, (np.asarray(aa, float) - 1j * np.asarray(ba, float) / w)[:, None, None])
    t = radiation_matrix(*HEAVE_PITCH_LEVERS, xi, dx, m, w, speed, end)
    return {"T": t, **coefficient_table(t, w, (3, 5))}


def transom_section(
    hull: Hull, sections: StripSections, *sectional: np.ndarray
) -> tuple[float, tuple[np.ndarray, ...]]:
    """The transom section's sectional values: the aftmost wetted strip's, scaled by the transom/strip area ratio.

    Parameters
    ----------
    hull : Hull
        The hull the sections were cut from (cut again at ``sections.x_aft`` for the transom area).
    sections : StripSections
        Its strip sections.
    *sectional : ndarray, shape (n_sec, ...)
        Sectional quantities (added mass, damping, diffraction term, ...) per section.

    Returns
    -------
    x_aft : float
        The transom's position, m (hull frame).
    values : tuple of ndarray
        Each of ``sectional`` at the transom, shape (...).
    """
    idx = int(np.flatnonzero(~np.asarray(sections.empty))[0])
    a_strip = float(sections.area[idx])
    try:
        a_transom = cut_section(hull, sections.x_aft).area
    except HullInputError:  # pragma: no cover - the waterline was already checked
        a_transom = 0.0
    ratio = a_transom / a_strip if a_strip > 0 else 0.0
    return sections.x_aft, tuple(ratio * np.asarray(v)[idx] for v in sectional)


def lateral_levers() -> tuple[np.ndarray, np.ndarray]:
    """The levers ``Q(xi) = q0 + xi q1`` of the sway-roll-yaw modes (2, 4, 6) on the section modes (sway, roll).

    Sway eta2 and roll eta4 move every section alike; yaw eta6 (bow to port) moves the section at xi
    sideways by ``xi eta6``: the lateral displacement of a section is ``eta2 + xi eta6`` and its roll
    ``eta4`` (Salvesen, Tuck & Faltinsen 1970, sway-roll-yaw coefficients).

    Returns
    -------
    q0, q1 : ndarray, shape (3, 2)
    """
    q0 = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])
    q1 = np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0]])
    return q0, q1


def radiation_matrix(
    q0: np.ndarray,
    q1: np.ndarray,
    xi: np.ndarray,
    dx: np.ndarray,
    complex_added_mass: np.ndarray,
    omega_e: np.ndarray,
    speed: float,
    transom: tuple[float, np.ndarray] | None = None,
) -> np.ndarray:
    """The radiation matrix T (F_rad = T eta) of any set of modes by STF strip theory with forward speed.

    A vessel mode j moves section mode s by the lever ``Q_js(xi) = q0_js + xi q1_js`` (heave-pitch:
    heave 1, pitch -xi on the section's heave; :func:`lateral_levers` for sway-roll-yaw). The
    section's normal velocity relative to the water is ``V = (i omega_e - U d/dx) Q^T eta`` (the
    U term is the steady stream seen by the rotated hull, STF's m_j term of the body condition),
    the sectional force ``f = -(i omega_e - U d/dx)(m V)`` with ``m = a - i b / omega_e``, and the
    vessel's force ``F_j = int Q_j f dx``. Integrating the x-derivative by parts (the forward end
    carries no section) gives, with ``P = -i omega_e Q - U q1`` and ``D = i omega_e Q - U q1``,

        T = sum_strips dx P m D^T  -  U Q_A m_A D_A^T

    (subscript A: the transom, STF's end terms). For heave-pitch this is the table of
    :func:`strip_coefficients`; for sway-roll-yaw it gives STF's A22 = int a22,
    A26 = int xi a22 + (U / w^2) B22^0, A62 = int xi a22 - (U / w^2) B22^0,
    A66 = int xi^2 a22 + (U^2 / w^2) A22^0 and their roll and damping counterparts.

    Parameters
    ----------
    q0, q1 : array_like, shape (n_modes, n_sm)
        Levers of the vessel modes on the section modes.
    xi, dx : array_like, shape (n_sec,)
        Section positions relative to G and strip lengths, m.
    complex_added_mass : array_like, shape (n_sec, n_freq, n_sm, n_sm)
        ``a - i b / omega_e`` of every section (whole vessel), SI per unit length.
    omega_e : array_like, shape (n_freq,)
        Encounter frequency, rad/s (nonzero; may be negative).
    speed : float
        Forward speed U, m/s.
    transom : (xi_A, m_A), optional
        The transom's position relative to G (m) and its complex added mass, shape (n_freq, n_sm, n_sm).

    Returns
    -------
    ndarray, complex, shape (n_freq, n_modes, n_modes)
    """
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    xi, dx = np.asarray(xi, float), np.asarray(dx, float)
    w = np.asarray(omega_e, float)[None, :, None, None]
    u = float(speed)
    lever = q0[None, None] + xi[:, None, None, None] * q1[None, None]  # (n_sec, 1, n_modes, n_sm)
    p = -1j * w * lever - u * q1
    d = 1j * w * lever - u * q1
    m = np.asarray(complex_added_mass, complex)
    t = np.einsum("s,sfjk,sfkl,sfil->fji", dx, p, m, d)
    if transom is not None:
        xa, ma = transom
        la = q0 + float(xa) * q1
        da = 1j * w[0] * la[None] - u * q1[None]  # (n_freq, n_modes, n_sm)
        t = t - u * np.einsum("jk,fkl,fil->fji", la, np.asarray(ma, complex), da)
    return t


def one_way_lever(
    q0: np.ndarray, q1: np.ndarray, xi: np.ndarray, dx: np.ndarray, one_way_added_mass: np.ndarray,
    xi_origin: np.ndarray, omega_e: np.ndarray, speed: float,
) -> np.ndarray:
    """The correction of the radiation matrix for the twin wave's part of the one-way scheme S3.

    In S3 (van 't Veer & Siregar 1995 eq. 2) the part of section j's force that the twin's wave
    brings is driven by the motion of the twin's section where that wave starts, at xi_o(j, omega_e)
    (:attr:`hullblend.hydrodynamics.SectionHydrodynamics.origin_x`), not by section j's own. Its
    normal velocity is ``D(xi_o) eta`` instead of ``D(xi_j) eta`` (:func:`radiation_matrix`), so

        Delta T = sum_strips dx P(xi_j) m_S3,twin (D(xi_o) - D(xi_j))^T,
        D(xi_o) - D(xi_j) = i omega_e (xi_o - xi_j) q1,

    zero for the modes that move every section alike (heave, sway, roll) and the pitch and yaw
    levers taken at the origin. At zero speed xi_o = xi_j (the opposite section) and Delta T = 0.

    Parameters
    ----------
    q0, q1 : array_like, shape (n_modes, n_sm)
        Levers of the vessel modes on the section modes.
    xi, dx : array_like, shape (n_sec,)
        Section positions relative to G and strip lengths, m.
    one_way_added_mass : array_like, shape (n_sec, n_freq, n_sm, n_sm)
        The twin wave's part ``a - i b / omega_e`` of the sections' complex added mass (whole vessel).
    xi_origin : array_like, shape (n_sec, n_freq)
        x - x_G of the origin of each section's twin wave (NaN: none), m.
    omega_e : array_like, shape (n_freq,)
        Encounter frequency, rad/s.
    speed : float
        Forward speed U, m/s.

    Returns
    -------
    ndarray, complex, shape (n_freq, n_modes, n_modes)
    """
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    xi, dx = np.asarray(xi, float), np.asarray(dx, float)
    w = np.asarray(omega_e, float)
    xo = np.asarray(xi_origin, float)
    shift = np.where(np.isfinite(xo), xo - xi[:, None], 0.0)  # (n_sec, n_freq)
    lever = q0[None, None] + xi[:, None, None, None] * q1[None, None]
    p = -1j * w[None, :, None, None] * lever - float(speed) * q1
    dd = (1j * w[None, :] * shift)[..., None, None] * q1[None, None]  # (n_sec, n_freq, n_modes, n_sm)
    return np.einsum("s,sfjk,sfkl,sfil->fji", dx, p, np.asarray(one_way_added_mass, complex), dd)


def coefficient_table(t: np.ndarray, omega_e: np.ndarray, names: tuple[int, ...]) -> dict[str, np.ndarray]:
    """``A_ij = Re T_ij / w^2`` and ``B_ij = -Im T_ij / w`` of a radiation matrix, keyed ``"A24"``, ``"B66"``, ...

    Parameters
    ----------
    t : ndarray, complex, shape (n_freq, n, n)
        Radiation matrix (:func:`radiation_matrix`).
    omega_e : ndarray, shape (n_freq,)
        Encounter frequency, rad/s.
    names : tuple of int, length n
        The modes' numbers, e.g. (2, 4, 6).

    Returns
    -------
    dict of ndarray, shape (n_freq,)
    """
    w = np.asarray(omega_e, float)[:, None, None]
    added, damp = t.real / w**2, -t.imag / w
    out = {}
    for a, i in enumerate(names):
        for b, j in enumerate(names):
            out[f"A{i}{j}"] = added[:, a, b]
            out[f"B{i}{j}"] = damp[:, a, b]
    return out


def strip_terms(
    vessel: Vessel, freq: EncounterFrequencies, levers: tuple[np.ndarray, np.ndarray], complex_added_mass: np.ndarray,
    fk: np.ndarray, h: np.ndarray, *, one_way: np.ndarray | None, origin_x: np.ndarray | None, transom_terms: bool,
    rho: float,
) -> tuple[np.ndarray, np.ndarray]:
    """The radiation matrix and the exciting force of one set of modes: what heave-pitch and sway-roll-yaw share.

    The sectional excitation takes the incident wave's phase ``e^{-ik xi cos beta}`` at each section (zero at
    empty ones); :func:`radiation_matrix` and :func:`hullblend.seakeeping.excitation.exciting_force` integrate
    them along the hull, with the transom's terms (:func:`transom_section`) when asked, and the twin wave's
    part moves with its origin's lever (:func:`one_way_lever`, the one-way scheme S3).

    Parameters
    ----------
    vessel : Vessel
        The vessel (sections, hull and G).
    freq : EncounterFrequencies
        The frequencies and the heading.
    levers : (q0, q1), each (n_modes, n_sm)
        The vessel modes' levers on the section modes.
    complex_added_mass : (n_sec, n_freq, n_sm, n_sm) complex
        ``a - i b / omega_e`` of every section (whole vessel, about G).
    fk, h : (n_sec, n_freq, n_sm) complex
        Sectional Froude-Krylov force and diffraction term, without the phase.
    one_way : (n_sec, n_freq, n_sm, n_sm) complex or None
        The twin wave's part of ``complex_added_mass`` (one-way scheme).
    origin_x : (n_sec, n_freq) or None
        x of that wave's origin, m (hull frame).
    transom_terms : bool
        Include STF's transom (end) terms.
    rho : float
        Water density, kg/m^3.

    Returns
    -------
    t : (n_freq, n_modes, n_modes) complex, F_rad = t eta.
    force : (n_freq, n_modes) complex, per m of wave amplitude.
    """
    from .excitation import exciting_force

    sections, lcg = vessel.sections, vessel.body.lcg
    xi = np.asarray(sections.x) - lcg
    w = freq.omega_signed
    phase = np.exp(-1j * freq.k[None, :] * xi[:, None] * freq.cos_beta)[..., None]
    empty = np.asarray(sections.empty)[:, None, None]
    fk = np.where(empty, 0.0, fk * phase)
    h = np.where(empty, 0.0, h * phase)
    radiation_end = force_end = None
    if transom_terms:
        x_a, (m_a, h_a) = transom_section(vessel.hull, sections, complex_added_mass, h)
        radiation_end, force_end = (x_a - lcg, m_a), (x_a - lcg, h_a)
    t = radiation_matrix(*levers, xi, sections.dx, complex_added_mass, w, freq.speed, radiation_end)
    if one_way is not None:
        t = t + one_way_lever(*levers, xi, sections.dx, one_way, origin_x - lcg, w, freq.speed)
    return t, exciting_force(*levers, fk, h, xi, sections.dx, w, freq.speed, rho, force_end)
