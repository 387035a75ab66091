"""Strip theory with forward speed: heave and pitch of monohulls and catamarans in regular waves.

The method is that of Salvesen, Tuck & Faltinsen (1970, "Ship motions and sea
loads", Trans. SNAME 78; "STF" below), as used for catamarans by Pien & Lee
(1972, seed 000, Table 1) and Doctors (1996, seed 004), with the twin-hull
section coefficients of :mod:`hullblend.hydrodynamics` (Frank close-fit;
interaction schemes S0 "none" and S2 "2d" of van 't Veer & Siregar 1995,
seed 002).

Conventions (``docs/conventions.md``)
-------------------------------------
x forward, y to port, z up; heading beta = 180 deg head seas, 0 following,
90 beam seas from starboard; time factor e^{+i omega_e t}. Heave eta3 is up;
pitch eta5 is the rotation about +y (port), i.e. **bow down** positive, so the
vertical displacement at x is ``eta3 - (x - x_G) eta5``. The incident wave
``zeta = A exp(i(omega_e t - k xi cos beta - k y sin beta))``, xi = x - x_G, has
its crest at the centre of gravity at t = 0: phases are relative to it.
The encounter frequency is ``omega_e = omega0 - k U cos beta`` (k = omega0^2/g).

Strip integrals (STF 1970, table of heave/pitch coefficients; Pien & Lee 1972, Table 1)
----------------------------------------------------------------------------
With the sectional complex added mass ``m(x) = a33(x) - i b33(x)/omega_e``
(per unit length, whole vessel), the section's vertical velocity
``V = i omega_e eta3 + (U - i omega_e xi) eta5`` (the U eta5 term is the
steady stream seen by the pitched hull, STF's m_j term of the body condition), and the pressure
``-rho (i omega_e - U d/dx) phi``, the radiation force is
``F3 = -i omega_e int m V dx - U m_A V_A`` and the pitch moment
``F5 = i omega_e int xi m V dx + U int m V dx + U xi_A m_A V_A``
(integration by parts along x; subscript A: the aftmost section, the transom).
Writing ``F = T eta`` and ``T = omega_e^2 A - i omega_e B`` gives

    A33 = int a - (U/w^2) b_A                    B33 = int b + U a_A
    A35 = -int xi a - (U/w^2) B0 + (U/w^2) xi_A b_A - (U^2/w^2) a_A
    B35 = -int xi b + U A0 - U xi_A a_A - (U^2/w^2) b_A
    A53 = -int xi a + (U/w^2) B0 + (U/w^2) xi_A b_A
    B53 = -int xi b - U A0 - U xi_A a_A
    A55 = int xi^2 a + (U^2/w^2) A0 - (U/w^2) xi_A^2 b_A + (U^2/w^2) xi_A a_A
    B55 = int xi^2 b + (U^2/w^2) B0 + U xi_A^2 a_A + (U^2/w^2) xi_A b_A

(A0 = int a, B0 = int b, w = omega_e), STF's Table 1 with the transom ("end")
terms in the pitch-heave couplings evaluated consistently with the
derivation above. The terms with subscript A are the transom terms (STF,
"transom stern"), off unless ``transom_terms=True``; the transom section's
coefficients are those of the aftmost strip scaled by the ratio of the transom
area (the hull cut at ``x_aft``) to that strip's area.

Exciting force (STF, "exciting forces": Froude-Krylov and diffraction)
----------------------------------------------------------------------
Froude-Krylov ``f_FK(x) = -int_C p0 n3 dl`` with the incident pressure
``p0 = rho g A e^{kz} e^{-ik(xi cos beta + y sin beta)}``, integrated exactly
over each straight segment. Diffraction by the STF/Haskind sectional relation:
the 2D diffraction potential satisfies ``d phi7/dn = -d phi0/dn`` and, by
Green's theorem with the heave radiation potential psi3 (per unit velocity, at
the encounter frequency), ``int_C phi7 n3 dl = -A h3(x)`` with
``h3 = i omega0 e^{-ik xi cos beta} int_C psi3 e^{kz} e^{-ik y sin beta} (n3 - i sin beta n2) dl``.
With the forward-speed terms ``F3D = -rho A [i omega_e int h3 dx + U h3_A]``,
``F5D = rho A [int (i omega_e xi + U) h3 dx + U xi_A h3_A]``.
For a catamaran both demihulls are summed (the port one at y = +S/2 and its
mirror twin): heave and pitch see the part of the incident wave symmetric
across the two, ``2 cos(k Y sin beta)`` with Y = S/2 + y (and its sine
counterpart on n2 in the diffraction term).

Equations of motion
-------------------
``[-omega_e^2 (M + A) + i omega_e B + C] eta = F`` about the centre of gravity,
M = diag(m, m (kyy L)^2), m = rho * volume (two demihulls for a catamaran);
C33 = rho g A_wp, C35 = C53 = -rho g A_wp (x_F - x_G),
C55 = rho g [I_L(G) + V (z_B - z_G)] (STF's restoring coefficients, with the BG term).

Supplemental damping (Pien & Lee 1972, sec. "supplemental damping"): optional,
off by default; ``supplemental_damping = zeta`` adds ``2 zeta sqrt((M33 + A33)
C33)`` to B33 and ``2 zeta sqrt((M55 + A55) C55)`` to B55 (a fraction of the
critical damping), reported in ``settings``.

Frequencies of (near) zero encounter frequency (``|omega_e| sqrt(L/g) < 0.05``,
possible in following seas), an ill-conditioned 2x2 system, or a section the
solver flagged are flagged; their values stay finite. Negative encounter
frequencies are handled by the symmetry of real signals (sectional
coefficients of |omega_e|, complex potentials conjugated).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from .errors import HullInputError
from .geometry import Hull, cut_section, read_only
from .hydrostatics import hydrostatics
from .sections import StripSections, strip_sections

__all__ = [
    "MotionResponse",
    "seakeeping",
    "strip_coefficients",
    "restoring_coefficients",
    "solve_heave_pitch",
    "froude_krylov_sectional",
    "diffraction_sectional",
    "sectional_excitation",
    "INTERACTIONS",
]

log = logging.getLogger(__name__)

#: Interaction schemes accepted (van 't Veer & Siregar 1995): S0, S2, S3 (not yet).
INTERACTIONS = ("none", "2d", "one-way")

#: |omega_e| sqrt(L/g) below which a frequency is flagged as (near) zero encounter frequency.
MIN_ENCOUNTER_ND = 0.05

_COEFF_KEYS = ("A33", "B33", "A35", "B35", "A53", "B53", "A55", "B55")


_ro = read_only


# =================================================================== kernels
def strip_coefficients(
    xi: np.ndarray,
    dx: np.ndarray,
    a33: np.ndarray,
    b33: np.ndarray,
    omega_e: np.ndarray,
    speed: float,
    transom: tuple[float, np.ndarray, np.ndarray] | None = None,
) -> dict[str, np.ndarray]:
    """Whole-vessel heave/pitch added mass and damping by STF strip theory.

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
        T = omega_e^2 A - i omega_e B (module docstring).
    """
    xi = np.asarray(xi, float)
    dx = np.asarray(dx, float)
    w = np.asarray(omega_e, float)
    m = np.asarray(a33, float) - 1j * np.asarray(b33, float) / w[None, :]
    wdx = dx[:, None]
    i0 = np.sum(m * wdx, axis=0)
    i1 = np.sum(m * (xi[:, None] * wdx), axis=0)
    i2 = np.sum(m * (xi[:, None] ** 2 * wdx), axis=0)
    u = float(speed)
    t = np.zeros((w.size, 2, 2), complex)
    t[:, 0, 0] = w**2 * i0
    t[:, 0, 1] = -1j * w * u * i0 - w**2 * i1
    t[:, 1, 0] = -(w**2) * i1 + 1j * w * u * i0
    t[:, 1, 1] = w**2 * i2 + u**2 * i0
    if transom is not None:
        xa, aa, ba = transom
        ma = np.asarray(aa, float) - 1j * np.asarray(ba, float) / w
        t[:, 0, 0] += -1j * w * u * ma
        t[:, 0, 1] += -(u**2) * ma + 1j * w * u * xa * ma
        t[:, 1, 0] += 1j * w * u * xa * ma
        t[:, 1, 1] += u**2 * xa * ma - 1j * w * u * xa**2 * ma
    added = t.real / (w**2)[:, None, None]
    damp = -t.imag / w[:, None, None]
    out = {"T": t}
    for key, (j, k) in zip(_COEFF_KEYS[0::2], ((0, 0), (0, 1), (1, 0), (1, 1))):
        out[key] = added[:, j, k]
        out["B" + key[1:]] = damp[:, j, k]
    return out


def restoring_coefficients(
    rho: float, g: float, waterplane_area: float, lcf: float, i_long_about_lcf: float, volume: float,
    lcg: float, zb: float, zg: float,
) -> np.ndarray:
    """Heave/pitch restoring matrix about G, (2, 2), N/m, N, N m (STF's restoring coefficients).

    C33 = rho g A_wp, C35 = C53 = -rho g A_wp (x_F - x_G),
    C55 = rho g [I_L + A_wp (x_F - x_G)^2 + V (z_B - z_G)].
    """
    d = lcf - lcg
    c = np.empty((2, 2))
    c[0, 0] = rho * g * waterplane_area
    c[0, 1] = c[1, 0] = -rho * g * waterplane_area * d
    c[1, 1] = rho * g * (i_long_about_lcf + waterplane_area * d * d + volume * (zb - zg))
    return c


def solve_heave_pitch(
    omega_e: np.ndarray, mass: np.ndarray, t_rad: np.ndarray, damping_extra: np.ndarray, restoring: np.ndarray,
    force: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Solve ``[-w^2 M + i w B_extra + C - T] eta = F`` at every frequency.

    Parameters
    ----------
    omega_e : (n_freq,) encounter frequency, rad/s.
    mass : (2, 2) rigid-body mass matrix about G.
    t_rad : (n_freq, 2, 2) complex radiation matrix (F_rad = T eta).
    damping_extra : (n_freq, 2, 2) supplemental damping.
    restoring : (2, 2) restoring matrix.
    force : (n_freq, 2) complex exciting force per unit wave amplitude.

    Returns
    -------
    eta : (n_freq, 2) complex (heave m/m, pitch rad/m), finite.
    ill : (n_freq,) bool, True where the system is singular or ill-conditioned
        (cond > 1e12) or the result is not finite.
    """
    w = np.asarray(omega_e, float)[:, None, None]
    z = -(w**2) * mass[None] + 1j * w * damping_extra + restoring[None] - t_rad
    cond = np.linalg.cond(z)
    ill = ~np.isfinite(cond) | (cond > 1e12)
    zz = np.where(ill[:, None, None], z + 1e-12 * np.abs(z).max() * np.eye(2)[None], z)
    try:
        eta = np.linalg.solve(zz, force[..., None])[..., 0]
    except np.linalg.LinAlgError:  # pragma: no cover - regularised above
        eta = np.zeros_like(force)
        ill[:] = True
    bad = ~np.all(np.isfinite(eta), axis=1)
    eta[bad] = 0.0
    return eta, ill | bad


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
    small = np.abs(d) < 1e-5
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


def sectional_excitation(
    potential: np.ndarray, midpoints: np.ndarray, normals: np.ndarray, lengths: np.ndarray, omega0: np.ndarray,
    k: np.ndarray, heading_deg: float, rho: float, g: float, separation: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Sectional Froude-Krylov force and STF/Haskind diffraction term on the section solver's panels.

    The same exact panel integrals of the incident exponential serve both (see
    :func:`froude_krylov_sectional` and :func:`diffraction_sectional`, which this equals; in head and
    following seas the mirror demihull's exponential equals the port one's and is not recomputed).

    Returns
    -------
    fk : (n_sec, n_freq) complex, N/m^2 per m of wave amplitude (whole vessel, without e^{-ik xi cos beta}).
    h3 : (n_sec, n_freq) complex, m^2/s (whole vessel, without e^{-ik xi cos beta}).
    """
    p0, p1 = _panel_ends(midpoints, normals, lengths)
    p0, p1 = p0[:, None], p1[:, None]
    nrm = np.asarray(normals, float)[:, None]
    n2, n3 = nrm[..., 0], nrm[..., 1]
    kk = np.asarray(k, float)[None, :, None]
    sb = math.sin(math.radians(heading_deg))
    sb = 0.0 if abs(sb) < 1e-12 else sb
    ky = kk * sb
    psi = np.asarray(potential)
    if separation is None:
        ex = _segment_exponential(p0, p1, kk, ky, 0.0)
        fk = np.sum(ex * n3, axis=-1)
        h = np.sum(psi * ex * (n3 - 1j * sb * n2), axis=-1)
    else:
        s2 = 0.5 * separation
        ex_p = _segment_exponential(p0, p1, kk, ky, s2)
        if sb == 0.0:
            fk = 2.0 * np.sum(ex_p * n3, axis=-1)
            h = 2.0 * np.sum(psi * ex_p * n3, axis=-1)
        else:
            ex_m = _segment_exponential(p0, p1, kk, -ky, s2)
            fk = np.sum((ex_p + ex_m) * n3, axis=-1)
            h = np.sum(psi * (ex_p * (n3 - 1j * sb * n2) + ex_m * (n3 + 1j * sb * n2)), axis=-1)
    return -rho * g * fk, 1j * np.asarray(omega0, float)[None, :] * h


def froude_krylov_sectional(
    y_nodes: np.ndarray, z_nodes: np.ndarray, k: np.ndarray, heading_deg: float, rho: float, g: float,
    separation: float | None = None,
) -> np.ndarray:
    """Sectional Froude-Krylov heave force per unit wave amplitude, whole vessel, N/m^2.

    ``f = -rho g int_C e^{kz} K(y) n3 dl`` with K = e^{-ik y sin beta} (monohull) or
    ``2 cos(k (S/2 + y) sin beta)`` (twin: the port demihull at +S/2 and its mirror),
    n the normal out of the hull; exact on every straight segment. The factor
    e^{-ik xi cos beta} is NOT included.

    Parameters
    ----------
    y_nodes, z_nodes : (n_sec, n_nodes) contour nodes (z relative to the waterline), m.
    k : (n_freq,) wave numbers, rad/m.
    heading_deg : float
    separation : float, optional
        Centre spacing S of a catamaran, m.

    Returns
    -------
    ndarray, shape (n_sec, n_freq), complex.
    """
    p = np.stack([np.asarray(y_nodes, float), np.asarray(z_nodes, float)], axis=-1)  # (ns, nn, 2)
    p0, p1 = p[:, None, :-1, :], p[:, None, 1:, :]
    t = p1 - p0
    length = np.hypot(t[..., 0], t[..., 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        n3 = np.where(length > 0, -t[..., 0] / np.where(length > 0, length, 1.0), 0.0)  # n = (t_z, -t_y)/|t|
    kk = np.asarray(k, float)[None, :, None]
    ky = kk * math.sin(math.radians(heading_deg))
    if separation is None:
        integ = _segment_exponential(p0, p1, kk, ky, 0.0)
    else:
        s2 = 0.5 * separation
        integ = _segment_exponential(p0, p1, kk, ky, s2) + _segment_exponential(p0, p1, kk, -ky, s2)
    return -rho * g * np.sum(integ * n3, axis=-1)


def diffraction_sectional(
    potential: np.ndarray, midpoints: np.ndarray, normals: np.ndarray, lengths: np.ndarray, omega0: np.ndarray,
    k: np.ndarray, heading_deg: float, separation: float | None = None,
) -> np.ndarray:
    """STF/Haskind sectional diffraction term h3 (without the factor e^{-ik xi cos beta}), m^2/s.

    ``h3 = i omega0 sum_sigma int_C psi3 e^{kz} e^{-i sigma k Y sin beta} (n3 - i sigma sin beta n2) dl``
    (sigma = +1 the hull itself; for a twin also sigma = -1, the mirror demihull; Y = S/2 + y),
    psi3 the heave radiation potential per unit velocity, constant on each panel,
    the exponential integrated exactly along each panel.

    Parameters
    ----------
    potential : (n_sec, n_freq, n_pan) complex psi3 on the panels, m^2/s per m/s.
    midpoints, normals : (n_sec, n_pan, 2) panel midpoints (y, z) and unit normals out of the hull.
    lengths : (n_sec, n_pan) panel lengths, m.
    omega0, k : (n_freq,) wave frequency (rad/s) and number (rad/m).

    Returns
    -------
    ndarray, shape (n_sec, n_freq), complex.
    """
    p0, p1 = _panel_ends(midpoints, normals, lengths)
    p0, p1 = p0[:, None], p1[:, None]
    nrm = np.asarray(normals, float)[:, None]
    kk = np.asarray(k, float)[None, :, None]
    sb = math.sin(math.radians(heading_deg))
    ky = kk * sb
    n2, n3 = nrm[..., 0], nrm[..., 1]
    psi = np.asarray(potential)
    if separation is None:
        total = np.sum(psi * _segment_exponential(p0, p1, kk, ky, 0.0) * (n3 - 1j * sb * n2), axis=-1)
    else:
        s2 = 0.5 * separation
        total = np.sum(
            psi
            * (
                _segment_exponential(p0, p1, kk, ky, s2) * (n3 - 1j * sb * n2)
                + _segment_exponential(p0, p1, kk, -ky, s2) * (n3 + 1j * sb * n2)
            ),
            axis=-1,
        )
    return 1j * np.asarray(omega0, float)[None, :] * total


# ================================================================= response
@dataclass(frozen=True, eq=False)
class MotionResponse:
    """Heave and pitch of a vessel in regular waves over a frequency grid (immutable).

    Arrays have shape (n_freq,) and are read-only. Amplitudes are per unit wave
    amplitude; phases (deg) relative to the wave crest at the centre of gravity,
    pitch positive bow down (module docstring).

    Attributes
    ----------
    omega, omega_e, freq_nd : wave frequency (rad/s), encounter frequency (rad/s), omega sqrt(L/g).
    heave_rao : |eta3|/A.
    pitch_rao : |eta5|/(k A).
    heave_phase_deg, pitch_phase_deg : phases, deg.
    heave_acc_nd, pitch_acc_nd : omega_e^2 |eta3| L/(g A), omega_e^2 |eta5| L/(g k A).
    heave_complex, pitch_complex : complex eta3/A (m/m) and eta5/A (rad/m).
    coefficients : A33 B33 A35 B35 A53 B53 A55 B55 (whole vessel, about G, SI), F3_abs (N/m), F5_abs (N m/m).
    flagged : bool per frequency (resonance, singular system, near-zero encounter frequency).
    length, speed, fn, heading_deg, s_over_l, separation, interaction, lcg, kg, zg, kyy, mass, inertia,
    draft, x_aft, x_fwd : particulars (m, m/s, kg, kg m^2).
    settings : mapping of the solver settings.
    """

    omega: np.ndarray
    omega_e: np.ndarray
    freq_nd: np.ndarray
    heave_rao: np.ndarray
    pitch_rao: np.ndarray
    heave_phase_deg: np.ndarray
    pitch_phase_deg: np.ndarray
    heave_acc_nd: np.ndarray
    pitch_acc_nd: np.ndarray
    heave_complex: np.ndarray
    pitch_complex: np.ndarray
    coefficients: Mapping[str, np.ndarray]
    flagged: np.ndarray
    length: float
    speed: float
    fn: float
    heading_deg: float
    s_over_l: float | None
    separation: float | None
    interaction: str
    lcg: float
    kg: float
    zg: float
    kyy: float
    mass: float
    inertia: float
    draft: float
    x_aft: float
    x_fwd: float
    settings: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in (
            "omega", "omega_e", "freq_nd", "heave_rao", "pitch_rao", "heave_phase_deg", "pitch_phase_deg",
            "heave_acc_nd", "pitch_acc_nd", "heave_complex", "pitch_complex", "flagged",
        ):
            object.__setattr__(self, name, _ro(getattr(self, name)))
        object.__setattr__(self, "coefficients", MappingProxyType({k: _ro(v) for k, v in self.coefficients.items()}))
        object.__setattr__(self, "settings", MappingProxyType(dict(self.settings)))

    @property
    def wave_number(self) -> np.ndarray:
        """k = omega^2/g, rad/m."""
        return self.omega**2 / float(self.settings.get("g", 9.81))

    def to_dict(self) -> dict[str, Any]:
        """The contract's JSON keys of ``hullblend seakeeping --json`` (plus particulars)."""
        return {
            "omega": self.omega.tolist(),
            "omega_e": self.omega_e.tolist(),
            "freq_nd": self.freq_nd.tolist(),
            "heave_rao": self.heave_rao.tolist(),
            "pitch_rao": self.pitch_rao.tolist(),
            "heave_phase_deg": self.heave_phase_deg.tolist(),
            "pitch_phase_deg": self.pitch_phase_deg.tolist(),
            "heave_acc_nd": self.heave_acc_nd.tolist(),
            "pitch_acc_nd": self.pitch_acc_nd.tolist(),
            "coefficients": {k: np.asarray(v).tolist() for k, v in self.coefficients.items()},
            "flagged": self.flagged.tolist(),
            "length": self.length,
            "speed": self.speed,
            "fn": self.fn,
            "heading_deg": self.heading_deg,
            "s_over_l": self.s_over_l,
            "separation": self.separation,
            "interaction": self.interaction,
            "lcg": self.lcg,
            "kg": self.kg,
            "kyy": self.kyy,
            "mass": self.mass,
            "inertia": self.inertia,
            "settings": dict(self.settings),
        }

    def vertical_motion(self, x: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Absolute vertical displacement, velocity and acceleration at station x (hull frame, m).

        ``s = eta3 - (x - x_G) eta5`` (pitch bow down), ``v = i omega_e s``, ``a = -omega_e^2 s``,
        complex per unit wave amplitude, each shape (n_freq,) (Pien & Lee 1972, "absolute and relative vertical motion").
        """
        s = self.heave_complex - (float(x) - self.lcg) * self.pitch_complex
        return s, 1j * self.omega_e * s, -(self.omega_e**2) * s

    def relative_motion(self, x: float) -> np.ndarray:
        """Relative vertical motion to the incident wave at station x on the centreplane (Pien & Lee 1972).

        ``r = s(x) - e^{-ik (x - x_G) cos beta}`` per unit wave amplitude, complex (n_freq,):
        positive when the hull rises above the undisturbed wave surface.
        """
        s, _, _ = self.vertical_motion(x)
        zeta = np.exp(-1j * self.wave_number * (float(x) - self.lcg) * math.cos(math.radians(self.heading_deg)))
        return s - zeta


def _transom_values(
    hull: Hull, sections: StripSections, a33: np.ndarray, b33: np.ndarray, h3: np.ndarray
) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """Transom section's coefficients: aftmost strip's, scaled by the transom/strip area ratio."""
    idx = int(np.flatnonzero(~np.asarray(sections.empty))[0])
    a_strip = float(sections.area[idx])
    try:
        a_transom = cut_section(hull, sections.x_aft).area
    except HullInputError:  # pragma: no cover - the waterline was already checked
        a_transom = 0.0
    ratio = a_transom / a_strip if a_strip > 0 else 0.0
    return sections.x_aft, ratio * a33[idx], ratio * b33[idx], ratio * h3[idx]


def _outward_sign(midpoints: np.ndarray, normals: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """+1 where the given panel normals point out of the hull (into the water), -1 otherwise, per section."""
    c = np.sum(midpoints * lengths[..., None], axis=1) / np.maximum(np.sum(lengths, axis=1), 1e-300)[:, None]
    flux = np.sum(np.sum((midpoints - c[:, None, :]) * normals, axis=-1) * lengths, axis=1)
    return np.where(flux >= 0, 1.0, -1.0)


def seakeeping(
    hull: Hull,
    fn: float,
    *,
    s_over_l: float | None = None,
    heading_deg: float = 180.0,
    freq_nd: np.ndarray | None = None,
    kyy: float = 0.25,
    lcg: float | None = None,
    kg: float | None = None,
    interaction: str = "2d",
    n_sections: int = 20,
    n_segments: int = 20,
    lid: bool = True,
    transom_terms: bool = False,
    supplemental_damping: float | None = None,
    rho: float = 1025.0,
    g: float = 9.81,
) -> MotionResponse:
    """Heave and pitch RAOs of a monohull or catamaran by STF strip theory with forward speed.

    Parameters
    ----------
    hull : Hull
        The monohull, or the port demihull in its own frame (catamaran with ``s_over_l``).
    fn : float
        Froude number U / sqrt(g L), L the waterline length (>= 0).
    s_over_l : float, optional
        Demihull centre spacing over L; None for a monohull.
    heading_deg : float
        Wave heading, deg (180 head seas, 0 following, 90 beam seas from starboard).
    freq_nd : array_like, optional
        Wave frequencies omega0 sqrt(L/g) (> 0); default ``np.linspace(0.5, 4, 36)``.
    kyy : float
        Pitch radius of gyration over L.
    lcg : float, optional
        x of the centre of gravity, m (default the LCB).
    kg : float, optional
        Height of the centre of gravity above the keel, m (default: at the centre of buoyancy).
    interaction : {"none", "2d", "one-way"}
        Twin-hull interaction of the section coefficients (S0, S2; S3 not yet available).
    n_sections, n_segments : int
        Strips along the length and segments per side of each section.
    lid : bool
        Waterline lid against irregular frequencies in the section solver.
    transom_terms : bool
        Include STF's transom (end) terms.
    supplemental_damping : float, optional
        Fraction of critical damping added to heave and pitch (Pien & Lee's supplemental damping).
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).

    Returns
    -------
    MotionResponse

    Raises
    ------
    HullInputError
        Fn < 0, a non-positive frequency, overlapping demihulls, a hull with no wetted section, bad options.
    NotImplementedError
        ``interaction="one-way"`` (scheme S3, a later issue).
    """
    from .hydrodynamics import section_hydrodynamics

    if not (math.isfinite(fn) and fn >= 0):
        raise HullInputError(f"--fn {fn!r}: the Froude number must be a finite number >= 0")
    if interaction not in INTERACTIONS:
        raise HullInputError(f"--interaction '{interaction}': choose from {', '.join(INTERACTIONS)}")
    if interaction == "one-way":
        raise NotImplementedError(
            "interaction 'one-way' (scheme S3, van 't Veer & Siregar 1995) is not implemented yet: use 'none' or '2d'"
        )
    if not (math.isfinite(kyy) and kyy > 0):
        raise HullInputError(f"--kyy {kyy!r}: must be a finite number > 0")
    if not math.isfinite(heading_deg):
        raise HullInputError("--heading: must be a finite number of degrees")
    if supplemental_damping is not None and not (math.isfinite(supplemental_damping) and supplemental_damping >= 0):
        raise HullInputError(f"--damping {supplemental_damping!r}: must be a fraction of critical >= 0")
    if s_over_l is not None and not (math.isfinite(s_over_l) and s_over_l > 0):
        raise HullInputError(f"--s-over-l {s_over_l!r}: must be a finite number > 0")
    fnd = np.linspace(0.5, 4.0, 36) if freq_nd is None else np.atleast_1d(np.asarray(freq_nd, dtype=float))
    if fnd.size == 0 or not np.all(np.isfinite(fnd)) or np.any(fnd <= 0):
        raise HullInputError("--freq-nd: every frequency omega0 sqrt(L/g) must be a finite number > 0")

    hs = hydrostatics(hull, rho=rho, n_sections=0)
    length = hs.length_wl
    if not length > 0:
        raise HullInputError(f"hull '{hull.name}': zero waterline length")
    sections = strip_sections(hull, n_sections, n_segments)
    twin = s_over_l is not None
    separation = s_over_l * length if twin else None
    if twin and separation / 2 + float(np.min(sections.y_nodes[~sections.empty])) <= 0.0:
        raise HullInputError(
            f"--s-over-l {s_over_l:g}: the demihulls overlap at centre spacing S = {separation:.4g} m "
            f"(inner half-breadth {-float(np.min(sections.y_nodes)):.4g} m)"
        )
    n_hulls = 2 if twin else 1
    speed = fn * math.sqrt(g * length)
    beta = math.radians(heading_deg)
    omega0 = fnd * math.sqrt(g / length)
    k = omega0**2 / g
    omega_e = omega0 - k * speed * math.cos(beta)
    w_min = MIN_ENCOUNTER_ND * math.sqrt(g / length)
    near_zero = np.abs(omega_e) < w_min
    w_sign = np.where(omega_e < 0, -1.0, 1.0)
    w_solve = np.maximum(np.abs(omega_e), w_min)  # what the section solver sees (> 0)
    w_eff = w_sign * w_solve  # finite stand-in for omega_e in the U / omega_e^2 terms

    # --- section coefficients: once per evaluation (sections x encounter frequencies)
    hyd = section_hydrodynamics(
        sections, w_solve, modes=("heave",), separation=separation, interaction="none" if not twin else interaction,
        lid=lid, rho=rho, g=g,
    )
    a33 = n_hulls * np.asarray(hyd.added_mass)[:, :, 0, 0]
    b33 = n_hulls * np.asarray(hyd.damping)[:, :, 0, 0]
    psi = np.asarray(hyd.potential)[:, :, 0, :]
    psi = np.where((w_sign < 0)[None, :, None], np.conj(psi), psi)
    nrm = np.asarray(hyd.normals) * _outward_sign(np.asarray(hyd.midpoints), np.asarray(hyd.normals),
                                                   np.asarray(hyd.lengths))[:, None, None]
    sec_flag = np.any(np.asarray(hyd.flagged), axis=0)

    # --- mass properties about G
    lcg_x = hs.lcb if lcg is None else float(lcg)
    zg = hs.vcb if kg is None else hull.keel_z + float(kg)
    kg_out = zg - hull.keel_z
    mass = n_hulls * rho * hs.volume
    inertia = mass * (kyy * length) ** 2
    mmat = np.diag([mass, inertia])
    cmat = n_hulls * restoring_coefficients(
        rho, g, hs.waterplane_area, hs.lcf, hs.bm_l * hs.volume, hs.volume, lcg_x, hs.vcb, zg
    )

    # --- strip integrals
    xi = np.asarray(sections.x) - lcg_x
    fk, h3 = sectional_excitation(psi, hyd.midpoints, nrm, hyd.lengths, omega0, k, heading_deg, rho, g, separation)
    phase = np.exp(-1j * k[None, :] * xi[:, None] * math.cos(beta))
    fk = np.where(np.asarray(sections.empty)[:, None], 0.0, fk * phase)
    h3 = np.where(np.asarray(sections.empty)[:, None], 0.0, h3 * phase)
    transom = None
    h3_a = np.zeros(omega0.size, complex)
    if transom_terms:
        x_a, a_a, b_a, h3_a = _transom_values(hull, sections, a33, b33, h3)
        transom = (x_a - lcg_x, a_a, b_a)
    coef = strip_coefficients(xi, sections.dx, a33, b33, w_eff, speed, transom)
    dxc = np.asarray(sections.dx)[:, None]
    xi_a = (sections.x_aft - lcg_x) if transom_terms else 0.0
    f3 = np.sum(fk * dxc, axis=0) - rho * (1j * w_eff * np.sum(h3 * dxc, axis=0) + speed * h3_a)
    f5 = -np.sum(xi[:, None] * fk * dxc, axis=0) + rho * (
        np.sum((1j * w_eff[None, :] * xi[:, None] + speed) * h3 * dxc, axis=0) + speed * xi_a * h3_a
    )
    force = np.stack([f3, f5], axis=1)

    # --- supplemental damping (fraction of critical) and the solve
    extra = np.zeros((omega0.size, 2, 2))
    if supplemental_damping:
        zeta = float(supplemental_damping)
        extra[:, 0, 0] = 2 * zeta * np.sqrt(np.maximum((mass + coef["A33"]) * cmat[0, 0], 0.0))
        extra[:, 1, 1] = 2 * zeta * np.sqrt(np.maximum((inertia + coef["A55"]) * cmat[1, 1], 0.0))
    eta, ill = solve_heave_pitch(w_eff, mmat, coef["T"], extra, cmat, force)
    flagged = ill | near_zero | sec_flag
    if np.any(flagged):
        log.info("hull '%s': %d of %d frequencies flagged", hull.name, int(flagged.sum()), flagged.size)
    eta3, eta5 = eta[:, 0], eta[:, 1]
    coefficients = {key: np.asarray(coef[key]) for key in _COEFF_KEYS}
    coefficients["B33"] = coefficients["B33"] + extra[:, 0, 0]
    coefficients["B55"] = coefficients["B55"] + extra[:, 1, 1]
    coefficients["F3_abs"] = np.abs(f3)
    coefficients["F5_abs"] = np.abs(f5)
    we2 = omega_e**2
    settings = {
        "n_sections": n_sections, "n_segments": n_segments, "lid": bool(lid), "transom_terms": bool(transom_terms),
        "supplemental_damping": supplemental_damping, "rho": rho, "g": g, "method": "STF 1970 strip theory",
        "pitch_sign": "bow down positive", "phase_reference": "wave crest at the centre of gravity",
    }
    return MotionResponse(
        omega=omega0, omega_e=omega_e, freq_nd=fnd,
        heave_rao=np.abs(eta3), pitch_rao=np.abs(eta5) / k,
        heave_phase_deg=np.degrees(np.angle(eta3)), pitch_phase_deg=np.degrees(np.angle(eta5)),
        heave_acc_nd=we2 * np.abs(eta3) * length / g, pitch_acc_nd=we2 * np.abs(eta5) * length / (g * k),
        heave_complex=eta3, pitch_complex=eta5, coefficients=coefficients, flagged=flagged,
        length=length, speed=speed, fn=float(fn), heading_deg=float(heading_deg), s_over_l=s_over_l,
        separation=separation, interaction=interaction if twin else "none", lcg=lcg_x, kg=kg_out, zg=zg,
        kyy=float(kyy), mass=mass, inertia=inertia, draft=hs.draft, x_aft=hs.x_aft, x_fwd=hs.x_fwd,
        settings=settings,
    )
