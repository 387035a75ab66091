"""Compiled (numba) solve of the section systems: matrices, LAPACK, potentials and far-field amplitudes.

For every (section, frequency) of a block, in parallel over sections: the matrix
is the kernel's wave part plus the closed-form parts, the source strengths come
from LAPACK's zgesv (``np.linalg.solve``, LU with partial pivoting), checked by
their residual; the body potentials and the far-field amplitudes (Newman 1977
sec. 6.17) follow. A system LAPACK fails on (exactly singular, or stopped by
another system's failure in its thread) is reported, and solved by the caller
(:func:`hullblend.hydrodynamics.backends.solve_systems`, least squares if
singular). Importing this module needs numba (extra ``hullblend[fast]``).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..conventions import TOL
from .numba_wave import sincos

__all__ = ["far_amplitudes", "far_factors", "norm1", "solve"]

_FAST_FINITE = {"nsz", "arcp", "contract", "reassoc"}  # fastmath without nnan/ninf: isfinite must keep working


@numba.njit(cache=True, fastmath=_FAST_FINITE, inline="always")
def _mod(c: complex) -> float:
    """|c| = sqrt(re^2 + im^2) (no overflow guard needed at the sizes here)."""
    return math.sqrt(c.real * c.real + c.imag * c.imag)


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def norm1(x, n, K):
    """Largest column 1-norm of x[:n, :K] (the 1-norm of a matrix, or of a set of right-hand sides)."""
    out = 0.0
    for k in range(K):
        acc = 0.0
        for i in range(n):
            acc += _mod(x[i, k])
        out = max(out, acc)
    return out


@numba.njit(cache=True, fastmath=_FAST_FINITE, inline="always")
def far_factors(s_, f, nu, ffy0, ffy1, eps, ffz, ffw, ng, ff):
    """Far-field factors 2 pi i int e^{nu zeta - i nu eta} ds (towards y -> -inf) of every source panel into ``ff``:
    the own set at the Gauss points ``ffy0`` plus ``eps`` times the mirror set at ``ffy1`` (Newman 1977 6.17).

    ``ff[j] = es + i ec`` with ec, es the sums of 2 pi e^{nu zeta} w (cos, sin) nu eta; towards +inf the
    factor is -es + i ec (:func:`far_amplitudes`).
    """
    v = nu[s_, f]
    for j in range(ff.shape[0]):
        ec = 0.0
        es = 0.0
        for g in range(ng):
            q = j * ng + g
            e = 2.0 * math.pi * math.exp(v * ffz[s_, q]) * ffw[s_, q]
            sa, ca = sincos(v * ffy0[s_, q])
            ec += e * ca
            es += e * sa
            if eps != 0.0:
                sa, ca = sincos(v * ffy1[s_, q])
                ec += eps * e * ca
                es += eps * e * sa
        ff[j] = complex(es, ec)


@numba.njit(cache=True, fastmath=_FAST_FINITE, inline="always")
def far_amplitudes(ff, x, k):
    """(A-, A+) of the strengths x[:, k] from the factors of :func:`far_factors` (A+ uses -Re + i Im)."""
    am = 0j
    ap = 0j
    for j in range(ff.shape[0]):
        am += ff[j] * x[j, k]
        ap += complex(-ff[j].real, ff[j].imag) * x[j, k]
    return am, ap


@numba.njit(cache=True, fastmath=_FAST_FINITE)
def _solve_one(s_, f, tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, ffy0, ffy1, ffz, ffw, eps, ng, nb, residual,
               a, b, ff, sources, potential, far, est, failed):
    """One (section, frequency) system of :func:`solve`, with work arrays a (N, N), b (N, K) complex, ff (N,)."""
    N = a.shape[0]
    K = rhs.shape[2]
    tn = 2.0 * nu[s_, f]
    for i in range(N):  # the matrix: closed-form parts plus the kernel's wave part
        for j in range(N):
            p = i * N + j
            a[i, j] = td[s_, p, f] + (rank_dn[s_, p] + tn * fnz_img[s_, p])
    for i in range(N):
        for k in range(K):
            b[i, k] = rhs[s_, i, k]
    an = norm1(a, N, N)  # 1-norms of the matrix and of the right-hand side
    bn = norm1(b, N, K)
    x = np.linalg.solve(a, b)
    res = 0.0  # residual check (a failed solve, e.g. an exactly singular matrix, goes to the caller)
    xm = 0.0
    for i in range(N):
        for k in range(K):
            rr = b[i, k]
            for j in range(N):
                rr -= a[i, j] * x[j, k]
            res = max(res, _mod(rr))
            xm = max(xm, _mod(x[i, k]))
    if not (res <= residual * (an * xm + bn)):
        failed[s_, f] = True
        return
    est[s_, f] = an * norm1(x, N, K) / (bn if bn > 0 else 1.0)
    for k in range(K):
        for j in range(N):
            sources[s_, f, k, j] = x[j, k]
    for k in range(K):  # potential on the body panels: phi = (closed form + wave part) sigma
        for i in range(nb):
            acc = 0j
            for j in range(N):
                p = i * N + j
                acc += (tp[s_, p, f] + rank_phi[s_, p]) * x[j, k]
            potential[s_, f, k, i] = acc
    far_factors(s_, f, nu, ffy0, ffy1, eps, ffz, ffw, ng, ff)
    for k in range(K):
        far[s_, f, k, 0], far[s_, f, k, 1] = far_amplitudes(ff, x, k)


@numba.njit(cache=True, parallel=True, fastmath=_FAST_FINITE)
def _solve_all(tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, ffy0, ffy1, ffz, ffw, eps, ng, nb, residual,
               sources, potential, far, est, failed):
    S, F = nu.shape
    N = rhs.shape[1]
    K = rhs.shape[2]
    for s_ in numba.prange(S):
        a = np.empty((N, N), np.complex128)
        b = np.empty((N, K), np.complex128)
        ff = np.empty(N, np.complex128)
        for f in range(F):
            _solve_one(s_, f, tp, td, rank_phi, rank_dn, fnz_img, nu, rhs, ffy0, ffy1, ffz, ffw, eps, ng, nb,
                       residual, a, b, ff, sources, potential, far, est, failed)


def solve(tp: np.ndarray, td: np.ndarray, rank_phi: np.ndarray, rank_dn: np.ndarray, fnz_img: np.ndarray,
          nu: np.ndarray, rhs: np.ndarray, ff_y0: np.ndarray, ff_y1: np.ndarray | None, ff_z: np.ndarray,
          ff_w: np.ndarray, eps: float, ng: int, nb: int) -> tuple[np.ndarray, ...]:
    """Solve the source strengths of every (section, frequency) and return potentials and far-field amplitudes.

    The matrix of (section s, frequency f) is td[s, :, f] + rank_dn[s] + 2 nu[s, f] fnz_img[s]
    (rows i * N + j: field i, source j), solved by LAPACK (zgesv); the body potentials are
    (tp[s, :, f] + rank_phi[s]) sigma and the far-field amplitudes sum_j sigma_j 2 pi i
    int_j e^{nu zeta -+ i nu eta} ds (own sources at the Gauss points ``ff_y0`` plus ``eps``
    times the mirror sources at ``ff_y1``; Newman 1977 6.17).

    Parameters
    ----------
    tp : ndarray, complex, shape (S, nb * N, F); td : (S, N * N, F)
        Wave parts from :func:`hullblend.hydrodynamics.numba_wave.accumulate_pf`.
    rank_phi : ndarray, shape (S, nb * N); rank_dn, fnz_img : (S, N * N)
        Closed-form parts (Rankine; field-normal z times the ln r1 integral).
    nu : ndarray, shape (S, F)
        Wave numbers, 1/m.
    rhs : ndarray, complex, shape (S, N, K)
        Right-hand sides (normal velocities; zero on lid rows).
    ff_y0, ff_y1, ff_z, ff_w : ndarray, shape (S, N * ng)
        Gauss points and weights of the source panels (``ff_y1`` the mirror set's y or None).
    eps : float
        Factor of the mirror set (0: none).
    ng, nb : int
        Gauss points per panel of the far-field integrals; body panels.

    Returns
    -------
    sources : ndarray, complex, shape (S, F, K, N)
        Source strengths sigma.
    potential : ndarray, complex, shape (S, F, K, nb)
    far : ndarray, complex, shape (S, F, K, 2)
    est : ndarray, shape (S, F)
        ||A||_1 ||x||_1 / ||b||_1 (a lower bound on the condition number).
    failed : ndarray, bool, shape (S, F)
        Systems LAPACK did not solve (left to the caller).
    """
    S, F = nu.shape
    K = rhs.shape[2]
    sources = np.zeros((S, F, K, rhs.shape[1]), complex)
    potential = np.zeros((S, F, K, nb), complex)
    far = np.zeros((S, F, K, 2), complex)
    est = np.full((S, F), -1.0)  # -1: not solved (every solved system sets est >= 0 or is marked failed)
    failed = np.zeros((S, F), np.bool_)
    if ff_y1 is None:
        ff_y1, eps = ff_y0, 0.0
    c = np.ascontiguousarray
    try:
        _solve_all(tp, td, c(rank_phi), c(rank_dn), c(fnz_img), c(nu, dtype=float), c(rhs, dtype=complex),
                   c(ff_y0), c(ff_y1), c(ff_z), c(ff_w), float(eps), int(ng), int(nb),
                   float(TOL.hydrodynamics.solve_residual), sources, potential, far, est, failed)
    except (np.linalg.LinAlgError, SystemError, ZeroDivisionError):
        pass  # an exactly singular matrix stops LAPACK inside a thread: its unsolved systems are reported below
    failed |= ~((est >= 0.0) | np.isnan(est))
    return sources, potential, far, est, failed
