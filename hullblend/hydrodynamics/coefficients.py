"""The public API of the section solver for node arrays: :func:`section_coefficients`, :func:`one_way_coefficients`.

:func:`section_coefficients` runs the named steps of the method (package
docstring): check the contours and options, put the lid where it is needed,
choose the symmetry (half section, twin from the port half), build the layout,
solve the problems of every frequency chunk on the chosen backend, and turn
potentials into forces with the energy check. It returns a frozen
:class:`SectionCoefficients`. The one-way scheme S3 (van 't Veer & Siregar 1995)
goes its own way (:mod:`.one_way`): every section's own system factorised once,
S0 solved with it, then S3 with the twin's S0 strengths on its right-hand side;
:func:`one_way_coefficients` returns both. :class:`SectionHydrodynamics` is the
result of :func:`~.strips.section_hydrodynamics` (strip sections).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from ..conventions import GRAVITY, RHO_SEA_WATER, TOL
from ..errors import HullInputError, check_number
from ..geometry import check_separation, read_only
from ..sections import is_symmetric, node_arrays
from .backends import Backend, Problem, get_backend
from .layout import NEAR, Layout, build_layout, mode_normals, segments
from .one_way import origin_pairs
from .resonances import irregular_frequency_bound

__all__ = ["MODES", "INTERACTIONS", "SectionCoefficients", "SectionHydrodynamics", "check_omega",
           "one_way_coefficients", "section_coefficients"]

#: Known modes and their twin symmetry (+1 symmetric, -1 antisymmetric about the twin's centre plane).
MODES: dict[str, int] = {"sway": -1, "heave": +1, "roll": -1}
#: Twin interaction schemes (van 't Veer & Siregar 1995): S0 "none", S2 "2d", S3 "one-way", and "auto",
#: the S2/S3/S0 blend of :mod:`hullblend.interaction` (:func:`section_hydrodynamics` only).
INTERACTIONS = ("none", "2d", "one-way", "auto")
_ARRAYS = ("omega", "added_mass", "damping", "potential", "far_field", "flagged", "midpoints", "normals", "lengths")


class _Frozen:
    """Read-only arrays and dict-like access (``res["added_mass"]``, ``keys()``) for the frozen result dataclasses."""

    def __post_init__(self) -> None:
        for name in _ARRAYS:
            v = getattr(self, name)
            if v is not None:
                object.__setattr__(self, name, read_only(np.asarray(v)))
        object.__setattr__(self, "modes", tuple(self.modes))

    def __getitem__(self, key: str) -> Any:
        if key not in self.keys():
            raise KeyError(key)
        return getattr(self, key)

    def keys(self) -> tuple[str, ...]:
        """The field names."""
        return tuple(f.name for f in fields(self))  # type: ignore[arg-type]

    def coefficient(self, mode_i: str, mode_j: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(added mass, damping), each shape (n_sec, n_freq), of one mode pair, e.g. ``coefficient("heave")``."""
        mode_j = mode_i if mode_j is None else mode_j
        i, j = self.modes.index(mode_i), self.modes.index(mode_j)
        return self.added_mass[:, :, i, j], self.damping[:, :, i, j]


@dataclass(frozen=True, eq=False)
class SectionCoefficients(_Frozen):
    """Added mass, damping and radiation potentials of sections given as node arrays (immutable).

    Attributes
    ----------
    omega : ndarray, shape (n_sec, n_freq)
        Frequencies used, rad/s.
    modes : tuple of str
        Mode names, e.g. ("heave",) or ("sway", "heave", "roll").
    added_mass : ndarray, shape (n_sec, n_freq, n_modes, n_modes)
        Sectional added mass per unit length per (demi)hull: kg/m (sway, heave),
        kg m/m (sway-roll, heave-roll), kg m^2/m (roll). Roll is about the point
        y = 0, z = 0 of the configuration (the twin's centre plane at the
        waterline; a monohull's own y = 0).
    damping : ndarray, shape (n_sec, n_freq, n_modes, n_modes)
        Sectional damping per unit length, kg/(m s) (and x m, m^2 as above).
    potential : ndarray, complex, shape (n_sec, n_freq, n_modes, n_panels)
        Radiation potential per unit velocity amplitude (m^2/s per m/s) on each
        body-panel midpoint of one (demi)hull, twin influence included.
    far_field : ndarray, complex, shape (n_sec, n_freq, n_modes, 2)
        Far-field amplitudes (A-, A+) of the whole configuration's potential
        (both demihulls for a twin) per unit velocity: phi ~ A+- e^{nu z - i nu |y|}
        as y -> +-inf (y of the configuration), m^2/s per m/s.
    flagged : ndarray of bool, shape (n_sec, n_freq)
        Ill-conditioned or singular solve, or damping that misses the radiated energy
        flux by more than ``TOL.hydrodynamics.energy_check`` (5 %) of the section's
        largest value (a part thinner than its panels; the scale has a floor of
        ``energy_floor``, 1 %, of the largest section's); values kept finite.
    midpoints : ndarray, shape (n_sec, n_panels, 2)
        Panel midpoints (y, z) in the (demi)hull's own frame, z rel. to the waterline, m.
    normals : ndarray, shape (n_sec, n_panels, 2)
        Outward unit normals (n_y, n_z), into the fluid.
    lengths : ndarray, shape (n_sec, n_panels)
        Panel lengths, m.
    """

    omega: np.ndarray
    modes: tuple[str, ...]
    added_mass: np.ndarray
    damping: np.ndarray
    potential: np.ndarray
    far_field: np.ndarray
    flagged: np.ndarray
    midpoints: np.ndarray
    normals: np.ndarray
    lengths: np.ndarray


@dataclass(frozen=True, eq=False)
class SectionHydrodynamics(SectionCoefficients):
    """Coefficients of strip sections (immutable): :class:`SectionCoefficients` and the twin set-up.

    Attributes
    ----------
    separation : float or None
        Centre spacing used, m (None: monohull).
    interaction : str
        One of :data:`INTERACTIONS`.
    scheme_weights : ndarray, shape (3, n_sec, n_freq), or None
        ``"auto"``: the weights of S2, S3 and S0 (:data:`hullblend.interaction.SCHEMES` order)
        each section and frequency took (:func:`hullblend.interaction.scheme_weights`).
    one_way_added_mass, one_way_damping : ndarray, shape (n_sec, n_freq, n_modes, n_modes), or None
        ``"one-way"`` and ``"auto"``: the part of ``added_mass`` and ``damping`` that the twin's wave
        brings, ``w_S3 (Q_S3 - Q_S0)``: it is driven by the motion of the twin's section where the wave
        starts (at ``origin_x``), not by this section's (van 't Veer & Siregar 1995 eq. 2; the strip
        integrals take its lever there, :func:`hullblend.seakeeping.strip.radiation_matrix`).
    origin_x : ndarray, shape (n_sec, n_freq), or None
        x of the twin's section whose wave reaches each section (NaN where none does), m.
    s0_added_mass, s0_damping : ndarray, shape (n_sec, n_freq, n_modes, n_modes), or None
        ``"one-way"`` and ``"auto"``: the sections' S0 coefficients (each demihull alone), NaN at the
        frequencies where S0 was not solved: the reference against which a step between neighbouring
        sections is told apart from the hull's own (:func:`hullblend.seakeeping.evaluation.schemes_used`).
    """

    separation: float | None = None
    interaction: str = "none"
    scheme_weights: np.ndarray | None = None
    one_way_added_mass: np.ndarray | None = None
    one_way_damping: np.ndarray | None = None
    origin_x: np.ndarray | None = None
    s0_added_mass: np.ndarray | None = None
    s0_damping: np.ndarray | None = None


@dataclass(frozen=True)
class _Contours:
    """Checked contours (S, n_nodes) and what the steps need to know of them."""

    y: np.ndarray
    z: np.ndarray
    closed: bool  # submerged (closed) contours; else open, ending on z = 0
    scale: float  # largest |coordinate|, m


def _check_contours(y_nodes: np.ndarray, z_nodes: np.ndarray) -> _Contours:
    """Node arrays checked: below the waterline, all open or all closed, no zero-length segment, counter-clockwise."""
    y, z = node_arrays(y_nodes, z_nodes)
    tol = TOL.hydrodynamics
    scale = max(float(np.abs(y).max()), float(np.abs(z).max()), 1e-300)
    if np.any(z > tol.waterline * scale):
        bad = np.argwhere(z > tol.waterline * scale)[0]
        raise HullInputError(f"z_nodes: node above the waterline in section {bad[0]}, node {bad[1]} "
                             f"(z = {z[tuple(bad)]:.4g} m)", parameter="z_nodes")
    z = np.minimum(z, 0.0)
    atol = tol.coincident * scale
    closed = np.isclose(y[:, 0], y[:, -1], atol=atol) & np.isclose(z[:, 0], z[:, -1], atol=atol)
    closed &= z.max(axis=1) < -tol.waterline * scale
    if np.any(closed) and not np.all(closed):
        raise HullInputError("y_nodes: a mix of open and closed (submerged) contours in one call", parameter="y_nodes")
    seg_len = np.hypot(np.diff(y, axis=1), np.diff(z, axis=1))
    if np.any(seg_len <= atol):
        bad = np.argwhere(seg_len <= atol)[0]
        raise HullInputError(f"y_nodes: zero-length segment in section {bad[0]} at node {bad[1]}", parameter="y_nodes")
    if not closed[0] and np.any(np.abs(z[:, [0, -1]]) > tol.waterline * scale):
        raise HullInputError("z_nodes: an open contour must start and end on the waterline z = 0", parameter="z_nodes")
    # orientation: counter-clockwise (starboard -> keel -> port), closed along the waterline
    signed = 0.5 * np.sum(y * np.roll(z, -1, axis=1) - np.roll(y, -1, axis=1) * z, axis=1)
    if np.any(signed <= 0):
        k = int(np.argmax(signed <= 0))
        raise HullInputError(f"y_nodes: contour {k} is not ordered starboard -> keel -> port (counter-clockwise)",
                             parameter="y_nodes")
    return _Contours(y, z, bool(closed[0]), scale)


def check_omega(omega: np.ndarray, n_sec: int) -> np.ndarray:
    """Frequencies as (n_sec, n_freq), finite and > 0 rad/s."""
    om = np.asarray(omega, float)
    if om.ndim == 1:
        om = np.broadcast_to(om[None, :], (n_sec, om.size))
    if om.ndim != 2 or om.shape[0] != n_sec:
        raise HullInputError(f"omega: must have shape (n_freq,) or ({n_sec}, n_freq), got {np.shape(omega)}",
                             parameter="omega")
    if not np.all(np.isfinite(om)) or np.any(om <= 0):
        raise HullInputError("omega: frequencies must be finite and > 0 rad/s", parameter="omega")
    return om


def _check_options(modes: Sequence[str], interaction: str, lid: bool | str, n_gauss: int, far_gauss: int,
                   near: float) -> tuple[str, ...]:
    """The modes as a tuple; the other options checked (HullInputError naming the parameter)."""
    modes = tuple(modes)
    for m in modes:
        if m not in MODES:
            raise HullInputError(f"modes: unknown mode {m!r} (known: {', '.join(MODES)})", parameter="modes")
    if interaction not in INTERACTIONS:
        raise HullInputError(f"interaction {interaction!r}: must be one of {', '.join(INTERACTIONS)}",
                             parameter="interaction")
    if lid not in (True, False, "always"):
        raise HullInputError(f"lid {lid!r}: must be True, False or 'always'", parameter="lid")
    check_number(n_gauss, "n_gauss", minimum=1)
    check_number(far_gauss, "far_gauss", minimum=1)
    check_number(near, "near", minimum=0)
    return modes


def _check_source_index(source_index: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """The S3 origin indices as (n_sec, n_freq) floats in [0, n_sec - 1] or NaN."""
    si = np.asarray(source_index, float)
    if si.shape != shape or np.any(np.isinf(si)) or np.any((si < 0) | (si > shape[0] - 1)):
        raise HullInputError(f"source_index: must have shape {shape} with values in [0, {shape[0] - 1}] or NaN",
                             parameter="source_index")
    return si


def _lid_need(c: _Contours, nu: np.ndarray, lid: bool | str) -> np.ndarray:
    """Per section: does it get the waterline lid (``lid=True``: where nu_max reaches lid_margin of its bound)?"""
    if c.closed or lid is False:
        return np.zeros(c.y.shape[0], bool)
    if lid == "always":
        return np.ones(c.y.shape[0], bool)
    return nu.max(axis=1) >= TOL.hydrodynamics.lid_margin * irregular_frequency_bound(c.y, c.z)


def _merge(parts: list[tuple[np.ndarray, SectionCoefficients]], n_sec: int) -> SectionCoefficients:
    """One result from results on complementary subsets of the sections."""
    first = parts[0][1]
    out = {}
    for name in _ARRAYS:
        val = getattr(first, name)
        arr = np.zeros((n_sec,) + val.shape[1:], val.dtype)
        for sel, res in parts:
            arr[sel] = getattr(res, name)
        out[name] = arr
    return SectionCoefficients(modes=first.modes, **out)


@dataclass(frozen=True)
class _Plan:
    """How the sections are solved: the layout to build and the problems on it."""

    half: bool  # a symmetric single section solved on its port half, mirror folded in
    twin_half: bool  # a twin of symmetric sections: own-hull wave part from the port half
    problems: tuple[Problem, ...]
    n_lid: int
    y_shift: float  # S / 2 for a twin (roll about the configuration's centre), else 0


def _plan(c: _Contours, modes: tuple[str, ...], separation: float, use_twin: bool, use_lid: bool,
          n_lid: int | None, symmetry: bool, backend: Backend) -> _Plan:
    """Choose the symmetry of the solve and the problems (own hull alone, or +-mirror per mode group)."""
    nb = c.y.shape[1] - 1
    nl = (2 * max(1, nb // 8) if n_lid is None else int(n_lid)) if use_lid else 0  # even: mirror-symmetric lid
    symmetric = not c.closed and nb % 2 == 0 and nl % 2 == 0 and is_symmetric(c.y, c.z, TOL.hydrodynamics.coincident)
    half = symmetry and symmetric and not use_twin and ("roll" not in modes or separation == 0.0)
    twin_half = symmetry and symmetric and use_twin and backend.twin_from_half
    sym = np.array([MODES[m] for m in modes])
    if use_twin or half:
        problems = tuple(Problem((1.0, float(e)), np.flatnonzero(sym == e)) for e in (+1, -1) if np.any(sym == e))
    else:
        problems = (Problem((1.0,), np.arange(len(modes))),)
    return _Plan(half, twin_half, problems, nl, separation / 2)


def _layout(c: _Contours, plan: _Plan, separation: float | None, nu: np.ndarray, backend: Backend, n_gauss: int,
            far_gauss: int, near: float) -> Layout:
    """The layout of the plan: full contour (with the twin's mirror set) or port half (with its mirror in y = 0)."""
    nh = (c.y.shape[1] - 1) // 2
    kw = dict(n_gauss=int(n_gauss), far_gauss=int(far_gauss), near=float(near), nu_min=float(nu.min()),
              nu_max=float(nu.max()))
    lay_half = None
    if plan.half or plan.twin_half:
        lay_half = build_layout(c.y[:, nh:], c.z[:, nh:], backend, n_lid=plan.n_lid // 2, twin_shift=0.0, **kw)
    if plan.half:
        return lay_half
    return build_layout(c.y, c.z, backend, n_lid=plan.n_lid, twin_shift=separation, own_half=lay_half, **kw)


def _solve(lay: Layout, plan: _Plan, nu: np.ndarray, modes: tuple[str, ...], backend: Backend,
           max_chunk: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Potentials (S, F, n_modes, nb), far-field amplitudes and flags of all frequencies, by chunks."""
    S, F = nu.shape
    body = slice(0, lay.nb)
    rhs = mode_normals(lay.field_y[:, body], lay.field_z[:, body], lay.field_ny[:, body], lay.field_nz[:, body],
                       modes, plan.y_shift).astype(complex)
    chunk = max(1, int(max_chunk // max(backend.work_per_frequency(lay, plan.problems), 1)))
    potential = np.zeros((S, F, len(modes), lay.nb), complex)
    far = np.zeros((S, F, len(modes), 2), complex)
    flagged = np.zeros((S, F), bool)
    for f0 in range(0, F, chunk):
        fs = slice(f0, min(F, f0 + chunk))
        sol = backend.solve(lay, np.ascontiguousarray(nu[:, fs]), plan.problems, rhs)
        potential[:, fs], far[:, fs], flagged[:, fs] = sol.potential, sol.far_field, sol.flagged
    if plan.half:  # the starboard panel nh-1-m mirrors the port panel nh+m
        sym = np.array([MODES[m] for m in modes])
        potential = np.concatenate([sym[None, None, :, None] * potential[..., ::-1], potential], axis=-1)
    return potential, far, flagged


def _forces(potential: np.ndarray, c: _Contours, plan: _Plan, modes: tuple[str, ...], om: np.ndarray, rho: float,
            coupled: bool) -> tuple[np.ndarray, np.ndarray, dict]:
    """Added mass and damping from F_jk = int phi_k n_j ds (a = -rho Re F, b = rho omega Im F), and the panels."""
    full = segments(c.y, c.z)
    normals = mode_normals(full["my"], full["mz"], full["ny"], full["nz"], modes, plan.y_shift)
    force = np.einsum("sfki,sij,si->sfjk", potential, normals, full["length"])
    if not coupled:  # no coupling between symmetric and antisymmetric (twin or half-section) modes
        sym = np.array([MODES[m] for m in modes])
        force = force * (sym[:, None] == sym[None, :])
    panels = {"midpoints": np.stack([full["my"], full["mz"]], axis=-1),
              "normals": np.stack([full["ny"], full["nz"]], axis=-1), "lengths": np.array(full["length"])}
    return -rho * force.real, rho * om[:, :, None, None] * force.imag, panels


def _energy_mismatch(damping: np.ndarray, far: np.ndarray, om: np.ndarray, rho: float, twin: bool) -> np.ndarray:
    """(S, F): pressure damping misses the radiated flux by more than ``energy_check`` of the section's scale.

    Newman (1977) sec. 6.17: b_kk = rho omega (|A+|^2 + |A-|^2) / 2 for one body (/ 4 per
    demihull of a twin). A mismatch marks a section the panels cannot resolve (a fin or
    notch thinner than its panels, a folded contour).
    """
    tol = TOL.hydrodynamics
    with np.errstate(invalid="ignore", over="ignore"):
        flux = rho * om[:, :, None] * np.sum(np.abs(far) ** 2, axis=-1) / (4.0 if twin else 2.0)
        diag = np.einsum("sfkk->sfk", damping)
        scale = np.maximum(np.abs(diag).max(axis=1, keepdims=True), flux.max(axis=1, keepdims=True))
        scale = np.maximum(scale, tol.energy_floor * scale.max(axis=0, keepdims=True))
        mismatch = np.abs(flux - diag) > tol.energy_check * np.where(scale > 0, scale, np.inf)
    return mismatch.any(axis=2)


def _coefficients(potential: np.ndarray, far: np.ndarray, flagged: np.ndarray, c: _Contours, plan: _Plan,
                  modes: tuple[str, ...], om: np.ndarray, rho: float, coupled: bool,
                  energy_twin: bool | None) -> SectionCoefficients:
    """Forces, the energy check (twin or single; None: none, S3) and the non-finite guard of solved potentials.

    Sections whose coefficients are not finite are flagged and zeroed (``potential``, ``far`` in place).
    """
    added_mass, damping, panels = _forces(potential, c, plan, modes, om, rho, coupled=coupled)
    flagged = flagged | (False if energy_twin is None else _energy_mismatch(damping, far, om, rho, energy_twin))
    bad = ~(np.isfinite(added_mass).all(axis=(2, 3)) & np.isfinite(damping).all(axis=(2, 3)))
    flagged = flagged | bad
    for arr in (added_mass, damping, potential, far):
        arr[bad] = 0.0
    return SectionCoefficients(omega=np.array(om), modes=modes, added_mass=added_mass, damping=damping,
                               potential=potential, far_field=far, flagged=flagged, **panels)


def _one_way_group(c: _Contours, g: np.ndarray, nu: np.ndarray, use_lid: bool, modes: tuple[str, ...], sep: float,
                   be: Backend, n_lid: int | None, quad: dict) -> dict:
    """The layout of the sections ``g`` with the twin's mirror set (own set from the port half where it can),
    their mode normals and segments (:func:`_one_way`)."""
    cg = _Contours(c.y[g], c.z[g], c.closed, c.scale)
    plan = _plan(cg, modes, sep, True, use_lid, n_lid, True, be)
    lay = _layout(cg, plan, sep, nu[g], be, quad["n_gauss"], quad["far_gauss"], quad["near"])
    rhs = mode_normals(lay.field_y[:, :lay.nb], lay.field_z[:, :lay.nb], lay.field_ny[:, :lay.nb],
                       lay.field_nz[:, :lay.nb], modes, sep / 2).astype(complex)
    return {"g": g, "cg": cg, "lay": lay, "rhs": rhs, "nl": plan.n_lid}


def _twin_strengths(solved: list[dict], sol0: list, index: np.ndarray, weight: np.ndarray, eps: np.ndarray,
                    S: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """The twin's strengths on each group's mirror panels and the wave they must send (:mod:`.one_way`).

    sigma_B = eps sum_e w_e sigma_S0(i_e) over the origin pairs (i_e, w_e): panel n of the origin
    goes to panel n of the receiving section's mirror set (the same body panels; a lid panel only
    where both have a lid: every lid has the same panel count). The wave the origin's own twin
    sends towards A is eps sum_e w_e A-(i_e) e^{-i nu S}, A- the S0 far-field amplitude towards
    -y (the mirror y' = -y - S turns the factor towards -y into the mirror's towards +y times
    e^{-i nu S}; Newman 1977 sec. 6.17); the backend scales sigma_B by one complex factor c so that
    its wave towards A is that (``twin_wave``): the arriving wave keeps the origin's amplitude and
    phase however the sections differ (c = 1 at zero speed, i = j). Returns per group
    (sigma_B (S_g, F, K, N_g), the wave without the common factor e^{-i nu S} (S_g, F, K)).
    """
    F, K = index.shape[1], eps.size
    n_max = max(d["lay"].length.shape[1] for d in solved)
    sig0 = np.zeros((S, F, K, n_max), complex)
    wave0 = np.zeros((S, F, K), complex)  # each section's S0 amplitude towards -y
    for d, sol in zip(solved, sol0):
        sig0[d["g"], :, :, : sol.sources.shape[-1]] = sol.sources
        wave0[d["g"]] = sol.far_field[..., 0]
    out = []
    f_idx = np.arange(F)[None, :]
    for d in solved:
        gidx = np.flatnonzero(d["g"])
        n = d["lay"].length.shape[1]
        sb = np.zeros((gidx.size, F, K, n), complex)
        want = np.zeros((gidx.size, F, K), complex)
        for e in (0, 1):
            w = weight[gidx, :, e]
            origin = np.where(w > 0, index[gidx, :, e], 0)
            sb += w[:, :, None, None] * sig0[origin, f_idx, :, :n]
            want += w[:, :, None] * wave0[origin, f_idx]
        out.append((sb * eps[None, None, :, None], want * eps))
    return out


def _one_way(c: _Contours, om: np.ndarray, nu: np.ndarray, need: np.ndarray, modes: tuple[str, ...], sep: float,
             source_index: np.ndarray, be: Backend, n_lid: int | None, quad: dict,
             rho: float, two_way: np.ndarray | None = None,
             max_chunk: int = 4_000_000) -> tuple[SectionCoefficients, ...]:
    """S0 and S3 (van 't Veer & Siregar 1995 eq. 2) of twin sections: one factorisation per (section, frequency).

    :mod:`.one_way`: every section's own-hull system G_AA is factorised and solved for S0; the
    twin's strengths sigma_B are the origin sections' S0 strengths (floor(i), ceil(i) of
    ``source_index`` (S, F), combined linearly in frac(i); NaN: no wave, sigma_B = 0 and S3 =
    S0), and S3 solves G_AA sigma_A = r - G_AB sigma_B with the same factors, G_AB the twin
    block of the section itself. Far fields are those of the port hull's own sources; the
    energy check is not applied to S3 (one-way coupling does not conserve energy: the twin's
    outgoing wave is not reflected). ``two_way``: frequency columns where S2 is also solved
    (G_AA + eps G_AB, from the same layout and own-hull matrices).
    """
    S, F = nu.shape
    eps = np.array([MODES[m] for m in modes], float)
    cols2 = np.asarray([] if two_way is None else two_way, np.intp)
    keep = np.full(F, -1, np.intp)
    keep[cols2] = np.arange(cols2.size)
    solved = [_one_way_group(c, g, nu, bool(lid_), modes, sep, be, n_lid, quad)
              for g, lid_ in ((need, True), (~need, False)) if np.any(g)]
    index, weight = origin_pairs(source_index)
    K = len(modes)
    res = {name: [{"potential": np.zeros((int(d["g"].sum()), nf, K, d["lay"].nb), complex),
                   "far": np.zeros((int(d["g"].sum()), nf, K, 2), complex),
                   "flagged": np.zeros((int(d["g"].sum()), nf), bool)} for d in solved]
           for name, nf in (("s0", F), ("s3", F), ("s2", cols2.size))}
    order = np.argsort(nu[0], kind="stable")  # the kernel's ascending order (the same grid for every section)
    per_freq = sum(be.one_way_work_per_frequency(d["lay"], K) for d in solved)
    chunk = max(1, int(max_chunk // max(per_freq, 1)))
    for f0 in range(0, F, chunk):
        fs = order[f0:f0 + chunk]
        kc = keep[fs]
        local = np.full(fs.size, -1, np.intp)
        local[kc >= 0] = np.arange(int(np.sum(kc >= 0)))
        states = [be.factor_own(d["lay"], np.ascontiguousarray(nu[d["g"]][:, fs]), d["rhs"], local) for d in solved]
        sig_b = _twin_strengths(solved, [st[0] for st in states], index[:, fs], weight[:, fs], eps, S)
        wave = np.any(weight[:, fs] > 0, axis=-1)
        for d, (sol0, st), (sb, want), r0, r3, r2 in zip(solved, states, sig_b, res["s0"], res["s3"], res["s2"]):
            sol3, sol2 = be.twin_wave(d["lay"], np.ascontiguousarray(nu[d["g"]][:, fs]), st, sb, want, wave[d["g"]],
                                      eps)
            for sol, r, cols in ((sol0, r0, fs), (sol3, r3, fs), (sol2, r2, kc[kc >= 0])):
                if sol is None:
                    continue
                r["potential"][:, cols] = sol.potential
                r["far"][:, cols] = sol.far_field
                r["flagged"][:, cols] = sol.flagged
    out = []
    for name in ("s0", "s3", "s2"):
        if name == "s2" and not cols2.size:
            continue
        parts = []
        cols = cols2 if name == "s2" else np.arange(F)
        for d, r in zip(solved, res[name]):
            plan = _Plan(False, False, (), d["nl"], sep / 2)
            parts.append((d["g"], _coefficients(r["potential"], r["far"], r["flagged"], d["cg"], plan, modes,
                                                om[d["g"]][:, cols], rho, coupled=name != "s2",
                                                energy_twin=None if name == "s3" else name == "s2")))
        out.append(_merge(parts, S))
    return tuple(out)


def _setup(y_nodes, z_nodes, omega, modes, separation, interaction, lid, n_gauss, far_gauss, near, backend, green,
           g) -> tuple[_Contours, np.ndarray, tuple[str, ...], Backend, float, np.ndarray, np.ndarray]:
    """The checks of :func:`section_coefficients`: contours, frequencies, options, backend, spacing, nu, lid need."""
    c = _check_contours(y_nodes, z_nodes)
    om = check_omega(omega, c.y.shape[0])
    modes = _check_options(modes, interaction, lid, n_gauss, far_gauss, near)
    if interaction == "auto":
        raise HullInputError("interaction 'auto': needs the sections' positions (use section_hydrodynamics)",
                             parameter="interaction")
    be = get_backend(backend, green)
    sep = 0.0 if separation is None else check_separation(
        separation, float(-c.y.min()), where=f"at section {int(np.argmin(c.y.min(axis=1)))}")
    nu = om**2 / g
    return c, om, modes, be, sep, nu, _lid_need(c, nu, lid)


def one_way_coefficients(
    y_nodes: np.ndarray, z_nodes: np.ndarray, omega: np.ndarray, *, separation: float,
    source_index: np.ndarray | None = None, modes: Sequence[str] = ("heave",), lid: bool | str = True,
    n_lid: int | None = None, n_gauss: int = 4, far_gauss: int = 1, near: float = NEAR, backend: str = "auto",
    green: str = "table", rho: float = RHO_SEA_WATER, g: float = GRAVITY, two_way: np.ndarray | None = None,
) -> tuple[SectionCoefficients, ...]:
    """S0 and S3 coefficients of twin sections in one pass (the S0 solve is the first step of S3).

    The parameters are those of :func:`section_coefficients` (``separation`` required,
    ``source_index`` as there). S0 here is solved on the full contour (the same result as
    ``interaction="none"`` to round-off); S3 is van 't Veer & Siregar's (1995) eq. 2
    (:mod:`.one_way`). ``two_way``: indices of frequency columns at which S2 is also
    returned, from the same layout with the twin's mirror set (``auto``'s few S2 columns;
    the same as ``interaction="2d"`` to 1e-6).

    Returns
    -------
    (SectionCoefficients, SectionCoefficients[, SectionCoefficients])
        S0 and S3 (all frequencies), and S2 at the columns ``two_way`` when given and not empty.
    """
    c, om, modes, be, sep, nu, need = _setup(y_nodes, z_nodes, omega, modes, separation, "one-way", lid, n_gauss,
                                             far_gauss, near, backend, green, g)
    S = c.y.shape[0]
    si = np.broadcast_to(np.arange(S, dtype=float)[:, None], om.shape) if source_index is None \
        else _check_source_index(source_index, om.shape)
    quad = dict(n_gauss=int(n_gauss), far_gauss=int(far_gauss), near=float(near))
    return _one_way(c, om, nu, need, modes, sep, si, be, n_lid, quad, rho, two_way)


def section_coefficients(
    y_nodes: np.ndarray,
    z_nodes: np.ndarray,
    omega: np.ndarray,
    *,
    modes: Sequence[str] = ("heave",),
    separation: float | None = None,
    interaction: str = "2d",
    lid: bool | str = True,
    n_lid: int | None = None,
    n_gauss: int = 4,
    far_gauss: int = 1,
    near: float = NEAR,
    backend: str = "auto",
    green: str = "table",
    rho: float = RHO_SEA_WATER,
    g: float = GRAVITY,
    max_chunk: int = 4_000_000,
    symmetry: bool = True,
    source_index: np.ndarray | None = None,
) -> SectionCoefficients:
    """Frank close-fit coefficients of sections given as plain node arrays.

    Parameters
    ----------
    y_nodes, z_nodes : array_like, shape (n_sec, n_nodes) or (n_nodes,)
        Full contours, starboard waterline -> keel -> port waterline (counter-clockwise
        in the (y, z) plane), z relative to the waterline (<= 0), m; a closed contour
        (first node = last node, all below z = 0) is a submerged section (no lid).
        All sections in one call must be of the same kind (open or closed).
    omega : array_like, shape (n_freq,) or (n_sec, n_freq)
        Frequencies, rad/s, > 0.
    modes : sequence of {"sway", "heave", "roll"}
    separation : float, optional
        Twin centre spacing S, m; the contour is the port demihull at y = +S/2.
    interaction : {"none", "2d", "one-way"}
        Ignore the twin (S0), include it two ways (S2, 2D), or one way (S3, van 't Veer &
        Siregar 1995 eq. 2: the twin's S0 strengths of the origin section on the right-hand side,
        :mod:`.one_way`).
    lid : {True, False, "always"}
        Waterline lid against irregular frequencies: True puts it on the sections whose
        highest frequency reaches ``TOL.hydrodynamics.lid_margin`` (0.6) of a lower bound of
        their first irregular frequency (:func:`irregular_frequency_bound`; below that the
        solution without the lid is the same to within the discretisation error), "always"
        on every open section, False nowhere.
    n_lid : int, optional
        Lid segments (default 2 max(1, n_body // 8), about a quarter of the body segments,
        even so that a symmetric section's lid is symmetric).
    n_gauss : int
        Gauss-Legendre points per segment for the wave part of the panel itself and its
        neighbours (within 1.2 panel lengths).
    far_gauss : int
        Gauss points for far pairs (field point farther than ``near`` panel lengths
        from the panel and from its image in z = 0; 2 points in between);
        ``far_gauss = n_gauss`` gives the plain uniform rule.
    near : float
        Near-pair distance in panel lengths.
    backend : {"auto", "numpy", "numba"}
        Where the systems are built and solved (:func:`~.backends.get_backend`): "numba"
        compiled (extra ``hullblend[fast]``), "auto" numba when installed, else numpy.
    green : {"table", "exact"}
        K(q) = e^q E1(q) + ln q from the log-polar table, or exactly (scipy's exp1, numpy only).
    rho, g : float
        Density (kg/m^3) and gravity (m/s^2).
    max_chunk : int
        Bound on the work-array size (elements) per frequency chunk.
    symmetry : bool
        Solve a symmetric single section (no twin interaction) on its port half with the
        mirror image folded in (half the unknowns; the result is the same); for a twin of
        symmetric sections (numba backend), compute the own-hull wave part on the port half
        and its mirror (the same result to 1e-6, half the kernel work).
    source_index : array_like, shape (n_sec, n_freq), optional
        S3 only: fractional index (into these sections) of the twin section whose wave reaches
        each section at each frequency, NaN where none does (that section gets S0);
        default each section's own index (the twin's wave arrives at the opposite section,
        van 't Veer & Siregar 1995 Figs 5-6).

    Returns
    -------
    SectionCoefficients
    """
    # (long by its docstring only: the body is the ~30 lines of named steps below)
    c, om, modes, be, sep, nu, need = _setup(y_nodes, z_nodes, omega, modes, separation, interaction, lid, n_gauss,
                                             far_gauss, near, backend, green, g)
    S = c.y.shape[0]
    twin = separation is not None
    if interaction == "one-way" and twin:
        return one_way_coefficients(y_nodes, z_nodes, omega, separation=separation, source_index=source_index,
                                    modes=modes, lid=lid, n_lid=n_lid, n_gauss=n_gauss, far_gauss=far_gauss,
                                    near=near, backend=backend, green=green, rho=rho, g=g)[1]
    if np.any(need) and not np.all(need):  # the lid only where it is needed: two calls
        kw = dict(modes=modes, separation=separation, interaction=interaction, n_lid=n_lid, n_gauss=n_gauss,
                  far_gauss=far_gauss, near=near, backend=be.name, green=green, rho=rho, g=g, max_chunk=max_chunk,
                  symmetry=symmetry)
        return _merge([(sel, section_coefficients(c.y[sel], c.z[sel], om[sel], lid=lid_, **kw))
                       for sel, lid_ in ((need, "always"), (~need, False))], S)
    use_twin = twin and interaction == "2d"
    plan = _plan(c, modes, sep, use_twin, bool(np.all(need)), n_lid, symmetry, be)
    lay = _layout(c, plan, sep if use_twin else None, nu, be, n_gauss, far_gauss, near)
    potential, far, flagged = _solve(lay, plan, nu, modes, be, max_chunk)
    return _coefficients(potential, far, flagged, c, plan, modes, om, rho, coupled=len(lay.entries) == 1,
                         energy_twin=use_twin)
