"""Compiled (numba) kernel for the wave part of the 2D free-surface Green function (extra ``hullblend[fast]``).

The same quadrature entries, table and formulas as the numpy path in
:mod:`hullblend.hydrodynamics` (``_wave_numpy``): for each entry (field point,
source panel, Gauss point) and each frequency,

    R     = -2 Re K + 2 ln nu + W,                    W = 2 pi e^{nu X} (sin nu|Y| + i cos nu|Y|)
    dR/dz = -2 nu (Re K - ln nu) + nu W               (+ 2 nu ln r1, closed form, added by the caller)
    dR/dy = sg [2 nu (Im K - arg q + pi e^{nu X} cos nu|Y|) - 2 pi i nu e^{nu X} sin nu|Y|]

with K(q) = e^q E1(q) + ln q interpolated bilinearly in the log-polar table
(small-|q| series and large-|q| asymptotic series outside it; Abramowitz &
Stegun 5.1.11, 5.1.51). Importing this module needs numba.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

try:
    import numba
except ImportError as exc:  # pragma: no cover - exercised only without numba
    raise ImportError("the compiled Green-function kernel needs numba: pip install 'hullblend[fast]'") from exc

__all__ = ["accumulate_pf", "entries", "expand_mirrored", "rankine", "solve", "threads"]

_EULER_GAMMA = 0.5772156649015329


def threads() -> int:
    """Number of threads the parallel kernels run on (numba's setting, ``NUMBA_NUM_THREADS``)."""
    return int(numba.get_num_threads())


@numba.njit(cache=True, fastmath=True, inline="always")
def _sincos(x: float) -> tuple[float, float]:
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
def _k_series(s: float, t: float, small: bool) -> complex:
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
            src, py, pz, qy, qz, n_col):
    """Accumulate factor * (wave-part influences) into phi (S_b, n_phi, F) and dn (S_b, N*N, F), complex.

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
            sa, ca = _sincos(nu[f] * y[i])
            re[i, f] = ee * ca
            im[i, f] = sign * ee * sa
    return re, im


@numba.njit(cache=True, fastmath=True)
def _section(sidx, sec, pair, X, Ya, sg, lnr, theta, w, fny, fnz, n_single, pair2, w2, fny2, fnz2, sg2,
             nu_lo, nu_hi, nu, lnnu, tab, s0, hs, ns_, t0, ht, nt_, factor, n_phi, phi, dn, order, offsets, n_f, two_pi,
             s_base, src, py, pz, qy, qz, n_col):
    """The entries of one section (see :func:`_kernel`).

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
                kk = _k_series(ss, th, fs < 0.0)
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
                  sections: tuple[int, int] | None = None) -> None:
    """Add ``factor`` times the wave-part influences of the entries ``ent``, in the kernel's own layout (no copies).

    Parameters
    ----------
    ent : hydrodynamics._Entries
        Quadrature entries (flat arrays).
    nu : ndarray, shape (S, F)
        Wave numbers omega^2 / g, 1/m.
    tab : hydrodynamics._KTable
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
        tp[rows, :, perm[lo:hi]] += tps.transpose(0, 2, 1)
        td[rows, :, perm[lo:hi]] += tds.transpose(0, 2, 1)
        return
    _kernel(
        ent.sec, ent.pair, ent.X, ent.Ya, ent.sg, ent.lnr, ent.theta, ent.w, ent.fny, ent.fnz,
        ent.n_single, ent.pair2, ent.w2, ent.fny2, ent.fnz2, ent.sg2, ent.nu_lo, ent.nu_hi, nu, np.log(nu),
        tab.by_angle, tab.s0, tab.hs, tab.ns, tab.t0, tab.ht, tab.nt, factor, nb * N, tp, td, order,
        offsets[lo:hi + 1], lo, ent.src, ent.py, ent.pz, ent.qy, ent.qz, N,
    )


@numba.njit(cache=True, parallel=True)
def expand_mirrored(a: np.ndarray, b: np.ndarray, flat: np.ndarray, same: np.ndarray, out: np.ndarray) -> None:
    """Full-contour wave parts of symmetric sections from their port half.

    out[s, p, f] = (a if same[p] else b)[s, flat[p], f] (complex; ``a`` the half's own and ``b``
    its mirror's influences, see ``hydrodynamics._MirroredHalf``), in parallel over sections.
    """
    n_s, n_p, n_f = out.shape
    for s_ in numba.prange(n_s):
        for p in range(n_p):
            q = flat[p]
            src = a[s_, q] if same[p] else b[s_, q]
            row = out[s_, p]
            for f in range(n_f):
                row[f] = src[f]


_FAST_FINITE = {"nsz", "arcp", "contract", "reassoc"}  # fastmath without nnan/ninf: isfinite must keep working


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _solve_one(s_, f, tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, ffy0, ffy1, ffz, ffw, eps, ng, nb, lapack,
               ar, ai, xr, xi, pr, pi_, potential, far, est, singular):
    """One (section, frequency) system of :func:`solve`, with work arrays ar, ai (N, N), xr, xi (N, K)."""
    N = ar.shape[0]
    K = rhs.shape[2]
    v = nu[s_, f]
    tn = 2.0 * v
    # the matrix (closed-form parts plus the kernel's wave part) and its 1-norm
    for i in range(N):
        for j in range(N):
            p = i * N + j
            c = td[s_, p, f]
            ar[i, j] = c.real + rank_dn[s_, p] + tn * fnz_img[s_, p]
            ai[i, j] = c.imag
    an = 0.0
    for j in range(N):
        acc = 0.0
        for i in range(N):
            acc += math.sqrt(ar[i, j] * ar[i, j] + ai[i, j] * ai[i, j])
        an = max(an, acc)
    bn = 0.0
    for k in range(K):
        acc = 0.0
        for i in range(N):
            xr[i, k] = rhs[s_, i, k]
            xi[i, k] = 0.0
            acc += abs(rhs[s_, i, k])
        bn = max(bn, acc)
    sing = False
    if lapack:  # LAPACK zgesv (raises on an exactly singular matrix: the caller then reruns without)
        a = np.empty((N, N), np.complex128)
        b = np.empty((N, K), np.complex128)
        for i in range(N):
            for j in range(N):
                a[i, j] = complex(ar[i, j], ai[i, j])
            for j in range(K):
                b[i, j] = complex(xr[i, j], xi[i, j])
        x = np.linalg.solve(a, b)
        # residual check: a failed solve (an exactly singular matrix, whose error may not reach
        # the caller from the threads) is marked singular and solved by least squares by the caller
        res = 0.0
        xm = 0.0
        for i in range(N):
            for k in range(K):
                rr = b[i, k]
                for j in range(N):
                    rr -= a[i, j] * x[j, k]
                res = max(res, abs(rr))
                xm = max(xm, abs(x[i, k]))
        if not (res <= 1e-8 * (an * xm + bn)):
            singular[s_, f] = True
            return
        for i in range(N):
            for j in range(K):
                xr[i, j] = x[i, j].real
                xi[i, j] = x[i, j].imag
        N_elim = 0
    else:
        N_elim = N
    # Gaussian elimination with partial pivoting (pivot by |re| + |im|, as LAPACK's izamax)
    for k in range(N_elim):
        piv = k
        best = abs(ar[k, k]) + abs(ai[k, k])
        for i in range(k + 1, N):
            m = abs(ar[i, k]) + abs(ai[i, k])
            if m > best:
                best = m
                piv = i
        if best == 0.0:
            sing = True
            break
        if piv != k:
            for j in range(N):
                t = ar[k, j]
                ar[k, j] = ar[piv, j]
                ar[piv, j] = t
                t = ai[k, j]
                ai[k, j] = ai[piv, j]
                ai[piv, j] = t
            for j in range(K):
                t = xr[k, j]
                xr[k, j] = xr[piv, j]
                xr[piv, j] = t
                t = xi[k, j]
                xi[k, j] = xi[piv, j]
                xi[piv, j] = t
        d = ar[k, k] * ar[k, k] + ai[k, k] * ai[k, k]
        ir = ar[k, k] / d
        ii = -ai[k, k] / d
        rkr = ar[k]
        rki = ai[k]
        for i in range(k + 1, N):
            rir = ar[i]
            rii = ai[i]
            lr = rir[k] * ir - rii[k] * ii
            li = rir[k] * ii + rii[k] * ir
            for j in range(k + 1, N):
                rir[j] -= lr * rkr[j] - li * rki[j]
                rii[j] -= lr * rki[j] + li * rkr[j]
            for j in range(K):
                xr[i, j] -= lr * xr[k, j] - li * xi[k, j]
                xi[i, j] -= lr * xi[k, j] + li * xr[k, j]
    singular[s_, f] = sing
    if sing:
        return
    for k in range(N_elim - 1, -1, -1):
        d = ar[k, k] * ar[k, k] + ai[k, k] * ai[k, k]
        ir = ar[k, k] / d
        ii = -ai[k, k] / d
        for j in range(K):
            sr = xr[k, j]
            si = xi[k, j]
            for m in range(k + 1, N):
                sr -= ar[k, m] * xr[m, j] - ai[k, m] * xi[m, j]
                si -= ar[k, m] * xi[m, j] + ai[k, m] * xr[m, j]
            xr[k, j] = sr * ir - si * ii
            xi[k, j] = sr * ii + si * ir
    xn = 0.0
    for k in range(K):
        acc = 0.0
        for i in range(N):
            acc += math.sqrt(xr[i, k] * xr[i, k] + xi[i, k] * xi[i, k])
        xn = max(xn, acc)
    est[s_, f] = an * xn / (bn if bn > 0 else 1.0)
    for i in range(N):
        for k in range(K):
            if not (math.isfinite(xr[i, k]) and math.isfinite(xi[i, k])):
                xr[i, k] = 0.0
                xi[i, k] = 0.0
    # potential on the body panels: phi = (closed form + wave part) sigma
    for k in range(K):
        for i in range(nb):
            sr = 0.0
            si = 0.0
            for j in range(N):
                p = i * N + j
                c = tp[s_, p, f]
                cr = c.real + rank_phi[s_, p]
                sr += cr * xr[j, k] - c.imag * xi[j, k]
                si += cr * xi[j, k] + c.imag * xr[j, k]
            potential[s_, f, k, i] = complex(sr, si)
    # far-field factors 2 pi i int e^{nu zeta -+ i nu eta} ds (y -> -inf, +inf), own set + eps mirror set
    for j in range(N):
        ec = 0.0
        es = 0.0
        for g in range(ng):
            q = j * ng + g
            e = 2.0 * math.pi * math.exp(v * ffz[s_, q]) * ffw[s_, q]
            sa, ca = _sincos(v * ffy0[s_, q])
            ec += e * ca
            es += e * sa
            if eps != 0.0:
                sa, ca = _sincos(v * ffy1[s_, q])
                ec += eps * e * ca
                es += eps * e * sa
        pr[j] = es  # minus: es + i ec; plus: -es + i ec
        pi_[j] = ec
    for k in range(K):
        mr = 0.0
        mi = 0.0
        qr = 0.0
        qi = 0.0
        for j in range(N):
            mr += pr[j] * xr[j, k] - pi_[j] * xi[j, k]
            mi += pr[j] * xi[j, k] + pi_[j] * xr[j, k]
            qr += -pr[j] * xr[j, k] - pi_[j] * xi[j, k]
            qi += -pr[j] * xi[j, k] + pi_[j] * xr[j, k]
        far[s_, f, k, 0] = complex(mr, mi)
        far[s_, f, k, 1] = complex(qr, qi)


@numba.njit(cache=True, parallel=True, fastmath=_FAST_FINITE)
def _solve_all(tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, ffy0, ffy1, ffz, ffw, eps, ng, nb, lapack,
               potential, far, est, singular):
    S, F = nu.shape
    N = rhs.shape[1]
    K = rhs.shape[2]
    for s_ in numba.prange(S):
        ar = np.empty((N, N))
        ai = np.empty((N, N))
        xr = np.empty((N, K))
        xi = np.empty((N, K))
        pr = np.empty(N)
        pi_ = np.empty(N)
        for f in range(F):
            _solve_one(s_, f, tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, ffy0, ffy1, ffz, ffw, eps, ng, nb, lapack,
                       ar, ai, xr, xi, pr, pi_, potential, far, est, singular)


def solve(tp: np.ndarray, td: np.ndarray, rank_phi: np.ndarray, rank_dn: np.ndarray, fnz_img: np.ndarray,
          nu: np.ndarray, rhs: np.ndarray, ff_y0: np.ndarray, ff_y1: np.ndarray | None, ff_z: np.ndarray,
          ff_w: np.ndarray, eps: float, ng: int, nb: int) -> tuple[np.ndarray, ...]:
    """Solve the source strengths of every (section, frequency) and return potentials and far-field amplitudes.

    The matrix of (section s, frequency f) is td[s, :, f] + rank_dn[s] + 2 nu[s, f] fnz_img[s]
    (rows i * N + j: field i, source j), solved by LAPACK (zgesv, LU with partial pivoting;
    on an exactly singular matrix the batch is redone by a compiled elimination that marks it);
    the body potentials are (tp[s, :, f] + rank_phi[s]) sigma and the far-field
    amplitudes sum_j sigma_j 2 pi i int_j e^{nu zeta -+ i nu eta} ds (own sources at the
    Gauss points ``ff_y0`` plus ``eps`` times the mirror sources at ``ff_y1``; Newman 1977 6.17).

    Parameters
    ----------
    tp : ndarray, complex, shape (S, nb * N, F); td : (S, N * N, F)
        Wave parts from :func:`accumulate_pf`.
    rank_phi : ndarray, shape (S, nb * N); rank_dn, fnz_img : (S, N * N)
        Closed-form parts (Rankine; field-normal z times the ln r1 integral).
    nu : ndarray, shape (S, F)
        Wave numbers, 1/m.
    rhs : ndarray, shape (S, N, K)
        Real right-hand sides (normal velocities; zero on lid rows).
    ff_y0, ff_y1, ff_z, ff_w : ndarray, shape (S, N * ng)
        Gauss points and weights of the source panels (``ff_y1`` the mirror set's y or None).
    eps : float
        Factor of the mirror set (0: none).

    Returns
    -------
    potential : ndarray, complex, shape (S, F, K, nb)
    far : ndarray, complex, shape (S, F, K, 2)
    est : ndarray, shape (S, F)
        ||A||_1 ||x||_1 / ||b||_1 (a lower bound on the condition number).
    singular : ndarray, bool, shape (S, F)
        Exactly singular systems (left unsolved: the caller solves them by least squares).
    """
    S, F = nu.shape
    K = rhs.shape[2]
    potential = np.zeros((S, F, K, nb), complex)
    far = np.zeros((S, F, K, 2), complex)
    est = np.zeros((S, F))
    singular = np.zeros((S, F), np.bool_)
    if ff_y1 is None:
        ff_y1, eps = ff_y0, 0.0
    args = (tp, td, np.ascontiguousarray(rank_phi), np.ascontiguousarray(rank_dn), np.ascontiguousarray(fnz_img),
            np.ascontiguousarray(nu, dtype=float), np.ascontiguousarray(rhs, dtype=float),
            np.ascontiguousarray(ff_y0), np.ascontiguousarray(ff_y1), np.ascontiguousarray(ff_z),
            np.ascontiguousarray(ff_w), float(eps), int(ng), int(nb))
    est[...] = -1.0  # not solved yet (every solved system sets est >= 0 or marks ``singular``)
    try:
        _solve_all(*args, True, potential, far, est, singular)
        failed = not np.all((est >= 0.0) | np.isnan(est) | singular)
    except (np.linalg.LinAlgError, SystemError, ZeroDivisionError):
        failed = True
    if failed:
        # an exactly singular matrix stops LAPACK's solve inside a thread (its error may be lost,
        # leaving the section's later systems unsolved): redo the batch with the compiled
        # elimination, which marks such systems in ``singular`` instead
        potential[...] = 0.0
        far[...] = 0.0
        singular[...] = False
        _solve_all(*args, False, potential, far, est, singular)
    return potential, far, est, singular


@numba.njit(cache=True, parallel=True)
def _polar(Xr, Y):
    """X = min(X, 0), |Y|, sign Y, ln |X + i Y| and arg(X + i |Y|) clipped to [pi/2, pi]."""
    E = Xr.size
    X = np.empty(E)
    Ya = np.empty(E)
    sg = np.empty(E)
    lnr = np.empty(E)
    theta = np.empty(E)
    for e in numba.prange(E):
        x = min(Xr[e], 0.0)
        y = Y[e]
        ya = abs(y)
        X[e] = x
        Ya[e] = ya
        sg[e] = 1.0 if y > 0 else (-1.0 if y < 0 else 0.0)
        r = math.sqrt(x * x + ya * ya)
        lnr[e] = math.log(r if r > 0 else 1e-300)
        theta[e] = min(max(math.atan2(ya, x), 0.5 * math.pi), math.pi)
    return X, Ya, sg, lnr, theta


@numba.njit(cache=True, parallel=True)
def _entries_compiled(cls, wave_nu, fy, fz, fny, fnz, ay, az, by, bz, length, mult, off,
                      xn, wn, xl, wl, xf, wf, single, upper_k):
    S, N, _ = cls.shape
    n_pts = xn.size + xl.size + xf.size  # source points per panel: the near, long and far rules in turn
    cm = np.zeros(S, np.intp)
    cs = np.zeros(S, np.intp)
    for s_ in numba.prange(S):
        n_multi = 0
        n_sing = 0
        for i in range(N):
            for j in range(N):
                c = cls[s_, i, j]
                if c == 0:
                    n_multi += xn.size
                elif c == 1:
                    n_multi += xl.size
                else:
                    if c == 2:
                        n_multi += xl.size
                    if single:
                        if j - i >= upper_k:
                            n_sing += 1
                    elif c == 3:
                        n_multi += xf.size
        cm[s_] = n_multi
        cs[s_] = n_sing
    n_multi = 0
    n_sing = 0
    mo = np.empty(S, np.intp)
    so = np.empty(S, np.intp)
    for s_ in range(S):
        mo[s_] = n_multi
        n_multi += cm[s_]
    for s_ in range(S):
        so[s_] = n_multi + n_sing
        n_sing += cs[s_]
    E = n_multi + n_sing
    sec = np.empty(E, np.intp)
    pair = np.empty(E, np.intp)
    Xr = np.empty(E)
    Y = np.empty(E)
    w = np.empty(E)
    eny = np.empty(E)
    enz = np.empty(E)
    lo = np.full(E, -1.0)
    hi = np.full(E, np.inf)
    src = np.empty(E, np.intp)
    pair2 = np.empty(n_sing, np.intp)
    w2 = np.empty(n_sing)
    fny2 = np.empty(n_sing)
    fnz2 = np.empty(n_sing)
    for s_ in numba.prange(S):
        m = mo[s_]
        q = so[s_]
        for i in range(N):
            for j in range(N):
                c = cls[s_, i, j]
                a_y = mult * ay[s_, j] + off
                b_y = mult * by[s_, j] + off
                a_z = az[s_, j]
                b_z = bz[s_, j]
                ln = length[s_, j]
                for part in range(2):
                    if part == 0:  # multi-point entries
                        if c == 0:
                            xs, ws, first = xn, wn, 0
                        elif c == 1 or c == 2:
                            xs, ws, first = xl, wl, xn.size
                        elif not single:
                            xs, ws, first = xf, wf, xn.size + xl.size
                        else:
                            continue
                        for g in range(xs.size):
                            sec[m] = s_
                            pair[m] = i * N + j
                            Xr[m] = fz[s_, i] + (a_z + (b_z - a_z) * xs[g])
                            Y[m] = fy[s_, i] - (a_y + (b_y - a_y) * xs[g])
                            w[m] = ln * ws[g]
                            src[m] = j * n_pts + first + g
                            eny[m] = fny[s_, i]
                            enz[m] = fnz[s_, i]
                            if c == 2:
                                lo[m] = wave_nu[s_, i, j]
                            m += 1
                    else:  # one midpoint entry for (i, j) and (j, i)
                        if not (single and c >= 2 and j - i >= upper_k):
                            continue
                        sec[q] = s_
                        pair[q] = i * N + j
                        Xr[q] = fz[s_, i] + (a_z + (b_z - a_z) * xf[0])
                        Y[q] = fy[s_, i] - (a_y + (b_y - a_y) * xf[0])
                        w[q] = ln * wf[0]
                        src[q] = j * n_pts + xn.size + xl.size
                        eny[q] = fny[s_, i]
                        enz[q] = fnz[s_, i]
                        if c == 2:
                            hi[q] = wave_nu[s_, i, j]
                        k2 = q - n_multi
                        pair2[k2] = j * N + i
                        w2[k2] = 0.0 if i == j else length[s_, i]
                        fny2[k2] = fny[s_, j]
                        fnz2[k2] = fnz[s_, j]
                        q += 1
    X, Ya, sg, lnr, theta = _polar(Xr, Y)
    sg2 = sg[n_multi:] * (-1.0 if mult > 0 else 1.0)
    return sec, pair, X, Ya, sg, lnr, theta, w, eny, enz, n_multi, pair2, w2, fny2, fnz2, sg2, lo, hi, src


def entries(cls: np.ndarray, wave_nu: np.ndarray, fy: np.ndarray, fz: np.ndarray, fny: np.ndarray, fnz: np.ndarray,
            seg: dict, mult: float, off: float, gauss: tuple, single: bool) -> tuple:
    """Quadrature entries of one source set, compiled (the same as ``hydrodynamics._make_entries``).

    Parameters
    ----------
    cls : ndarray, int8, shape (S, N, N)
        Pair class: 0 near (``gauss[0]`` points), 1 long (``gauss[1]``), 2 long at the frequencies
        nu > ``wave_nu`` (``gauss[1]``; else the far rule), 3 far (``gauss[2]``).
    wave_nu : ndarray, shape (S, N, N)
        The switching wave number of class-2 pairs, 1/m.
    fy, fz, fny, fnz : ndarray, shape (S, N)
        Field points and the normals of their rows.
    seg : dict
        Source segments (``ay``, ``az``, ``by``, ``bz``, ``length``, each (S, N)); the set's
        y is ``mult * y + off``.
    gauss : tuple of three (nodes on [0, 1], weights) pairs
    single : bool
        One-point far pairs (``gauss[2]`` a single point) evaluated once for (i, j) and (j, i).

    Returns
    -------
    tuple
        The fields of ``hydrodynamics._Entries`` in order, then nu_lo, nu_hi, and the kernel's
        separable-factor points: src (E,), the source point of each entry in qy, qz (S, N * G),
        G the points of the three rules together (near, long, far) per panel.
    """
    (xn, wn), (xl, wl), (xf, wf) = gauss
    c = np.ascontiguousarray
    t = np.concatenate([xn, xl, xf])
    ay, by = mult * seg["ay"] + off, mult * seg["by"] + off
    qy = c((ay[..., None] + (by - ay)[..., None] * t).reshape(ay.shape[0], -1))
    qz = c((seg["az"][..., None] + (seg["bz"] - seg["az"])[..., None] * t).reshape(ay.shape[0], -1))
    return _entries_compiled(
        c(cls, dtype=np.int8), c(wave_nu, dtype=float), c(fy), c(fz), c(fny), c(fnz), c(seg["ay"]), c(seg["az"]),
        c(seg["by"]), c(seg["bz"]), c(seg["length"]), float(mult), float(off), c(xn), c(wn), c(xl), c(wl), c(xf),
        c(wf), bool(single), 0 if mult < 0 else 1,
    ) + (qy, qz)


@numba.njit(cache=True, inline="always")
def _log_seg(py, pz, ay, az, by, bz, self_panel):
    """Closed-form integral of ln|P - Q| over A -> B and its gradient (``hydrodynamics._log_integral``)."""
    L = math.hypot(by - ay, bz - az)
    safe = L if L > 0 else 1.0
    ty = (by - ay) / safe
    tz = (bz - az) / safe
    dy = py - ay
    dz = pz - az
    u = dy * ty + dz * tz
    v = -dy * tz + dz * ty
    ra2 = u * u + v * v
    rb2 = (u - L) * (u - L) + v * v
    if self_panel:
        alpha = -math.pi
        v = 0.0
    else:
        alpha = math.atan2(L * v, v * v + u * (u - L))
    la = math.log(ra2 if ra2 > 0 else 1e-300)
    lb = math.log(rb2 if rb2 > 0 else 1e-300)
    val = 0.5 * ((u * la if u != 0 else 0.0) - ((u - L) * lb if u != L else 0.0)) - L + v * alpha
    dldu = 0.5 * (la - lb)
    return val, dldu * ty - alpha * tz, dldu * tz + alpha * ty


@numba.njit(cache=True, parallel=True)
def rankine(fy, fz, fny, fnz, ay, az, by, bz, n_self):
    """Rankine influences ln r + ln r1 of every source segment on every field point (Frank 1967).

    Parameters
    ----------
    fy, fz, fny, fnz : ndarray, shape (S, M)
        Field points and the normals of their rows.
    ay, az, by, bz : ndarray, shape (S, N)
        Source segments.
    n_self : int
        Segments i < n_self are on their own field point i (self-influence, approached from
        the fluid side: alpha = -pi).

    Returns
    -------
    phi, dn, img : ndarray, shape (S, M, N)
        The integral of ln r + ln r1, its derivative along the row normal, and that of ln r1 alone.
    """
    S, M = fy.shape
    N = ay.shape[1]
    phi = np.empty((S, M, N))
    dn = np.empty((S, M, N))
    img = np.empty((S, M, N))
    for s_ in numba.prange(S):
        for i in range(M):
            py = fy[s_, i]
            pz = fz[s_, i]
            for j in range(N):
                v1, gy1, gz1 = _log_seg(py, pz, ay[s_, j], az[s_, j], by[s_, j], bz[s_, j], i == j and i < n_self)
                v2, gy2, gz2 = _log_seg(py, pz, ay[s_, j], -az[s_, j], by[s_, j], -bz[s_, j], False)
                phi[s_, i, j] = v1 + v2
                dn[s_, i, j] = fny[s_, i] * (gy1 + gy2) + fnz[s_, i] * (gz1 + gz2)
                img[s_, i, j] = v2
    return phi, dn, img
