"""Wave excitation of heave and pitch: Froude-Krylov and diffraction (STF "exciting forces").

Salvesen, Tuck & Faltinsen (1970, "STF"). Froude-Krylov ``f_FK(x) = -int_C p0 n3 dl``
with the incident pressure ``p0 = rho g A e^{kz} e^{-ik(xi cos beta + y sin beta)}``,
integrated exactly over each straight segment (:func:`froude_krylov_sectional`).
Diffraction by the STF/Haskind sectional relation: the 2D diffraction potential
satisfies ``d phi7/dn = -d phi0/dn`` and, by Green's theorem with the heave
radiation potential psi3 (per unit velocity, at the encounter frequency),
``int_C phi7 n3 dl = -A h3(x)`` with
``h3 = i omega0 e^{-ik xi cos beta} int_C psi3 e^{kz} e^{-ik y sin beta} (n3 - i sin beta n2) dl``
(:func:`diffraction_sectional`). With the forward-speed terms
``F3D = -rho A [i omega_e int h3 dx + U h3_A]``,
``F5D = rho A [int (i omega_e xi + U) h3 dx + U xi_A h3_A]`` (:func:`heave_pitch_force`).

For a catamaran both demihulls are summed (the port one at y = +S/2 and its
mirror twin): heave and pitch see the part of the incident wave symmetric
across the two, ``2 cos(k Y sin beta)`` with Y = S/2 + y (and its sine
counterpart on n2 in the diffraction term).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..conventions import TOL

if TYPE_CHECKING:  # pragma: no cover
    from ..hydrodynamics import SectionHydrodynamics
    from .condition import EncounterFrequencies

__all__ = [
    "froude_krylov_sectional",
    "diffraction_sectional",
    "sectional_excitation",
    "outward_normals",
    "heave_pitch_force",
    "mode_excitation",
    "solved_excitation",
    "exciting_force",
    "surge_yaw_sectional",
]


def _segment_exponential(p0: np.ndarray, p1: np.ndarray, k: np.ndarray, ky: np.ndarray, y_shift: float) -> np.ndarray:
    """Exact integral of exp(k z - i ky (y + y_shift)) along straight segments.

    p0, p1: (..., n_pan, 2) segment ends (y, z); k, ky: broadcastable (..., 1) wave numbers.
    Returns (..., n_pan) complex: ``L (e^{E1} - e^{E0}) / (E1 - E0)`` (its limit ``L e^{E}`` when E1 = E0).
    """
    length = np.hypot(p1[..., 0] - p0[..., 0], p1[..., 1] - p0[..., 1])
    if not np.any(ky):  # head and following seas: a real exponent (the same formulas, half the work)
        e0, e1 = k * p0[..., 1], k * p1[..., 1]
    else:
        e0 = k * p0[..., 1] - 1j * ky * (p0[..., 0] + y_shift)
        e1 = k * p1[..., 1] - 1j * ky * (p1[..., 0] + y_shift)
    x0, x1 = np.exp(e0), np.exp(e1)
    d = e1 - e0
    small = np.abs(d) < TOL.seakeeping.exponent_series
    # second-order mean for nearly constant exponent (error O(d^3)), exact quotient otherwise
    near = 0.5 * (x0 + x1) * (1.0 - d * d / 12.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        far = (x1 - x0) / np.where(small, 1.0, d)
    return (length * np.where(small, near, far)).astype(complex, copy=False)


def _panel_ends(midpoints: np.ndarray, normals: np.ndarray, lengths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Panel end points (y, z) from midpoints, unit normals and lengths (orientation irrelevant here)."""
    mid = np.asarray(midpoints, float)
    nrm = np.asarray(normals, float)
    tang = np.stack([nrm[..., 1], -nrm[..., 0]], axis=-1)
    half = 0.5 * np.asarray(lengths, float)[..., None] * tang
    return mid - half, mid + half


def _froude_krylov_integral(
    p0: np.ndarray, p1: np.ndarray, n3: np.ndarray, k: np.ndarray, heading_deg: float, separation: float | None,
) -> np.ndarray:
    """``sum_sigma int_C e^{kz} K_sigma n3 dl`` per section, the heave Froude-Krylov panel integral.

    The incident exponential ``K = e^{-ik Y sin beta}`` of each demihull sigma (the hull itself,
    and for a twin also its mirror, Y = S/2 + y) integrated exactly along every segment; in head
    and following seas the mirror's exponential equals the port one's and is not recomputed.
    p0, p1: (n_sec, 1, n_pan, 2) segment ends; n3: (n_sec, 1, n_pan) normals out of the hull.
    Returns (n_sec, n_freq).
    """
    kk = np.asarray(k, float)[None, :, None]
    sb = math.sin(math.radians(heading_deg))
    sb = 0.0 if abs(sb) < TOL.seakeeping.head_seas_sine else sb
    if separation is None:
        return np.sum(_segment_exponential(p0, p1, kk, kk * sb, 0.0) * n3, axis=-1)
    s2 = 0.5 * separation
    ex_p = _segment_exponential(p0, p1, kk, kk * sb, s2)
    ex_m = ex_p if sb == 0.0 else _segment_exponential(p0, p1, kk, -kk * sb, s2)
    return np.sum((ex_p + ex_m) * n3, axis=-1)


def sectional_excitation(
    potential: np.ndarray, midpoints: np.ndarray, normals: np.ndarray, lengths: np.ndarray, omega0: np.ndarray,
    k: np.ndarray, heading_deg: float, rho: float, g: float, separation: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Sectional heave Froude-Krylov force and STF/Haskind diffraction term on the section solver's panels.

    :func:`mode_excitation` of the heave mode alone; the first result equals :func:`froude_krylov_sectional`
    on the panels' nodes, the second :func:`diffraction_sectional`.

    Parameters
    ----------
    potential : (n_sec, n_freq, n_pan) complex
        Heave radiation potential psi3 on the panels, m^2/s per m/s.
    midpoints, normals : (n_sec, n_pan, 2)
        Panel midpoints (y, z) and unit normals out of the hull.
    lengths : (n_sec, n_pan)
        Panel lengths, m.
    omega0, k : (n_freq,)
        Wave frequency (rad/s) and number (rad/m).
    heading_deg : float
        Wave heading, deg.
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).
    separation : float, optional
        Centre spacing S of a catamaran, m.

    Returns
    -------
    fk : (n_sec, n_freq) complex, N/m^2 per m of wave amplitude (whole vessel, without e^{-ik xi cos beta}).
    h3 : (n_sec, n_freq) complex, m^2/s (whole vessel, without e^{-ik xi cos beta}).
    """
    fk, h = mode_excitation(np.asarray(potential)[:, :, None], midpoints, normals, lengths, omega0, k, heading_deg,
                            rho, g, ("heave",), separation)
    return fk[..., 0], h[..., 0]


def _node_segments(y_nodes: np.ndarray, z_nodes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Segment ends p0, p1 (n_sec, 1, n_seg, 2) of contours given by nodes, and n3 of the normal out of the hull.

    Nodes starboard waterline -> keel -> port waterline: ``n = (t_z, -t_y) / |t|`` (0 on zero-length segments).
    """
    p = np.stack([np.asarray(y_nodes, float), np.asarray(z_nodes, float)], axis=-1)  # (ns, nn, 2)
    p0, p1 = p[:, None, :-1, :], p[:, None, 1:, :]
    t = p1 - p0
    length = np.hypot(t[..., 0], t[..., 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        n3 = np.where(length > 0, -t[..., 0] / np.where(length > 0, length, 1.0), 0.0)
    return p0, p1, n3


def froude_krylov_sectional(
    y_nodes: np.ndarray, z_nodes: np.ndarray, k: np.ndarray, heading_deg: float, rho: float, g: float,
    separation: float | None = None,
) -> np.ndarray:
    """Sectional Froude-Krylov heave force per unit wave amplitude, whole vessel, N/m^2, from contour nodes.

    ``f = -rho g int_C e^{kz} K(y) n3 dl`` with K = e^{-ik y sin beta} (monohull) or
    ``2 cos(k (S/2 + y) sin beta)`` (twin: the port demihull at +S/2 and its mirror),
    n the normal out of the hull; exact on every straight segment. The factor
    e^{-ik xi cos beta} is NOT included.

    Parameters
    ----------
    y_nodes, z_nodes : (n_sec, n_nodes)
        Contour nodes, starboard waterline -> keel -> port waterline (z relative to the waterline), m.
    k : (n_freq,)
        Wave numbers, rad/m.
    heading_deg : float
        Wave heading, deg.
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).
    separation : float, optional
        Centre spacing S of a catamaran, m.

    Returns
    -------
    ndarray, shape (n_sec, n_freq), complex.
    """
    p0, p1, n3 = _node_segments(y_nodes, z_nodes)
    return -rho * g * _froude_krylov_integral(p0, p1, n3, k, heading_deg, separation)


def diffraction_sectional(
    potential: np.ndarray, midpoints: np.ndarray, normals: np.ndarray, lengths: np.ndarray, omega0: np.ndarray,
    k: np.ndarray, heading_deg: float, separation: float | None = None,
) -> np.ndarray:
    """STF/Haskind sectional diffraction term h3 (without the factor e^{-ik xi cos beta}), m^2/s.

    ``h3 = i omega0 sum_sigma int_C psi3 e^{kz} e^{-i sigma k Y sin beta} (n3 - i sigma sin beta n2) dl``
    (sigma = +1 the hull itself; for a twin also sigma = -1, the mirror demihull; Y = S/2 + y),
    psi3 the heave radiation potential per unit velocity, constant on each panel, the exponential
    integrated exactly along each panel: the second result of :func:`sectional_excitation`, whose
    parameters these are (potential, midpoints, normals, lengths, omega0, k, heading_deg, separation).

    Returns
    -------
    ndarray, shape (n_sec, n_freq), complex.
    """
    return sectional_excitation(potential, midpoints, normals, lengths, omega0, k, heading_deg, 1.0, 1.0,
                                separation)[1]


def outward_normals(midpoints: np.ndarray, normals: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """The panel normals turned, section by section, to point out of the hull (into the water).

    A section's normals point outward when the flux ``sum (r - c) . n L`` of the panel midpoints
    r about the contour's centroid c is >= 0 (the divergence theorem: twice the enclosed area).

    Parameters
    ----------
    midpoints, normals : (n_sec, n_pan, 2)
        Panel midpoints (y, z) and unit normals of either orientation.
    lengths : (n_sec, n_pan)
        Panel lengths, m.

    Returns
    -------
    ndarray, shape (n_sec, n_pan, 2)
    """
    mid, nrm, lng = (np.asarray(v) for v in (midpoints, normals, lengths))
    c = np.sum(mid * lng[..., None], axis=1) / np.maximum(np.sum(lng, axis=1), 1e-300)[:, None]
    flux = np.sum(np.sum((mid - c[:, None, :]) * nrm, axis=-1) * lng, axis=1)
    return nrm * np.where(flux >= 0, 1.0, -1.0)[:, None, None]


def heave_pitch_force(
    fk: np.ndarray, h3: np.ndarray, xi: np.ndarray, dx: np.ndarray, omega_e: np.ndarray, speed: float, rho: float,
    transom: tuple[float, np.ndarray] | None = None,
) -> np.ndarray:
    """Heave force and pitch moment per unit wave amplitude: the sectional terms integrated along the hull.

    ``F3 = int f_FK dx - rho [i omega_e int h3 dx + U h3_A]``,
    ``F5 = -int xi f_FK dx + rho [int (i omega_e xi + U) h3 dx + U xi_A h3_A]`` (STF; module docstring).

    Parameters
    ----------
    fk, h3 : (n_sec, n_freq) complex
        Sectional Froude-Krylov force (N/m^2) and diffraction term (m^2/s), with their e^{-ik xi cos beta}.
    xi, dx : (n_sec,)
        Section positions relative to G and strip lengths, m.
    omega_e : (n_freq,)
        Encounter frequency, rad/s (nonzero).
    speed : float
        Forward speed U, m/s.
    rho : float
        Water density, kg/m^3.
    transom : (xi_A, h3_A), optional
        The transom's position relative to G (m) and its h3, shape (n_freq,); None drops the end terms.

    Returns
    -------
    ndarray, shape (n_freq, 2), complex
        F3 (N/m) and F5 (N m/m).
    """
    from .strip import HEAVE_PITCH_LEVERS

    end = None if transom is None else (transom[0], np.asarray(transom[1])[:, None])
    return exciting_force(*HEAVE_PITCH_LEVERS, np.asarray(fk)[..., None], np.asarray(h3)[..., None], xi, dx,
                          np.asarray(omega_e, float), speed, rho, end)


def _mode_normals(mid: np.ndarray, nrm: np.ndarray, modes: tuple[str, ...], y_shift: float) -> np.ndarray:
    """Generalised normals (n_sec, n_pan, n_sm) of the section modes at the panel midpoints.

    Sway n2, heave n3, roll about the configuration's (0, 0) (the twin's centreline at the waterline)
    ``(y + y_shift) n3 - z n2`` (the solver's own, :func:`hullblend.hydrodynamics.layout.mode_normals`).
    """
    y, z, n2, n3 = mid[..., 0] + y_shift, mid[..., 1], nrm[..., 0], nrm[..., 1]
    cols = {"sway": n2, "heave": n3, "roll": y * n3 - z * n2}
    return np.stack([cols[m] for m in modes], axis=-1)


def mode_excitation(
    potential: np.ndarray, midpoints: np.ndarray, normals: np.ndarray, lengths: np.ndarray, omega0: np.ndarray,
    k: np.ndarray, heading_deg: float, rho: float, g: float, modes: tuple[str, ...],
    separation: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Sectional Froude-Krylov force and STF/Haskind diffraction term of any section modes, whole vessel.

    For a section mode s of generalised normal N_s (sway n2, heave n3, roll ``y n3 - z n2`` about the
    configuration's centreline at the waterline) and radiation potential psi_s:
    ``f_FK,s = -rho g sum_sigma eps_s^sigma int_C e^{kz} e^{-ik Y_sigma sin beta} N_s dl`` and
    ``h_s = i omega0 sum_sigma eps_s^sigma int_C psi_s e^{kz} e^{-ik Y_sigma sin beta} (n3 - i sigma sin beta n2) dl``
    (Salvesen, Tuck & Faltinsen 1970; Haskind's relation for the diffraction part), summed over
    the port (demi)hull (sigma = +1, Y = S/2 + y) and, for a catamaran, its mirror (sigma = -1,
    eps_s = +1 heave, -1 sway and roll: the mirror's normal and potential of an antisymmetric
    motion change sign). The exponential is integrated exactly along each panel and the roll
    arm taken at the panel's midpoint (second order in the panel length). The factor
    e^{-ik xi cos beta} is not included. :func:`sectional_excitation` is its heave mode alone.

    Parameters
    ----------
    potential : (n_sec, n_freq, n_sm, n_pan) complex
        Radiation potentials of the section modes on the panels, per unit velocity.
    midpoints, normals : (n_sec, n_pan, 2)
        Panel midpoints (y, z; z relative to the waterline) and unit normals out of the hull, m.
    lengths : (n_sec, n_pan)
        Panel lengths, m.
    omega0, k : (n_freq,)
        Wave frequency (rad/s) and number (rad/m).
    heading_deg : float
        Wave heading, deg.
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).
    modes : tuple of {"sway", "heave", "roll"}
        The section modes, in the order of ``potential``'s third axis.
    separation : float, optional
        Centre spacing S of a catamaran, m.

    Returns
    -------
    fk : (n_sec, n_freq, n_sm) complex, N/m^2 (sway), N m/m^2 (roll) per m of wave amplitude.
    h : (n_sec, n_freq, n_sm) complex, m^2/s (sway, heave), m^3/s (roll).
    """
    from ..hydrodynamics import MODES

    p0, p1 = _panel_ends(midpoints, normals, lengths)
    p0, p1 = p0[:, None], p1[:, None]
    nrm = np.asarray(normals, float)
    n2, n3 = nrm[:, None, :, 0], nrm[:, None, :, 1]
    kk = np.asarray(k, float)[None, :, None]
    sb = math.sin(math.radians(heading_deg))
    sb = 0.0 if abs(sb) < TOL.seakeeping.head_seas_sine else sb
    shift = 0.0 if separation is None else 0.5 * separation
    normal = _mode_normals(np.asarray(midpoints, float), nrm, modes, shift)[:, None]  # (ns, 1, np, nsm)
    psi = np.asarray(potential)
    ex_p = _segment_exponential(p0, p1, kk, kk * sb, shift)
    fk = np.einsum("sfp,sfpm->sfm", ex_p, normal)
    h = np.einsum("sfmp,sfp->sfm", psi, ex_p * (n3 - 1j * sb * n2))
    if separation is not None:
        eps = np.array([MODES[m] for m in modes], float)
        # head and following seas: the mirror's exponential is the port one's
        ex_m = ex_p if sb == 0.0 else _segment_exponential(p0, p1, kk, -kk * sb, shift)
        fk = fk + eps * np.einsum("sfp,sfpm->sfm", ex_m, normal)
        h = h + eps * np.einsum("sfmp,sfp->sfm", psi, ex_m * (n3 + 1j * sb * n2))
    return -rho * g * fk, 1j * np.asarray(omega0, float)[None, :, None] * h


def exciting_force(
    q0: np.ndarray, q1: np.ndarray, fk: np.ndarray, h: np.ndarray, xi: np.ndarray, dx: np.ndarray,
    omega_e: np.ndarray, speed: float, rho: float, transom: tuple[float, np.ndarray] | None = None,
) -> np.ndarray:
    """The exciting force of any set of vessel modes: sectional terms integrated along the hull (STF).

    ``F_j = int Q_j f_FK dx + rho [int P_j h dx - U Q_j,A h_A]`` with the levers ``Q = q0 + xi q1``
    of :func:`hullblend.seakeeping.strip.radiation_matrix` and ``P = -i omega_e Q - U q1``
    (the diffraction pressure's forward-speed operator integrated by parts, as for the radiation
    force). For heave-pitch this is :func:`heave_pitch_force`.

    Parameters
    ----------
    q0, q1 : (n_modes, n_sm)
        Levers of the vessel modes on the section modes.
    fk, h : (n_sec, n_freq, n_sm) complex
        Sectional Froude-Krylov force and diffraction term, with their e^{-ik xi cos beta}.
    xi, dx : (n_sec,)
        Section positions relative to G and strip lengths, m.
    omega_e : (n_freq,)
        Encounter frequency, rad/s (nonzero).
    speed : float
        Forward speed U, m/s.
    rho : float
        Water density, kg/m^3.
    transom : (xi_A, h_A), optional
        The transom's position relative to G (m) and its h, shape (n_freq, n_sm).

    Returns
    -------
    ndarray, complex, shape (n_freq, n_modes)
    """
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    xi, dx = np.asarray(xi, float), np.asarray(dx, float)
    w = np.asarray(omega_e, float)[None, :, None, None]
    lever = q0[None, None] + xi[:, None, None, None] * q1[None, None]
    p = -1j * w * lever - float(speed) * q1
    force = np.einsum("s,sjm,sfm->fj", dx, lever[:, 0], fk) + rho * np.einsum("s,sfjm,sfm->fj", dx, p, h)
    if transom is not None:
        xa, ha = transom
        force = force - rho * float(speed) * np.einsum("jm,fm->fj", q0 + float(xa) * q1, np.asarray(ha))
    return force


def surge_yaw_sectional(
    y_nodes: np.ndarray, z_nodes: np.ndarray, k: np.ndarray, heading_deg: float, rho: float, g: float,
    separation: float | None = None, n_lid: int = 16,
) -> np.ndarray:
    """Sectional yaw moment of the Froude-Krylov surge force, per unit wave amplitude, N m/m (whole vessel).

    The yaw moment ``M6 = -int_S p (x n2 - y n1) dS`` has, beside the sway forces' ``x f2`` of the strips, the
    surge forces' ``int_S p y n1 dS = int_V y dp/dx dV`` (Gauss's theorem over the hull, closed by the
    waterplane where n1 = 0): per unit length ``m6 = -i k cos beta rho g sum_sigma int_A Y e^{kz - ik Y sin beta} dA``
    with the incident pressure of :func:`froude_krylov_sectional`, summed over the (demi)hull and, for a
    catamaran, its mirror (Y = S/2 + y and -(S/2 + y)). Small for a monohull; for a catamaran the lever
    +-S/2 makes it cancel much of the sway forces' yaw moment (Newman 1977 sec. 6.17: the Froude-Krylov
    force of long waves is the pressure gradient over the volume, ``M6 ~ (int x^2 dV - int y^2 dV)``).
    The area integral by the divergence theorem, ``int_A f dA = (1/k) [int_C f n3 dl + int_lid f dy]``
    for ``f = Y e^{kz - ik Y sin beta}`` (d/dz f = k f; contour out of the hull, the waterline lid z = 0
    from the starboard to the port end), the exponential exact on every segment with Y at its midpoint,
    the lid by Gauss-Legendre. The factor e^{-ik xi cos beta} is not included.

    Parameters
    ----------
    y_nodes, z_nodes, k, heading_deg, rho, g, separation
        As for :func:`froude_krylov_sectional` (contour nodes, m; wave numbers > 0, rad/m; heading, deg;
        density, kg/m^3; gravity, m/s^2; catamaran centre spacing, m).
    n_lid : int
        Gauss-Legendre points on the lid.

    Returns
    -------
    ndarray, shape (n_sec, n_freq), complex.
    """
    kk = np.asarray(k, float)
    sb = math.sin(math.radians(heading_deg))
    sb = 0.0 if abs(sb) < TOL.seakeeping.head_seas_sine else sb
    cb = math.cos(math.radians(heading_deg))
    shift = 0.0 if separation is None else 0.5 * separation
    y = np.asarray(y_nodes, float)
    p0, p1, n3 = _node_segments(y_nodes, z_nodes)
    y_mid = 0.5 * (p0[..., 0] + p1[..., 0]) + shift
    gy, gw = np.polynomial.legendre.leggauss(n_lid)
    ya, yb = y[:, 0] + shift, y[:, -1] + shift  # the lid, from the starboard to the port waterline end
    y_lid = 0.5 * (ya + yb)[:, None] + 0.5 * (yb - ya)[:, None] * gy[None, :]  # (n_sec, n_lid)
    kcol = kk[None, :, None]

    def area_integral(sign: float) -> np.ndarray:  # int_A Y e^{kz - i sign k Y sin beta} dA, (n_sec, n_freq)
        ex = _segment_exponential(p0, p1, kcol, sign * kcol * sb, shift)
        contour = np.sum(y_mid * ex * n3, axis=-1)
        lid = 0.5 * (yb - ya)[:, None] * np.sum(gw * y_lid[:, None, :] * np.exp(-1j * sign * kcol * sb
                                                                                 * y_lid[:, None, :]), axis=-1)
        return (contour + lid) / kk[None, :]

    total = area_integral(1.0)
    if separation is not None:
        total = total - area_integral(-1.0)
    return -1j * kk[None, :] * cb * rho * g * total


def solved_excitation(hyd: SectionHydrodynamics, freq: EncounterFrequencies, separation: float | None, rho: float,
                      g: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`mode_excitation` of every mode the section solver solved, at one heading, once for all sets of modes.

    The potentials are conjugated where the encounter frequency is negative (real signals), and the
    panel normals turned out of the hull (:func:`outward_normals`).

    Parameters
    ----------
    hyd : SectionHydrodynamics
        The section solver's result at ``freq.omega_solve``.
    freq : EncounterFrequencies
        The frequencies and the heading.
    separation : float or None
        Centre spacing of a catamaran, m.
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).

    Returns
    -------
    fk, h : (n_sec, n_freq, n_modes) complex, in the order of ``hyd.modes`` (whole vessel, without
        e^{-ik xi cos beta}).
    """
    psi = np.asarray(hyd.potential)
    psi = np.where(freq.negative[None, :, None, None], np.conj(psi), psi)
    normals = outward_normals(np.asarray(hyd.midpoints), np.asarray(hyd.normals), np.asarray(hyd.lengths))
    return mode_excitation(psi, hyd.midpoints, normals, hyd.lengths, freq.omega0, freq.k, freq.heading_deg, rho, g,
                           tuple(hyd.modes), separation)
