"""Compiled (numba) wave part of the 2D free-surface Green function: influence accumulation per section block.

The same quadrature entries, table and formulas as the numpy backend
(:mod:`.backend_numpy`): for each entry (field point, source panel, Gauss point)
and each frequency,

    R     = -2 Re K + 2 ln nu + W,                    W = 2 pi e^{nu X} (sin nu|Y| + i cos nu|Y|)
    dR/dz = -2 nu (Re K - ln nu) + nu W               (+ 2 nu ln r1, closed form, added by the caller)
    dR/dy = sg [2 nu (Im K - arg q + pi e^{nu X} cos nu|Y|) - 2 pi i nu e^{nu X} sin nu|Y|]

with K(q) = e^q E1(q) + ln q interpolated bilinearly in the log-polar table of
:mod:`.kernel` (small-|q| series and large-|q| asymptotic series outside it;
Abramowitz & Stegun 5.1.11, 5.1.51). Importing this module needs numba (extra
``hullblend[fast]``).
"""

from __future__ import annotations

import math
from typing import Any

import numba
import numpy as np

from .kernel import EULER_GAMMA

__all__ = ["accumulate_pf", "expand_mirrored", "k_series", "sincos", "threads"]

_EULER_GAMMA = EULER_GAMMA  # a module global numba can freeze into the compiled series


def threads() -> int:
    """Number of threads the parallel kernels run on (numba's current setting; read only, never set here)."""
    return int(numba.get_num_threads())


@numba.njit(cache=True, fastmath=True, inline="always")
def sincos(x: float) -> tuple[float, float]:
    """(sin x, cos x) for moderate |x| (< 1e6): reduction to [-pi, pi], Taylor series of degree 15 at x/4
    (remainder < 3e-14) and two angle doublings. About 5x faster than libm here."""
    k = math.floor(x * 0.15915494309189535 + 0.5)
    r = (x - k * 6.283185307179586) - k * 2.4492935982947064e-16
    h = 0.25 * r
    h2 = h * h
    sh = h * (1.0 + h2 * (-1.0 / 6 + h2 * (1.0 / 120 + h2 * (-1.0 / 5040 + h2 * (1.0 / 362880 + h2 * (
        -1.0 / 39916800 + h2 * (1.0 / 6227020800 + h2 * (-1.0 / 1307674368000))))))))
    ch = 1.0 + h2 * (-0.5 + h2 * (1.0 / 24 + h2 * (-1.0 / 720 + h2 * (1.0 / 40320 + h2 * (
        -1.0 / 3628800 + h2 * (1.0 / 479001600 + h2 * (-1.0 / 87178291200)))))))
    s2 = 2.0 * sh * ch
    c2 = ch * ch - sh * sh
    return 2.0 * s2 * c2, c2 * c2 - s2 * s2


@numba.njit(cache=True)
def k_series(s: float, t: float, small: bool) -> complex:
    q = math.exp(s) * complex(math.cos(t), math.sin(t))
    if small:
        lq = complex(s, t)
        ein = q - q * q / 4.0 + q * q * q / 18.0 - q * q * q * q / 96.0
        eq = np.exp(q)
        return eq * (-_EULER_GAMMA + ein) + (1.0 - eq) * lq
    inv = 1.0 / q
    term = inv
    acc = inv
    for n in range(1, 12):
        term = term * (-n) * inv
        acc += term
    return acc + complex(s, t)


@numba.njit(cache=True, fastmath=True, parallel=True)
def _kernel(sec, pair, X, Ya, sg, lnr, theta, w, fny, fnz, n_single, pair2, w2, fny2, fnz2, sg2, nu_lo, nu_hi,
            nu, lnnu, tab, s0, hs, ns_, t0, ht, nt_, factor, n_phi, phi, dn, order, offsets, s_base,
            src, py, pz, qy, qz, n_col, zero):
    """Accumulate factor * (wave-part influences) into phi (S_b, n_phi, F) and dn (S_b, N*N, F), complex
    (``zero``: set a section's rows to zero first, in its own thread).

    ``offsets`` spans a block of consecutive sections starting at section ``s_base``
    (row s - s_base of ``phi`` and ``dn``; ``nu`` and ``lnnu`` are indexed by the section itself).
    The propagating factor e^{nu X} e^{i nu Y} of an entry is separable, the product of
    e^{nu z + i nu y} at its field point (``py``, ``pz``, (S, n_col), field i = pair // n_col)
    and e^{nu zeta - i nu eta} at its source point ``src`` (``qy``, ``qz``, (S, n_q)): both are
    tabulated per section and frequency once, instead of an exponential and a sine and cosine
    per entry and frequency.

    Sections run in parallel threads (``order`` groups the entries by section,
    ``offsets[s]:offsets[s + 1]`` being section s's; a section's entries write only
    its own rows, so the threads never share an output element). Within a section:
    entry-major, frequency-minor (measured faster here than frequency-block/entry
    orders): the writes of one entry are contiguous and the table reads move along
    |q| (the table is stored angle-major).
    """
    n_f = nu.shape[1]
    two_pi = 2.0 * math.pi
    for sidx in numba.prange(offsets.size - 1):
        if zero:
            phi[sidx] = 0.0
            dn[sidx] = 0.0
        _section(sidx, sec, pair, X, Ya, sg, lnr, theta, w, fny, fnz, n_single, pair2, w2, fny2, fnz2, sg2,
                 nu_lo, nu_hi, nu, lnnu, tab, s0, hs, ns_, t0, ht, nt_, factor, n_phi, phi, dn, order, offsets, n_f, two_pi,
                 s_base, src, py, pz, qy, qz, n_col)


@numba.njit(cache=True, fastmath=True, inline="always")
def _exp_neg(x: float) -> float:
    """e^x for x <= 0 (branch-free, vectorisable): Taylor series of degree 11 at max(x, -40) / 64
    (|.| <= 0.625, remainder < 4e-15) and six squarings; below -40 the result is e^-40 = 4e-18
    instead of a smaller value (the wave terms it multiplies are then negligible)."""
    h = max(x, -40.0) * 0.015625
    y = 1.0 + h * (1.0 + h * (0.5 + h * (1.0 / 6 + h * (1.0 / 24 + h * (1.0 / 120 + h * (1.0 / 720 + h * (
        1.0 / 5040 + h * (1.0 / 40320 + h * (1.0 / 362880 + h * (1.0 / 3628800 + h * (1.0 / 39916800)))))))))))
    y = y * y
    y = y * y
    y = y * y
    y = y * y
    y = y * y
    return y * y


@numba.njit(cache=True, fastmath=True, inline="always")
def _phase_factors(y, z, nu, sign):
    """e^{nu z} (cos nu y, sign sin nu y) at points (y, z) for every nu: two arrays (n_points, n_nu)."""
    re = np.empty((y.size, nu.size))
    im = np.empty((y.size, nu.size))
    for i in range(y.size):
        for f in range(nu.size):
            ee = _exp_neg(nu[f] * z[i])
            sa, ca = sincos(nu[f] * y[i])
            re[i, f] = ee * ca
            im[i, f] = sign * ee * sa
    return re, im


@numba.njit(cache=True, fastmath=True)
def _section(sidx, sec, pair, X, Ya, sg, lnr, theta, w, fny, fnz, n_single, pair2, w2, fny2, fnz2, sg2,
             nu_lo, nu_hi, nu, lnnu, tab, s0, hs, ns_, t0, ht, nt_, factor, n_phi, phi, dn, order, offsets, n_f, two_pi,
             s_base, src, py, pz, qy, qz, n_col):
    """The entries of one section (see :func:`_kernel`); one compiled loop nest (splitting it costs speed).

    ``nu`` must be sorted ascending in each section's row: an entry's frequencies
    (nu_lo < nu <= nu_hi) are then a contiguous range. Per entry, a first pass over them
    interpolates K (a gather from the table), a second, branch-free pass forms the
    influences (vectorisable over frequencies).
    """
    kbr = np.zeros(n_f)
    kbi = np.zeros(n_f)
    if offsets[sidx + 1] <= offsets[sidx]:
        return
    s_ = sec[order[offsets[sidx]]]
    nur = nu[s_]
    lnr_ = lnnu[s_]
    out = s_ - s_base
    # separable propagating factors at the field points (P) and source points (Q), per frequency
    p_re, p_im = _phase_factors(py[s_], pz[s_], nur, 1.0)
    q_re, q_im = _phase_factors(qy[s_], qz[s_], nur, -1.0)
    for k in range(offsets[sidx], offsets[sidx + 1]):
        e = order[k]
        p = pair[e]
        ft = (theta[e] - t0) / ht
        if ft > nt_ - 1.000001:
            ft = nt_ - 1.000001
        j = int(ft)
        b = ft - j
        we, sge, ny, nz, th, lr = w[e] * factor, sg[e], fny[e], fnz[e], theta[e], lnr[e]
        pr_row = p_re[p // n_col]
        pi_row = p_im[p // n_col]
        qr_row = q_re[src[e]]
        qi_row = q_im[src[e]]
        # the frequencies of this entry (nu sorted ascending per section): nu_lo < nu <= nu_hi
        fa = np.searchsorted(nur, nu_lo[e], side="right")
        fb = np.searchsorted(nur, nu_hi[e], side="right")
        if fb <= fa:
            continue
        for f in range(fa, fb):
            ss = lr + lnr_[f]
            fs = (ss - s0) / hs
            if fs >= 0.0 and fs < ns_ - 1:
                i = int(fs)
                a = fs - i
                c00 = (1 - a) * (1 - b)
                c01 = a * (1 - b)
                c10 = (1 - a) * b
                c11 = a * b
                kbr[f] = (c00 * tab[j, i, 0] + c01 * tab[j, i + 1, 0]
                          + c10 * tab[j + 1, i, 0] + c11 * tab[j + 1, i + 1, 0])
                kbi[f] = (c00 * tab[j, i, 1] + c01 * tab[j, i + 1, 1]
                          + c10 * tab[j + 1, i, 1] + c11 * tab[j + 1, i + 1, 1])
            else:
                kk = k_series(ss, th, fs < 0.0)
                kbr[f] = kk.real
                kbi[f] = kk.imag
        dn_row = dn[out, p]
        in_phi = p < n_phi
        phi_row = phi[out, p if in_phi else 0]
        pw = we if in_phi else 0.0
        cz = nz * we
        cy = ny * sge * we
        two = e >= n_single
        if two:
            e2 = e - n_single
            p2 = pair2[e2]
            we2 = w2[e2] * factor
            dn2 = dn[out, p2]
            in2 = p2 < n_phi
            phi2 = phi[out, p2 if in2 else 0]
            pw2 = we2 if in2 else 0.0
            cz2 = fnz2[e2] * we2
            cy2 = fny2[e2] * sg2[e2] * we2
        else:
            dn2 = dn_row
            phi2 = phi_row
            pw2 = cz2 = cy2 = 0.0
        for f in range(fa, fb):
            v = nur[f]
            lv = lnr_[f]
            kr = kbr[f]
            ki = kbi[f]
            # 2 pi e^{nu X} (cos nu|Y|, sin nu|Y|) = 2 pi (Re, sg Im) of P Q (Y = y - eta)
            a_r, a_i, b_r, b_i = pr_row[f], pi_row[f], qr_row[f], qi_row[f]
            c = two_pi * (a_r * b_r - a_i * b_i)
            sn = two_pi * sge * (a_r * b_i + a_i * b_r)
            rvr = -2.0 * kr + 2.0 * lv + sn
            rvi = c
            rzr = v * (-2.0 * (kr - lv) + sn)
            rzi = v * c
            ryr = 2.0 * v * (ki - th + 0.5 * c)
            ryi = -v * sn
            if in_phi:
                phi_row[f] += complex(rvr * pw, rvi * pw)
            dn_row[f] += complex(cz * rzr + cy * ryr, cz * rzi + cy * ryi)
            if two:
                phi2[f] += complex(rvr * pw2, rvi * pw2)
                dn2[f] += complex(cz2 * rzr + cy2 * ryr, cz2 * rzi + cy2 * ryi)


def _by_section(sec: np.ndarray, n_sections: int) -> tuple[np.ndarray, np.ndarray]:
    """Permutation grouping entries by section (stable) and each section's range in it."""
    order = np.argsort(sec, kind="stable")
    offsets = np.searchsorted(sec[order], np.arange(n_sections + 1))
    return order.astype(np.intp), offsets.astype(np.intp)


def accumulate_pf(ent: Any, nu: np.ndarray, tab: Any, factor: float, nb: int, N: int, tp: np.ndarray, td: np.ndarray,
                  sections: tuple[int, int] | None = None, zero: bool = False) -> None:
    """Add ``factor`` times the wave-part influences of the entries ``ent``, in the kernel's own layout (no copies).

    Parameters
    ----------
    ent : hydrodynamics.layout.Entries
        Quadrature entries (flat arrays).
    nu : ndarray, shape (S, F)
        Wave numbers omega^2 / g, 1/m.
    tab : hydrodynamics.kernel.KTable
        The log-polar table of K(q).
    factor : float
        Twin symmetry factor (+1 own hull or symmetric twin, -1 antisymmetric twin).
    nb, N : int
        Body panels (rows of the potential) and all panels.
    tp : ndarray, complex, shape (S_b, nb * N, F), C-contiguous (updated in place)
    td : ndarray, complex, shape (S_b, N * N, F), C-contiguous (updated in place)
    sections : (int, int), optional
        The block of sections lo <= s < hi to accumulate (rows s - lo of ``tp`` and ``td``,
        S_b = hi - lo); default all S. Blocks of a few sections keep the work arrays in cache.
    zero : bool
        Set ``tp`` and ``td`` to the influences instead of adding to them (each section's rows
        zeroed by the thread that fills them: no separate pass over the arrays).
    """
    nu = np.ascontiguousarray(nu, dtype=float)
    S = nu.shape[0]
    lo, hi = (0, S) if sections is None else (int(sections[0]), int(sections[1]))
    if not (0 <= lo < hi <= S) or tp.shape[0] != hi - lo or td.shape[0] != hi - lo:
        raise ValueError(f"accumulate_pf: section block {lo}:{hi} does not match nu {nu.shape} and tp {tp.shape}")
    if getattr(ent, "order", None) is None or ent.offsets.size != S + 1:
        ent.order, ent.offsets = _by_section(ent.sec, S)
    order, offsets = ent.order, ent.offsets
    if np.any(np.diff(nu[lo:hi], axis=1) < 0):  # the kernel wants each section's nu ascending
        perm = np.argsort(nu, axis=1, kind="stable")
        tps = np.zeros_like(tp)
        tds = np.zeros_like(td)
        accumulate_pf(ent, nu[np.arange(S)[:, None], perm], tab, factor, nb, N, tps, tds, (lo, hi))
        rows = np.arange(hi - lo)[:, None]
        if zero:
            tp[...] = 0.0
            td[...] = 0.0
        tp[rows, :, perm[lo:hi]] += tps.transpose(0, 2, 1)
        td[rows, :, perm[lo:hi]] += tds.transpose(0, 2, 1)
        return
    _kernel(
        ent.sec, ent.pair, ent.X, ent.Ya, ent.sg, ent.lnr, ent.theta, ent.w, ent.fny, ent.fnz,
        ent.n_single, ent.pair2, ent.w2, ent.fny2, ent.fnz2, ent.sg2, ent.nu_lo, ent.nu_hi, nu, np.log(nu),
        tab.by_angle, tab.s0, tab.hs, tab.ns, tab.t0, tab.ht, tab.nt, factor, nb * N, tp, td, order,
        offsets[lo:hi + 1], lo, ent.src, ent.py, ent.pz, ent.qy, ent.qz, N, bool(zero),
    )


@numba.njit(cache=True, parallel=True)
def expand_mirrored(a: np.ndarray, b: np.ndarray, flat: np.ndarray, same: np.ndarray, out: np.ndarray) -> None:
    """Full-contour wave parts of symmetric sections from their port half.

    out[s, p, f] = (a if same[p] else b)[s, flat[p], f] (complex; ``a`` the half's own and ``b``
    its mirror's influences, see ``hydrodynamics.layout.MirroredHalf``), in parallel over sections.
    """
    n_s, n_p, n_f = out.shape
    for s_ in numba.prange(n_s):
        for p in range(n_p):
            q = flat[p]
            src = a[s_, q] if same[p] else b[s_, q]
            row = out[s_, p]
            for f in range(n_f):
                row[f] = src[f]


