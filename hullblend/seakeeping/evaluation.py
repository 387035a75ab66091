"""One strip-theory evaluation, :func:`seakeeping`, as a sequence of named steps.

Checks of the options; the vessel (hydrostatics, strip sections, demihull
spacing, mass properties); the encounter frequencies; the section
hydrodynamics (:func:`hullblend.hydrodynamics.section_hydrodynamics`, once per
evaluation, with the twin-hull interaction scheme; for ``"auto"`` the scheme
chooser :func:`hullblend.interaction.choose_schemes` first); the heave-pitch
motions (:mod:`.heave_pitch`: strip integrals, excitation, equations of motion);
the result (:class:`~.response.MotionResponse`), with the scheme used per
frequency (:func:`schemes_used`).

``interaction_used`` (per frequency): the scheme named, for ``"none"``, ``"2d"``,
``"one-way"`` (and every monohull: ``"none"``); for ``"auto"`` the scheme of
:data:`hullblend.interaction.SCHEMES` whose strip-length-weighted mean weight over
the hull is at least one half at that frequency, else ``"mixed"``. A frequency is
*scheme-flagged* (``interaction_flagged``, and counted in ``flagged``) where,
between two neighbouring sections whose dominant scheme differs or one of which
takes some S2 (``"2d"``: every section), the blended sectional heave coefficient
|a33 + b33 / omega_e| changes by more than :data:`SCHEME_JUMP` of its largest
value along the hull: a step in the sectional distribution that the strip
integrals turn into a step of the response, at a scheme boundary or at a
two-way twin-gap resonance of one strip (the single-frequency spikes of S2 that
van 't Veer & Siregar 1995 and Southampton SSR 93 find over-predicted at speed).
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..conventions import GRAVITY, RHO_SEA_WATER, TOL
from ..errors import HullInputError, check_number
from ..geometry import Hull, check_separation
from ..hydrostatics import hydrostatics
from ..interaction import SCHEMES, choose_schemes
from ..sections import strip_sections
from .condition import EncounterFrequencies, Vessel, encounter_frequencies, rigid_body
from .excitation import solved_excitation
from .heave_pitch import HeavePitchMotions, heave_pitch_motions, heave_sections
from .response import MotionResponse
from .sway_roll_yaw import LATERAL_MODES, LateralMotions, lateral_motions, lateral_sections

if TYPE_CHECKING:  # pragma: no cover
    from ..hydrodynamics import SectionHydrodynamics

__all__ = ["INTERACTIONS", "SCHEME_JUMP", "REUSE_GRID", "seakeeping", "seakeeping_headings",
           "section_interpolator",
           "schemes_used"]

log = logging.getLogger("hullblend.seakeeping")

#: Interaction schemes accepted (van 't Veer & Siregar 1995): S0, S2, S3 and their blend (module docstring).
INTERACTIONS = ("none", "2d", "one-way", "auto")
#: step of the blended sectional heave coefficient between neighbouring sections of different dominant
#: schemes, as a fraction of its largest value along the hull, above which a frequency is scheme-flagged
SCHEME_JUMP = 0.5
#: a sweep over headings interpolates the section solutions when their encounter frequencies number more than
#: this many times the frequency grid's (:func:`seakeeping_headings`), on a grid of that many
REUSE_GRID = 2

#: The method and conventions recorded in every response's settings.
_METHOD = {
    "method": "STF 1970 strip theory", "pitch_sign": "bow down positive",
    "phase_reference": "wave crest at the centre of gravity",
}


def seakeeping(
    hull: Hull,
    fn: float,
    *,
    s_over_l: float | None = None,
    heading_deg: float = 180.0,
    freq_nd: np.ndarray | None = None,
    kyy: float = 0.25,
    lcg: float | None = None,
    kg: float | None = None,
    interaction: str = "2d",
    n_sections: int = 20,
    n_segments: int = 20,
    lid: bool = True,
    transom_terms: bool = False,
    supplemental_damping: float | None = None,
    rho: float = RHO_SEA_WATER,
    g: float = GRAVITY,
    kxx: float = 0.4,
    kxx_m: float | None = None,
    kzz: float | None = None,
    lateral: bool | None = None,
    roll_damping: float | None = None,
    allow_negative_gm: bool = False,
    viscous_roll_damping: bool | None = None,
    roll_amplitude_deg: float = 10.0,
    bilge_keel: tuple[float, float] | None = None,
) -> MotionResponse:
    """Heave, pitch, and sway, roll and yaw RAOs of a monohull or catamaran by STF strip theory with forward speed.

    Parameters
    ----------
    hull : Hull
        The monohull, or the port demihull in its own frame (catamaran with ``s_over_l``).
    fn : float
        Froude number U / sqrt(g L), L the waterline length (>= 0).
    s_over_l : float, optional
        Demihull centre spacing over L; None for a monohull.
    heading_deg : float
        Wave heading, deg (180 head seas, 0 following, 90 beam seas from starboard).
    freq_nd : array_like, optional
        Wave frequencies omega0 sqrt(L/g) (> 0); default ``np.linspace(0.5, 4, 36)``.
    kyy : float
        Pitch radius of gyration over L.
    lcg : float, optional
        x of the centre of gravity, m (default the LCB).
    kg : float, optional
        Height of the centre of gravity above the keel, m (default: at the centre of buoyancy).
    interaction : {"none", "2d", "one-way", "auto"}
        Twin-hull interaction of the section coefficients (van 't Veer & Siregar 1995): S0, S2,
        S3, or their blend by where the waves go (:mod:`hullblend.interaction`).
    n_sections, n_segments : int
        Strips along the length and segments per side of each section.
    lid : bool
        Waterline lid against irregular frequencies in the section solver.
    transom_terms : bool
        Include STF's transom (end) terms.
    supplemental_damping : float, optional
        Fraction of critical damping added to heave and pitch (Pien & Lee's supplemental damping).
    rho, g : float
        Water density (kg/m^3) and gravity (m/s^2).
    kxx : float
        Roll radius of gyration over the overall waterline beam (the demihull's beam plus the spacing for a
        catamaran).
    kxx_m : float, optional
        Roll radius of gyration, m (overrides ``kxx``).
    kzz : float, optional
        Yaw radius of gyration over L (default ``kyy``).
    lateral : bool, optional
        Solve sway, roll and yaw (:mod:`.sway_roll_yaw`); default: when the heading has a lateral
        component (not head or following seas, where the lateral motions vanish).
    roll_damping : float, optional
        Roll damping added to the potential B44, as a fraction of critical (any hull).
    allow_negative_gm : bool
        Accept a KG that makes GM_T <= 0 (the roll is then flagged at every frequency) instead of refusing it.
    viscous_roll_damping : bool, optional
        Add Ikeda's viscous roll damping (friction, eddy, lift, bilge keel; :mod:`.roll_damping`) to B44;
        default: for a monohull (potential roll damping alone is far too small), not for a catamaran
        (Ikeda's method is for monohulls: give ``roll_damping`` there).
    roll_amplitude_deg : float
        The roll amplitude at which the viscous damping is linearised, deg.
    bilge_keel : (length, breadth), optional
        Each of the two bilge keels, m (viscous roll damping).

    Returns
    -------
    MotionResponse

    Raises
    ------
    HullInputError
        Fn < 0, a non-positive frequency, overlapping demihulls, a hull with no wetted section, a heading
        outside [0, 360), kxx <= 0, GM_T <= 0 with lateral motions, bad options (the message names the
        parameter).
    """
    return seakeeping_headings(
        hull, fn, (heading_deg,), s_over_l=s_over_l, freq_nd=freq_nd, kyy=kyy, lcg=lcg, kg=kg,
        interaction=interaction, n_sections=n_sections, n_segments=n_segments, lid=lid, transom_terms=transom_terms,
        supplemental_damping=supplemental_damping, rho=rho, g=g, kxx=kxx, kxx_m=kxx_m, kzz=kzz, lateral=lateral,
        roll_damping=roll_damping, allow_negative_gm=allow_negative_gm, viscous_roll_damping=viscous_roll_damping,
        roll_amplitude_deg=roll_amplitude_deg, bilge_keel=bilge_keel, reuse="exact",
    )[0]


def seakeeping_headings(
    hull: Hull,
    fn: float,
    headings_deg: Sequence[float],
    *,
    s_over_l: float | None = None,
    freq_nd: np.ndarray | None = None,
    kyy: float = 0.25,
    lcg: float | None = None,
    kg: float | None = None,
    interaction: str = "2d",
    n_sections: int = 20,
    n_segments: int = 20,
    lid: bool = True,
    transom_terms: bool = False,
    supplemental_damping: float | None = None,
    rho: float = RHO_SEA_WATER,
    g: float = GRAVITY,
    kxx: float = 0.4,
    kxx_m: float | None = None,
    kzz: float | None = None,
    lateral: bool | None = None,
    roll_damping: float | None = None,
    allow_negative_gm: bool = False,
    viscous_roll_damping: bool | None = None,
    roll_amplitude_deg: float = 10.0,
    bilge_keel: tuple[float, float] | None = None,
    reuse: str = "interpolate",
) -> tuple[MotionResponse, ...]:
    """The motions of one vessel at several headings, the section solutions shared between them.

    What depends on the heading is the encounter frequency and the excitation; the vessel
    (hydrostatics, sections, mass properties) is built once, and the section problems (the
    radiation potentials, added mass and damping, which depend on the encounter frequency
    only) are solved once on the union of the headings' encounter frequencies: exactly at
    each (``reuse="exact"``; at zero speed every heading has the same ones), or, when that union
    is larger than :data:`REUSE_GRID` times the frequency count, on a geometric grid of that
    many frequencies over its range with the coefficients and potentials interpolated by cubic
    splines in omega_e (``reuse="interpolate"``: what a sweep over headings at speed costs; the
    error is measured in ``benchmarks/bench_lateral.py``). The Froude-Krylov and diffraction
    forces, strip integrals and equations are evaluated per heading.

    Parameters
    ----------
    hull, fn, s_over_l, freq_nd, kyy, lcg, kg, interaction, n_sections, n_segments, lid, transom_terms,
    supplemental_damping, rho, g, kxx, kxx_m, kzz, lateral, roll_damping, allow_negative_gm,
    viscous_roll_damping, roll_amplitude_deg, bilge_keel
        As :func:`seakeeping` (``lateral`` None: solved when any heading is oblique).
    headings_deg : sequence of float
        Wave headings, deg, each in [0, 360).
    reuse : {"exact", "interpolate"}
        How the section solutions are shared (above).

    Returns
    -------
    tuple of MotionResponse, one per heading in the order given.
    """
    headings = [float(h) for h in headings_deg]
    if not headings:
        raise HullInputError("headings_deg: give at least one heading", parameter="heading_deg")
    if reuse not in ("exact", "interpolate"):
        raise HullInputError(f"reuse {reuse!r}: must be 'exact' or 'interpolate'", parameter="reuse")
    for heading in headings:
        _check_options(fn, interaction, kyy, heading, supplemental_damping, s_over_l)
    _check_lateral_options(kxx, kxx_m, kzz, roll_damping)
    fnd = _checked_frequencies(freq_nd)
    vessel = _vessel(hull, s_over_l, kyy, lcg, kg, n_sections, n_segments, rho, kxx=kxx, kxx_m=kxx_m, kzz=kzz)
    viscous = _viscous_roll_options(vessel, viscous_roll_damping, roll_amplitude_deg, bilge_keel)
    length = vessel.hydrostatics.length_wl
    freqs = [encounter_frequencies(fnd, length, fn * math.sqrt(g * length), h, g) for h in headings]
    if lateral is None:
        lateral = any(abs(math.sin(math.radians(h))) >= TOL.seakeeping.head_seas_sine for h in headings)
    grid = np.unique(np.concatenate([f.omega_solve for f in freqs]))
    interpolate = reuse == "interpolate" and grid.size > REUSE_GRID * fnd.size
    if interpolate:
        grid = np.geomspace(grid[0], grid[-1], int(round(REUSE_GRID * fnd.size)))
    hyd_all = _section_hydrodynamics(vessel, grid, freqs[0].speed, interaction, lid, rho, g, lateral=bool(lateral))
    settings = {
        "n_sections": n_sections, "n_segments": n_segments, "lid": bool(lid), "transom_terms": bool(transom_terms),
        "supplemental_damping": supplemental_damping, "roll_damping": roll_damping, "lateral": bool(lateral),
        "section_reuse": "interpolated" if interpolate else "exact", "rho": rho, "g": g, **_METHOD,
        "viscous_roll_damping": None if viscous is None else (
            f"Ikeda (friction, eddy, lift, bilge keel) at a roll amplitude of {roll_amplitude_deg:g} deg"),
    }
    out = []
    solutions_at = section_interpolator(hyd_all, interpolate)
    for freq in freqs:
        hyd = solutions_at(freq.omega_solve)
        excitation = solved_excitation(hyd, freq, vessel.separation, rho, g)  # every solved mode, once
        motions = heave_pitch_motions(
            vessel, heave_sections(hyd, vessel.n_hulls, excitation), freq, transom_terms=transom_terms,
            damping_fraction=supplemental_damping, rho=rho, g=g,
        )
        lateral_result = None
        if lateral:
            ikeda = None if viscous is None else _ikeda(vessel, freq, viscous, rho, g)
            lateral_result = _check_gm(lateral_motions(
                vessel, lateral_sections(hyd, vessel, freq, excitation, rho=rho, g=g), freq,
                transom_terms=transom_terms,
                roll_damping_fraction=roll_damping, viscous_roll_damping=None if ikeda is None else ikeda.total,
                rho=rho, g=g,
            ), vessel, allow_negative_gm)
            if ikeda is not None:
                lateral_result.coefficients["B44_viscous"] = np.asarray(ikeda.total)
                settings["viscous_roll_validity"] = list(ikeda.validity_notes)
        used, jumps = schemes_used(hyd, vessel)
        out.append(_response(vessel, freq, motions, fn=fn, s_over_l=s_over_l, interaction=interaction, kyy=kyy,
                             g=g, settings=settings, used=used, jumps=jumps, lateral=lateral_result))
    return tuple(out)


_SPLINED = ("added_mass", "damping", "potential", "far_field", "one_way_added_mass", "one_way_damping",
            "s0_added_mass", "s0_damping")


def section_interpolator(
    hyd: SectionHydrodynamics, interpolate: bool
) -> Callable[[np.ndarray], SectionHydrodynamics]:
    """The section solutions at any frequencies: picked from ``hyd``'s, or spline-interpolated between them.

    The splines are built once; the function returned evaluates them for one set of frequencies per call
    (each one of the grid's unless ``interpolate``).

    Parameters
    ----------
    hyd : SectionHydrodynamics
        Solutions on a sorted grid of frequencies (the same for every section).
    interpolate : bool
        Cubic-spline interpolation in omega of the added mass, damping, potentials, far-field amplitudes,
        one-way parts, S0 references and scheme weights (flags: those of either neighbour; the twin waves'
        origins linear between finite neighbours).

    Returns
    -------
    callable
        ``omega`` (n_freq,) rad/s -> SectionHydrodynamics.
    """
    grid = np.asarray(hyd.omega)[0]
    flags = np.asarray(hyd.flagged)
    if not interpolate:
        def pick(target: np.ndarray) -> SectionHydrodynamics:
            idx = np.searchsorted(grid, np.asarray(target, float))
            take = lambda a, axis=1: None if a is None else np.take(a, idx, axis=axis)  # noqa: E731
            return dataclasses.replace(hyd, omega=take(hyd.omega), flagged=take(hyd.flagged),
                                       scheme_weights=take(hyd.scheme_weights, 2), origin_x=take(hyd.origin_x),
                                       **{k: take(getattr(hyd, k)) for k in _SPLINED})

        return pick
    from scipy.interpolate import CubicSpline

    splines = {k: CubicSpline(grid, getattr(hyd, k), axis=1) for k in _SPLINED if getattr(hyd, k) is not None}
    weights = None if hyd.scheme_weights is None else CubicSpline(grid, hyd.scheme_weights, axis=2)

    def at(omega: np.ndarray) -> SectionHydrodynamics:
        target = np.asarray(omega, float)
        hi = np.clip(np.searchsorted(grid, target), 1, grid.size - 1)
        return dataclasses.replace(
            hyd, omega=np.broadcast_to(target, (hyd.omega.shape[0], target.size)).copy(),
            flagged=flags[:, hi - 1] | flags[:, hi],
            scheme_weights=None if weights is None else np.clip(weights(target), 0.0, 1.0),
            origin_x=None if hyd.origin_x is None else _nearest_origin(grid, hyd.origin_x, target),
            **{k: (splines[k](target) if k in splines else None) for k in _SPLINED})

    return at


def _nearest_origin(grid: np.ndarray, origin_x: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The twin waves' origins at the frequencies ``target``: linear in omega between finite neighbours, else NaN."""
    hi = np.clip(np.searchsorted(grid, target), 1, grid.size - 1)
    lo = hi - 1
    t = (target - grid[lo]) / (grid[hi] - grid[lo])
    a, b = origin_x[:, lo], origin_x[:, hi]
    return np.where(np.isfinite(a) & np.isfinite(b), (1 - t) * a + t * b, np.where(t < 0.5, a, b))


def _check_options(
    fn: float, interaction: str, kyy: float, heading_deg: float, supplemental_damping: float | None,
    s_over_l: float | None,
) -> None:
    """The options' checks, each error naming its parameter."""
    if not (math.isfinite(fn) and fn >= 0):
        raise HullInputError(f"fn {fn!r}: the Froude number must be a finite number >= 0", parameter="fn")
    if interaction not in INTERACTIONS:
        raise HullInputError(f"interaction '{interaction}': choose from {', '.join(INTERACTIONS)}",
                             parameter="interaction")
    check_number(kyy, "kyy", minimum=0.0, strict=True)
    check_number(heading_deg, "heading_deg")
    if not 0.0 <= heading_deg < 360.0:
        raise HullInputError(f"heading_deg {heading_deg!r}: the heading must lie in [0, 360) deg",
                             parameter="heading_deg")
    if supplemental_damping is not None:
        check_number(supplemental_damping, "supplemental_damping", minimum=0.0)
    if s_over_l is not None:
        check_number(s_over_l, "s_over_l", minimum=0.0, strict=True)


def _check_lateral_options(kxx: float, kxx_m: float | None, kzz: float | None, roll_damping: float | None) -> None:
    """The lateral modes' options, each error naming its parameter."""
    check_number(kxx, "kxx", minimum=0.0, strict=True)
    if kxx_m is not None:
        check_number(kxx_m, "kxx_m", minimum=0.0, strict=True)
    if kzz is not None:
        check_number(kzz, "kzz", minimum=0.0, strict=True)
    if roll_damping is not None:
        check_number(roll_damping, "roll_damping", minimum=0.0)


def _viscous_roll_options(
    vessel: Vessel, viscous: bool | None, amplitude_deg: float, bilge_keel: tuple[float, float] | None
) -> dict | None:
    """The options of Ikeda's viscous roll damping, or None when it is not added (default: monohulls only)."""
    if viscous is None:
        viscous = vessel.separation is None
    if not viscous:
        return None
    if vessel.separation is not None:
        raise HullInputError("viscous_roll_damping: Ikeda's method is for monohulls; give a catamaran a fraction of "
                             "critical roll damping (roll_damping) instead", parameter="viscous_roll_damping")
    check_number(amplitude_deg, "roll_amplitude_deg", minimum=0.0, maximum=45.0, strict=True)
    keel = (0.0, 0.0) if bilge_keel is None else tuple(float(v) for v in bilge_keel)
    if len(keel) != 2:
        raise HullInputError("bilge_keel: give (length, breadth) in m", parameter="bilge_keel")
    return {"roll_amplitude": math.radians(amplitude_deg), "bilge_keel_length": keel[0],
            "bilge_keel_breadth": keel[1]}


def _ikeda(vessel: Vessel, freq: EncounterFrequencies, options: dict, rho: float, g: float):
    """Ikeda's viscous roll damping of the monohull at the encounter frequencies (:mod:`.roll_damping`).

    C_M from the largest strip section (the hydrostatics of an evaluation skip the section scan).
    """
    from .roll_damping import ikeda_roll_damping

    hs, sections = vessel.hydrostatics, vessel.sections
    cm = min(float(np.max(np.asarray(sections.area))) / (hs.beam_wl * hs.draft), 1.0)
    result = ikeda_roll_damping(
        length=hs.length_wl, beam=hs.beam_wl, draft=hs.draft, block_coefficient=min(hs.cb, 1.0),
        midship_coefficient=cm, kg=vessel.body.kg, speed=freq.speed, omega=freq.omega_solve, rho=rho, g=g,
        **options,
    )
    if result.outside_validity:
        log.info("hull '%s': Ikeda's roll damping outside its range: %s", vessel.hull.name,
                 "; ".join(result.validity_notes))
    return result


def _check_gm(lateral: LateralMotions, vessel: Vessel, allow_negative: bool) -> LateralMotions:
    """GM_T > 0 for the lateral motions, else an error naming the KG (or, when allowed, every roll flagged)."""
    if lateral.gm_t > 0:
        return lateral
    if not allow_negative:
        raise HullInputError(
            f"kg {vessel.body.kg:.4g} m: GM_T is {lateral.gm_t:.4g} m (<= 0), the vessel is unstable in roll; "
            "lower the KG or allow a negative GM", parameter="kg")
    log.warning("hull '%s': GM_T %.4g m <= 0, the roll is flagged at every frequency", vessel.hull.name,
                lateral.gm_t)
    return dataclasses.replace(lateral, flagged=np.ones_like(lateral.flagged))


def _checked_frequencies(freq_nd: np.ndarray | None) -> np.ndarray:
    """The wave frequencies omega0 sqrt(L/g) as a 1-D float array, each finite and > 0 (default 0.5 .. 4, 36)."""
    fnd = np.linspace(0.5, 4.0, 36) if freq_nd is None else np.atleast_1d(np.asarray(freq_nd, dtype=float))
    if fnd.size == 0 or not np.all(np.isfinite(fnd)) or np.any(fnd <= 0):
        raise HullInputError("freq_nd: every frequency omega0 sqrt(L/g) must be a finite number > 0",
                             parameter="freq_nd")
    return fnd


def _vessel(
    hull: Hull, s_over_l: float | None, kyy: float, lcg: float | None, kg: float | None, n_sections: int,
    n_segments: int, rho: float, *, kxx: float = 0.4, kxx_m: float | None = None, kzz: float | None = None,
) -> Vessel:
    """Hydrostatics, strip sections and the demihull spacing (checked for overlap), and the mass properties."""
    hs = hydrostatics(hull, rho=rho, n_sections=0)
    if not hs.length_wl > 0:
        raise HullInputError(f"hull '{hull.name}': zero waterline length")
    sections = strip_sections(hull, n_sections, n_segments)
    separation = None
    if s_over_l is not None:
        inner = -float(np.min(sections.y_nodes[~sections.empty]))
        separation = check_separation(s_over_l * hs.length_wl, inner, where="at the waterline sections")
    body = rigid_body(hull, hs, 1 if separation is None else 2, kyy, lcg, kg, rho, separation=separation,
                      kxx=kxx, kxx_m=kxx_m, kzz=kzz)
    return Vessel(hull=hull, hydrostatics=hs, sections=sections, separation=separation, body=body)


def _section_hydrodynamics(
    vessel: Vessel, omega: np.ndarray, speed: float, interaction: str, lid: bool, rho: float, g: float, *,
    lateral: bool = False,
) -> SectionHydrodynamics:
    """The sections' heave coefficients at |omega_e| (floored), once per evaluation, with the interaction scheme.

    ``"auto"``: the S2/S3/S0 weights of every (frequency, section) from where the waves go
    (:func:`hullblend.interaction.choose_schemes`, the "phase" sweep of van 't Veer & Siregar 1995 §5.2).
    """
    from ..hydrodynamics import section_hydrodynamics

    scheme = "none" if vessel.separation is None else interaction
    weights = None
    if scheme == "auto":
        weights = choose_schemes(omega, speed, vessel.separation, vessel.sections, g=g)
    return section_hydrodynamics(
        vessel.sections, omega, modes=("heave", *LATERAL_MODES) if lateral else ("heave",),
        separation=vessel.separation, interaction=scheme, lid=lid, speed=speed, weights=weights, rho=rho, g=g,
    )


def schemes_used(hyd: SectionHydrodynamics, vessel: Vessel) -> tuple[tuple[str, ...], np.ndarray]:
    """The scheme used per frequency and the scheme-flagged frequencies (module docstring).

    The step between two neighbouring sections is measured on the part of the blended coefficient that
    the twin interaction adds, ``q - q_S0``, where the sections' S0 coefficients were solved at that
    frequency (``one-way`` and ``auto``): a hull whose own sections change fast (a bulb and its neck)
    has steps in ``q`` under every scheme, and they are no scheme boundary. Elsewhere (``2d``) the step
    of ``q`` itself counts.

    Returns
    -------
    used : tuple of str, one per frequency
    jumps : ndarray of bool, shape (n_freq,)
    """
    F = hyd.omega.shape[1]
    if hyd.separation is None or hyd.interaction in ("none", "one-way"):
        return (hyd.interaction,) * F, np.zeros(F, bool)
    w = np.asarray(hyd.scheme_weights) if hyd.scheme_weights is not None else np.stack(
        [np.ones(hyd.omega.shape), np.zeros(hyd.omega.shape), np.zeros(hyd.omega.shape)])  # "2d": S2 everywhere
    wet = ~np.asarray(vessel.sections.empty, bool)
    dx = np.where(wet, np.asarray(vessel.sections.dx, float), 0.0)
    mean = np.einsum("ksf,s->kf", w, dx) / max(float(dx.sum()), 1e-300)
    used = tuple(SCHEMES[int(k)] if mean[k, f] >= 0.5 else "mixed"
                 for f, k in enumerate(np.argmax(mean, axis=0))) if hyd.interaction == "auto" else ("2d",) * F
    j = list(hyd.modes).index("heave")
    q = np.abs(hyd.added_mass[:, :, j, j] + hyd.damping[:, :, j, j] / hyd.omega)  # (n_sec, n_freq)
    added = q
    if hyd.s0_added_mass is not None:
        q0 = np.abs(hyd.s0_added_mass[:, :, j, j] + hyd.s0_damping[:, :, j, j] / hyd.omega)
        added = np.where(np.isfinite(q0), q - q0, q)
    dom = np.argmax(w, axis=0)
    pair = wet[1:] & wet[:-1]
    two_way = (w[0, 1:] > 0) | (w[0, :-1] > 0)
    change = ((dom[1:] != dom[:-1]) | two_way) & pair[:, None]
    step = np.abs(np.diff(added, axis=0)) > SCHEME_JUMP * np.maximum(q.max(axis=0), 1e-300)
    return used, np.any(change & step, axis=0)


def _response(
    vessel: Vessel, freq: EncounterFrequencies, motions: HeavePitchMotions, *, fn: float, s_over_l: float | None,
    interaction: str, kyy: float, g: float, settings: dict, used: tuple[str, ...], jumps: np.ndarray,
    lateral: LateralMotions | None = None,
) -> MotionResponse:
    """The MotionResponse of the evaluation: RAOs, phases, accelerations, coefficients, flags, particulars."""
    hs, body = vessel.hydrostatics, vessel.body
    flagged = motions.flagged | freq.near_zero | jumps
    lateral_flagged = np.zeros_like(flagged) if lateral is None else lateral.flagged | freq.near_zero
    flagged = flagged | lateral_flagged
    if np.any(jumps):
        log.info("hull '%s': a step of the sectional heave coefficients at a scheme boundary or a two-way gap "
                 "resonance at %d frequencies (interaction_flagged)", vessel.hull.name, int(jumps.sum()))
    if np.any(flagged):
        log.info("hull '%s': %d of %d frequencies flagged", vessel.hull.name, int(flagged.sum()), flagged.size)
    eta3, eta5 = motions.eta[:, 0], motions.eta[:, 1]
    length, k, we2 = hs.length_wl, freq.k, freq.omega_e**2
    coefficients = dict(motions.coefficients)
    lateral_fields = {}
    if lateral is not None:
        coefficients.update(lateral.coefficients)
        lateral_fields = dict(sway_complex=lateral.eta[:, 0], roll_complex=lateral.eta[:, 1],
                              yaw_complex=lateral.eta[:, 2], gm_t=lateral.gm_t)
    return MotionResponse(
        omega=freq.omega0, omega_e=freq.omega_e, freq_nd=freq.freq_nd,
        heave_rao=np.abs(eta3), pitch_rao=np.abs(eta5) / k,
        heave_phase_deg=np.degrees(np.angle(eta3)), pitch_phase_deg=np.degrees(np.angle(eta5)),
        heave_acc_nd=we2 * np.abs(eta3) * length / g, pitch_acc_nd=we2 * np.abs(eta5) * length / (g * k),
        heave_complex=eta3, pitch_complex=eta5, coefficients=coefficients, flagged=flagged,
        length=length, speed=freq.speed, fn=float(fn), heading_deg=float(freq.heading_deg), s_over_l=s_over_l,
        separation=vessel.separation, interaction=interaction if vessel.separation is not None else "none",
        lcg=body.lcg, kg=body.kg, zg=body.zg, kyy=float(kyy), mass=body.mass, inertia=body.inertia,
        draft=hs.draft, x_aft=hs.x_aft, x_fwd=hs.x_fwd, settings=settings, interaction_used=used,
        interaction_flagged=jumps, lateral=lateral is not None, lateral_flagged=lateral_flagged,
        kxx_m=body.kxx_m, roll_inertia=body.roll_inertia, yaw_inertia=body.yaw_inertia,
        waterline_z=hs.waterline_z, **lateral_fields,
    )
