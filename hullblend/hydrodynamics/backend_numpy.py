"""The numpy backend of the section solver: wave part by array operations, dense batched solves.

Every quadrature entry (:class:`~.layout.Entries`) is evaluated at every
frequency at once (K(q) from the table of :mod:`.kernel`, or exactly with
scipy's exp1), the influences are summed into dense (S, F, N, N) matrices
(``np.bincount``), and the systems of a frequency chunk are solved together by
:func:`~.backends.solve_systems`. The formulas are those of the package
docstring (shared notes on the Green function).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .backends import Problem, Solution, solve_systems
from .kernel import k_exact, k_polar
from .layout import Entries, Layout, entries_numpy, far_field, rankine_numpy

__all__ = ["NumpyBackend", "wave_factor", "wave_influences"]


def wave_factor(sigma_b: np.ndarray, minus: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The factor c of S3 (:mod:`.one_way`): target / sum_n sigma_B,n F-_n, 1 where that sum vanishes.

    Parameters
    ----------
    sigma_b : ndarray, complex, shape (S, F, K, N)
        The twin's strengths on the receiving section's mirror panels.
    minus : ndarray, complex, shape (S, F, N)
        The receiving section's own far-field factors towards -y (its mirror's towards +y, but
        for the common factor e^{-i nu S}).
    target : ndarray, complex, shape (S, F, K)
        The origin's twin wave without that factor.

    Returns
    -------
    ndarray, complex, shape (S, F, K); 1 where |sum| <= 1e-6 sum |sigma_B| |F-|.
    """
    have = np.einsum("sfkn,sfn->sfk", sigma_b, minus)
    ok = np.abs(have) > 1e-6 * np.einsum("sfkn,sfn->sfk", np.abs(sigma_b), np.abs(minus))
    return np.where(ok, target / np.where(ok, have, 1.0), 1.0)


def wave_influences(ent: Entries, nu: np.ndarray, green: str, S: int, N: int) -> tuple[np.ndarray, np.ndarray]:
    """Wave-part influences of one source set (numpy): potential and normal derivative, each (S, F, N, N) complex.

    Per entry (shared notes): R = -2 Re K + 2 ln nu + W, W = 2 pi e^{nu X} (sin nu|Y| + i cos nu|Y|),
    dR/dz = -2 nu (Re K - ln nu) + nu W (+ 2 nu ln r1, integrated in closed form elsewhere),
    dR/dy = sg [2 nu (Im H + pi e^{nu X} cos nu|Y|) - 2 pi i nu e^{nu X} sin nu|Y|], Im H = Im K - arg q.
    """
    F = nu.shape[1]
    nuv = nu[ent.sec]  # (E, F)
    lnnu = np.log(nuv)
    if green == "exact":
        q = np.exp(ent.lnr[:, None] + lnnu + 1j * ent.theta[:, None])
        q = q.real + 1j * np.maximum(q.imag, 0.0)
        K = k_exact(q)
    else:
        K = k_polar(ent.lnr[:, None] + lnnu, np.broadcast_to(ent.theta[:, None], nuv.shape))
    E = 2.0 * np.pi * np.exp(nuv * ent.X[:, None])
    arg = nuv * ent.Ya[:, None]
    C = E * np.cos(arg)
    Sn = E * np.sin(arg)
    # each entry is used at the frequencies with nu_lo < nu <= nu_hi (the far-pair rule per frequency)
    w = ent.w[:, None] * ((nuv > ent.nu_lo[:, None]) & (nuv <= ent.nu_hi[:, None]))
    rv_re = (-2.0 * K.real + 2.0 * lnnu + Sn) * w
    rv_im = C * w
    ny, nz, sg = ent.fny[:, None], ent.fnz[:, None], ent.sg[:, None]
    dn_re = (nz * (-2.0 * nuv * (K.real - lnnu) + nuv * Sn) + ny * sg * 2.0 * nuv * (K.imag - ent.theta[:, None] + 0.5 * C)) * w
    dn_im = (nz * nuv * C - ny * sg * nuv * Sn) * w
    base = (ent.sec[:, None] * F + np.arange(F)[None, :]) * (N * N)
    idx = (base + ent.pair[:, None]).ravel()
    size = S * F * N * N

    def acc(index, re, im):
        return np.bincount(index, re.ravel(), minlength=size) + 1j * np.bincount(index, im.ravel(), minlength=size)

    phi = acc(idx, rv_re, rv_im)
    dn = acc(idx, dn_re, dn_im)
    n1 = ent.n_single
    if ent.pair2.size:  # transposed far pairs: field j, source i (same X, |Y|; Y -> sg2)
        idx2 = (base[n1:] + ent.pair2[:, None]).ravel()
        w2 = (ent.w2 / ent.w[n1:])[:, None]
        phi += acc(idx2, rv_re[n1:] * w2, rv_im[n1:] * w2)  # rv already carries the frequency mask
        ny2, nz2, sg2 = ent.fny2[:, None], ent.fnz2[:, None], ent.sg2[:, None]
        nuf, lnf, Kf, Cf, Sf = nuv[n1:], lnnu[n1:], K[n1:], C[n1:], Sn[n1:]
        th = ent.theta[n1:, None]
        w2 = ent.w2[:, None] * (w[n1:] != 0.0)
        d2_re = (nz2 * (-2.0 * nuf * (Kf.real - lnf) + nuf * Sf) + ny2 * sg2 * 2.0 * nuf * (Kf.imag - th + 0.5 * Cf)) * w2
        d2_im = (nz2 * nuf * Cf - ny2 * sg2 * nuf * Sf) * w2
        dn += acc(idx2, d2_re, d2_im)
    return phi.reshape(S, F, N, N), dn.reshape(S, F, N, N)


class NumpyBackend:
    """The numpy backend (see :class:`~.backends.Backend`); ``green`` "table" or "exact" evaluates K(q)."""

    name = "numpy"
    twin_from_half = False

    def __init__(self, green: str = "table") -> None:
        self.green = green

    rankine = staticmethod(rankine_numpy)
    entries = staticmethod(entries_numpy)

    def influences(self, lay: Layout, nu: np.ndarray, weights: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        """Influence matrices of the source sets summed with ``weights``, for wave numbers nu (S, F).

        Returns the potential influence on the body rows (S, F, nb, N) and the normal-derivative
        influence of all rows (S, F, N, N) (body rows d/dn, lid rows d/dz): the Rankine part
        (closed form), the closed-form 2 nu ln r1 part of dR/dz, and the wave part by quadrature.
        """
        S, N = lay.length.shape
        nb = lay.nb
        F = nu.shape[1]
        rank_phi = sum(f * lay.rank_phi[k][:, :nb] for k, f in enumerate(weights))
        rank_dn = sum(f * lay.rank_dn[k] for k, f in enumerate(weights))
        img = sum(f * lay.rank_img[k] for k, f in enumerate(weights))
        phi = np.empty((S, F, nb, N), complex)
        phi[...] = rank_phi[:, None]
        dn = np.empty((S, F, N, N), complex)
        dn.real = rank_dn[:, None] + (lay.field_nz[:, None, :, None] * (2.0 * nu[:, :, None, None])) * img[:, None]
        dn.imag = 0.0
        for k, f in enumerate(weights):
            if f != 0.0:
                wphi, wdn = wave_influences(lay.entries[k], nu, self.green, S, N)
                phi += f * wphi[:, :, :nb]
                dn += f * wdn
        return phi, dn

    def solve(self, lay: Layout, nu: np.ndarray, problems: Sequence[Problem], rhs: np.ndarray) -> Solution:
        """Solve every problem at every (section, frequency) of the chunk; see :class:`~.backends.Backend`."""
        S, N = lay.length.shape
        F = nu.shape[1]
        nm = rhs.shape[-1]
        sources = np.zeros((S, F, nm, N), complex)
        potential = np.zeros((S, F, nm, lay.nb), complex)
        far = np.zeros((S, F, nm, 2), complex)
        flagged = np.zeros((S, F), bool)
        sets = max(len(p.weights) for p in problems)
        factors = [far_field(lay, k, nu) for k in range(sets)]
        # each set's influences once when several problems weight them differently
        cached = [self.influences(lay, nu, w) for w in ((1.0, 0.0), (0.0, 1.0))] if sets > 1 and len(problems) > 1 else None
        for prob in problems:
            if cached is not None:
                (p0, d0), (p1, d1) = cached
                phi, dn = p0 + prob.eps * p1, d0 + prob.eps * d1
            else:
                phi, dn = self.influences(lay, nu, prob.weights)
            b = np.zeros((S, F, N, prob.modes.size), complex)
            b[:, :, : lay.nb, :] = rhs[:, None, :, prob.modes]
            sigma, bad = solve_systems(dn, b)
            flagged |= bad
            sources[:, :, prob.modes, :] = sigma.transpose(0, 1, 3, 2)
            potential[:, :, prob.modes, :] = np.einsum("sfij,sfjm->sfmi", phi, sigma)
            for side in (0, 1):
                ff = sum(w * factors[k][side] for k, w in enumerate(prob.weights))
                far[:, :, prob.modes, side] = np.einsum("sfj,sfjm->sfm", ff, sigma)
        return Solution(sources, potential, far, flagged)

    def factor_own(self, lay: Layout, nu: np.ndarray, rhs: np.ndarray, keep: np.ndarray) -> tuple[Solution, dict]:
        """S0 with the own set alone (dense solve); the state for :meth:`twin_wave` (see the numba backend's)."""
        S, N = lay.length.shape
        phi0, dn0 = self.influences(lay, nu, (1.0,))
        b = np.zeros((S, nu.shape[1], N, rhs.shape[-1]), complex)
        b[:, :, : lay.nb] = rhs[:, None]
        sigma, bad = solve_systems(dn0, b)
        factors = far_field(lay, 0, nu)
        far = np.stack([np.einsum("sfj,sfjm->sfm", fac, sigma) for fac in factors], axis=-1)
        sol = Solution(sigma.transpose(0, 1, 3, 2), np.einsum("sfij,sfjm->sfmi", phi0, sigma), far, bad)
        return sol, {"phi0": phi0, "dn0": dn0, "b": b, "keep": np.asarray(keep, np.intp), "bad": bad, "sol0": sol,
                     "factors": factors}

    def twin_wave(self, lay: Layout, nu: np.ndarray, state: dict, sigma_b: np.ndarray, target: np.ndarray,
                  wave: np.ndarray, eps: np.ndarray) -> tuple[Solution, Solution | None]:
        """S3 (r - G_AB c sigma_B, dense solve) and S2 at the kept columns; see the numba backend's."""
        phi1, dn1 = self.influences(lay, nu, (0.0, 1.0))
        phi0, dn0, b, f0 = state["phi0"], state["dn0"], state["b"], state["factors"]
        sigma_b = sigma_b * wave_factor(sigma_b, f0[0], target)[..., None]
        sb = np.swapaxes(sigma_b, -1, -2)  # (S, F, N, K)
        sigma3, bad3 = solve_systems(dn0, b - dn1 @ sb)
        f1 = far_field(lay, 1, nu)
        far3 = np.stack([np.einsum("sfj,sfjm->sfm", fac, sigma3) for fac in f0], axis=-1)
        pot3 = np.einsum("sfij,sfjm->sfmi", phi0, sigma3) + np.einsum("sfij,sfjm->sfmi", phi1, sb)
        sol0 = state["sol0"]
        w4 = wave[:, :, None, None]
        sol3 = Solution(np.where(w4, sigma3.transpose(0, 1, 3, 2), sol0.sources), np.where(w4, pot3, sol0.potential),
                        np.where(w4, far3, sol0.far_field), np.where(wave, bad3 | state["bad"], state["bad"]))
        cols = np.flatnonzero(state["keep"] >= 0)
        if not cols.size:
            return sol3, None
        cols = cols[np.argsort(state["keep"][cols])]
        S, N = lay.length.shape
        K = sb.shape[-1]
        src2 = np.zeros((S, cols.size, K, N), complex)
        pot2 = np.zeros((S, cols.size, K, lay.nb), complex)
        far2 = np.zeros((S, cols.size, K, 2), complex)
        bad2 = np.zeros((S, cols.size), bool)
        for e in np.unique(eps):
            k = np.flatnonzero(eps == e)
            sigma, bad = solve_systems(dn0[:, cols] + e * dn1[:, cols], b[:, cols][..., k])
            bad2 |= bad
            src2[:, :, k] = sigma.transpose(0, 1, 3, 2)
            pot2[:, :, k] = np.einsum("sfij,sfjm->sfmi", phi0[:, cols] + e * phi1[:, cols], sigma)
            for side in (0, 1):
                far2[:, :, k, side] = np.einsum("sfj,sfjm->sfm", f0[side][:, cols] + e * f1[side][:, cols], sigma)
        return sol3, Solution(src2, pot2, far2, bad2)

    def one_way_work_per_frequency(self, lay: Layout, n_modes: int) -> int:
        """Elements per frequency of the one-way scheme: the own and twin sets' dense matrices, the right-hand
        sides and strengths, and the entries' temporaries."""
        S, N = lay.length.shape
        return S * (2 * (lay.nb + N) * N + 4 * N * n_modes) + self.work_per_frequency(lay, (Problem((1.0,), np.arange(1)),))

    def work_per_frequency(self, lay: Layout, problems: Sequence[Problem]) -> int:
        """Work-array elements per frequency: the entries' temporaries and the dense matrices."""
        S, N = lay.length.shape
        return sum(e.w.size for e in lay.entries) * 12 + 8 * S * N * N
