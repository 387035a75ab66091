"""The numba backend of the section solver: compiled layout builders, wave kernel and solve, by section blocks.

The kernel (:func:`~.numba_wave.accumulate_pf`) accumulates the wave part of a
block of sections in its own frequency-minor layout, and
:func:`~.numba_solve.solve` adds the closed-form parts, solves every (section,
frequency) system by LAPACK and forms the body potentials and far-field
amplitudes, in parallel over sections (no (S, F, N, N) matrices in numpy).
Sections go in blocks of :data:`SECTION_BLOCK` per thread, so that the
wave-part work arrays (a few MB per block) are reused from block to block and
stay in cache instead of being faulted in fresh (measured: allocating them for
all sections at once cost more than the kernel itself); the kernel zeroes a
section's rows in the thread that fills them, and the work arrays and the one-way
state come from a per-thread arena (:class:`_Arena`) that hands the same memory out
again at the next call, so that an optimiser's thousands of evaluations do not fault
it in afresh each time. With a :class:`~.layout.MirroredHalf` own set (a twin of
symmetric sections) the own-hull part is computed on the port half and expanded
(:func:`~.numba_wave.expand_mirrored`), or for the one-way scheme solved in its
symmetric and antisymmetric halves (:mod:`.numba_one_way`). Systems LAPACK fails on are solved by
:func:`~.backends.solve_systems`. Importing this module needs numba (extra
``hullblend[fast]``).
"""

from __future__ import annotations

import threading
from collections.abc import Sequence

import numpy as np

from ..conventions import TOL
from . import numba_layout, numba_one_way, numba_solve, numba_wave
from .backends import Problem, Solution, solve_systems
from .kernel import k_table
from .layout import Layout, MirroredHalf, far_field, half_panels

__all__ = ["SECTION_BLOCK", "NumbaBackend"]

#: Sections per thread in one block (the work arrays of a block stay in cache).
SECTION_BLOCK = 1


class _Arena(threading.local):
    """Per-thread complex work buffers, reused from one call to the next.

    A fresh large array costs its page faults again at every evaluation (measured: about
    10 ms of a 110 ms catamaran evaluation for the one-way state); a buffer given back
    is handed out again instead. :meth:`take` carves one buffer into C-contiguous arrays
    that nobody else holds until :meth:`give` returns it; at most :attr:`keep` buffers are
    kept, the largest.
    """

    keep = 4

    def __init__(self) -> None:
        self.free: list[np.ndarray] = []

    def take(self, shapes: Sequence[tuple[int, ...]]) -> tuple[np.ndarray, list[np.ndarray]]:
        """A buffer and the arrays of ``shapes`` (complex, uninitialised) carved from it."""
        sizes = [int(np.prod(sh)) for sh in shapes]
        need = max(1, sum(sizes))
        fit = [i for i, b in enumerate(self.free) if b.size >= need]
        buf = self.free.pop(min(fit, key=lambda i: self.free[i].size)) if fit else np.empty(need, complex)
        out, at = [], 0
        for sh, n in zip(shapes, sizes):
            out.append(buf[at:at + n].reshape(sh))
            at += n
        return buf, out

    def give(self, buf: np.ndarray) -> None:
        """Return a buffer of :meth:`take` (its arrays must no longer be used)."""
        self.free.append(buf)
        self.free.sort(key=lambda b: -b.size)
        del self.free[self.keep:]


_ARENA = _Arena()


class _Work:
    """Wave-part accumulators of one block: (own, twin) parts, the combined part, and the port half's (A, B).

    Carved from the thread's :class:`_Arena`; :meth:`release` gives the buffer back.
    """

    def __init__(self, lay: Layout, n_work: int, F: int, separate: bool) -> None:
        nbs, N = lay.nb, lay.length.shape[1]
        own = lay.entries[0]
        half = own.half if isinstance(own, MirroredHalf) else None

        def pair(rows: int, cols: int) -> list[tuple[int, ...]]:
            return [(n_work, rows * cols, F), (n_work, cols * cols, F)]

        shapes = pair(nbs, N) * (3 if separate else 1)
        if half is not None:
            shapes += pair(half.nb, half.nb + half.nl) * 2
        self._buffer, arrays = _ARENA.take(shapes)
        pairs = [tuple(arrays[i:i + 2]) for i in range(0, len(arrays), 2)]
        self.out = pairs[0]
        self.own, self.twin = (pairs[1], pairs[2]) if separate else (None, None)
        self.half = None
        if half is not None:
            self.half = pairs[-2:]
            self.flat_p = np.ascontiguousarray(own.flat[: nbs * N])
            self.same_p = np.ascontiguousarray(own.same[: nbs * N])

    def release(self) -> None:
        """Give the accumulators back to the arena (they must no longer be used)."""
        _ARENA.give(self._buffer)


class NumbaBackend:
    """The compiled backend (see :class:`~.backends.Backend`); K(q) from the table."""

    name = "numba"
    twin_from_half = True

    def rankine(self, fy, fz, fny, fnz, ay, az, by, bz, n_self):
        """Rankine influences (compiled :func:`~.numba_layout.rankine`)."""
        return numba_layout.rankine(fy, fz, fny, fnz, ay, az, by, bz, n_self)

    def entries(self, cls, wave_nu, fy, fz, fny, fnz, seg, mult, off, rules, single):
        """Quadrature entries (compiled :func:`~.numba_layout.entries`)."""
        return numba_layout.entries(cls, wave_nu, fy, fz, fny, fnz, seg, mult, off, rules, single)

    def work_per_frequency(self, lay: Layout, problems: Sequence[Problem]) -> int:
        """Kernel accumulator elements per frequency, (S, rows * columns) complex per part."""
        S, N = lay.length.shape
        return S * (lay.nb + N) * N * (2 if len(problems) > 1 and lay.entries[1:] else 1)

    def one_way_work_per_frequency(self, lay: Layout, n_modes: int) -> int:
        """Elements per frequency that :meth:`factor_own` keeps for :meth:`twin_wave` (LU factors, own potential
        matrices, far-field factors, the S0 and S3 results of every section) plus the kernel's block work arrays."""
        S, N = lay.length.shape
        own = lay.entries[0]
        n, nbh, nblk = ((own.half.length.shape[1], own.half.nb, 2) if isinstance(own, MirroredHalf)
                        else (N, lay.nb, 1))
        kept = nblk * n * (n + nbh) + N + 2 * n_modes * (N + lay.nb + 2)
        return S * kept + 2 * min(S, SECTION_BLOCK * numba_wave.threads()) * (lay.nb + N) * N

    def _accumulate(self, lay: Layout, k: int, nu: np.ndarray, factor: float, out: tuple, lo: int, hi: int,
                    zero: bool = True) -> None:
        """Add ``factor`` times source set k's wave part of sections lo:hi into ``out`` (its (tp, td) pair)."""
        tp, td = (o[: hi - lo] for o in out)
        numba_wave.accumulate_pf(lay.entries[k], nu, k_table(), factor, lay.nb, lay.length.shape[1], tp, td, (lo, hi),
                                 zero=zero)

    def _own(self, lay: Layout, nu: np.ndarray, work: _Work, out: tuple, lo: int, hi: int) -> None:
        """The own set's wave part of sections lo:hi into ``out`` (from the port half if it is a MirroredHalf)."""
        b = hi - lo
        if work.half is None:
            self._accumulate(lay, 0, nu, 1.0, out, lo, hi)
            return
        own = lay.entries[0]
        (ap, ad), (bp, bd) = work.half
        numba_wave.expand_mirrored(ap[:b], bp[:b], work.flat_p, work.same_p, out[0][:b])
        numba_wave.expand_mirrored(ad[:b], bd[:b], own.flat, own.same, out[1][:b])

    def influences(self, lay: Layout, nu: np.ndarray, weights: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        """Dense influence matrices (S, F, nb, N) and (S, F, N, N) of the weighted source sets (as numpy's)."""
        S, N = lay.length.shape
        nb = lay.nb
        nu = np.ascontiguousarray(nu, dtype=float)
        F = nu.shape[1]
        tp = np.zeros((S, nb * N, F), complex)
        td = np.zeros((S, N * N, F), complex)
        for k, f in enumerate(weights):
            ent = lay.entries[k]
            if f == 0.0:
                continue
            if isinstance(ent, MirroredHalf):
                raise ValueError("influences: a layout whose own set comes from the port half (use symmetry=False)")
            numba_wave.accumulate_pf(ent, nu, k_table(), float(f), nb, N, tp, td)
        phi = tp.transpose(0, 2, 1).reshape(S, F, nb, N) + sum(
            f * lay.rank_phi[k][:, None, :nb] for k, f in enumerate(weights))
        dn = td.transpose(0, 2, 1).reshape(S, F, N, N) + sum(
            f * (lay.rank_dn[k][:, None] + 2.0 * nu[:, :, None, None] * lay.field_nz[:, None, :, None]
                 * lay.rank_img[k][:, None]) for k, f in enumerate(weights))
        return phi, dn

    def solve(self, lay: Layout, nu: np.ndarray, problems: Sequence[Problem], rhs: np.ndarray) -> Solution:
        """Solve every problem at every (section, frequency) of the chunk, by blocks of sections.

        Each section's frequencies go in ascending nu (the kernel's order) and are put back.
        With several problems on two source sets, the own and mirror parts are accumulated
        once per block and combined per problem.
        """
        S, N = lay.length.shape
        nbs, F, nm = lay.nb, nu.shape[1], rhs.shape[-1]
        perm = np.argsort(nu, axis=1, kind="stable")
        nu = np.ascontiguousarray(nu[np.arange(S)[:, None], perm])
        mirror = len(lay.entries) > 1
        separate = mirror and len(problems) > 1
        block = max(1, SECTION_BLOCK * numba_wave.threads())
        work = _Work(lay, min(block, S), F, separate)
        closed = {p.eps: self._closed_form(lay, p.weights) for p in problems}
        sources = np.zeros((S, F, nm, N), complex)
        potential = np.zeros((S, F, nm, nbs), complex)
        far = np.zeros((S, F, nm, 2), complex)
        flagged = np.zeros((S, F), bool)
        for lo in range(0, S, block):
            hi = min(S, lo + block)
            b = hi - lo
            if work.half is not None:  # the port half (A) and its mirror (B)
                half = lay.entries[0].half
                for k, part in enumerate(work.half):
                    self._accumulate(half, k, nu, 1.0, part, lo, hi)
            if separate:
                self._own(lay, nu, work, work.own, lo, hi)
                self._accumulate(lay, 1, nu, 1.0, work.twin, lo, hi)
            for prob in problems:
                tp, td = work.out[0][:b], work.out[1][:b]
                if separate:
                    np.multiply(work.twin[0][:b], prob.eps, out=tp)
                    tp += work.own[0][:b]
                    np.multiply(work.twin[1][:b], prob.eps, out=td)
                    td += work.own[1][:b]
                else:
                    self._own(lay, nu, work, work.out, lo, hi)
                    if mirror:
                        self._accumulate(lay, 1, nu, prob.eps, work.out, lo, hi, zero=False)
                rank_phi, rank_dn, fnz_img = (part[lo:hi] for part in closed[prob.eps])
                rb = np.zeros((b, N, prob.modes.size), complex)
                rb[:, :nbs, :] = rhs[lo:hi][:, :, prob.modes]
                src, pot, farv, est, failed = numba_solve.solve(
                    tp, td, rank_phi, rank_dn, fnz_img, nu[lo:hi], rb, lay.ff_y[0][lo:hi],
                    lay.ff_y[1][lo:hi] if mirror else None, lay.ff_z[lo:hi], lay.ff_w[lo:hi], prob.eps, lay.ng, nbs,
                )
                bad = ~np.isfinite(est) | (est > TOL.hydrodynamics.condition)
                if np.any(failed):
                    bad |= self._resolve_failed(lay, nu, prob, lo, (tp, td), (rank_phi, rank_dn, fnz_img), rb,
                                                failed, (src, pot, farv))
                pb = perm[lo:hi]
                rows = np.arange(lo, hi)[:, None]
                flagged[rows, pb] |= bad
                sources[rows[:, :, None], pb[:, :, None], prob.modes[None, None, :], :] = src
                potential[rows[:, :, None], pb[:, :, None], prob.modes[None, None, :], :] = pot
                far[rows[:, :, None], pb[:, :, None], prob.modes[None, None, :], :] = farv
        work.release()
        return Solution(sources, potential, far, flagged)

    def factor_own(self, lay: Layout, nu: np.ndarray, rhs: np.ndarray, keep: np.ndarray) -> tuple[Solution, dict]:
        """S0 with the own set alone, its LU factors kept for :meth:`twin_wave` (:mod:`.numba_one_way`, pass 1).

        Parameters
        ----------
        lay : Layout
            With the mirror (twin) set; the own set may come from the port half.
        nu : ndarray, shape (S, F)
            Wave numbers, ascending along each row (the kernel's order).
        rhs : ndarray, complex, shape (S, nb, K)
            Body normal velocities of the modes.
        keep : ndarray of int, shape (F,)
            Index of the column among those where S2 is wanted too (its own-hull matrix is kept), -1 elsewhere.

        Returns
        -------
        Solution
            S0 (sources of the own panels).
        dict
            The state of pass 1 (LU factors, own potential matrices, kept matrices), in a buffer of the
            thread's arena that :meth:`twin_wave` gives back (it uses the state up).
        """
        S, N = lay.length.shape
        nbs, F, K = lay.nb, nu.shape[1], rhs.shape[-1]
        n_keep = int(np.max(keep, initial=-1)) + 1
        own = lay.entries[0]
        if isinstance(own, MirroredHalf):  # symmetric and antisymmetric halves (numba_one_way.factor_own)
            half = own.half
            n, nbh, nblk = half.length.shape[1], half.nb, 2
            closed = tuple(np.stack(parts, axis=1) for parts in
                           zip(self._closed_form(half, (1.0, 1.0)), self._closed_form(half, (1.0, -1.0))))
            blocks = (*half_panels(lay.nb, lay.nl), np.ascontiguousarray(own.flat), np.ascontiguousarray(own.same))
            # panels in the plane of symmetry (a zero-thickness keel fin): they coincide with their mirror images
            size = np.abs(lay.field_y).max(axis=1, keepdims=True)
            void = np.abs(half.field_y) <= TOL.hydrodynamics.coincident * size
            void[:, half.nb:] = False
        else:
            n, nbh, nblk = N, nbs, 1
            closed = tuple(part[:, None] for part in self._closed_form(lay, (1.0,)))
            blocks = (np.arange(N), np.arange(N), np.zeros(0, np.intp), np.zeros(0, bool))
            void = np.zeros((S, N), bool)
        buffer, (lu, pmat, a_keep, ff) = _ARENA.take([(S, F, nblk, n, n), (S, F, nblk, nbh, n),
                                                      (S, max(n_keep, 1), N, N), (S, F, N)])
        state = {"buffer": buffer, "lu": lu, "piv": np.zeros((S, F, nblk, n), np.intp), "pmat": pmat,
                 "a_keep": a_keep, "anorm": np.zeros((S, F)), "ff": ff,
                 "sources": np.zeros((S, F, K, N), complex), "potential": np.zeros((S, F, K, nbs), complex),
                 "far": np.zeros((S, F, K, 2), complex), "est": np.zeros((S, F)), "failed": np.zeros((S, F), bool)}
        block = max(1, SECTION_BLOCK * numba_wave.threads())
        work = _Work(lay, min(block, S), F, False)
        b_all = np.zeros((S, N, K), complex)
        b_all[:, :nbs] = rhs
        for lo in range(0, S, block):
            hi = min(S, lo + block)
            b = hi - lo
            if work.half is not None:
                for k, part in enumerate(work.half):
                    self._accumulate(own.half, k, nu, 1.0, part, lo, hi)
                (ap, ad), (bp, bd) = ((x[:b] for x in part) for part in work.half)
                tp, td = (ap, bp), (ad, bd)
            else:
                self._own(lay, nu, work, work.out, lo, hi)
                tp, td = (work.out[0][:b],) * 2, (work.out[1][:b],) * 2
            numba_one_way.factor_own(tp, td, tuple(x[lo:hi] for x in closed), nu[lo:hi], b_all[lo:hi],
                                     lay.ff_y[0][lo:hi], lay.ff_z[lo:hi], lay.ff_w[lo:hi], lay.ng, keep, blocks,
                                     void[lo:hi], state, lo)
        work.release()
        state["rhs"] = b_all
        state["keep"] = np.asarray(keep, np.intp)
        state["blocks"] = blocks[:2]
        state["void"] = void
        return Solution(state["sources"], state["potential"], state["far"], self._bad(state)), state

    @staticmethod
    def _bad(out: dict) -> np.ndarray:
        """Flags of a pass: failed, or the conditioning estimate non-finite or above the limit."""
        return out["failed"] | ~np.isfinite(out["est"]) | (out["est"] > TOL.hydrodynamics.condition)

    def twin_wave(self, lay: Layout, nu: np.ndarray, state: dict, sigma_b: np.ndarray, target: np.ndarray,
                  wave: np.ndarray, eps: np.ndarray) -> tuple[Solution, Solution | None]:
        """S3 by back-substitution with pass 1's factors, and S2 at its kept columns (:mod:`.numba_one_way`, pass 2).

        Parameters
        ----------
        lay, nu
            As :meth:`factor_own`.
        state : dict
            :meth:`factor_own`'s state.
        sigma_b : ndarray, complex, shape (S, F, K, N)
            The twin's strengths on the mirror set's panels (eps times the origin's S0 strengths).
        target : ndarray, complex, shape (S, F, K)
            The wave they must send towards the hull (the origin's, :mod:`.one_way`), but for the factor
            e^{-i nu S}: sigma_B is scaled by target / sum_n sigma_B,n F-_n (F- the own far-field factors
            towards -y), 1 where that sum vanishes.
        wave : ndarray of bool, shape (S, F)
            Where a twin wave arrives (elsewhere S3 is S0, copied).
        eps : ndarray, shape (K,)
            Twin symmetry of each mode (+1 heave, -1 sway and roll).

        Returns
        -------
        Solution, Solution or None
            S3 at every column; S2 at the kept columns (None if there are none).
        """
        S, N = lay.length.shape
        nbs, F, K = lay.nb, nu.shape[1], sigma_b.shape[2]
        n_keep = int(np.max(state["keep"], initial=-1)) + 1

        def arrays(cols):
            return {"sources": np.zeros((S, cols, K, N), complex), "potential": np.zeros((S, cols, K, nbs), complex),
                    "far": np.zeros((S, cols, K, 2), complex), "est": np.zeros((S, cols)),
                    "failed": np.zeros((S, cols), bool)}

        out3, out2 = arrays(F), arrays(max(n_keep, 1))
        block = max(1, SECTION_BLOCK * numba_wave.threads())
        work = _Work(lay, min(block, S), F, False)
        rank_phi, rank_dn, fnz_img = self._closed_form(lay, (0.0, 1.0))
        for lo in range(0, S, block):
            hi = min(S, lo + block)
            self._accumulate(lay, 1, nu, 1.0, work.out, lo, hi)
            numba_one_way.solve_twin_wave(
                work.out[0][: hi - lo], work.out[1][: hi - lo], rank_phi[lo:hi], rank_dn[lo:hi], fnz_img[lo:hi],
                nu[lo:hi], state["rhs"][lo:hi], sigma_b[lo:hi], target[lo:hi], wave[lo:hi], eps, lay.ff_y[0][lo:hi],
                lay.ff_y[1][lo:hi], lay.ff_z[lo:hi], lay.ff_w[lo:hi], lay.ng, state["keep"], state["blocks"],
                state["void"][lo:hi], state, out3, out2, lo)
        work.release()
        _ARENA.give(state.pop("buffer"))  # the state's factors are used up
        sol3 = Solution(out3["sources"], out3["potential"], out3["far"], self._bad(out3))
        if not n_keep:
            return sol3, None
        return sol3, Solution(out2["sources"], out2["potential"], out2["far"], self._bad(out2))

    @staticmethod
    def _closed_form(lay: Layout, weights: Sequence[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Closed-form parts of all sections for one weighting: rank_phi (S, nb N), rank_dn, nz * img (S, N N)."""
        S, N = lay.length.shape
        nbs = lay.nb
        return (
            sum(f * lay.rank_phi[k][:, :nbs] for k, f in enumerate(weights)).reshape(S, nbs * N),
            sum(f * lay.rank_dn[k] for k, f in enumerate(weights)).reshape(S, N * N),
            (lay.field_nz[:, :, None] * sum(f * lay.rank_img[k] for k, f in enumerate(weights))).reshape(S, N * N),
        )

    @staticmethod
    def _resolve_failed(lay, nu, prob, lo, wave, closed, rb, failed, out) -> np.ndarray:
        """Solve the systems LAPACK failed on in the compiled pass with :func:`solve_systems` (in place).

        Returns their flags (singular: least squares; or ill-conditioned), shape of ``failed``.
        """
        N = lay.length.shape[1]
        nbs = lay.nb
        (tp, td), (rank_phi, rank_dn, fnz_img), (src, pot, farv) = wave, closed, out
        ss, fs = np.nonzero(failed)
        mat = (td[ss, :, fs] + rank_dn[ss] + 2.0 * nu[lo + ss, fs][:, None] * fnz_img[ss]).reshape(-1, N, N)
        x, bad = solve_systems(mat, rb[ss])
        src[ss, fs] = x.transpose(0, 2, 1)
        pot[ss, fs] = np.einsum("eij,ejm->emi", (tp[ss, :, fs] + rank_phi[ss]).reshape(-1, nbs, N), x)
        factors = [far_field(lay, k, nu) for k in range(len(prob.weights))]
        for side in (0, 1):
            ff = sum(w * factors[k][side][lo + ss, fs] for k, w in enumerate(prob.weights))
            farv[ss, fs, :, side] = np.einsum("ej,ejm->em", ff, x)
        out = np.zeros(failed.shape, bool)
        out[ss, fs] = bad
        return out
