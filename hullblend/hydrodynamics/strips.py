r"""Coefficients of strip sections: :func:`section_hydrodynamics`, with the S0, S2, S3 and ``auto`` twin schemes.

The sections of a (port demi)hull (:class:`~hullblend.sections.StripSections`) are
solved by :func:`~.coefficients.section_coefficients` (open and submerged sections
apart, empty sections zero). For a catamaran the twin interaction is one of
(van 't Veer & Siregar 1995, §2.2):

``"none"`` (S0)
    each demihull alone;
``"2d"`` (S2)
    two-way 2D interaction of opposite sections (Lee, Jones & Bedel 1971);
``"one-way"`` (S3)
    section j feels the wave of the twin's section x_src(j) it comes from at forward speed
    (:func:`hullblend.interaction.wave_arrival`, eq. 1; speed 0: the opposite section), S0
    where no wave reaches it (:mod:`.one_way`);
``"auto"``
    per frequency f and section j the continuous blend of :func:`hullblend.interaction.scheme_weights`
    (S2 where the wave lands within a strip of its own section, S3 where it lands
    downstream, S0 where it misses the hull; van 't Veer & Siregar 1995 §6):

    .. math:: Q_{fj} = w_{S2}\,Q_{S2} + w_{S3}\,Q_{S3} + w_{S0}\,Q_{S0}

    on every sectional quantity Q (added mass, damping, potential, hence the
    Haskind diffraction term of the exciting force, which is linear in the potential).
    A scheme is solved only at the frequencies where some section gives it a non-zero
    weight (S0 and S3 in one pass: S0 is the first step of S3).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from ..conventions import GRAVITY, RHO_SEA_WATER
from ..errors import HullInputError
from ..interaction import SchemeWeights, choose_schemes, inner_half_breadths, wave_arrival
from ..sections import StripSections, bulb_sections
from .coefficients import (
    INTERACTIONS,
    SectionCoefficients,
    SectionHydrodynamics,
    check_omega,
    one_way_coefficients,
    section_coefficients,
)
from .refinement import refine_bulb_sections

__all__ = ["section_hydrodynamics", "blend_schemes", "check_strip_size", "MIN_SECTIONS", "MAX_SECTIONS",
           "MIN_SEGMENTS", "MAX_SEGMENTS", "MAX_FREQUENCIES", "MAX_STRIP_LAYOUT", "MAX_STRIP_WORK"]

# Limits of a strip problem: n_freq frequencies, n_sections strips of n_segments segments per side. Each is
# chosen from the memory and time its largest value costs (the formula beside it), for the callers to check
# before anything is allocated (:func:`check_strip_size`).
#: Strips along the length. Time = n_sections x n_freq Frank close-fit solves: 200 strips (10x the default 20)
#: cost 10x the default time.
MIN_SECTIONS, MAX_SECTIONS = 3, 200
#: Segments per side of a section. A catamaran section has 2 x 2 M unknowns (M per side, two demihulls): its dense
#: complex matrix takes 16 (4 M)^2 B (2.6 MB at M = 100) and its LU (4 M)^3 / 3 complex operations (2e7, ~20 ms).
MIN_SEGMENTS, MAX_SEGMENTS = 2, 100
#: Frequencies: one solve of every section each, ~0.05-0.5 s per frequency at the default grids.
MAX_FREQUENCIES = 1000
#: Most n_sections x n_segments^2: the layout of the strips (segments, lid, quadrature entries of every pair of
#: segments of every section) is held at once, ~1.8 kB per section and squared segment (measured: 3.8 GB peak at
#: 200 x 100^2, S2 catamaran with lid), so the limit keeps it near 1 GB (500 000, e.g. 200 x 50^2 or 50 x 100^2).
MAX_STRIP_LAYOUT = 500_000
#: Most n_freq x n_sections x n_segments^2: the frequencies are solved in chunks of bounded memory, so the
#: product bounds the time: one (2 M)^2 influence matrix per section and frequency, ~10 us per unit measured
#: (S2 catamaran, 2 cores; "auto" the same): ~8 min at the limit, against 3 s at the default 36 x 20 x 20^2.
MAX_STRIP_WORK = 50_000_000


def check_strip_size(n_freq: int, n_sections: int, n_segments: int,
                     names: tuple[str, str, str] = ("n_freq", "n_sections", "n_segments")) -> None:
    """Refuse a strip problem whose layout memory or solve time is beyond the limits, before any allocation.

    Parameters
    ----------
    n_freq, n_sections, n_segments : int
        Frequencies, strips and segments per side.
    names : tuple of str
        How the caller's user names the three sizes (the message starts with them).

    Raises
    ------
    HullInputError
        One line with the product, the formula and the limit (:data:`MAX_STRIP_LAYOUT`,
        :data:`MAX_STRIP_WORK`); ``parameter`` "n_sections".
    """
    nf, ns, nseg = names
    layout = n_sections * n_segments**2
    if layout > MAX_STRIP_LAYOUT:
        raise HullInputError(
            f"{ns} x {nseg}^2 = {n_sections} x {n_segments}^2 = {layout}: more than {MAX_STRIP_LAYOUT}, the limit of "
            f"the section solver's memory (its layout holds ~1.8 kB per section and squared segment, "
            f"{1.8e3 * layout / 1e9:.1f} GB here)", parameter="n_sections")
    work = n_freq * layout
    if work > MAX_STRIP_WORK:
        raise HullInputError(
            f"{nf} x {ns} x {nseg}^2 = {n_freq} x {n_sections} x {n_segments}^2 = {work}: more than "
            f"{MAX_STRIP_WORK}, the limit of the section solver's time (one (2 M)^2 influence matrix per section "
            f"and frequency, M segments per side, ~10 us per unit: {1e-5 * work / 60:.0f} min here)",
            parameter="n_sections")

_PER_FREQUENCY = ("added_mass", "damping", "potential", "far_field", "flagged")
_PER_SECTION = ("midpoints", "normals", "lengths")


def _arrays(ns: int, F: int, nm: int, nb: int) -> dict[str, np.ndarray]:
    """Zero result arrays of ``ns`` sections, ``F`` frequencies, ``nm`` modes, ``nb`` panels."""
    shapes = {"added_mass": (F, nm, nm), "damping": (F, nm, nm), "potential": (F, nm, nb), "far_field": (F, nm, 2),
              "flagged": (F,), "midpoints": (nb, 2), "normals": (nb, 2), "lengths": (nb,)}
    return {k: np.zeros((ns,) + shp, complex if k in ("potential", "far_field") else bool if k == "flagged" else float)
            for k, shp in shapes.items()}


def _fill(out: dict, idx: np.ndarray, cols: np.ndarray, res: SectionCoefficients) -> None:
    """Put a result on sections ``idx`` and frequency columns ``cols`` into the arrays ``out``."""
    for key in _PER_FREQUENCY:
        out[key][np.ix_(idx, cols)] = res[key]
    for key in _PER_SECTION:
        out[key][idx] = res[key]


def _local_index(source_index: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Fractional section indices of the whole hull as indices into its subset ``idx`` (NaN kept).

    Interpolated over the subset's positions in the hull's order, so a wave from an empty
    section (zero sources) is taken from its nearest solved neighbours.
    """
    ok = np.isfinite(source_index)
    local = np.interp(np.where(ok, source_index, 0.0), idx.astype(float), np.arange(idx.size, dtype=float))
    return np.where(ok, local, np.nan)


def blend_schemes(parts: dict[str, dict[str, np.ndarray]], weights: np.ndarray) -> dict[str, np.ndarray]:
    """Q = sum_s w_s Q_s on every per-frequency array (module docstring); flags OR-ed where w_s > 0.

    Parameters
    ----------
    parts : dict
        Scheme name (:data:`hullblend.interaction.SCHEMES`) -> result arrays (``_arrays`` keys), each
        (n_sec, n_freq, ...); a scheme missing here must have zero weight.
    weights : ndarray, shape (3, n_sec, n_freq)
        Weights in :data:`hullblend.interaction.SCHEMES` order.

    Returns
    -------
    dict of the blended arrays (the per-section panel arrays of any part).
    """
    from ..interaction import SCHEMES

    first = next(iter(parts.values()))
    out = {k: np.zeros_like(first[k]) for k in _PER_FREQUENCY}
    for key in _PER_SECTION:
        out[key] = first[key]
    for name, w in zip(SCHEMES, weights):
        if name not in parts:
            if np.any(w > 0):
                raise ValueError(f"blend_schemes: scheme {name!r} has weight but no result")
            continue
        q = parts[name]
        for key in ("added_mass", "damping", "potential", "far_field"):
            out[key] = out[key] + w.reshape(w.shape + (1,) * (q[key].ndim - 2)) * q[key]
        out["flagged"] |= q["flagged"] & (w > 0)
    return out


def _by_kind(sections: StripSections, om: np.ndarray, nm: int,
             solve: Callable[[np.ndarray, np.ndarray], dict[str, SectionCoefficients]]) -> dict[str, dict]:
    """Run ``solve(idx, om[idx])`` on the open and on the submerged sections; scheme -> full arrays.

    ``solve`` returns scheme -> (frequency columns, result) or (columns, result, rows into ``idx``).
    """
    ns, nn = sections.y_nodes.shape
    F = om.shape[1]
    empty = np.asarray(sections.empty, bool)
    sub = np.asarray(sections.submerged, bool)
    out: dict[str, dict] = {}
    for kind in (False, True):  # open and submerged (closed) sections apart
        idx = np.flatnonzero(~empty & (sub == kind))
        if not idx.size:
            continue
        for name, (cols, res, *rows) in solve(idx, om[idx]).items():
            arrays = out.setdefault(name, _arrays(ns, F, nm, nn - 1))
            _fill(arrays, idx[rows[0]] if rows else idx, cols, res)
    return out


def section_hydrodynamics(
    sections: StripSections,
    omega: np.ndarray,
    *,
    modes: Sequence[str] = ("heave",),
    separation: float | None = None,
    interaction: str = "2d",
    lid: bool | str = True,
    speed: float = 0.0,
    weights: SchemeWeights | None = None,
    kinematics: str = "phase",
    rho: float = RHO_SEA_WATER,
    g: float = GRAVITY,
    **options,
) -> SectionHydrodynamics:
    """Added mass, damping and potentials of every strip section (Frank close-fit, twin or single).

    Parameters
    ----------
    sections : StripSections
        The (port demi)hull's sections in its own frame.
    omega : array_like, shape (n_freq,) or (n_sec, n_freq)
        Encounter frequencies, rad/s, > 0 (the same for every section with "one-way" and "auto").
    modes : sequence of {"sway", "heave", "roll"}
        Modes to solve (twin: heave symmetric, sway and roll antisymmetric).
    separation : float, optional
        Centre spacing of twin demihulls, m (None: monohull; every scheme is then S0).
    interaction : {"none", "2d", "one-way", "auto"}
        The twin scheme (module docstring).
    lid : {True, False, "always"}
        Waterline lid removing irregular frequencies (see :func:`~.coefficients.section_coefficients`).
    speed : float
        Ship speed U, m/s ("one-way" and "auto": where the waves go).
    weights : SchemeWeights, optional
        "auto": the S2/S3/S0 weights (default :func:`hullblend.interaction.choose_schemes` of
        these sections at ``speed`` with ``kinematics``).
    kinematics : {"phase", "group", "wedge"}
        The sweep of the interaction wave (:func:`hullblend.interaction.sweep`).
    rho, g : float
        kg/m^3, m/s^2.
    **options
        ``n_lid``, ``n_gauss``, ``far_gauss``, ``near``, ``backend``, ``green``, ``max_chunk``,
        ``symmetry`` of :func:`~.coefficients.section_coefficients`.

    Returns
    -------
    SectionHydrodynamics
        Coefficients per (demi)hull section per unit length; empty sections give zeros.
    """
    # (long by its docstring: the body is the ~35 lines of the four schemes)
    if not isinstance(sections, StripSections):
        raise HullInputError("sections: must be a StripSections", parameter="sections")
    if interaction not in INTERACTIONS:
        raise HullInputError(f"interaction {interaction!r}: must be one of {', '.join(INTERACTIONS)}",
                             parameter="interaction")
    ns = sections.y_nodes.shape[0]
    om = check_omega(omega, ns)
    modes = tuple(modes)
    scheme = "none" if separation is None else interaction
    F = om.shape[1]
    all_cols = np.arange(F)
    kw = dict(modes=modes, separation=separation, lid=lid, rho=rho, g=g, **options)
    stack = None
    one_way: dict[str, np.ndarray] = {}
    if scheme in ("none", "2d"):
        parts = _by_kind(sections, om, len(modes), lambda idx, o: {
            scheme: (all_cols, section_coefficients(sections.y_nodes[idx], sections.z_nodes[idx], o,
                                                    interaction=scheme, **kw))})
        arrays = _refined(sections, om, parts, kw)[scheme]
    else:
        ow = {k: v for k, v in kw.items() if k not in ("max_chunk", "symmetry")}
        if scheme == "one-way":
            src = wave_arrival(om[0], speed, separation, sections.x, inner_half_breadths(sections),
                               x_aft=sections.x_aft, x_fwd=sections.x_fwd, kinematics=kinematics, g=g).source_index.T

            def solve(idx, o):
                s0, s3 = one_way_coefficients(sections.y_nodes[idx], sections.z_nodes[idx], o,
                                              source_index=_local_index(src[idx], idx), **ow)[:2]
                return {"none": (all_cols, s0), "one-way": (all_cols, s3)}

            parts = _by_kind(sections, om, len(modes), solve)
            arrays = parts["one-way"]
            w3 = np.isfinite(src).astype(float)
            one_way = _one_way_part(parts, w3, sections, src)
            one_way.update(_s0_reference(parts))
        else:
            sw = weights if weights is not None else choose_schemes(om[0], speed, separation, sections,
                                                                    kinematics=kinematics, g=g)
            stack = np.transpose(sw.stack(), (0, 2, 1))  # (3, n_sec, n_freq)
            if stack.shape[1:] != om.shape:
                raise HullInputError(f"weights: shape {sw.two_way.shape} does not match the frequencies and sections "
                                     f"{om.shape[::-1]}", parameter="weights")
            parts = _auto_parts(sections, om, stack, sw.source_index.T, kw, ow)
            one_way = _one_way_part(parts, stack[1], sections, sw.source_index.T)  # before S0's bulb refinement
            arrays = blend_schemes(_refined(sections, om, parts, kw), stack)
            one_way.update(_s0_reference(parts))
    return SectionHydrodynamics(omega=np.array(om), modes=modes,
                                separation=None if separation is None else float(separation),
                                interaction=scheme, scheme_weights=stack, **arrays, **one_way)


def _one_way_part(parts: dict[str, dict], w3: np.ndarray, sections: StripSections,
                  source_index: np.ndarray) -> dict[str, np.ndarray]:
    """The twin wave's part ``w_S3 (Q_S3 - Q_S0)`` of the added mass and damping, and the origin's x.

    ``parts`` holds S0 ("none") and S3 ("one-way") on the same columns (zero where a scheme was not
    solved, and there ``w3`` is zero); ``source_index`` (n_sec, n_freq) the fractional index of the
    twin's section the wave comes from (NaN: none), mapped to x along the sections.
    """
    if "one-way" not in parts or "none" not in parts:
        return {}
    s0, s3 = parts["none"], parts["one-way"]
    w = np.asarray(w3, float)[..., None, None]
    ok = np.isfinite(source_index)
    x = np.asarray(sections.x, float)
    origin = np.where(ok, np.interp(np.where(ok, source_index, 0.0), np.arange(x.size, dtype=float), x), np.nan)
    return {"one_way_added_mass": w * (s3["added_mass"] - s0["added_mass"]),
            "one_way_damping": w * (s3["damping"] - s0["damping"]), "origin_x": origin}


def _s0_reference(parts: dict[str, dict]) -> dict[str, np.ndarray]:
    """The S0 coefficients where they were solved (NaN at the other frequencies), as the step reference."""
    if "none" not in parts:
        return {}
    s0 = parts["none"]
    solved = np.any(s0["added_mass"] != 0.0, axis=(0, 2, 3))  # a wetted section's S0 added mass is never 0
    return {f"s0_{k}": np.where(solved[None, :, None, None], s0[k], np.nan) for k in ("added_mass", "damping")}


def _refined(sections: StripSections, om: np.ndarray, parts: dict[str, dict], kw: dict) -> dict[str, dict]:
    """The S0 and S2 parts with their flagged bulb sections re-solved on subdivided contours (in place).

    :mod:`.refinement`; S3 carries no energy check (one-way coupling does not conserve energy).
    """
    bulbs = bulb_sections(sections)
    for name in ("none", "2d"):
        if name in parts:
            redo = np.flatnonzero(parts[name]["flagged"].any(axis=1) & bulbs)
            if redo.size:
                refine_bulb_sections(sections, om, redo, parts[name], section_coefficients, interaction=name, **kw)
    return parts


def _auto_parts(sections: StripSections, om: np.ndarray, stack: np.ndarray, src: np.ndarray, kw: dict,
                ow: dict) -> dict[str, dict]:
    """The schemes ``auto`` needs, each at the frequencies where some section weights it (module docstring).

    S0 and S3 come from one pass, S2 at its few columns from the same layout with the twin's
    mirror set (:func:`~.coefficients.one_way_coefficients`); frequencies that no section
    weights with S0 or S3 (zero speed) take the plain S2 solve.
    """
    cols2 = np.flatnonzero(np.any(stack[0] > 0, axis=0))
    cols30 = np.flatnonzero(np.any(stack[1:] > 0, axis=(0, 1)))

    def solve(idx, o):
        out = {}
        y, z = sections.y_nodes[idx], sections.z_nodes[idx]
        if not cols30.size:
            return {"2d": (cols2, section_coefficients(y, z, o[:, cols2], interaction="2d", **kw))}
        both = np.intersect1d(cols2, cols30)
        res = one_way_coefficients(y, z, o[:, cols30], source_index=_local_index(src[idx][:, cols30], idx),
                                   two_way=np.searchsorted(cols30, both), **ow)
        out["none"], out["one-way"] = (cols30, res[0]), (cols30, res[1])
        only2 = np.setdiff1d(cols2, cols30)
        if only2.size:  # S2 alone at a frequency: the plain solve (then S2 at both sets of columns)
            out["2d"] = (cols2, section_coefficients(y, z, o[:, cols2], interaction="2d", **kw))
        elif both.size:
            out["2d"] = (both, res[2])
        return out

    return _by_kind(sections, om, len(kw["modes"]), solve)
