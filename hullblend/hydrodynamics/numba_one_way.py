r"""Compiled (numba) one-way scheme S3: the S0 systems factorised once, then the twin's wave on the right-hand side.

van 't Veer & Siregar (1995) eq. 2 for the twin section j (port hull A, twin B)::

    G_AA sigma_A = r_A - G_AB sigma_B

with sigma_B the twin's S0 strengths of the section its wave comes from (:mod:`.one_way`).
Two passes over the sections of a frequency chunk, in parallel over sections:

1. :func:`factor_own`: the own-hull matrix G_AA (the kernel's wave part plus the
   closed-form parts), its LU factors (partial pivoting, kept), the S0 solve, the
   S0 potentials, far-field factors and amplitudes, and the potential matrix of the
   own set (kept for pass 2); at the columns where S2 is also wanted, the full G_AA.
2. :func:`solve_twin_wave`: the right-hand side r - G_AB sigma_B with the twin block
   G_AB of the same section (wave part plus closed form, applied as it is formed), the
   back-substitution with the kept factors (O(N^2), no second factorisation), the S3
   potentials (own set times sigma_A plus the twin block times sigma_B); and at the S2
   columns the two-way system G_AA + eps G_AB (Lee, Jones & Bedel 1971), factorised whole.

A symmetric section's own system splits in two. With A the port half's own influences
and B those of its mirror image in y = 0, G_AA is [[A, B], [B, A]] over (port, starboard)
panels, so a vector's symmetric part s = (x_port + x_stbd) / 2 and antisymmetric part
a = (x_port - x_stbd) / 2 solve (A + B) s = r_s and (A - B) a = r_a: two factorisations
of half the size, a quarter of the work of one, and half the memory kept (the own
potential matrix is split the same way). S3's right-hand side has both parts whatever
the mode, so both halves are kept. An asymmetric section (an effective hull's) goes whole.

The LU is written here (numba reaches LAPACK through ``np.linalg.solve`` only, which does
not return its factors): Doolittle with partial pivoting on |re| + |im|, row-major. A zero
pivot marks the system failed (sources zero, flagged). Importing this module needs numba
(extra ``hullblend[fast]``).
"""

from __future__ import annotations

import numba
import numpy as np

from .numba_solve import _FAST_FINITE, _mod, far_amplitudes, far_factors, norm1

__all__ = ["factor_own", "solve_twin_wave"]


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def lu_factor(a: np.ndarray, piv: np.ndarray) -> bool:
    """LU factors of the square complex matrix ``a`` in place (unit lower L below the diagonal), pivots ``piv``.

    Returns False at a zero pivot (the matrix is singular).
    """
    n = a.shape[0]
    for k in range(n):
        p = k
        best = abs(a[k, k].real) + abs(a[k, k].imag)
        for i in range(k + 1, n):
            v = abs(a[i, k].real) + abs(a[i, k].imag)
            if v > best:
                best = v
                p = i
        piv[k] = p
        if best == 0.0:
            return False
        if p != k:
            for j in range(n):
                t = a[k, j]
                a[k, j] = a[p, j]
                a[p, j] = t
        inv = 1.0 / a[k, k]
        for i in range(k + 1, n):
            m = a[i, k] * inv
            a[i, k] = m
            mr, mi = m.real, m.imag
            for j in range(k + 1, n):
                u = a[k, j]
                a[i, j] = a[i, j] - complex(mr * u.real - mi * u.imag, mr * u.imag + mi * u.real)
    return True


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def lu_solve(a: np.ndarray, piv: np.ndarray, b: np.ndarray) -> None:
    """Solve with the factors of :func:`lu_factor`: ``b`` (n, K) is overwritten by the solution."""
    n = a.shape[0]
    K = b.shape[1]
    for k in range(n):
        p = piv[k]
        if p != k:
            for c in range(K):
                t = b[k, c]
                b[k, c] = b[p, c]
                b[p, c] = t
    for c in range(K):
        for i in range(n):
            acc = b[i, c]
            for j in range(i):
                acc -= a[i, j] * b[j, c]
            b[i, c] = acc
        for i in range(n - 1, -1, -1):
            acc = b[i, c]
            for j in range(i + 1, n):
                acc -= a[i, j] * b[j, c]
            b[i, c] = acc / a[i, i]


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _split(x, port, stbd, y, void):
    """Full vectors x (N, K) into the blocks y (n_blocks, n, K): y[0] = x (one block), or the symmetric and
    antisymmetric parts y[0] = (x_port + x_stbd) / 2, y[1] = (x_port - x_stbd) / 2 over the port half
    (zero at the ``void`` panels, :func:`_void_rows`)."""
    for h in range(y.shape[1]):
        for k in range(y.shape[2]):
            p = x[port[h], k]
            if y.shape[0] == 1:
                y[0, h, k] = p
            else:
                q = x[stbd[h], k]
                y[0, h, k] = 0.5 * (p + q)
                y[1, h, k] = 0.0 if void[h] else 0.5 * (p - q)


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _void_rows(m, void):
    """The two blocks m (2, n, n) at the ``void`` panels: those in the plane of symmetry (a zero-thickness
    keel fin), each its own mirror image.

    Such a panel's source and its mirror's coincide, so only their sum acts: the antisymmetric unknown is
    zero and its row, which no source can meet (the mean normal velocity on a zero-thickness plate), is
    dropped (identity row and column of A - B). The mirror's influence on the panel's own collocation
    point lies on the sheet, where the normal derivative jumps; taken from the fluid side it equals the
    panel's own (B_hh = A_hh; which side the log integral's branch picks depends on the sign of a zero),
    so the symmetric block's diagonal there is 2 A_hh = (A + B)_hh + (A - B)_hh.
    """
    n = m.shape[1]
    for h in range(n):
        if void[h]:
            m[0, h, h] += m[1, h, h]
            for j in range(n):
                m[1, h, j] = 0.0
                m[1, j, h] = 0.0
            m[1, h, h] = 1.0


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _join(y, port, stbd, x):
    """The inverse of :func:`_split`: x_port = y[0] + y[1], x_stbd = y[0] - y[1] (one block: x = y[0])."""
    for h in range(y.shape[1]):
        for k in range(y.shape[2]):
            if y.shape[0] == 1:
                x[port[h], k] = y[0, h, k]
            else:
                x[port[h], k] = y[0, h, k] + y[1, h, k]
                x[stbd[h], k] = y[0, h, k] - y[1, h, k]


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _own_potential(pm, y, port, stbd, v, out):
    """Body potentials out (nb, K) of the block strengths y: v[b] = pm[b] y[b] (pm (n_blocks, nb_h, n)), joined."""
    for blk in range(pm.shape[0]):
        for i in range(pm.shape[1]):
            for k in range(y.shape[2]):
                acc = 0j
                for j in range(pm.shape[2]):
                    acc += pm[blk, i, j] * y[blk, j, k]
                v[blk, i, k] = acc
    _join(v, port, stbd, out)


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _norm1_blocks(m):
    """Largest column 1-norm of the full matrix of the blocks m (n_blocks, n, n): the matrix itself, or
    [[A, B], [B, A]] over the two halves with m[0] = A + B, m[1] = A - B."""
    n = m.shape[1]
    if m.shape[0] == 1:
        return norm1(m[0], n, n)
    out = 0.0
    for j in range(n):
        acc = 0.0
        for i in range(n):
            acc += 0.5 * (_mod(m[0, i, j] + m[1, i, j]) + _mod(m[0, i, j] - m[1, i, j]))
        out = max(out, acc)
    return out


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _expand(m, flat, same, out):
    """The full (N, N) matrix of the blocks m (:func:`_norm1_blocks`) into out; ``flat``, ``same`` as
    :class:`~.layout.MirroredHalf` (A[h(i), h(j)] on the same side, B[h(i), h(j)] across)."""
    if m.shape[0] == 1:
        out[...] = m[0]
        return
    n = m.shape[1]
    N = out.shape[0]
    for p in range(N * N):
        q = flat[p]
        a0 = m[0, q // n, q % n]
        a1 = m[1, q // n, q % n]
        out[p // N, p % N] = 0.5 * (a0 + a1) if same[p] else 0.5 * (a0 - a1)


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _block_work(N, K, nblk, n, nbh, nb):
    """Work arrays of one solve of K right-hand sides: full vectors (N, K), their blocks (nblk, n, K), the
    blocks' body potentials (nblk, nbh, K) and the joined potentials (nb, K) (:func:`_own_potential`)."""
    return (np.empty((N, K), np.complex128), np.empty((nblk, n, K), np.complex128),
            np.empty((nblk, nbh, K), np.complex128), np.empty((nb, K), np.complex128))


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _factor_section(s_, tpa, tda, tpb, tdb, cf_phi, cf_dn, cf_img, nu, rhs, ffy, ffz, ffw, ng, keep, port, stbd, flat, same,
                void, lu, piv, pmat, a_keep, anorm, ffs, sources, potential, far, est, failed):
    """Pass 1 of section s_ (:func:`factor_own`)."""
    S, F = nu.shape
    N = rhs.shape[1]
    K = rhs.shape[2]
    nblk, n = lu.shape[2], lu.shape[3]
    nbh = pmat.shape[3]
    nb = potential.shape[3]
    b, y, v, pb = _block_work(N, K, nblk, n, nbh, nb)
    tdt = np.empty((nblk, F, n * n), np.complex128)  # the blocks' wave parts frequency-major
    for blk in range(nblk):
        sg = 1.0 if blk == 0 else -1.0
        for p in range(n * n):
            for f in range(F):
                tdt[blk, f, p] = tda[s_, p, f] + sg * tdb[s_, p, f] if nblk == 2 else tda[s_, p, f]
        for p in range(nbh * n):
            for f in range(F):
                w = tpa[s_, p, f] + sg * tpb[s_, p, f] if nblk == 2 else tpa[s_, p, f]
                pmat[s_, f, blk, p // n, p % n] = w + cf_phi[s_, blk, p]
    for f in range(F):
        tn = 2.0 * nu[s_, f]
        m = lu[s_, f]
        for blk in range(nblk):
            row = tdt[blk, f]
            for i in range(n):
                for j in range(n):
                    p = i * n + j
                    m[blk, i, j] = row[p] + (cf_dn[s_, blk, p] + tn * cf_img[s_, blk, p])
        if keep[f] >= 0:
            _expand(m, flat, same, a_keep[s_, keep[f]])
        an = _norm1_blocks(m)
        anorm[s_, f] = an
        if nblk == 2:
            _void_rows(m, void[s_])
        for i in range(N):
            for k in range(K):
                b[i, k] = rhs[s_, i, k]
        bn = norm1(b, N, K)
        ok = True
        for blk in range(nblk):
            ok = ok and lu_factor(m[blk], piv[s_, f, blk])
        if not ok:
            failed[s_, f] = True
            continue
        _split(b, port, stbd, y, void[s_])
        for blk in range(nblk):
            lu_solve(m[blk], piv[s_, f, blk], y[blk])
        _join(y, port, stbd, b)
        est[s_, f] = an * norm1(b, N, K) / (bn if bn > 0 else 1.0)
        _own_potential(pmat[s_, f], y, port, stbd, v, pb)
        for k in range(K):
            for j in range(N):
                sources[s_, f, k, j] = b[j, k]
            for i in range(nb):
                potential[s_, f, k, i] = pb[i, k]
        far_factors(s_, f, nu, ffy, ffy, 0.0, ffz, ffw, ng, ffs[s_, f])  # kept for pass 2
        for k in range(K):
            far[s_, f, k, 0], far[s_, f, k, 1] = far_amplitudes(ffs[s_, f], b, k)


@numba.njit(cache=True, parallel=True, fastmath=_FAST_FINITE)
def _factor_all(tpa, tda, tpb, tdb, cf_phi, cf_dn, cf_img, nu, rhs, ffy, ffz, ffw, ng, keep, port, stbd, flat, same,
                void, lu, piv, pmat, a_keep, anorm, ffs, sources, potential, far, est, failed):
    for s_ in numba.prange(nu.shape[0]):  # one type of index: one compile
        _factor_section(np.int64(s_), tpa, tda, tpb, tdb, cf_phi, cf_dn, cf_img, nu, rhs, ffy, ffz, ffw, ng, keep, port, stbd,
                        flat, same, void, lu, piv, pmat, a_keep, anorm, ffs, sources, potential, far, est, failed)


def factor_own(tp, td, closed, nu, rhs, ff_y, ff_z, ff_w, ng, keep, blocks, void, state, lo):
    """Pass 1 on the sections lo:lo + b of a chunk: factorise the own-hull systems, solve S0 (see the module docstring).

    The own system goes in one block (G_AA itself) or, for a symmetric section, in its symmetric and
    antisymmetric halves: with the port half's own influences A and their mirror's B, G_AA is
    [[A, B], [B, A]] over (port, starboard), and (A + B) s = (r_port + r_stbd) / 2, (A - B) a =
    (r_port - r_stbd) / 2 give sigma_port = s + a, sigma_stbd = s - a: two (N/2)^3 factorisations,
    a quarter of one N^3.

    Parameters
    ----------
    tp, td : tuple of ndarray, complex, shapes (b, nb_h * n, F), (b, n * n, F)
        Wave parts (:func:`~.numba_wave.accumulate_pf`): (own, own) for one block (n = N, nb_h = nb),
        (A, B) of the port half for two (n = N / 2, nb_h = nb / 2).
    closed : tuple of ndarray
        The blocks' closed-form parts (b, n_blocks, nb_h * n), (b, n_blocks, n * n), (b, n_blocks, n * n):
        Rankine potential, its normal derivative, nz times the image's (A + B and A - B for two blocks).
    nu : ndarray, shape (b, F)
    rhs : ndarray, complex, shape (b, N, K)
        Normal velocities of the modes (zero on lid rows).
    ff_y, ff_z, ff_w : ndarray, shape (b, N * ng)
        Own set's far-field Gauss points and weights.
    keep : ndarray of int, shape (F,)
        Index into ``state["a_keep"]`` of the columns whose full matrix is kept for S2, -1 elsewhere.
    blocks : tuple of ndarray
        ``port``, ``stbd`` (n,): the full panels of each block row (:func:`~.layout.half_panels`; one
        block: arange(N)), ``flat``, ``same`` of :class:`~.layout.MirroredHalf` (empty for one block).
    void : ndarray of bool, shape (b, n)
        Port-half panels in the plane of symmetry (their antisymmetric unknown is zero, :func:`_void_rows`).
    state : dict
        Chunk arrays (section axis over the whole chunk): ``lu`` (S, F, n_blocks, n, n), ``piv``
        (S, F, n_blocks, n), ``pmat`` (S, F, n_blocks, nb_h, n), ``a_keep`` (S, F2, N, N), ``anorm`` (S, F),
        the far-field factors ``ff`` (S, F, N) (:func:`~.numba_solve.far_factors`) and the S0 results
        ``sources`` (S, F, K, N), ``potential`` (S, F, K, nb), ``far`` (S, F, K, 2), ``est``, ``failed`` (S, F).
    lo : int
        First section of the block in the chunk arrays.
    """
    b = nu.shape[0]
    sl = slice(lo, lo + b)
    c = np.ascontiguousarray
    _factor_all(tp[0], td[0], tp[1], td[1], *(c(x) for x in closed), c(nu, dtype=float), c(rhs, dtype=complex),
                c(ff_y), c(ff_z), c(ff_w), int(ng), c(keep, dtype=np.intp), *blocks, c(void, dtype=np.bool_),
                *(state[k][sl] for k in ("lu", "piv", "pmat", "a_keep", "anorm", "ff", "sources", "potential", "far",
                                         "est", "failed")))


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _twin_section(s_, tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, sigma_b, target, wave, eps, ffy0, ffy1, ffz, ffw, ng, keep,
              port, stbd, void, lu, piv, pmat, a_keep, anorm, ffs, failed0, src0, pot0, far0, est0, src3, pot3, far3,
              est3, fail3, src2, pot2, far2, est2, fail2):
    """Pass 2 of section s_ (:func:`solve_twin_wave`)."""
    S, F = nu.shape
    N = rhs.shape[1]
    K = rhs.shape[2]
    nblk, n = lu.shape[2], lu.shape[3]
    nbh = pmat.shape[3]
    nb = pot0.shape[3]
    b, y, v, pb = _block_work(N, K, nblk, n, nbh, nb)
    r, y1, v1, pb1 = _block_work(N, 1, nblk, n, nbh, nb)  # one S2 mode at a time
    dab = np.empty((N, N), np.complex128)
    ff1 = np.empty(N, np.complex128)
    sb = np.zeros((N, K, F), np.complex128)  # sigma_B scaled by c, frequency-minor (zero where not solved)
    rb = np.empty((N, K, F), np.complex128)  # r - G_AB sigma_B
    pt = np.zeros((nb, K, F), np.complex128)  # the twin block's potential of sigma_B
    tn = np.empty(F)
    exact = np.zeros(n, np.bool_)
    for f in range(F):
        tn[f] = 2.0 * nu[s_, f]
        if not (wave[s_, f] and not failed0[s_, f]):
            continue
        ff0 = ffs[s_, f]
        for k in range(K):  # c: the wave of sigma_B towards A is the origin's (target)
            have = 0j
            size = 0.0
            for j in range(N):
                have += sigma_b[s_, f, k, j] * ff0[j]
                size += _mod(sigma_b[s_, f, k, j]) * _mod(ff0[j])
            c = target[s_, f, k] / have if _mod(have) > 1e-6 * size else 1.0 + 0j
            for j in range(N):
                sb[j, k, f] = c * sigma_b[s_, f, k, j]
    for i in range(N):  # r - G_AB sigma_B and the twin's potential, all frequencies at once (contiguous)
        for k in range(K):
            for f in range(F):
                rb[i, k, f] = rhs[s_, i, k]
        for j in range(N):
            q = i * N + j
            g0, g1 = rank_dn[s_, q], fnz_img[s_, q]
            row = td[s_, q]
            for k in range(K):
                for f in range(F):
                    rb[i, k, f] -= (row[f] + (g0 + tn[f] * g1)) * sb[j, k, f]
            if i < nb:
                h0 = rank_phi[s_, q]
                row = tp[s_, q]
                for k in range(K):
                    for f in range(F):
                        pt[i, k, f] += (row[f] + h0) * sb[j, k, f]
    for f in range(F):
        if not wave[s_, f]:  # no twin wave here: S3 is S0
            src3[s_, f] = src0[s_, f]
            pot3[s_, f] = pot0[s_, f]
            far3[s_, f] = far0[s_, f]
            est3[s_, f] = est0[s_, f]
            fail3[s_, f] = failed0[s_, f]
        elif failed0[s_, f]:
            fail3[s_, f] = True
        else:
            for i in range(N):
                for k in range(K):
                    b[i, k] = rb[i, k, f]
            bn = norm1(b, N, K)
            _split(b, port, stbd, y, void[s_])
            for blk in range(nblk):
                lu_solve(lu[s_, f, blk], piv[s_, f, blk], y[blk])
            _join(y, port, stbd, b)
            est3[s_, f] = anorm[s_, f] * norm1(b, N, K) / (bn if bn > 0 else 1.0)
            _own_potential(pmat[s_, f], y, port, stbd, v, pb)
            for k in range(K):
                for j in range(N):
                    src3[s_, f, k, j] = b[j, k]
                for i in range(nb):  # own set times sigma_A plus the twin block times sigma_B
                    pot3[s_, f, k, i] = pb[i, k] + pt[i, k, f]
                far3[s_, f, k, 0], far3[s_, f, k, 1] = far_amplitudes(ffs[s_, f], b, k)
        f2 = keep[f]
        if f2 < 0:
            continue
        for i in range(N):  # S2: G_AA + eps G_AB, one system per mode (eps of the mode)
            for j in range(N):
                q = i * N + j
                dab[i, j] = td[s_, q, f] + (rank_dn[s_, q] + tn[f] * fnz_img[s_, q])
        for k in range(K):
            e = eps[k]
            a2 = a_keep[s_, f2] + e * dab
            an = norm1(a2, N, N)
            for i in range(N):
                r[i, 0] = rhs[s_, i, k]
            bn = norm1(r, N, r.shape[1])
            p2 = np.empty(N, np.intp)
            if not lu_factor(a2, p2):
                fail2[s_, f2] = True
                continue
            lu_solve(a2, p2, r)
            est2[s_, f2] = max(est2[s_, f2], an * norm1(r, N, r.shape[1]) / (bn if bn > 0 else 1.0))
            _split(r, port, stbd, y1, exact)  # the potential of the solved r: no void
            _own_potential(pmat[s_, f], y1, port, stbd, v1, pb1)
            for j in range(N):
                src2[s_, f2, k, j] = r[j, 0]
            for i in range(nb):
                acc = pb1[i, 0]
                for j in range(N):
                    q = i * N + j
                    acc += e * (tp[s_, q, f] + rank_phi[s_, q]) * r[j, 0]
                pot2[s_, f2, k, i] = acc
            far_factors(s_, f, nu, ffy0, ffy1, e, ffz, ffw, ng, ff1)  # own + eps mirror set
            far2[s_, f2, k, 0], far2[s_, f2, k, 1] = far_amplitudes(ff1, r, 0)


@numba.njit(cache=True, parallel=True, fastmath=_FAST_FINITE)
def _twin_all(tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, sigma_b, target, wave, eps, ffy0, ffy1, ffz, ffw, ng, keep,
              port, stbd, void, lu, piv, pmat, a_keep, anorm, ffs, failed0, src0, pot0, far0, est0, src3, pot3, far3,
              est3, fail3, src2, pot2, far2, est2, fail2):
    for s_ in numba.prange(nu.shape[0]):  # one type of index: one compile
        _twin_section(np.int64(s_), tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, sigma_b, target, wave, eps, ffy0, ffy1, ffz,
                      ffw, ng, keep, port, stbd, void, lu, piv, pmat, a_keep, anorm, ffs, failed0, src0, pot0, far0,
                      est0, src3, pot3, far3, est3, fail3, src2, pot2, far2, est2, fail2)


def solve_twin_wave(tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, sigma_b, target, wave, eps, ff_y0, ff_y1, ff_z, ff_w, ng,
                    keep, blocks, void, state, out3, out2, lo):
    """Pass 2 on the sections lo:lo + b of a chunk: S3 by back-substitution, S2 at the kept columns.

    Parameters
    ----------
    tp, td : ndarray, complex, shape (b, nb * N, F), (b, N * N, F)
        The mirror (twin) set's wave parts.
    rank_phi : ndarray, shape (b, nb * N); rank_dn, fnz_img : (b, N * N)
        The mirror set's closed-form parts: Rankine potential, its normal derivative, nz times the image's.
    sigma_b : ndarray, complex, shape (b, F, K, N)
        The twin's strengths eps sigma_S0 of the origin section on the mirror set's panels (scaled here by
        the factor that gives their wave towards A the value ``target``).
    target : ndarray, complex, shape (b, F, K)
        That wave but for the factor e^{-i nu S} (:func:`hullblend.hydrodynamics.backend_numpy.wave_factor`).
    wave : ndarray of bool, shape (b, F)
        A twin wave arrives (elsewhere S3 is S0's result, copied).
    eps : ndarray, shape (K,)
        Twin symmetry of each mode.
    ff_y0, ff_y1 : ndarray, shape (b, N * ng)
        Far-field Gauss points of the own and the mirror set.
    keep, blocks, void, state
        As :func:`factor_own` (``blocks``: ``port``, ``stbd``; ``state``: its pass-1 arrays).
    out3, out2 : dict
        ``sources``, ``potential``, ``far``, ``est``, ``failed`` of S3 (chunk shape) and of S2 at the kept columns.
    """
    b = nu.shape[0]
    sl = slice(lo, lo + b)
    c = np.ascontiguousarray
    _twin_all(tp, td, c(rank_phi), c(rank_dn), c(fnz_img), c(nu, dtype=float), c(rhs, dtype=complex),
              c(sigma_b, dtype=complex), c(target, dtype=complex), c(wave, dtype=np.bool_), c(eps, dtype=float),
              c(ff_y0), c(ff_y1), c(ff_z), c(ff_w), int(ng), c(keep, dtype=np.intp), *blocks, c(void, dtype=np.bool_),
              *(state[k][sl] for k in ("lu", "piv", "pmat", "a_keep", "anorm", "ff", "failed", "sources", "potential",
                                       "far", "est")),
              *(out3[k][sl] for k in ("sources", "potential", "far", "est", "failed")),
              *(out2[k][sl] for k in ("sources", "potential", "far", "est", "failed")))
