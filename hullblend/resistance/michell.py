"""Michell's wave resistance: the wave-angle quadrature of Michell's integral and the catamaran interference.

Michell (1898) in the form of Tuck (1989): with the hull amplitude F(lambda) of
:func:`~hullblend.resistance.amplitude.michell_amplitude` (eq. 2),

    R_w = (4 rho g^2 / (pi U^2)) * int_1^inf  lambda^2 / sqrt(lambda^2 - 1) * |F(lambda)|^2  d lambda      (1)

The singularity of (1) at lambda = 1 (theta = 0, transverse waves) is removed by lambda = 1 + u^2
on [1, 2] (d lambda / sqrt(lambda^2 - 1) = 2 du / sqrt(2 + u^2)); beyond lambda = 2 the variable
is the phase phi = k0 (L + |d|) lambda + k0 S lambda^2 of the integrand's fastest oscillation, so
the composite Gauss-Legendre rule has the same number of nodes per oscillation at every Froude
number. The integral is cut at ``lambda_max`` (default: where exp(k0 lambda^2 z) has fallen to
e^-6 at 1/8 of the draft, at least 4 and 40 / (k0 L), at most the table's resolution
pi / (k0 dx)) and the rest added from the algebraic decay of (1): with a finite waterline slope
at the ends, |F| ~ lambda^-3 (two integrations by parts of (2)) and the integrand ~ lambda^-5,
so the tail is lambda_max f(lambda_max) / 4, f averaged over the last panel (within 4e-4 of a
400 001-point reference, see the tests).

Catamaran (Tuck & Lazauskas 1998, "Optimum spacing of a family of multihulls", Ship Technology
Research 45; Insel & Molland 1992): the port demihull at (x, y) = (+d/2, +S/2) and its mirror
image at (-d/2, -S/2) (S the centre spacing, d the stagger, port hull forward for d > 0) have
the same thickness F(lambda) and their free waves superpose with phases exp(i (k_x x0 + k_y y0)),
k_x = k0 lambda, k_y = k0 lambda sqrt(lambda^2 - 1). Folding theta and -theta into (1), |F|^2
is multiplied by

    I(lambda) = 2 [cos^2(k_x d/2 + k_y S/2) + cos^2(k_x d/2 - k_y S/2)]      (3)

which is 4 cos^2(k_y S / 2) without stagger and averages to 2 (twice one demihull) as S -> infinity.

Limits (checked before anything is allocated, :func:`wave_angle_nodes`): the node count follows the
phase, about 2.55 / Fn^2 for a monohull at low Fn, and at most :data:`MAX_NODES_PER_SPEED` are taken
per speed, so Froude numbers below about :data:`MIN_FROUDE` (0.0036) are refused; speeds are
evaluated in groups of at most that many nodes. Demihulls with k0 S >= :data:`FAR_APART_K0S` (1000)
are computed as twice one demihull (the factor (3) replaced by its mean 2), so any spacing costs no
more than a monohull.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..conventions import GRAVITY, RHO_SEA_WATER
from ..errors import HullInputError
from .amplitude import michell_amplitude

__all__ = ["interference_factor", "michell_wave_resistance", "wave_angle_nodes", "MAX_NODES_PER_SPEED",
           "MIN_FROUDE", "FAR_APART_K0S"]

#: Gauss-Legendre nodes per panel of the wave-angle quadrature.
_GL_NODES = 8
#: Phase (rad) spanned by one Gauss-Legendre panel beyond lambda = 2 (two oscillations).
_PANEL_PHASE = 4.0 * math.pi
_GL = np.polynomial.legendre.leggauss(_GL_NODES)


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


#: Demihulls far apart: at k0 S = S / (Fn^2 L) of at least this, the catamaran's wave resistance is computed as
#: twice one demihull's (the factor (3) replaced by its mean 2 at every node). The cross term of (3) oscillates
#: k0 S lambda sqrt(lambda^2 - 1) / (2 pi) times and cancels: measured |R_w / (2 R_w,demihull) - 1| < 7e-5 for
#: k0 S >= 25, < 2e-5 for k0 S >= 100 and < 4e-6 for k0 S >= 300 (Wigley and chine-transom demihulls, Fn 0.2-1,
#: S/L 0.5-64), far below the quadrature's 4e-4. Without it the phase k0 S lambda^2 would set the node count
#: (4e9 nodes at S/L = 1e8).
FAR_APART_K0S = 1000.0


def _effective_separation(k0: float, separation: float | None) -> float:
    """S in the node layout: 0 for a monohull or for demihulls far apart (k0 S >= :data:`FAR_APART_K0S`)."""
    if separation is None or k0 * float(separation) >= FAR_APART_K0S:
        return 0.0
    return float(separation)


def _panel_counts(kk: float, l_eff: float, s_eff: float, lambda_max: float, n_theta: int | None
                  ) -> tuple[float, float, int, int, int]:
    """(lambda_max, lambda_c, panels of part 1, 2 and 3) of one speed's quadrature (see :func:`_lambda_nodes`)."""
    lm = max(float(lambda_max), 2.5)
    lc = lm if s_eff == 0 else min(lm, max(2.5, 0.5 * lm, math.sqrt(40.0 * math.pi / (kk * s_eff))))
    # part 1: lambda = 1 + u^2, u in [0, 1]
    ph1 = kk * (l_eff + 3.0 * s_eff)
    n1 = max(2, math.ceil(2.0 * ph1 / _PANEL_PHASE))
    p2a0, p2a1 = kk * (l_eff * 2.0 + s_eff * 4.0), kk * (l_eff * lc + s_eff * lc * lc)
    n2a = max(1, math.ceil((p2a1 - p2a0) / _PANEL_PHASE))
    n2b = math.ceil(kk * l_eff * (lm - lc) / _PANEL_PHASE) if lm > lc * (1 + 1e-12) else 0
    if n_theta is not None:
        per = max(3, int(n_theta) // _GL_NODES)
        n1 = max(1, per // 4)
        if n2b:
            n2a = max(1, (per - n1) // 2)
            n2b = max(1, per - n1 - n2a)
        else:
            n2a = max(1, per - n1)
    return lm, lc, n1, n2a, n2b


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
    l_eff = length + abs(stagger)
    owners, lams, weights, lasts, avgs = [], [], [], [], []
    lmax_out = np.empty(len(k0))
    for iq, kk in enumerate(np.atleast_1d(k0)):
        s_eff = _effective_separation(kk, separation)
        lm, lc, n1, n2a, n2b = _panel_counts(kk, l_eff, s_eff, float(lambda_max[iq]), n_theta)
        lmax_out[iq] = lm
        p2a0, p2a1 = kk * (l_eff * 2.0 + s_eff * 4.0), kk * (l_eff * lc + s_eff * lc * lc)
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
        avg[0 if s_eff == 0 else lam1.size + lam2.size :] = True  # far apart: every node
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
#: Most wave-angle nodes of one speed, and of the speeds evaluated together. A node costs ~100 B of node arrays
#: and one hull amplitude (2) over the n_x x n_z table (~13 us at the default 121 x 25): 200 000 nodes are
#: 20 MB and ~3 s. The count is (8 / (4 pi)) times the phase k0 (L lambda_max + S lambda_c^2) spanned,
#: 2.55 / Fn^2 for a monohull at low Fn (lambda_max = 4): the limit is reached at Fn = 0.0036
#: (:data:`MIN_FROUDE`); lower Froude numbers are refused, not computed.
MAX_NODES_PER_SPEED = 200_000
#: About the lowest Froude number U / sqrt(g L) Michell's integral is computed at (the exact bound depends on
#: the hull's depth and a catamaran's spacing, see :func:`wave_angle_nodes`): sqrt(2.55 / MAX_NODES_PER_SPEED).
#: Below it the wave resistance is negligible: C_W / C_F < 2e-8 at Fn 0.004 on every library parent (Wigley:
#: C_W = 6e-10 against C_F = 0.011).
MIN_FROUDE = math.sqrt(8.0 / math.pi / MAX_NODES_PER_SPEED)


def _lambda_max(k0: np.ndarray, x: np.ndarray, z: np.ndarray, lambda_max: float | None) -> np.ndarray:
    """lambda_max per speed: the given one or the default (:func:`_default_lambda_max`), capped at _LAMBDA_CAP."""
    if lambda_max is None:
        lmax = _default_lambda_max(k0, float(x[-1] - x[0]), float(-z[0]), float(x[1] - x[0]))
    else:
        lmax = np.full(k0.shape, float(lambda_max))
    return np.minimum(lmax, _LAMBDA_CAP)


def wave_angle_nodes(
    x: np.ndarray,
    z: np.ndarray,
    speed: np.ndarray,
    *,
    separation: float | None = None,
    stagger: float = 0.0,
    g: float = GRAVITY,
    n_theta: int | None = None,
    lambda_max: float | None = None,
) -> np.ndarray:
    """Wave-angle nodes the quadrature of (1) takes at each speed, counted before anything is allocated.

    Parameters
    ----------
    x, z : ndarray
        Stations and heights of the offsets table, m (as :func:`michell_wave_resistance`).
    speed : ndarray, shape (n_u,)
        Speeds U > 0, m/s.
    separation, stagger, g, n_theta, lambda_max
        As :func:`michell_wave_resistance`.

    Returns
    -------
    ndarray of int, shape (n_u,)
        ``_GL_NODES`` times the panels, each spanning ``_PANEL_PHASE`` of the phase
        k0 (L lambda + S lambda^2): about 2.55 / Fn^2 for a monohull at low Fn.
    """
    x = np.asarray(x, float)
    u = np.atleast_1d(np.asarray(speed, float))
    k0 = g / (u * u)
    lmax = _lambda_max(k0, x, np.asarray(z, float), lambda_max)
    l_eff = float(x[-1] - x[0]) + abs(stagger)
    out = np.empty(u.size, int)
    for i, kk in enumerate(k0):
        _, _, n1, n2a, n2b = _panel_counts(float(kk), l_eff, _effective_separation(float(kk), separation),
                                           float(lmax[i]), n_theta)
        out[i] = _GL_NODES * (n1 + n2a + n2b)
    return out


def _default_lambda_max(k0: np.ndarray, length: float, depth: float, dx: float) -> np.ndarray:
    """Default lambda_max: exp(k0 lambda^2 z) decayed to e^-6 at 1/8 of the depth, at least 4 and
    40 / (k0 L), at most the resolution pi / (k0 dx) of the offsets; the algebraic tail beyond it
    is added by formula."""
    by_depth = np.sqrt(8.0 * 6.0 / (k0 * max(depth, 1e-12)))
    by_length = 40.0 / (k0 * length)
    by_grid = math.pi / (k0 * dx)
    return np.clip(np.maximum(np.maximum(by_depth, by_length), 4.0), 4.0, np.maximum(by_grid, 4.0))




def _weighted_amplitudes(
    x: np.ndarray,
    z: np.ndarray,
    half_thickness: np.ndarray,
    speed: np.ndarray,
    separation: float | None,
    stagger: float,
    g: float,
    n_theta: int | None,
    lambda_max: float | None,
) -> tuple[_Nodes, np.ndarray, np.ndarray, np.ndarray]:
    """The integrand of (1) at every wave-angle node of every speed: (nodes, lambda^2 |F|^2, I of (3), speeds).

    I is replaced by its mean 2 on the nodes flagged ``averaged`` (see :func:`_lambda_nodes`).
    """
    x = np.asarray(x, float)
    z = np.asarray(z, float)
    y = np.asarray(half_thickness, float)
    if y.shape != (x.size, z.size):
        raise HullInputError(
            f"half_thickness: must have shape {(x.size, z.size)}, got {y.shape}", parameter="half_thickness"
        )
    u = np.atleast_1d(np.asarray(speed, float))
    k0 = g / (u * u)
    nodes = _lambda_nodes(k0, float(x[-1] - x[0]), separation, stagger, n_theta, _lambda_max(k0, x, z, lambda_max))
    lam = nodes.lam
    kq = k0[nodes.owner]
    # in chunks of nodes: the (n_x, n_nodes) work arrays stay small at very low Froude numbers
    f = np.empty(lam.shape, complex)
    for a in range(0, lam.size, _CHUNK):
        f[a : a + _CHUNK] = michell_amplitude(x, z, y, kq[a : a + _CHUNK], lam[a : a + _CHUNK])
    factor = interference_factor(kq, lam, separation, stagger)
    if separation is not None:
        factor = np.where(nodes.averaged, 2.0, factor)
    return nodes, lam * lam * np.abs(f) ** 2, factor, u


def _michell_integral(nodes: _Nodes, integrand: np.ndarray, n_u: int, tail: bool) -> np.ndarray:
    """Sum of integrand * weight per speed, plus the algebraic tail beyond lambda_max."""
    owner, lam, w = nodes.owner, nodes.lam, nodes.weight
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
    isolated: bool = False,
) -> np.ndarray:
    """Michell's wave resistance (1) of a thin hull or a catamaran of two (3), vectorised over speed.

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
    isolated : bool
        Also return R_w of the same hulls far apart, from the same amplitudes: the factor (3)
        replaced by its mean 2 (twice one demihull alone; a single hull's own R_w).

    Returns
    -------
    ndarray, shape (n_u,), or (2, n_u) with ``isolated``
        Wave resistance R_w of the whole configuration (both demihulls of a catamaran), N;
        with ``isolated`` stacked over that of the hulls far apart.
    """
    u = np.atleast_1d(np.asarray(speed, float))
    if np.any(~np.isfinite(u)) or np.any(u <= 0):
        raise HullInputError("speed: every speed must be finite and > 0", parameter="speed")
    counts = wave_angle_nodes(x, z, u, separation=separation, stagger=stagger, g=g, n_theta=n_theta,
                              lambda_max=lambda_max)
    if counts.max() > MAX_NODES_PER_SPEED:
        i = int(np.argmax(counts))
        raise HullInputError(
            f"speed {u[i]:g}: Michell's integral needs {counts[i]} wave-angle nodes at this speed, more than the "
            f"limit {MAX_NODES_PER_SPEED} (memory and time per node; the count grows as 1 / Fn^2)", parameter="speed")
    rw = np.empty(u.size)
    rw_iso = np.empty(u.size)
    for group in _speed_groups(counts):  # bounded memory: at most MAX_NODES_PER_SPEED nodes at once
        nodes, f2, factor, ug = _weighted_amplitudes(
            x, z, half_thickness, u[group], separation, stagger, g, n_theta, lambda_max
        )
        scale = 4.0 * rho * g * g / (math.pi * ug * ug)
        rw[group] = scale * _michell_integral(nodes, f2 * factor, ug.size, tail)
        if isolated and separation is not None:
            rw_iso[group] = scale * _michell_integral(nodes, f2 * 2.0, ug.size, tail)
    if not isolated:
        return rw
    if separation is None:
        return np.stack([rw, rw])
    return np.stack([rw, rw_iso])


def _speed_groups(counts: np.ndarray) -> list[slice]:
    """Consecutive speeds in groups of at most MAX_NODES_PER_SPEED nodes together (each group one speed or more)."""
    groups, start, total = [], 0, 0
    for i, c in enumerate(counts):
        if total and total + c > MAX_NODES_PER_SPEED:
            groups.append(slice(start, i))
            start, total = i, 0
        total += int(c)
    groups.append(slice(start, counts.size))
    return groups
