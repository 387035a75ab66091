"""Frequency-independent layout of the section solver: segments, lid, source sets, Rankine parts, quadrature entries.

A :class:`Layout` holds, for a batch of sections with the same segment counts,
everything of the boundary-integral system that does not depend on the
frequency (Frank 1967):

- the collocation points (segment midpoints; lid rows ask d/dz = 0) and the
  source segments of the contour and its waterline lid;
- one *source set* per image of the sources: the contour itself (own hull:
  ``mult`` 1, ``off`` 0) and, for a twin or a symmetric section solved on its
  half, its mirror image y' = -y - off (twin: off = S, the other demihull;
  half section: off = 0, the mirror in y = 0);
- per set, the closed-form Rankine integrals of ln r + ln r1 and their normal
  derivatives (:func:`log_integral`), and the quadrature entries of the
  bounded wave part (:class:`Entries`) under the near/far rule of
  :func:`pair_classes`;
- the Gauss points of the far-field amplitude integrals.

A twin of symmetric demihull sections may take its own-hull set from the port
half and its mirror (:class:`MirroredHalf`, :func:`mirror_maps`). The builders
of the Rankine parts and of the entries are those of the backend
(:mod:`.backends`); the numpy ones (:func:`rankine_numpy`, :func:`entries_numpy`)
are here.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from scipy.special import xlogy

from ..conventions import TOL

__all__ = [
    "Entries", "Layout", "LayoutBuilders", "MirroredHalf", "build_layout", "entries_numpy", "far_field", "gauss",
    "gauss_points", "half_panels", "log_integral", "mirror_maps", "mode_normals", "pair_classes", "rankine_numpy",
    "segments", "with_lid",
    "ADJACENT", "NEAR", "PAIR_NEAR", "PAIR_LONG", "PAIR_WAVE", "PAIR_FAR",
]

#: Pairs within ADJACENT panel lengths (the panel itself and its neighbours) get ``n_gauss`` points.
ADJACENT = 1.2
#: Default near-pair distance in panel lengths (2 Gauss points within it).
NEAR = 2.0
#: Pair classes of the quadrature rule: near (``n_gauss`` points), long (2), long at high
#: frequencies only (2 where nu L > TOL.hydrodynamics.far_pair_nu_l, else the far rule), far.
PAIR_NEAR, PAIR_LONG, PAIR_WAVE, PAIR_FAR = 0, 1, 2, 3
_TINY = 1e-300  # floor under logarithms of squared distances (the terms vanish there)


def segments(y: np.ndarray, z: np.ndarray) -> dict[str, np.ndarray]:
    """Segments of node polylines (..., n + 1): endpoints, midpoints, lengths and outward normals (..., n).

    The outward normal of a counter-clockwise contour (starboard -> keel -> port) is
    (t_z, -t_y), t the unit tangent (shared notes).
    """
    ay, az, by, bz = y[..., :-1], z[..., :-1], y[..., 1:], z[..., 1:]
    ln = np.hypot(by - ay, bz - az)
    safe = np.where(ln > 0, ln, 1.0)
    ty, tz = (by - ay) / safe, (bz - az) / safe
    return {
        "ay": ay, "az": az, "by": by, "bz": bz,
        "my": 0.5 * (ay + by), "mz": 0.5 * (az + bz),
        "length": ln, "ny": tz, "nz": -ty,
    }


def log_integral(py, pz, ay, az, by, bz, self_mask=None):
    """Closed-form integral of ln|P - Q| over the straight segment A -> B, and its gradient in P.

    With u, v the coordinates of P along the segment and its inward normal and L its
    length (Hess & Smith 1964; Frank 1967)::

        I = [u ln r_A - (u - L) ln r_B] - L + v alpha,   alpha the angle A-P-B

    Returns (I, dI/dy_P, dI/dz_P); shapes broadcast. ``self_mask`` marks P at the
    segment's own midpoint, approached from the outward (fluid) side (normal
    derivative +pi; Frank 1967).
    """
    L = np.hypot(by - ay, bz - az)
    safe = np.where(L > 0, L, 1.0)
    ty, tz = (by - ay) / safe, (bz - az) / safe
    dy, dz = py - ay, pz - az
    u = dy * ty + dz * tz
    v = -dy * tz + dz * ty  # along n_hat = (-t_z, t_y), the inward normal of a counter-clockwise contour
    ra2 = u * u + v * v
    rb2 = (u - L) ** 2 + v * v
    alpha = np.arctan2(L * v, v * v + u * (u - L))
    if self_mask is not None:
        alpha = np.where(self_mask, -np.pi, alpha)
        v = np.where(self_mask, 0.0, v)
    val = 0.5 * (xlogy(u, ra2) - xlogy(u - L, rb2)) - L + v * alpha
    with np.errstate(divide="ignore"):
        dldu = 0.5 * (np.log(np.where(ra2 > 0, ra2, _TINY)) - np.log(np.where(rb2 > 0, rb2, _TINY)))
    gy = dldu * ty - alpha * tz
    gz = dldu * tz + alpha * ty
    return val, gy, gz


@functools.lru_cache(maxsize=16)
def gauss(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre points and weights of order n on [0, 1] (cached, read-only)."""
    x, w = np.polynomial.legendre.leggauss(n)
    x, w = 0.5 * (x + 1.0), 0.5 * w
    x.setflags(write=False)
    w.setflags(write=False)
    return x, w


@dataclass
class Entries:
    """Quadrature entries of the wave part: one per (field point, source panel, Gauss point).

    All arrays shape (E,); ``sec`` the section, ``pair`` = i * N + j (field i, source panel j).
    Entries ``[n_single:]`` are one-point far pairs that also give the transposed pair (j, i)
    (X = z_i + z_j and |Y| are symmetric in i and j).
    """

    sec: np.ndarray
    pair: np.ndarray
    X: np.ndarray  # z_P + zeta_Q (<= 0)
    Ya: np.ndarray  # |y_P - eta_Q|
    sg: np.ndarray  # sign(y_P - eta_Q), 0 at 0
    lnr: np.ndarray  # ln |X + i Y|
    theta: np.ndarray  # arg(X + i |Y|) in [pi/2, pi]
    w: np.ndarray  # quadrature weight (m)
    fny: np.ndarray  # field-point normal used for the row (n_y, n_z); lid rows (0, 1)
    fnz: np.ndarray
    n_single: int
    pair2: np.ndarray  # (E - n_single,) j * N + i
    w2: np.ndarray  # weight (length of panel i; 0 on the diagonal)
    fny2: np.ndarray  # normal of field point j
    fnz2: np.ndarray
    sg2: np.ndarray  # sign of Y for the transposed pair (-sg for the own hull, +sg for the twin mirror)
    nu_lo: np.ndarray  # (E,) the entry is used at the frequencies with nu_lo < nu <= nu_hi, 1/m
    nu_hi: np.ndarray
    order: np.ndarray | None = None  # numba backend: entries grouped by section (set on first use)
    offsets: np.ndarray | None = None
    src: np.ndarray | None = None  # numba backend: (E,) source point of each entry in qy, qz
    qy: np.ndarray | None = None  # (S, n_q) source points of the set (every rule's Gauss points), m
    qz: np.ndarray | None = None
    py: np.ndarray | None = None  # (S, N) field points, m
    pz: np.ndarray | None = None


@dataclass
class Layout:
    """Frequency-independent geometry and Rankine influences of a batch of sections (same panel counts).

    ``rank_phi``, ``rank_dn``, ``rank_img`` and ``entries`` hold one item per source set
    (0: own hull, 1: the mirror set if any), each (S, M, N) for the Rankine parts (M = N =
    nb + nl collocation rows, body rows first).
    """

    nb: int  # body panels
    nl: int  # lid panels
    field_y: np.ndarray  # (S, M) collocation points
    field_z: np.ndarray
    field_ny: np.ndarray  # (S, M); lid rows: (0, 1), i.e. d/dz
    field_nz: np.ndarray
    length: np.ndarray  # (S, N) all source panels
    rank_phi: list  # closed-form ln r + ln r1 integrals
    rank_dn: list  # their derivatives along the row normal
    rank_img: list  # closed-form integral of ln r1 alone
    entries: list  # Entries or MirroredHalf
    ff_y: list  # per source set: (S, N * G) Gauss point y for the far-field integrals
    ff_z: np.ndarray  # (S, N * G)
    ff_w: np.ndarray  # (S, N * G)
    ng: int


@dataclass
class MirroredHalf:
    """Own-hull wave part of a symmetric section taken from its port half (a twin, S2, numba backend).

    ``half`` is the port half's layout with its two source sets, the half itself (A) and its
    mirror image in y = 0 (B). By the section's symmetry the full contour's influence of
    source j at field point i is A[h(i), h(j)] if i and j are on the same side and
    B[h(i), h(j)] otherwise (h: the port-half panel a full panel is or mirrors), so the
    full (N, N) own-hull matrices need only the half's N^2 / 2 wave-part entries.
    """

    half: Layout
    flat: np.ndarray  # (N * N,) h(i) * Nh + h(j), Nh the half's panels
    same: np.ndarray  # (N * N,) bool, i and j on the same side


class LayoutBuilders(Protocol):
    """The two builders a backend supplies to :func:`build_layout` (numpy: :func:`rankine_numpy`, ...)."""

    def rankine(self, fy: np.ndarray, fz: np.ndarray, fny: np.ndarray, fnz: np.ndarray, ay: np.ndarray,
                az: np.ndarray, by: np.ndarray, bz: np.ndarray, n_self: int) -> tuple[np.ndarray, ...]: ...

    def entries(self, cls: np.ndarray, wave_nu: np.ndarray, fy: np.ndarray, fz: np.ndarray, fny: np.ndarray,
                fnz: np.ndarray, seg: dict, mult: float, off: float, rules: tuple, single: bool) -> Entries: ...


def _half_index(nb: int, nl: int) -> tuple[np.ndarray, np.ndarray]:
    """The port-half panel h(i) each full panel i is or mirrors, and whether it mirrors it (see :func:`mirror_maps`)."""
    nh, lh = nb // 2, nl // 2
    i = np.arange(nb + nl)
    h = np.empty(nb + nl, np.intp)
    mirrored = np.empty(nb + nl, bool)
    h[:nh], mirrored[:nh] = nh - 1 - i[:nh], True  # starboard body mirrors the port half
    h[nh:nb], mirrored[nh:nb] = i[nh:nb] - nh, False
    lid = i[nb:] - nb
    port = lid < lh
    h[nb:] = np.where(port, nh + lid, nh + (nl - 1 - lid))
    mirrored[nb:] = ~port
    return h, mirrored


def mirror_maps(nb: int, nl: int) -> tuple[np.ndarray, np.ndarray]:
    """Index maps of a symmetric contour (nb body, nl lid panels, both even) onto its port half.

    Full order: starboard waterline -> keel -> port waterline, then the lid from the port to
    the starboard waterline point; the port half: keel -> port waterline (nb / 2 panels), then
    its lid from the port waterline point to y = 0 (nl / 2). Returns ``flat`` and ``same`` of
    :class:`MirroredHalf`.
    """
    h, mirrored = _half_index(nb, nl)
    n_half = (nb + nl) // 2
    flat = (h[:, None] * n_half + h[None, :]).ravel()
    same = (mirrored[:, None] == mirrored[None, :]).ravel()
    return flat, same


def half_panels(nb: int, nl: int) -> tuple[np.ndarray, np.ndarray]:
    """The full panels of each port-half panel of a symmetric contour (order of :func:`mirror_maps`).

    Returns ``port`` and ``starboard``, shape ((nb + nl) / 2,): the full-contour index of
    port-half panel h and of its mirror image (body panels first, as in the half).
    """
    h, mirrored = _half_index(nb, nl)
    port = np.empty(h.size // 2, np.intp)
    starboard = np.empty(h.size // 2, np.intp)
    port[h[~mirrored]] = np.flatnonzero(~mirrored)
    starboard[h[mirrored]] = np.flatnonzero(mirrored)
    return port, starboard


def gauss_points(seg: dict, mult: float, off: float, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Gauss points (y, z) and weights (m) of n-point rules on every segment of a source set, each (S, N, n)."""
    xg, wg = gauss(n)
    ay, by = mult * seg["ay"] + off, mult * seg["by"] + off
    gy = ay[..., None] + (by - ay)[..., None] * xg
    gz = seg["az"][..., None] + (seg["bz"] - seg["az"])[..., None] * xg
    gw = seg["length"][..., None] * wg
    return gy, gz, gw


def rankine_numpy(fy, fz, fny, fnz, ay, az, by, bz, n_self):
    """Rankine influences of ln r + ln r1 (numpy): (phi, dn, img), each (S, M, N); see :class:`LayoutBuilders`.

    Source segment j < ``n_self`` on its own field point j is approached from the fluid side.
    """
    M, N = fy.shape[1], ay.shape[1]
    P = (fy[:, :, None], fz[:, :, None])
    A = (ay[:, None, :], az[:, None, :], by[:, None, :], bz[:, None, :])
    k = np.arange(min(n_self, M, N))
    self_mask = np.zeros((1, M, N), bool)
    self_mask[0, k, k] = True
    i1, gy1, gz1 = log_integral(*P, *A, self_mask=self_mask if n_self else None)
    # image in z = 0 (ln r1): the segment mirrored to z -> -z
    i2, gy2, gz2 = log_integral(*P, A[0], -A[1], A[2], -A[3])
    dn = fny[:, :, None] * (gy1 + gy2) + fnz[:, :, None] * (gz1 + gz2)
    return i1 + i2, dn, i2


def _entry_columns(seg, fy, fz, fny, fnz, mult, off, rule, ss, ii, jj, lo=None, hi=None) -> list[np.ndarray]:
    """Columns (sec, pair, X, Y, w, fny, fnz, nu_lo, nu_hi) of the entries of pairs (ss, ii, jj) under one rule."""
    S, N = fy.shape
    n = rule[0].size
    xg, wg = rule
    ay, by = mult * seg["ay"] + off, mult * seg["by"] + off
    gy = ay[ss, jj][:, None] + (by - ay)[ss, jj][:, None] * xg
    gz = seg["az"][ss, jj][:, None] + (seg["bz"] - seg["az"])[ss, jj][:, None] * xg
    gw = seg["length"][ss, jj][:, None] * wg
    return [
        np.repeat(ss, n), np.repeat(ii * N + jj, n), (fz[ss, ii][:, None] + gz).ravel(),
        (fy[ss, ii][:, None] - gy).ravel(), gw.ravel(), np.repeat(fny[ss, ii], n), np.repeat(fnz[ss, ii], n),
        np.repeat(np.full(ss.size, -1.0) if lo is None else lo, n),
        np.repeat(np.full(ss.size, np.inf) if hi is None else hi, n),
    ]


def entries_numpy(cls, wave_nu, fy, fz, fny, fnz, seg, mult, off, rules, single) -> Entries:
    """Quadrature entries of one source set (numpy); see :class:`LayoutBuilders` and :func:`pair_classes`.

    ``rules`` are the (points, weights) of the near, long and far rules; class-2 pairs get
    the long rule at the frequencies with nu > ``wave_nu`` and the far rule below.
    ``single``: the far rule is one midpoint, evaluated once for (i, j) and (j, i).
    """
    S, N = fy.shape
    near_rule, long_rule, far_rule = rules
    parts = []
    for c, rule in ((PAIR_NEAR, near_rule), (PAIR_LONG, long_rule)):
        parts.append(_entry_columns(seg, fy, fz, fny, fnz, mult, off, rule, *np.nonzero(cls == c)))
    ss, ii, jj = np.nonzero(cls == PAIR_WAVE)
    parts.append(_entry_columns(seg, fy, fz, fny, fnz, mult, off, long_rule, ss, ii, jj, lo=wave_nu[ss, ii, jj]))
    far = cls >= PAIR_WAVE
    n_single = sum(p[0].size for p in parts)
    if single:  # (i, j) with i < j (i <= j for the twin mirror) also gives (j, i)
        upper = np.triu(np.ones((N, N), bool), k=0 if mult < 0 else 1)
        ss2, ii2, jj2 = np.nonzero(far & upper[None])
        hi = np.where(cls[ss2, ii2, jj2] == PAIR_WAVE, wave_nu[ss2, ii2, jj2], np.inf)
        parts.append(_entry_columns(seg, fy, fz, fny, fnz, mult, off, far_rule, ss2, ii2, jj2, hi=hi))
    else:
        parts.append(_entry_columns(seg, fy, fz, fny, fnz, mult, off, far_rule, *np.nonzero(cls == PAIR_FAR)))
        n_single = sum(p[0].size for p in parts)
        ss2 = ii2 = jj2 = np.zeros(0, np.intp)
    cat = [np.concatenate(col) for col in zip(*parts)]
    X = np.minimum(cat[2], 0.0)
    Y = cat[3]
    Ya = np.abs(Y)
    r = np.hypot(X, Ya)
    # sign of Y; at Y = 0 the y-derivative of R (even in Y) vanishes, so 0 there (exact, and it keeps
    # the table's small error on the cut from breaking the port/starboard symmetry)
    sg = np.sign(Y)
    length = seg["length"]
    return Entries(
        sec=cat[0].astype(np.intp), pair=cat[1].astype(np.intp), X=X, Ya=Ya, sg=sg,
        lnr=np.log(np.where(r > 0, r, _TINY)), theta=np.clip(np.arctan2(Ya, X), np.pi / 2, np.pi),
        w=cat[4], fny=cat[5], fnz=cat[6], n_single=int(n_single),
        pair2=(jj2 * N + ii2).astype(np.intp), w2=np.where(ii2 == jj2, 0.0, length[ss2, ii2]),
        fny2=fny[ss2, jj2], fnz2=fnz[ss2, jj2], sg2=sg[n_single:] * (-1.0 if mult > 0 else 1.0),
        nu_lo=cat[7], nu_hi=cat[8],
    )


def pair_classes(fy, fz, seg, mult, off, near, nu_min, nu_max, single) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature class of every (field i, source panel j) pair of one source set, (S, N, N) int8.

    With d the distance from field point i to the midpoint of panel j or of its image in
    z = 0, and L the longer of the two panels: d < ``ADJACENT`` L (the panel itself and its
    neighbours): near; d < ``near`` L: long (2 points); beyond, pairs long on the wave scale
    (nu L > ``TOL.hydrodynamics.far_pair_nu_l``: the wave part oscillates as e^{-i nu |y|},
    and the midpoint rule errs by ~(nu L)^2 / 24, 4e-4 at 0.1) at every frequency in
    [nu_min, nu_max]: long; at some: PAIR_WAVE (switching at the returned wave number
    ``far_pair_nu_l / L``); else far. The criteria are symmetric in i and j (so that
    one-point far pairs can be evaluated once for both). Without ``single`` (a far rule of
    several points) every pair long on the wave scale at some frequency is long.
    """
    nu_l = TOL.hydrodynamics.far_pair_nu_l
    ay, by = mult * seg["ay"] + off, mult * seg["by"] + off
    my, mz = 0.5 * (ay + by), 0.5 * (seg["az"] + seg["bz"])
    py, pz = fy[:, :, None], fz[:, :, None]
    d_min = np.minimum(np.hypot(py - my[:, None, :], pz - mz[:, None, :]),
                       np.hypot(py - my[:, None, :], pz + mz[:, None, :]))
    lmax = np.maximum(seg["length"][:, None, :], seg["length"][:, :, None])
    is_near = d_min < min(ADJACENT, near) * lmax
    is_long = (d_min < near * lmax) & ~is_near
    is_wave = (nu_max * lmax > nu_l) & ~is_near & ~is_long
    if single:
        is_long |= is_wave & (nu_min * lmax > nu_l)  # long at every frequency
        is_wave &= ~is_long
    else:
        is_long |= is_wave
        is_wave[...] = False
    cls = np.full(is_near.shape, PAIR_FAR, np.int8)
    cls[is_wave] = PAIR_WAVE
    cls[is_long] = PAIR_LONG
    cls[is_near] = PAIR_NEAR
    return cls, nu_l / lmax


def with_lid(y_nodes: np.ndarray, body: dict, n_lid: int) -> dict:
    """Body segments followed by ``n_lid`` lid segments on z = 0 from the port to the starboard waterline point."""
    t = np.linspace(0.0, 1.0, n_lid + 1)
    ly = y_nodes[:, -1:] + (y_nodes[:, :1] - y_nodes[:, -1:]) * t[None, :]
    lidseg = segments(ly, np.zeros_like(ly))
    return {k: np.concatenate([body[k], lidseg[k]], axis=1) for k in body}


def _set_from_half(lay_half: Layout, nb: int, nl: int) -> tuple[list[np.ndarray], MirroredHalf]:
    """The own set's Rankine parts (phi, dn, img) and wave part of a symmetric contour from its port half."""
    S = lay_half.field_y.shape[0]
    N = nb + nl
    flat, same = mirror_maps(nb, nl)
    parts = []
    for half_parts in (lay_half.rank_phi, lay_half.rank_dn, lay_half.rank_img):
        a_, b_ = (np.asarray(x).reshape(S, -1) for x in half_parts)
        parts.append(np.where(same, a_[:, flat], b_[:, flat]).reshape(S, N, N))
    return parts, MirroredHalf(lay_half, flat, same)


def build_layout(
    y_nodes: np.ndarray, z_nodes: np.ndarray, builders: LayoutBuilders, *, n_lid: int, twin_shift: float | None,
    n_gauss: int, far_gauss: int = 1, near: float = NEAR, nu_min: float = 0.0, nu_max: float = 0.0,
    own_half: Layout | None = None,
) -> Layout:
    """Geometry, Rankine influences and wave-part quadrature entries of sections (S, n_nodes).

    Parameters
    ----------
    y_nodes, z_nodes : ndarray, shape (S, n_nodes)
        Contours (checked), m.
    builders : LayoutBuilders
        The backend's Rankine and entry builders.
    n_lid : int
        Lid segments (0: no lid).
    twin_shift : float or None
        None (no mirror set) or the offset of the mirror set (its sources at y' = -y - shift
        in the own frame: the twin's centre spacing S, or 0 for the mirror in y = 0).
    n_gauss, far_gauss, near : int, int, float
        The quadrature rule (:func:`pair_classes`).
    nu_min, nu_max : float
        Range of nu = omega^2 / g to be solved, 1/m (entries of both rules are built for the
        pairs that switch inside it, each carrying the range of nu where it is used).
    own_half : Layout, optional
        The port-half layout of a symmetric contour (its own set and its mirror in y = 0,
        ``n_lid / 2`` lid segments, ``twin_shift`` 0): the own set is then taken from it
        (:class:`MirroredHalf`) instead of being built for the full contour.
    """
    S, n_nodes = y_nodes.shape
    body = segments(y_nodes, z_nodes)
    nb, nl = n_nodes - 1, int(n_lid)
    seg = with_lid(y_nodes, body, nl) if nl else body
    N = nb + nl
    fy, fz = seg["my"], seg["mz"]
    # lid rows: the vertical derivative d/dz (zero normal velocity on the lid)
    fny = np.concatenate([body["ny"], np.zeros((S, nl))], axis=1)
    fnz = np.concatenate([body["nz"], np.ones((S, nl))], axis=1)
    sets = [(1.0, 0.0)] + ([] if twin_shift is None else [(-1.0, -float(twin_shift))])
    far_gauss = min(int(far_gauss), int(n_gauss))
    single = far_gauss == 1
    rules = (gauss(n_gauss), gauss(min(max(2, far_gauss), n_gauss)), gauss(far_gauss))
    lid_diag = np.arange(nb, N)
    rank: list[list[np.ndarray]] = [[], [], []]
    entries: list[Any] = []
    ff_y = []
    for mult, off in sets:
        gy, _, _ = gauss_points(seg, mult, off, n_gauss)
        ff_y.append(gy.reshape(S, -1))
        if own_half is not None and mult > 0:  # the own set from the port half and its mirror
            parts, half = _set_from_half(own_half, nb, nl)
            for lst, part in zip(rank, parts):
                lst.append(part)
            entries.append(half)
            continue
        c = np.ascontiguousarray
        ay, by = mult * seg["ay"] + off, mult * seg["by"] + off
        phi, dn, img = builders.rankine(c(fy), c(fz), c(fny), c(fnz), c(ay), c(seg["az"]), c(by), c(seg["bz"]),
                                        nb if mult > 0 else 0)
        if mult > 0 and nl:
            # a lid segment on its own midpoint, approached from below: ln r and ln r1 coincide, -pi each
            dn[:, lid_diag, lid_diag] = -2.0 * np.pi
            phi[:, lid_diag, lid_diag] = 2.0 * (phi - img)[:, lid_diag, lid_diag]
        for lst, part in zip(rank, (phi, dn, img)):
            lst.append(part)
        cls, wave_nu = pair_classes(fy, fz, seg, mult, off, near, nu_min, nu_max, single)
        entries.append(builders.entries(cls, wave_nu, fy, fz, fny, fnz, seg, mult, off, rules, single))
    _, gz, gw = gauss_points(seg, 1.0, 0.0, n_gauss)
    return Layout(nb, nl, fy, fz, fny, fnz, seg["length"], rank[0], rank[1], rank[2], entries, ff_y,
                  gz.reshape(S, -1), gw.reshape(S, -1), n_gauss)


def far_field(lay: Layout, k_set: int, nu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Far-field factors 2 pi i int e^{nu zeta -+ i nu eta} ds of each source panel of set ``k_set``.

    Returns the factors for y -> -inf and y -> +inf, each (S, F, N) complex (Newman 1977
    sec. 6.17: phi ~ A+- e^{nu z - i nu |y|}, A = sum_j sigma_j factor_j).
    """
    S, N = lay.length.shape
    nuv = nu[:, :, None]
    gy = lay.ff_y[k_set][:, None, :]
    e = (2.0 * np.pi) * np.exp(nuv * lay.ff_z[:, None, :]) * lay.ff_w[:, None, :]
    arg = nuv * gy
    ec = (e * np.cos(arg)).reshape(S, nu.shape[1], N, lay.ng).sum(-1)
    es = (e * np.sin(arg)).reshape(S, nu.shape[1], N, lay.ng).sum(-1)
    # 2 pi i e (cos -+ i sin) = 2 pi (+-sin + i cos) e
    return es + 1j * ec, -es + 1j * ec


def mode_normals(fy: np.ndarray, fz: np.ndarray, fny: np.ndarray, fnz: np.ndarray, modes: Sequence[str],
                 y_shift: float) -> np.ndarray:
    """Generalised normals of the modes at points (y, z) of normal (n_y, n_z), shape (..., M, n_modes).

    Sway n_y, heave n_z, roll about the configuration's (0, 0): (y + y_shift) n_z - z n_y
    (``y_shift`` S / 2 for the port demihull of a twin).
    """
    cols = []
    for m in modes:
        if m == "sway":
            cols.append(fny)
        elif m == "heave":
            cols.append(fnz)
        else:
            cols.append((fy + y_shift) * fnz - fz * fny)
    return np.stack(cols, axis=-1)
