"""The backend interface of the section solver, its registry, and the one dense solve shared by the backends.

A backend turns a :class:`~.layout.Layout` and wave numbers into solved
systems. It supplies:

- the layout builders ``rankine`` and ``entries`` (:class:`~.layout.LayoutBuilders`);
- ``influences(lay, nu, weights)``: the dense influence matrices of the
  weighted source sets, (S, F, nb, N) for the potential on the body panels and
  (S, F, N, N) for the normal velocity (lid rows d/dz);
- ``solve(lay, nu, problems, rhs)``: the source strengths of every
  :class:`Problem` at every (section, frequency), returned as body potentials,
  far-field amplitudes and a flag (:class:`Solution`);
- ``work_per_frequency(lay, problems)``: the work-array size per frequency,
  to cut the frequencies into chunks (``one_way_work_per_frequency(lay, n_modes)``:
  the same for the one-way scheme's two passes);
- ``factor_own(lay, nu, rhs, keep)`` and ``twin_wave(lay, nu, state, sigma_b,
  target, wave, eps)``: the one-way scheme S3 (:mod:`.one_way`): S0 with the own set's
  systems factorised and kept, then the twin's strengths sigma_B on the twin
  block moved to the right-hand side and solved with the same factors (and S2
  at the columns ``keep`` names, from the same two blocks).

A *problem* is the set of systems of one weighting of the source sets: the own
hull alone (weights (1,)), or the own hull plus its mirror set times eps (+1
symmetric, -1 antisymmetric: the twin's heave, and its sway and roll about the
twin's centre; or the mirror of a symmetric section in y = 0), solved for the
right-hand sides of some of the modes.

Backends: ``"numpy"`` (:mod:`.backend_numpy`; K(q) tabulated or exact) and
``"numba"`` (:mod:`.backend_numba`, compiled, extra ``hullblend[fast]``;
imported only when selected). ``"auto"`` is numba when it is importable.
"""

from __future__ import annotations

import importlib
import importlib.util
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ..conventions import TOL
from ..errors import HullInputError
from .layout import Entries, Layout

__all__ = ["BACKENDS", "Backend", "Problem", "Solution", "get_backend", "solve_systems"]

#: Registered backends: name -> (module, class), imported on first use.
BACKENDS: dict[str, tuple[str, str]] = {
    "numpy": (".backend_numpy", "NumpyBackend"),
    "numba": (".backend_numba", "NumbaBackend"),
}


@dataclass(frozen=True)
class Problem:
    """The systems of one weighting of the source sets, for some modes.

    Attributes
    ----------
    weights : tuple of float
        Factor of each source set of the layout: (1.0,) the own hull alone, (1.0, eps) with
        the mirror set (eps +1 symmetric, -1 antisymmetric).
    modes : ndarray of int
        Indices of the modes (columns of the right-hand side) solved in this problem.
    """

    weights: tuple[float, ...]
    modes: np.ndarray

    @property
    def eps(self) -> float:
        """Weight of the mirror set (0.0 without one)."""
        return float(self.weights[1]) if len(self.weights) > 1 else 0.0


@dataclass(frozen=True)
class Solution:
    """Solved systems of one frequency chunk.

    Attributes
    ----------
    sources : ndarray, complex, shape (S, F, n_modes, N)
        Source strengths sigma of the own hull's panels (body, then lid), m/s per m/s (for the
        mirror set: eps times the mirrored strengths).
    potential : ndarray, complex, shape (S, F, n_modes, nb)
        Potential on the body panels per unit velocity, m^2/s per m/s.
    far_field : ndarray, complex, shape (S, F, n_modes, 2)
        Far-field amplitudes (A-, A+) of the configuration's potential.
    flagged : ndarray of bool, shape (S, F)
        Ill-conditioned or singular systems (values kept finite).
    """

    sources: np.ndarray
    potential: np.ndarray
    far_field: np.ndarray
    flagged: np.ndarray


class Backend(Protocol):
    """What :func:`~.coefficients.section_coefficients` needs of a backend (see the module docstring)."""

    name: str
    #: the backend can take a symmetric twin section's own-hull wave part from the port half
    twin_from_half: bool

    def rankine(self, fy: np.ndarray, fz: np.ndarray, fny: np.ndarray, fnz: np.ndarray, ay: np.ndarray,
                az: np.ndarray, by: np.ndarray, bz: np.ndarray, n_self: int) -> tuple[np.ndarray, ...]: ...

    def entries(self, cls: np.ndarray, wave_nu: np.ndarray, fy: np.ndarray, fz: np.ndarray, fny: np.ndarray,
                fnz: np.ndarray, seg: dict, mult: float, off: float, rules: tuple, single: bool) -> Entries: ...

    def influences(self, lay: Layout, nu: np.ndarray, weights: Sequence[float]) -> tuple[np.ndarray, np.ndarray]: ...

    def solve(self, lay: Layout, nu: np.ndarray, problems: Sequence[Problem], rhs: np.ndarray) -> Solution: ...

    def work_per_frequency(self, lay: Layout, problems: Sequence[Problem]) -> int: ...

    def one_way_work_per_frequency(self, lay: Layout, n_modes: int) -> int: ...

    def factor_own(self, lay: Layout, nu: np.ndarray, rhs: np.ndarray, keep: np.ndarray) -> tuple[Solution, dict]: ...

    def twin_wave(self, lay: Layout, nu: np.ndarray, state: dict, sigma_b: np.ndarray, target: np.ndarray,
                  wave: np.ndarray, eps: np.ndarray) -> tuple[Solution, Solution | None]: ...


def get_backend(name: str = "auto", green: str = "table") -> Backend:
    """The backend called ``name`` ("auto", "numpy" or "numba"), evaluating K(q) by ``green``.

    Parameters
    ----------
    name : {"auto", "numpy", "numba"}
        "auto": numba when it is importable, else numpy (always numpy for ``green="exact"``).
    green : {"table", "exact"}
        The log-polar table of K(q) (both backends) or scipy's exp1 (numpy only).

    Raises
    ------
    ImportError
        ``name="numba"`` without numba installed (names the extra ``hullblend[fast]``).
    HullInputError
        An unknown name, or "exact" asked of the numba backend.
    """
    if green not in ("table", "exact"):
        raise HullInputError(f"green {green!r}: must be 'table' or 'exact'", parameter="green")
    if name == "auto":
        name = "numba" if green == "table" and importlib.util.find_spec("numba") is not None else "numpy"
    if name not in BACKENDS:
        raise HullInputError(f"backend {name!r}: must be 'auto' or one of {', '.join(BACKENDS)}", parameter="backend")
    if name == "numba" and green != "table":
        raise HullInputError("green 'exact': only the numpy backend evaluates K(q) exactly", parameter="green")
    module, cls = BACKENDS[name]
    try:
        mod = importlib.import_module(module, __package__)
    except ImportError as exc:
        if name == "numba":
            raise ImportError("backend 'numba' needs numba: pip install 'hullblend[fast]'") from exc
        raise
    return getattr(mod, cls)(green) if name == "numpy" else getattr(mod, cls)()


def solve_systems(mat: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Batched dense solve (LAPACK zgesv) with least squares for singular systems and a conditioning flag.

    Parameters
    ----------
    mat : ndarray, complex, shape (..., N, N)
    rhs : ndarray, complex, shape (..., N, K)

    Returns
    -------
    x : ndarray, complex, shape (..., N, K)
        The solutions (non-finite values replaced by 0).
    bad : ndarray of bool, shape (...)
        Singular systems (solved by least squares), and systems whose lower bound
        ||A||_1 ||x||_1 / ||b||_1 on the condition number exceeds ``TOL.hydrodynamics.condition``.
    """
    batch = mat.shape[:-2]
    bad = np.zeros(batch, bool)
    try:
        x = np.linalg.solve(mat, rhs)
    except np.linalg.LinAlgError:
        x = np.empty(np.broadcast_shapes(batch, rhs.shape[:-2]) + rhs.shape[-2:], complex)
        for idx in np.ndindex(*batch):
            try:
                x[idx] = np.linalg.solve(mat[idx], rhs[idx])
            except np.linalg.LinAlgError:
                x[idx] = np.linalg.lstsq(mat[idx], rhs[idx], rcond=None)[0]
                bad[idx] = True
    an = np.abs(mat).sum(axis=-2).max(axis=-1)  # 1-norms
    xn = np.abs(x).sum(axis=-2).max(axis=-1)
    bn = np.abs(rhs).sum(axis=-2).max(axis=-1)
    est = an * xn / np.where(bn > 0, bn, 1.0)
    bad |= ~np.isfinite(est) | (est > TOL.hydrodynamics.condition)
    return np.where(np.isfinite(x), x, 0.0), bad
