"""Calm-water resistance: Michell's thin-ship wave resistance, ITTC-57 friction, catamaran interference.

Wave resistance (Michell 1898, in the form given by Tuck 1989, "The wave
resistance formula of J.H. Michell (1898) and its significance to recent
research in ship hydrodynamics", J. Austral. Math. Soc. B 30, 365-377)
------------------------------------------------------------------------------
A thin hull of half-breadth ``Y(x, z)`` (z <= 0 below the waterline, x forward)
moving at speed U is represented by a centreplane source sheet of density

    sigma(x, z) = (U / 2 pi) dY/dx       (potential phi = -int sigma G dS, G = 1/r + wave part)

per unit centreplane area: the two sides together displace 2 U dY/dx per unit
area, a source of strength m = 4 pi sigma (Michell 1898; Tuck 1989). Its
far-field waves give

    R_w = (4 rho g^2 / (pi U^2)) * int_1^inf  lambda^2 / sqrt(lambda^2 - 1) * |F(lambda)|^2  d lambda      (1)

    F(lambda) = int int  Y_x(x, z) exp(k0 lambda^2 z) exp(i k0 lambda x)  dx dz,      k0 = g / U^2      (2)

with lambda = sec(theta), theta the angle of the wave's crest normal to the
track. The singularity of (1) at lambda = 1 (theta = 0, transverse waves) is
removed by lambda = 1 + u^2 on [1, 2] (d lambda / sqrt(lambda^2 - 1) =
2 du / sqrt(2 + u^2)); beyond lambda = 2 the variable is the phase
phi = k0 (L + |d|) lambda + k0 S lambda^2 of the integrand's fastest oscillation,
so the composite Gauss-Legendre rule has the same number of nodes per
oscillation at every Froude number. The integral is cut at ``lambda_max``
(default: where exp(k0 lambda^2 z) has fallen to e^-6 at 1/8 of the draft, at
least 4 and 40 / (k0 L), at most the table's resolution pi / (k0 dx)) and the
rest added from the algebraic decay of (1): with a finite waterline slope at
the ends, |F| ~ lambda^-3 (two integrations by parts of (2)) and the integrand
~ lambda^-5, so the tail is lambda_max f(lambda_max) / 4, f averaged over the
last panel (measured: within 4e-4 of a 400 001-point reference, see the tests).

Hull amplitude (2): Filon-type quadrature (Filon 1928; e.g. Iserles & Norsett
2005). The half-breadth table ``Y[i, j]`` at equally spaced x_i (odd count) and
z_j (odd count) is taken as piecewise quadratic in x and in z (pairs of
intervals); the oscillatory factor exp(i b x) and the decaying factor exp(a z)
are integrated *exactly* against those polynomials (moments
int_{-1}^{1} s^n exp(w s) ds, by series for |w| < 1 and in closed form
otherwise), so the scheme stays accurate at low Froude number where b h is
not small. A transom stern (Y != 0 at the aft end) is taken as *dry*: the source
sheet stops at the transom (no closing sink; the "hollow" behind it is open),
as in Tuck & Lazauskas' Michlet and Doctors & Day (1997).

Asymmetric demihulls: the half-thickness ``(y_port - y_starboard) / 2`` drives
the source sheet; the camber ``(y_port + y_starboard) / 2`` is a lifting
(antisymmetric, vortex-sheet) problem that needs a Kutta condition and gives a
side force, not a source sheet, and is dropped as in Pien & Lee (1972, part 2,
seed 000) and Tuck (1989): to leading order the wave resistance of a
distorted demihull is that of its thickness distribution.

Catamaran (e.g. Tuck & Lazauskas 1998, "Optimum spacing of a family of
multihulls", Ship Technology Research 45; Insel & Molland 1992): the port
demihull at (x, y) = (+d/2, +S/2) and its mirror image at (-d/2, -S/2) (S the
centre spacing, d the stagger, port hull forward for d > 0) have the same
thickness F(lambda) and their free waves superpose with phases
exp(i (k_x x0 + k_y y0)), k_x = k0 lambda, k_y = k0 lambda sqrt(lambda^2 - 1).
Folding theta and -theta into (1), |F|^2 is multiplied by

    I(lambda) = 2 [cos^2(k_x d/2 + k_y S/2) + cos^2(k_x d/2 - k_y S/2)]      (3)

which is 4 cos^2(k_y S / 2) without stagger and averages to 2 (twice one
demihull) as S -> infinity.

Friction and total
------------------
C_F = 0.075 / (log10 Re - 2)^2, Re = U L_WL / nu (ITTC 1957). With a form
factor k and a correlation allowance C_A,

    C_T = (1 + k) C_F + C_W + C_A,        R_T = 0.5 rho U^2 S_wet C_T           (ITTC 1978 procedure 7.5-02-03-01.4)

on the whole vessel's static wetted surface S_wet (both demihulls). For a
catamaran ``form_factor`` is the (1 + beta k) - 1 of Insel & Molland (1992)
(see ``southampton_catamaran_form_factors.csv``). The optional transom drag of
a dry transom is the hydrostatic pressure force missing on it,
R_tr = rho g A_T z_c (z_c the depth of the transom area's centroid below the
waterline; rho g B T_T^2 / 2 = rho g A_T T_T / 2 for a rectangle), as in
Doctors & Day (1997, "Resistance prediction for transom-stern vessels", FAST'97)
and Molland, Turnock & Hudson (2011, "Ship Resistance and Propulsion"); it is
added to R_T and reported as C_TR on the wetted surface. It assumes the transom
runs dry, which holds above a transom Froude number U / sqrt(g T_T) of about
3-5 (Doctors): below it the option overestimates.
"""

from __future__ import annotations

import functools
import logging
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .conventions import GRAVITY, NU_SEA_WATER, RHO_SEA_WATER
from .errors import HullInputError
from .geometry import (
    Hull,
    analysis_hull,
    cached_per_hull,
    clip_triangles_below,
    cut_sections,
    read_only,
    surface_triangles,
)
from .hydrostatics import hydrostatics

__all__ = [
    "CentreplaneOffsets",
    "ResistanceResult",
    "WaveSpectrum",
    "centreplane_offsets",
    "ittc57_friction",
    "interference_factor",
    "michell_wave_resistance",
    "michell_amplitude",
    "resistance",
    "wave_spectrum",
    "free_wave_amplitude",
]

log = logging.getLogger(__name__)

#: Default number of stations (x samples, odd) of the offsets table.
DEFAULT_N_X = 121
#: Default number of waterlines (z samples, odd) of the offsets table.
DEFAULT_N_Z = 25
#: Gauss-Legendre nodes per panel of the wave-angle quadrature.
_GL_NODES = 8
#: Phase (rad) spanned by one Gauss-Legendre panel beyond lambda = 2 (two oscillations).
_PANEL_PHASE = 4.0 * math.pi


_GL = np.polynomial.legendre.leggauss(_GL_NODES)


_ro = functools.partial(read_only, dtype=float)


# --------------------------------------------------------------------- moments
def _moments_oscillatory(theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """M0, M1 = int_{-1}^{1} s^n exp(i theta s) ds, n = 0, 1 (complex), vectorised, stable at small theta.

    Closed forms M0 = 2 sin(t)/t, M1 = 2 i (sin t - t cos t)/t^2; Taylor series for |t| < 1
    (M0 = 2 sum (-1)^m t^2m/(2m+1)!, M1 = 2i sum (-1)^m t^(2m+1) (2m+2)/(2m+3)!).
    """
    t = np.asarray(theta, dtype=float)
    small = np.abs(t) < 1.0
    ts = np.where(small, t, 1.0)
    tl = np.where(small, 1.0, t)
    m0_l = 2.0 * np.sin(tl) / tl
    m1_l = 2.0 * (np.sin(tl) - tl * np.cos(tl)) / tl**2
    t2 = ts * ts
    # series to t^16: error < 1e-16 for |t| < 1
    m0_s = np.zeros_like(ts)
    m1_s = np.zeros_like(ts)
    term0 = np.ones_like(ts)  # t^(2m) / (2m+1)!
    for m in range(9):
        if m > 0:
            term0 = -term0 * t2 / ((2 * m) * (2 * m + 1))
        m0_s = m0_s + term0
        # t^(2m+1) (2m+2)/(2m+3)! = term0 * t * (2m+2) / ((2m+2)(2m+3)) = term0 * t / (2m+3)
        m1_s = m1_s + term0 * ts / (2 * m + 3)
    m0 = np.where(small, 2.0 * m0_s, m0_l)
    m1 = np.where(small, 2.0 * m1_s, m1_l)
    return m0.astype(complex), 1j * m1


def _moments_decaying(phi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """N_n = exp(-phi) int_{-1}^{1} s^n exp(phi s) ds, n = 0, 1, 2, for phi >= 0 (scaled, no overflow).

    Closed forms from repeated integration by parts; Taylor series of the unscaled moments
    (int s^n e^(phi s) = sum phi^m/m! * 2/(n+m+1) over n+m even) times exp(-phi) for phi < 1.
    """
    p = np.asarray(phi, dtype=float)
    small = p < 1.0
    ps = np.where(small, p, 0.0)
    pl = np.where(small, 1.0, p)
    e2 = np.exp(-2.0 * pl)
    n0_l = (1.0 - e2) / pl
    n1_l = (1.0 + e2) / pl - (1.0 - e2) / pl**2
    n2_l = (1.0 / pl - 2.0 / pl**2 + 2.0 / pl**3) - e2 * (1.0 / pl + 2.0 / pl**2 + 2.0 / pl**3)
    s0 = np.zeros_like(ps)
    s1 = np.zeros_like(ps)
    s2 = np.zeros_like(ps)
    term = np.ones_like(ps)  # phi^m / m!
    for m in range(18):
        if m > 0:
            term = term * ps / m
        if m % 2 == 0:
            s0 = s0 + term * 2.0 / (m + 1)
            s2 = s2 + term * 2.0 / (m + 3)
        else:
            s1 = s1 + term * 2.0 / (m + 2)
    sc = np.exp(-ps)
    return (
        np.where(small, s0 * sc, n0_l),
        np.where(small, s1 * sc, n1_l),
        np.where(small, s2 * sc, n2_l),
    )


def _check_grid(v: np.ndarray, name: str) -> float:
    if v.ndim != 1 or v.size < 3 or v.size % 2 == 0:
        raise HullInputError(f"michell: {name} must be a 1-D array of an odd number (>= 3) of samples, got {v.shape}")
    h = np.diff(v)
    if not np.all(h > 0) or np.ptp(h) > 1e-6 * abs(h.mean()):
        raise HullInputError(f"michell: {name} samples must be equally spaced and increasing")
    return float(h.mean())


# ------------------------------------------------------------ amplitude (2)
def michell_amplitude(
    x: np.ndarray, z: np.ndarray, half_thickness: np.ndarray, k0: np.ndarray, lam: np.ndarray
) -> np.ndarray:
    """Michell's hull amplitude F(lambda) of eq. (2) (Tuck 1989 eq. 2.3), Filon quadrature.

    Parameters
    ----------
    x : ndarray, shape (n_x,)
        Equally spaced stations, m (odd count, aft to fore).
    z : ndarray, shape (n_z,)
        Equally spaced heights relative to the waterline, m (odd count, z <= 0, keel to waterline).
    half_thickness : ndarray, shape (n_x, n_z)
        Half-breadth (half-thickness) Y(x_i, z_j), m.
    k0 : ndarray, shape (n_q,)
        Wavenumber g / U^2 of each evaluation, 1/m.
    lam : ndarray, shape (n_q,)
        lambda = sec(theta) >= 1 of each evaluation.

    Returns
    -------
    ndarray of complex, shape (n_q,)
        F = int int Y_x exp(k0 lambda^2 z + i k0 lambda x) dx dz, m^2; Y is taken piecewise
        quadratic in x and z and the exponentials are integrated exactly against it.
    """
    x = np.asarray(x, float)
    z = np.asarray(z, float)
    y = np.asarray(half_thickness, float)
    hx = _check_grid(x, "x")
    hz = _check_grid(z, "z")
    k0 = np.asarray(k0, float)
    lam = np.asarray(lam, float)
    a = k0 * lam * lam  # decay rate in z, 1/m
    b = k0 * lam  # wavenumber in x, 1/m
    # --- z integral: Zint[i, q] = int Y(x_i, z) exp(a z) dz, Y quadratic on each pair of z intervals
    z_top = z[2::2]  # panel tops
    n0, n1, n2 = _moments_decaying(a * hz)  # (n_q,)
    # Lagrange basis on s in [-1, 1]: L0 = s(s-1)/2, L1 = 1 - s^2, L2 = s(s+1)/2
    w0 = 0.5 * (n2 - n1)
    w1 = n0 - n2
    w2 = 0.5 * (n2 + n1)
    # int over panel = hz * exp(a z_m) * int Y(s) e^(phi s) ds = hz * exp(a z_top) * sum_k Y_k w_k
    scale = hz * np.exp(np.minimum(np.outer(z_top, a), 0.0))  # (n_pz, n_q)
    wz = np.zeros((z.size, a.size))
    wz[0:-1:2] = scale * w0
    wz[1::2] = scale * w1
    wz[2::2] += scale * w2
    zint = y @ wz  # (n_x, n_q)
    # --- x integral of d/dx: on each pair of x intervals, dY/ds = Y0 (s - 1/2) - 2 Y1 s + Y2 (s + 1/2)
    m0, m1 = _moments_oscillatory(b * hx)  # (n_q,)
    c0 = m1 - 0.5 * m0
    c1 = -2.0 * m1
    c2 = m1 + 0.5 * m0
    # sum over panels p of exp(i b x_m,p) G_p, x_m,p = x_m,0 + 2 hx p: Horner in zeta = exp(2 i b hx)
    zeta = np.exp(2j * b * hx)
    n_px = (x.size - 1) // 2
    acc = np.zeros(b.shape, complex)
    for p in range(n_px - 1, -1, -1):
        acc = acc * zeta + (zint[2 * p] * c0 + zint[2 * p + 1] * c1 + zint[2 * p + 2] * c2)
    f = acc * np.exp(1j * b * x[1])
    return f


# ----------------------------------------------------------- interference (3)
def interference_factor(
    k0: np.ndarray, lam: np.ndarray, separation: float | None, stagger: float = 0.0
) -> np.ndarray:
    """Catamaran factor I(lambda) of eq. (3) multiplying one demihull's |F|^2 (Tuck & Lazauskas 1998).

    Parameters
    ----------
    k0, lam : ndarray, shape (n,)
        g / U^2 (1/m) and lambda = sec(theta).
    separation : float or None
        Centre spacing S of the demihulls, m; None for a monohull (factor 1).
    stagger : float
        Longitudinal offset d of the port demihull ahead of the starboard one, m.

    Returns
    -------
    ndarray, shape (n,)
        2 [cos^2(k_x d/2 + k_y S/2) + cos^2(k_x d/2 - k_y S/2)], k_x = k0 lambda,
        k_y = k0 lambda sqrt(lambda^2 - 1); 1 for a monohull.
    """
    k0 = np.asarray(k0, float)
    lam = np.asarray(lam, float)
    if separation is None:
        return np.ones(np.broadcast(k0, lam).shape)
    kx = k0 * lam
    ky = k0 * lam * np.sqrt(np.maximum(lam * lam - 1.0, 0.0))
    p = 0.5 * kx * stagger
    q = 0.5 * ky * separation
    return 2.0 * (np.cos(p + q) ** 2 + np.cos(p - q) ** 2)


# -------------------------------------------------------------- quadrature
def _gauss_panels(lo: float, hi: float, n_panels: int) -> tuple[np.ndarray, np.ndarray]:
    """Composite Gauss-Legendre nodes and weights on [lo, hi] with ``n_panels`` equal panels."""
    g_x, g_w = _GL
    edges = np.linspace(lo, hi, n_panels + 1)
    half = 0.5 * np.diff(edges)[:, None]
    mid = 0.5 * (edges[:-1] + edges[1:])[:, None]
    return (mid + half * g_x).ravel(), (half * g_w).ravel()


@dataclass(frozen=True)
class _Nodes:
    """Flattened wave-angle nodes for several speeds (see :func:`_lambda_nodes`)."""

    owner: np.ndarray  # speed index of each node
    lam: np.ndarray  # lambda = sec(theta)
    weight: np.ndarray  # quadrature weight including d lambda / sqrt(lambda^2 - 1)
    last: np.ndarray  # node in the last panel (tail estimate)
    averaged: np.ndarray  # interference factor replaced by its mean 2 (beyond lambda_c)
    lambda_max: np.ndarray  # per speed


def _lambda_nodes(
    k0: np.ndarray,
    length: float,
    separation: float | None,
    stagger: float,
    n_theta: int | None,
    lambda_max: np.ndarray,
) -> _Nodes:
    """Quadrature nodes of (1) for every speed, flattened into one vector (vectorised evaluation).

    Per speed (k0 = g/U^2): [1, 2] by lambda = 1 + u^2 (removes the 1/sqrt singularity);
    [2, lambda_c] uniform in the phase k0 (L lambda + S lambda^2) of the fastest factor of
    |F|^2 I; [lambda_c, lambda_max] uniform in k0 L lambda with the catamaran factor I replaced
    by its mean 2: beyond lambda_c = max(sqrt(40 pi / (k0 S)), lambda_max / 2) the cross term has
    oscillated more than 20 times and what remains of it is < 4 / (40 pi) of the tail there
    (integration by parts). Each panel spans ``_PANEL_PHASE`` of phase with ``_GL_NODES`` points.
    ``n_theta`` (if given) fixes the node count per speed instead (split evenly).
    """
    s_eff = 0.0 if separation is None else float(separation)
    l_eff = length + abs(stagger)
    owners, lams, weights, lasts, avgs = [], [], [], [], []
    lmax_out = np.empty(len(k0))
    for iq, kk in enumerate(np.atleast_1d(k0)):
        lm = max(float(lambda_max[iq]), 2.5)
        lmax_out[iq] = lm
        lc = lm if s_eff == 0 else min(lm, max(2.5, 0.5 * lm, math.sqrt(40.0 * math.pi / (kk * s_eff))))
        # part 1: lambda = 1 + u^2, u in [0, 1]
        ph1 = kk * (l_eff + 3.0 * s_eff)
        n1 = max(2, int(math.ceil(2.0 * ph1 / _PANEL_PHASE)))
        p2a0, p2a1 = kk * (l_eff * 2.0 + s_eff * 4.0), kk * (l_eff * lc + s_eff * lc * lc)
        n2a = max(1, int(math.ceil((p2a1 - p2a0) / _PANEL_PHASE)))
        n2b = int(math.ceil(kk * l_eff * (lm - lc) / _PANEL_PHASE)) if lm > lc * (1 + 1e-12) else 0
        if n_theta is not None:
            per = max(3, int(n_theta) // _GL_NODES)
            n1 = max(1, per // 4)
            if n2b:
                n2a = max(1, (per - n1) // 2)
                n2b = max(1, per - n1 - n2a)
            else:
                n2a = max(1, per - n1)
        u, wu = _gauss_panels(0.0, 1.0, n1)
        lam1 = 1.0 + u * u
        w1 = wu * 2.0 / np.sqrt(2.0 + u * u)
        ph, wph = _gauss_panels(p2a0, p2a1, n2a)
        if s_eff > 0:
            lam2 = 2.0 * ph / (kk * (l_eff + np.sqrt(l_eff * l_eff + 4.0 * s_eff * ph / kk)))
        else:
            lam2 = ph / (kk * l_eff)
        w2 = wph / (kk * (l_eff + 2.0 * s_eff * lam2)) / np.sqrt(lam2 * lam2 - 1.0)
        if n2b:
            lam3, w3 = _gauss_panels(lc, lm, n2b)
            w3 = w3 / np.sqrt(lam3 * lam3 - 1.0)
        else:
            lam3, w3 = np.empty(0), np.empty(0)
        n = lam1.size + lam2.size + lam3.size
        last = np.zeros(n, bool)
        last[-_GL_NODES:] = True
        avg = np.zeros(n, bool)
        avg[lam1.size + lam2.size :] = True
        owners.append(np.full(n, iq))
        lams.append(np.concatenate([lam1, lam2, lam3]))
        weights.append(np.concatenate([w1, w2, w3]))
        lasts.append(last)
        avgs.append(avg)
    cat = np.concatenate
    return _Nodes(cat(owners), cat(lams), cat(weights), cat(lasts), cat(avgs), lmax_out)


#: Wave-angle nodes evaluated at once (memory: 16 n_x bytes each).
_CHUNK = 8192
#: Largest lambda_max accepted (a cap on the node count).
_LAMBDA_CAP = 400.0
#: Most wave-angle nodes per speed (memory guard).
_MAX_NODES_PER_SPEED = 200_000


def _default_lambda_max(k0: np.ndarray, length: float, depth: float, dx: float) -> np.ndarray:
    """Default lambda_max: exp(k0 lambda^2 z) decayed to e^-6 at 1/8 of the depth, at least 4 and
    40 / (k0 L), at most the resolution pi / (k0 dx) of the offsets; the algebraic tail beyond it
    is added by formula."""
    by_depth = np.sqrt(8.0 * 6.0 / (k0 * max(depth, 1e-12)))
    by_length = 40.0 / (k0 * length)
    by_grid = math.pi / (k0 * dx)
    return np.clip(np.maximum(np.maximum(by_depth, by_length), 4.0), 4.0, np.maximum(by_grid, 4.0))


def michell_wave_resistance(
    x: np.ndarray,
    z: np.ndarray,
    half_thickness: np.ndarray,
    speed: np.ndarray,
    *,
    separation: float | None = None,
    stagger: float = 0.0,
    rho: float = RHO_SEA_WATER,
    g: float = GRAVITY,
    n_theta: int | None = None,
    lambda_max: float | None = None,
    tail: bool = True,
    _isolated: bool = False,
) -> np.ndarray:
    """Michell's wave resistance (1) of a thin hull or a catamaran of two, vectorised over speed.

    Parameters
    ----------
    x : ndarray, shape (n_x,)
        Equally spaced stations, m, aft to fore (odd count).
    z : ndarray, shape (n_z,)
        Equally spaced heights relative to the waterline, m, keel (< 0) to waterline (0), odd count.
    half_thickness : ndarray, shape (n_x, n_z)
        Half-thickness Y(x, z) = (y_port - y_starboard) / 2 of the (demi)hull, m.
    speed : ndarray, shape (n_u,)
        Ship speeds U > 0, m/s.
    separation : float, optional
        Centre spacing S of a catamaran's demihulls, m (None: a single hull).
    stagger : float
        Longitudinal offset of the port demihull ahead of the starboard one, m.
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).
    n_theta : int, optional
        Total wave-angle nodes per speed (default: adaptive, 8 Gauss points per 2 pi of phase).
    lambda_max : float, optional
        Upper limit of lambda = sec(theta) (default: from depth decay and grid resolution).
    tail : bool
        Add the algebraic tail beyond ``lambda_max`` (Tuck 1989).

    Returns
    -------
    ndarray, shape (n_u,)
        Wave resistance R_w of the whole configuration (both demihulls of a catamaran), N.
    """
    x = np.asarray(x, float)
    z = np.asarray(z, float)
    y = np.asarray(half_thickness, float)
    if y.shape != (x.size, z.size):
        raise HullInputError(f"michell: half_thickness must have shape {(x.size, z.size)}, got {y.shape}")
    u = np.atleast_1d(np.asarray(speed, float))
    if np.any(~np.isfinite(u)) or np.any(u <= 0):
        raise HullInputError("michell: every speed must be finite and > 0")
    k0 = g / (u * u)
    length = float(x[-1] - x[0])
    depth = float(-z[0])
    dx = float(x[1] - x[0])
    if lambda_max is None:
        lmax = _default_lambda_max(k0, length, depth, dx)
    else:
        lmax = np.full(k0.shape, float(lambda_max))
    lmax = np.minimum(lmax, _LAMBDA_CAP)
    nodes = _lambda_nodes(k0, length, separation, stagger, n_theta, lmax)
    if nodes.lam.size > _MAX_NODES_PER_SPEED * u.size:
        raise HullInputError("michell: too many wave-angle nodes (lower lambda_max or n_theta)")
    owner, lam, w = nodes.owner, nodes.lam, nodes.weight
    kq = k0[owner]
    # in chunks of nodes: the (n_x, n_nodes) work arrays stay small at very low Froude numbers
    f = np.empty(lam.shape, complex)
    for a in range(0, lam.size, _CHUNK):
        f[a : a + _CHUNK] = michell_amplitude(x, z, y, kq[a : a + _CHUNK], lam[a : a + _CHUNK])
    factor = interference_factor(kq, lam, separation, stagger)
    if separation is not None:
        factor = np.where(nodes.averaged, 2.0, factor)
    f2 = lam * lam * np.abs(f) ** 2
    if _isolated:
        # the same amplitudes with the mean factor 2: the two hulls far apart
        iso = _michell_integral(nodes, f2 * 2.0, w, u.size, tail)
        return np.stack([_michell_integral(nodes, f2 * factor, w, u.size, tail), iso]) * (
            4.0 * rho * g * g / (math.pi * u * u)
        )
    return 4.0 * rho * g * g / (math.pi * u * u) * _michell_integral(nodes, f2 * factor, w, u.size, tail)


def _michell_integral(nodes: _Nodes, integrand: np.ndarray, w: np.ndarray, n_u: int, tail: bool) -> np.ndarray:
    """Sum of integrand * weight per speed, plus the algebraic tail beyond lambda_max."""
    owner, lam = nodes.owner, nodes.lam
    integral = np.bincount(owner, weights=integrand * w, minlength=n_u)
    if tail:
        # integrand of (1) in lambda ~ C lambda^-5 (lambda^2/sqrt(lambda^2-1) |F|^2 ~ lambda |F|^2, |F| ~ lambda^-3):
        # the tail beyond lambda_max is lambda_max * f(lambda_max) / 4, f averaged over the last panel
        root = np.sqrt(lam * lam - 1.0)
        wl = np.where(nodes.last, w * root, 0.0)
        mean_last = np.bincount(owner, weights=integrand / root * wl, minlength=n_u) / np.maximum(
            np.bincount(owner, weights=wl, minlength=n_u), 1e-300
        )
        integral = integral + nodes.lambda_max * mean_last / 4.0
    return integral


def _michell_pair(
    x: np.ndarray,
    z: np.ndarray,
    y: np.ndarray,
    u: np.ndarray,
    separation: float | None,
    stagger: float,
    rho: float,
    g: float,
    n_theta: int | None,
    lambda_max: float | None,
    tail: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """(R_w of the configuration, R_w of the same hulls far apart) from one set of amplitudes, N."""
    if separation is None:
        r = michell_wave_resistance(x, z, y, u, rho=rho, g=g, n_theta=n_theta, lambda_max=lambda_max, tail=tail)
        return r, r
    both = michell_wave_resistance(
        x, z, y, u, separation=separation, stagger=stagger, rho=rho, g=g, n_theta=n_theta,
        lambda_max=lambda_max, tail=tail, _isolated=True,
    )
    return both[0], both[1]


# ------------------------------------------------------------------ offsets
@dataclass(frozen=True, eq=False)
class CentreplaneOffsets:
    """The thin-ship offsets of a (demi)hull on an equally spaced x-z table (immutable).

    Attributes
    ----------
    x : ndarray, shape (n_x,)
        Stations over the wetted length, m (hull frame), aft to fore.
    z : ndarray, shape (n_z,)
        Heights relative to the waterline, m, from the keel (< 0) to the waterline (0).
    half_thickness : ndarray, shape (n_x, n_z)
        (y_port - y_starboard) / 2 at (x, z): drives Michell's source sheet, m.
    camber : ndarray, shape (n_x, n_z)
        (y_port + y_starboard) / 2 (0 for a symmetric hull; not used by Michell's integral), m.
    waterline_z : float
        Height of the waterline in the hull frame, m.
    """

    x: np.ndarray
    z: np.ndarray
    half_thickness: np.ndarray
    camber: np.ndarray
    waterline_z: float

    def __post_init__(self) -> None:
        for name in ("x", "z", "half_thickness", "camber"):
            object.__setattr__(self, name, _ro(getattr(self, name)))


def _widths(ys: np.ndarray, zs: np.ndarray, levels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Port-most and starboard-most y of a closed polygon at each height (NaN where it misses)."""
    y0, z0 = ys, zs
    y1, z1 = np.roll(ys, -1), np.roll(zs, -1)
    zq = levels[:, None]
    dz = z1 - z0
    flat = np.abs(dz) < 1e-14
    t = (zq - z0) / np.where(flat, 1.0, dz)
    hit = ~flat & (t >= 0.0) & (t <= 1.0)
    yc = y0 + t * (y1 - y0)
    on = flat & (np.abs(zq - z0) < 1e-12)
    ymax = np.maximum(
        np.where(hit, yc, -np.inf).max(axis=1), np.where(on, np.maximum(y0, y1), -np.inf).max(axis=1)
    )
    ymin = np.minimum(np.where(hit, yc, np.inf).min(axis=1), np.where(on, np.minimum(y0, y1), np.inf).min(axis=1))
    miss = ~np.isfinite(ymax)
    return np.where(miss, np.nan, ymax), np.where(miss, np.nan, ymin)


@cached_per_hull
def centreplane_offsets(hull: Hull, n_x: int = DEFAULT_N_X, n_z: int = DEFAULT_N_Z) -> CentreplaneOffsets:
    """Sample a hull's wetted part to the equally spaced x-z table Michell's integral needs.

    The analysis hull (:func:`hullblend.geometry.analysis_hull`, spline-refined) is cut at
    ``n_x`` equally spaced stations over the wetted length (the ends moved inside by 1e-7 L, so a
    transom gives its section) and each wetted section at ``n_z`` equally spaced heights from the
    lowest wetted point to the waterline; at each height the section's port-most and
    starboard-most points give y_port and y_starboard (a section with a bulb or tumblehome is
    taken by its outer envelope).

    Parameters
    ----------
    hull : Hull
        The (demi)hull at its design waterline.
    n_x, n_z : int
        Odd numbers (>= 3) of stations and waterlines.

    Returns
    -------
    CentreplaneOffsets
    """
    if n_x < 3 or n_x % 2 == 0 or n_z < 3 or n_z % 2 == 0:
        raise HullInputError(f"offsets: n_x and n_z must be odd and >= 3, got {n_x}, {n_z}")
    wl = hull.check_waterline()
    ah = analysis_hull(hull)
    tri, _ = surface_triangles(ah)
    wet, _ = clip_triangles_below(tri, wl)
    if wet.shape[0] == 0:
        raise HullInputError(f"hull '{hull.name}': nothing is wetted at waterline z = {wl:.4g} m")
    xa, xf = float(wet[:, :, 0].min()), float(wet[:, :, 0].max())
    zk = float(wet[:, :, 2].min())
    if not xf - xa > 1e-9 * max(1.0, abs(xa)):
        raise HullInputError(f"hull '{hull.name}': zero-length waterline (wetted length {xf - xa:.3g} m)")
    if not wl - zk > 0:
        raise HullInputError(f"hull '{hull.name}': zero draft")
    x = np.linspace(xa, xf, n_x)
    zrel = np.linspace(zk - wl, 0.0, n_z)
    levels = wl + zrel
    levels[-1] = wl - 1e-9 * (wl - zk)  # just below the waterline: the contour's ends lie on it
    yp = np.zeros((n_x, n_z))
    ys = np.zeros((n_x, n_z))
    for i, sec in enumerate(cut_sections(ah, x, wl)):
        if sec.is_empty:
            continue
        hi, lo = _widths(np.asarray(sec.y), np.asarray(sec.z), levels)
        ok = np.isfinite(hi)
        yp[i, ok] = hi[ok]
        ys[i, ok] = lo[ok]
    half = np.maximum(0.5 * (yp - ys), 0.0)
    return CentreplaneOffsets(x, zrel, half, 0.5 * (yp + ys), wl)


# ----------------------------------------------------------------- friction
def ittc57_friction(reynolds: np.ndarray) -> np.ndarray:
    """ITTC-1957 model-ship correlation line C_F = 0.075 / (log10 Re - 2)^2.

    Parameters
    ----------
    reynolds : array_like
        Reynolds number U L / nu (> 100).

    Returns
    -------
    ndarray
        C_F, same shape.
    """
    re = np.asarray(reynolds, float)
    if np.any(~(re > 100.0)):
        raise HullInputError("ITTC-57: Reynolds number must be > 100")
    return 0.075 / (np.log10(re) - 2.0) ** 2


# ------------------------------------------------------------------- result
@dataclass(frozen=True, eq=False)
class ResistanceResult:
    """Calm-water resistance of the whole vessel over Froude numbers (arrays read-only, shape (n_fn,)).

    Coefficients are on the whole vessel's static wetted surface ``wetted_surface`` (both
    demihulls of a catamaran, transom excluded), forces in N, speeds in m/s.

    Attributes
    ----------
    fn, speed, reynolds : Froude number U / sqrt(g L_WL), speed, Reynolds number U L_WL / nu.
    cw, cf, ct : wave-making (Michell), frictional (ITTC-57) and total coefficients;
        ct = (1 + form_factor) cf + cw + correlation_allowance + c_transom.
    c_transom : the dry-transom hydrostatic drag on the wetted surface (0 unless asked).
    rw, rf, r_transom, rt : wave, frictional ((1 + k) C_F q S), transom and total resistance, N.
    rw_isolated : wave resistance of the same number of hulls far apart (2 R_w of one
        demihull alone for a catamaran; = rw for a monohull), N.
    interference : rw / rw_isolated (the catamaran interference factor; 1 for a monohull).
    form_factor, correlation_allowance : k in (1 + k) and C_A used.
    wetted_surface, length : whole-vessel wetted surface (m^2) and waterline length (m).
    s_over_l, separation, stagger : catamaran spacing S/L, S (m) and stagger (m); None/0 for a monohull.
    n_hulls : 1 or 2.
    rho, nu, g : water density, kinematic viscosity and gravity used.
    """

    fn: np.ndarray
    speed: np.ndarray
    reynolds: np.ndarray
    cw: np.ndarray
    cf: np.ndarray
    ct: np.ndarray
    c_transom: np.ndarray
    rw: np.ndarray
    rf: np.ndarray
    r_transom: np.ndarray
    rt: np.ndarray
    rw_isolated: np.ndarray
    interference: np.ndarray
    form_factor: float
    correlation_allowance: float
    wetted_surface: float
    length: float
    s_over_l: float | None
    separation: float | None
    stagger: float
    n_hulls: int
    rho: float
    nu: float
    g: float
    transom_drag: bool = False
    transom_area: float = 0.0
    notes: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        for name in (
            "fn", "speed", "reynolds", "cw", "cf", "ct", "c_transom", "rw", "rf", "r_transom", "rt",
            "rw_isolated", "interference",
        ):
            object.__setattr__(self, name, _ro(getattr(self, name)))
        object.__setattr__(self, "notes", tuple(self.notes))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary: the contract keys ``fn``, ``cw``, ``cf``, ``ct``, ``rt`` and extras."""
        arrays = {
            k: getattr(self, k).tolist()
            for k in (
                "fn", "cw", "cf", "ct", "rt", "speed", "reynolds", "rw", "rf", "r_transom", "c_transom",
                "rw_isolated", "interference",
            )
        }
        scalars = {
            "form_factor": self.form_factor,
            "correlation_allowance": self.correlation_allowance,
            "wetted_surface": self.wetted_surface,
            "length": self.length,
            "s_over_l": self.s_over_l,
            "separation": self.separation,
            "stagger": self.stagger,
            "n_hulls": self.n_hulls,
            "transom_drag": self.transom_drag,
            "transom_area": self.transom_area,
            "rho": self.rho,
            "nu": self.nu,
            "g": self.g,
        }
        return {**arrays, **scalars}


def _check_finite(value: float, name: str, lo: float | None = None, strict: bool = False) -> float:
    v = float(value)
    if not math.isfinite(v) or (lo is not None and (v <= lo if strict else v < lo)):
        rel = ">" if strict else ">="
        raise HullInputError(f"{name} = {value!r}: must be a finite number" + (f" {rel} {lo}" if lo is not None else ""))
    return v


def _transom(ah: Hull, x_aft: float, wl: float, length: float) -> tuple[float, float]:
    """(area, centroid depth) of the wetted transom: the section at the aft end of the wetted length."""
    sec = cut_sections(ah, np.array([x_aft]), wl)[0]
    if sec.is_empty:
        return 0.0, 0.0
    area = sec.area
    if area <= 1e-6 * length * length * 1e-2:
        return 0.0, 0.0
    return area, wl - sec.centroid[1]


def resistance(
    hull: Hull,
    fn: np.ndarray,
    *,
    s_over_l: float | None = None,
    stagger: float = 0.0,
    form_factor: float = 0.0,
    correlation_allowance: float = 0.0,
    transom_drag: bool = False,
    rho: float = RHO_SEA_WATER,
    nu: float = NU_SEA_WATER,
    g: float = GRAVITY,
    n_theta: int | None = None,
    n_x: int = DEFAULT_N_X,
    n_z: int = DEFAULT_N_Z,
) -> ResistanceResult:
    """Calm-water resistance of a monohull, or of a catamaran of two mirror-image demihulls.

    Parameters
    ----------
    hull : Hull
        A monohull, or the port demihull (own frame) of a catamaran.
    fn : array_like, shape (n_fn,)
        Froude numbers U / sqrt(g L_WL) (> 0).
    s_over_l : float, optional
        Demihull centre spacing over the waterline length; None for a monohull.
    stagger : float
        Longitudinal offset of the port demihull ahead of the starboard one, m (catamaran only).
    form_factor : float
        k in (1 + k) C_F (for a catamaran the (1 + beta k) - 1 of Insel & Molland 1992), >= -1.
    correlation_allowance : float
        C_A added to C_T (default 0).
    transom_drag : bool
        Add the hydrostatic drag rho g A_T z_c of a dry transom (Doctors & Day 1997).
    rho, nu, g : float
        Density (kg/m^3), kinematic viscosity (m^2/s), gravity (m/s^2).
    n_theta : int, optional
        Wave-angle nodes per Froude number (default adaptive).
    n_x, n_z : int
        Odd sizes of the offsets table (stations, waterlines).

    Returns
    -------
    ResistanceResult

    Raises
    ------
    HullInputError
        For Fn <= 0, a zero-length waterline, a spacing that makes the demihulls overlap, or a bad option.
    """
    fn_arr = np.atleast_1d(np.asarray(fn, dtype=float))
    if fn_arr.ndim != 1 or fn_arr.size == 0:
        raise HullInputError("--fn: give at least one Froude number")
    if np.any(~np.isfinite(fn_arr)) or np.any(fn_arr <= 0):
        raise HullInputError(f"--fn: every Froude number must be finite and > 0 (got {fn_arr.min():.4g})")
    rho = _check_finite(rho, "--rho", 0.0, strict=True)
    nu = _check_finite(nu, "nu", 0.0, strict=True)
    g = _check_finite(g, "--g", 0.0, strict=True)
    k = _check_finite(form_factor, "--form-factor", -1.0, strict=True)
    ca = _check_finite(correlation_allowance, "--ca")
    stagger = _check_finite(stagger, "--stagger")
    hs = hydrostatics(hull)
    length = hs.length_wl
    if not length > 0:
        raise HullInputError(f"hull '{hull.name}': zero-length waterline")
    separation = None
    n_hulls = 1
    if s_over_l is not None:
        s_over_l = _check_finite(s_over_l, "--s-over-l", 0.0, strict=True)
        separation = s_over_l * length
        if separation / 2 + float(hull.y.min()) <= 0.0:
            raise HullInputError(
                f"--s-over-l {s_over_l:g}: separation S = {separation:.4g} m makes the demihulls overlap "
                f"(the demihull reaches {-float(hull.y.min()):.4g} m inboard of its centreline)"
            )
        n_hulls = 2
    elif stagger != 0.0:
        raise HullInputError("--stagger needs --s-over-l (a catamaran)")
    off = centreplane_offsets(hull, n_x, n_z)
    speed = fn_arr * math.sqrt(g * length)
    rw, rw_iso = _michell_pair(off.x, off.z, off.half_thickness, speed, separation, stagger, rho, g, n_theta, None)
    wetted = n_hulls * hs.wetted_surface
    q = 0.5 * rho * speed * speed
    reynolds = speed * length / nu
    cf = ittc57_friction(reynolds)
    cw = rw / (q * wetted)
    area_t, depth_t = (0.0, 0.0)
    if transom_drag:
        area_t, depth_t = _transom(analysis_hull(hull), float(off.x[0]), off.waterline_z, length)
    r_tr = np.full(fn_arr.shape, n_hulls * rho * g * area_t * depth_t)
    c_tr = r_tr / (q * wetted)
    ct = (1.0 + k) * cf + cw + ca + c_tr
    rt = q * wetted * ct
    rf = q * wetted * (1.0 + k) * cf
    with np.errstate(divide="ignore", invalid="ignore"):
        inter = np.where(rw_iso > 0, rw / np.where(rw_iso > 0, rw_iso, 1.0), 1.0)
    notes = []
    if transom_drag and area_t == 0.0:
        notes.append("transom drag asked but the hull has no wetted transom")
    return ResistanceResult(
        fn=fn_arr, speed=speed, reynolds=reynolds, cw=cw, cf=cf, ct=ct, c_transom=c_tr, rw=rw, rf=rf,
        r_transom=r_tr, rt=rt, rw_isolated=rw_iso, interference=inter, form_factor=k,
        correlation_allowance=ca, wetted_surface=wetted, length=length, s_over_l=s_over_l,
        separation=separation, stagger=stagger, n_hulls=n_hulls, rho=rho, nu=nu, g=g,
        transom_drag=bool(transom_drag), transom_area=n_hulls * area_t, notes=tuple(notes),
    )


# ------------------------------------------------------------ wave spectrum
@dataclass(frozen=True, eq=False)
class WaveSpectrum:
    """Free-wave amplitude spectrum of a hull or catamaran at one speed (arrays read-only).

    The far-field waves are zeta = Re int A(theta) exp(-i k0 sec^2(theta) (x cos theta +
    y sin theta)) d theta over (-pi/2, pi/2), normalised so that Havelock's (1934) energy
    formula R_w = (pi rho U^2 / 2) int |A|^2 cos^3(theta) d theta holds (Eggers 1955 form).

    Attributes
    ----------
    theta : ndarray, shape (n,)
        Wave angles, rad (0: transverse waves; positive: waves travelling to port).
    amplitude : ndarray of complex, shape (n,)
        A(theta), m (phase relative to the origin of the hull frame).
    fn, speed : float
    separation, stagger : float or None, float
    """

    theta: np.ndarray
    amplitude: np.ndarray
    fn: float
    speed: float
    separation: float | None
    stagger: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "theta", _ro(self.theta))
        amp = np.array(self.amplitude, dtype=complex, copy=True)
        amp.setflags(write=False)
        object.__setattr__(self, "amplitude", amp)

    @property
    def abs_amplitude(self) -> np.ndarray:
        """|A(theta)|, m."""
        return np.abs(self.amplitude)


def free_wave_amplitude(
    x: np.ndarray,
    z: np.ndarray,
    half_thickness: np.ndarray,
    speed: float,
    theta: np.ndarray,
    *,
    separation: float | None = None,
    stagger: float = 0.0,
    g: float = GRAVITY,
) -> np.ndarray:
    """Free-wave amplitude A(theta) = (2 k0 / pi) sec^3(theta) F_tot(theta) (see :class:`WaveSpectrum`).

    F_tot is Michell's F (eq. 2) times the catamaran's phase sum
    exp(i (k_x d/2 + k_y S/2)) + exp(-i (k_x d/2 + k_y S/2)) (k_y signed with theta).

    Parameters
    ----------
    x, z, half_thickness : the offsets table (see :func:`michell_amplitude`).
    speed : float
        U, m/s.
    theta : ndarray, shape (n,)
        Wave angles in (-pi/2, pi/2), rad.
    separation, stagger : catamaran centre spacing and stagger, m.
    g : float

    Returns
    -------
    ndarray of complex, shape (n,), m
    """
    th = np.asarray(theta, float)
    if np.any(np.abs(th) >= 0.5 * math.pi):
        raise HullInputError("wave spectrum: every theta must lie in (-pi/2, pi/2)")
    k0 = g / float(speed) ** 2
    lam = 1.0 / np.cos(th)
    f = michell_amplitude(x, z, half_thickness, np.full(th.shape, k0), lam)
    if separation is not None:
        kx = k0 * lam
        ky = k0 * lam * lam * np.sin(th)
        ph = 0.5 * (kx * stagger + ky * separation)
        f = f * 2.0 * np.cos(ph)
    return 2.0 * k0 / math.pi * lam**3 * f


def wave_spectrum(
    hull: Hull,
    fn: float,
    *,
    s_over_l: float | None = None,
    stagger: float = 0.0,
    theta: np.ndarray | None = None,
    g: float = GRAVITY,
    n_x: int = DEFAULT_N_X,
    n_z: int = DEFAULT_N_Z,
) -> WaveSpectrum:
    """Free-wave amplitude spectrum of a hull (or catamaran) at a Froude number.

    Parameters
    ----------
    hull : Hull
    fn : float
        Froude number U / sqrt(g L_WL) (> 0).
    s_over_l, stagger : catamaran spacing (S / L) and stagger (m), as in :func:`resistance`.
    theta : ndarray, optional
        Wave angles in (-pi/2, pi/2), rad (default 721 from -88 to 88 deg).
    g : float
    n_x, n_z : int
        Offsets table size.

    Returns
    -------
    WaveSpectrum
    """
    fn = _check_finite(fn, "--fn", 0.0, strict=True)
    off = centreplane_offsets(hull, n_x, n_z)
    length = float(off.x[-1] - off.x[0])
    length = hydrostatics(hull).length_wl or length
    separation = None
    if s_over_l is not None:
        s_over_l = _check_finite(s_over_l, "--s-over-l", 0.0, strict=True)
        separation = s_over_l * length
        if separation / 2 + float(hull.y.min()) <= 0.0:
            raise HullInputError(f"--s-over-l {s_over_l:g}: separation S = {separation:.4g} m makes the demihulls overlap")
    th = np.radians(np.linspace(-88.0, 88.0, 721)) if theta is None else np.asarray(theta, float)
    speed = fn * math.sqrt(g * length)
    amp = free_wave_amplitude(off.x, off.z, off.half_thickness, speed, th, separation=separation,
                              stagger=stagger, g=g)
    return WaveSpectrum(th, amp, fn, speed, separation, stagger)
