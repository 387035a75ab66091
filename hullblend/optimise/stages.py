"""The built-in pipeline stages: blend -> distortion -> hydrostatics -> seakeeping / resistance.

Each stage reads and extends the candidate context (see
:mod:`~hullblend.optimise.registry`) and imports its physics module only when
it runs, so that loading a study stays cheap. Registered on import:

- ``blend``: Doctors' (1996) linear combination of the parents at the study's
  fixed wetted length and displacement, refined if the study asks;
- ``distortion``: Pien & Lee (1972) effective-hull streamline distortion into a demihull;
- ``hydrostatics``: the particulars, GM_T = KB + BM_T - KG;
- ``seakeeping``: strip-theory motions (Salvesen, Tuck & Faltinsen 1970) at the headings the objectives
  need, with sway, roll and yaw when one needs them;
- ``resistance``: Michell wave resistance and ITTC-57 friction of the vessel.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from ..conventions import GRAVITY
from .registry import ObjectiveSpec, Stage, load_parents, module_has, register_stage
from .study import Study

__all__ = ["separation", "froude_number", "frequency_grid", "resistance_froude", "nominal_length",
           "study_headings", "objective_headings", "LATERAL_OBJECTIVES"]

#: objective kinds that need the lateral modes (sway, roll, yaw) solved
LATERAL_OBJECTIVES = frozenset({"peak_roll", "rms_lateral_acc"})


@functools.lru_cache(maxsize=16)
def _targets(names: tuple[str, ...], fix: str, length: float | None, volume: float | None) -> tuple[float, float]:
    """Target length and volume (default: the first parent's, Doctors' fixed L and displacement).

    The length is the wetted length (the submerged extent, bulb included) for ``length-displacement``,
    the waterline length for ``waterline-length-displacement``.
    """
    from ..hydrostatics import hydrostatics

    if length is not None and volume is not None:
        return length, volume
    hs = hydrostatics(load_parents(names)[0])
    own = hs.length_wetted if fix == "length-displacement" else hs.length_wl
    return (length if length is not None else own, volume if volume is not None else hs.volume)


def separation(ctx: dict[str, Any], study: Study) -> float | None:
    """The candidate's centre spacing over length S/L (None for a monohull)."""
    s = ctx["decoded"]["s_over_l"]
    return None if not study.catamaran or s is None else float(s)


def nominal_length(ctx: dict[str, Any], study: Study) -> float:
    """Doctors' (1996) nominal length L_N, m: the reference of Fn, S/L, k_yy/L, LCG/L and the non-dimensional
    frequencies and accelerations.

    With ``fix = "length-displacement"`` it is the fixed wetted length, the same for every candidate, so
    that a blend whose waterline a bulb shortens runs at the same speed, spacing and frequencies as the
    base; otherwise the candidate's own waterline length L_WL.
    """
    if study.fix == "length-displacement":
        return _targets(study.parents, study.fix, study.length, study.volume)[0]
    return float(ctx["particulars"]["length_wl"])


def froude_number(ctx: dict[str, Any], study: Study) -> float:
    """The condition's Froude number Fn = U / sqrt(g L_N) (given, or from the speed; :func:`nominal_length`)."""
    if study.condition["fn"] is not None:
        return float(study.condition["fn"])
    return float(study.condition["speed"]) / math.sqrt(GRAVITY * nominal_length(ctx, study))


def frequency_grid(condition: dict[str, Any]) -> np.ndarray:
    """The study's non-dimensional wave frequencies omega0 sqrt(L/g), shape (N,), from ``freq_nd = [A, B, N]``."""
    a, b, n = condition["freq_nd"]
    return np.linspace(a, b, n)


def resistance_froude(spec: ObjectiveSpec, condition: dict[str, Any]) -> float | None:
    """The Froude number of a ``total_resistance`` objective: its ``fn``, else the condition's (None: not given)."""
    return spec.options.get("fn", condition.get("resistance_fn") or condition.get("fn"))


def _blend(ctx: dict[str, Any], study: Study) -> None:
    """Doctors' blend (1996, eqs 1-3) at fixed wetted length and displacement (k_y = k_z)."""
    from ..blending import blend
    from ..geometry import refine

    parents = load_parents(study.parents)
    kw: dict[str, Any] = {}
    if study.fix.endswith("length-displacement"):
        kw["length"], kw["volume"] = _targets(study.parents, study.fix, study.length, study.volume)
    hull = blend(parents, ctx["decoded"]["alpha"], fix=study.fix, name=f"{study.name}-candidate", **kw)
    if study.refine != (1, 1):
        hull = refine(hull, *study.refine)
    ctx["hull"] = hull
    ctx["demihull"] = hull


def _distortion(ctx: dict[str, Any], study: Study) -> None:
    """Pien & Lee (1972) effective-hull streamline distortion of the blend into a demihull."""
    from ..effective_hull import distort

    d = distort(ctx["hull"], separation(ctx, study), model=study.vessel["distortion_model"])
    ctx["demihull"] = d.hull
    ctx["particulars"]["max_lateral_shift"] = float(d.max_lateral_shift)
    ctx["particulars"]["volume_change"] = float(d.volume_change)


def _hydrostatics(ctx: dict[str, Any], study: Study) -> None:
    """Particulars of the (demi)hull; GM_T = KB + BM_T - KG with KG from the study (default: the draft)."""
    from ..hydrostatics import catamaran_hydrostatics, hydrostatics

    hull = ctx["demihull"]
    # the geometric screen needs no sectional areas (CM, CP: NaN then), the evaluation does
    hs = hydrostatics(hull, n_sections=0) if ctx.get("screening") else hydrostatics(hull)
    ctx["hydrostatics"] = hs
    kg = ctx["decoded"]["kg"]
    kg = hs.draft if kg is None else float(kg)
    p = ctx["particulars"]
    p.update(
        length_wl=hs.length_wl, length_wetted=hs.length_wetted,
        beam_wl=hs.beam_wl, draft=hs.draft, volume=hs.volume, displacement=hs.displacement,
        wetted_surface=hs.wetted_surface, lcb=hs.lcb, lcb_over_l=hs.lcb_over_l, kb=hs.kb, bm_t=hs.bm_t,
        bm_l=hs.bm_l, cb=hs.cb, cp=hs.cp, cm=hs.cm, cwp=hs.cwp, kg=kg,
        l_over_b=hs.length_wl / hs.beam_wl if hs.beam_wl > 0 else math.inf,
        b_over_t=hs.beam_wl / hs.draft if hs.draft > 0 else math.inf,
    )
    lcg_over_l = ctx["decoded"]["lcg_over_l"]
    length_n = nominal_length(ctx, study)
    p["length_nominal"] = length_n
    p["lcg"] = hs.lcb + (0.0 if lcg_over_l is None else float(lcg_over_l)) * length_n
    s = separation(ctx, study)
    if s is not None:
        cat = catamaran_hydrostatics(hull, s * length_n, demihull=hs)
        p.update(s_over_l=s, separation=cat.separation, total_volume=cat.volume, total_wetted_surface=cat.wetted_surface,
                 gm_t=hs.kb + cat.bm_t - kg)
    else:
        p["gm_t"] = hs.kb + hs.bm_t - kg


def study_headings(study: Study) -> tuple[list[float], bool]:
    """The headings the study's objectives need (the condition's first) and whether any needs the lateral modes.

    An objective's ``heading_deg`` (a number or a list) adds its headings; the kinds of
    :data:`LATERAL_OBJECTIVES`, and any objective at a ``point`` off the centreline, need sway, roll and yaw.
    """
    headings = [float(study.condition["heading_deg"])]
    lateral = False
    for spec in study.objectives:
        for h in objective_headings(spec, study.condition):
            if h not in headings:
                headings.append(h)
        point = spec.options.get("point")
        lateral |= spec.kind in LATERAL_OBJECTIVES or (point is not None and float(point[1]) != 0.0)
    return headings, lateral


def objective_headings(spec: ObjectiveSpec, condition: dict[str, Any]) -> list[float]:
    """An objective's headings, deg: its ``heading_deg`` (number or list), else the condition's."""
    h = spec.options.get("heading_deg", condition["heading_deg"])
    return [float(v) for v in (h if isinstance(h, list) else [h])]


def _seakeeping(ctx: dict[str, Any], study: Study) -> None:
    """Strip-theory motions (Salvesen, Tuck & Faltinsen 1970) over the study's frequency band and headings.

    The seakeeping takes its lengths on the candidate's L_WL; with r = L_N / L_WL (:func:`nominal_length`)
    the study's Fn, S/L, k_yy/L and omega0 sqrt(L_N/g) become Fn sqrt(r), r S/L, r k_yy/L and
    omega0 sqrt(L_WL/g) = omega0 sqrt(L_N/g) / sqrt(r), and the accelerations omega_e^2 |eta3| L/(g A) and
    omega_e^2 |eta5| L/(g k A) are brought to L_N by the factor r (Doctors 1996 non-dimensionalises on L_N).
    Several headings (:func:`study_headings`) share the section solutions
    (:func:`hullblend.seakeeping.seakeeping_headings`); the flagged count is the largest over them.
    """
    from ..seakeeping import seakeeping_headings

    p = ctx["particulars"]
    r = nominal_length(ctx, study) / p["length_wl"]
    s = separation(ctx, study)
    f = frequency_grid(study.condition)
    headings, lateral = study_headings(study)
    v = study.vessel
    kw: dict[str, Any] = dict(
        s_over_l=None if s is None else s * r, freq_nd=f / math.sqrt(r), kyy=v["kyy"] * r, lcg=p["lcg"],
        interaction=study.condition["interaction"], n_sections=study.condition["n_sections"],
        n_segments=study.condition["n_segments"], kxx=v.get("kxx", 0.4),
        kzz=None if v.get("kzz") is None else v["kzz"] * r, roll_damping=v.get("roll_damping"),
        lateral=None if lateral else False,
    )
    if ctx["decoded"]["kg"] is not None:
        kw["kg"] = float(ctx["decoded"]["kg"])
    responses = seakeeping_headings(ctx["demihull"], froude_number(ctx, study) * math.sqrt(r), headings, **kw)
    m = responses[0]
    ctx["motions"] = m
    ctx["motions_by_heading"] = dict(zip(headings, responses))
    p["n_flagged_frequencies"] = max(int(np.asarray(x.flagged, dtype=bool).sum()) for x in responses)
    ctx["curves"] = {
        "freq_nd": f.tolist(),
        "heave_acc_nd": (r * np.asarray(m.heave_acc_nd, float)).tolist(),
        "pitch_acc_nd": (r * np.asarray(m.pitch_acc_nd, float)).tolist(),
        "heave_rao": np.asarray(m.heave_rao, float).tolist(),
        "pitch_rao": np.asarray(m.pitch_rao, float).tolist(),
    }


def _resistance(ctx: dict[str, Any], study: Study) -> None:
    """Michell wave resistance + ITTC-57 friction for the whole vessel at the objectives' Froude numbers."""
    from ..resistance import resistance

    fns = sorted({float(resistance_froude(o, study.condition) or 0.0)
                  for o in study.objectives if o.kind == "total_resistance"})
    ratio = nominal_length(ctx, study) / ctx["particulars"]["length_wl"]  # Fn and S/L on L_N, as _seakeeping
    s = separation(ctx, study)
    r = resistance(ctx["demihull"], np.array(fns) * math.sqrt(ratio), s_over_l=None if s is None else s * ratio)
    ctx["resistance"] = {f: float(v) for f, v in zip(fns, np.asarray(r.rt, float))}


register_stage(Stage("blend", _blend))
register_stage(Stage("distortion", _distortion, module_has("hullblend.effective_hull", "distort"), ("blend",)))
register_stage(Stage("hydrostatics", _hydrostatics, after=("blend",)))
register_stage(Stage("seakeeping", _seakeeping, module_has("hullblend.seakeeping", "seakeeping"), ("hydrostatics",)))
register_stage(Stage("resistance", _resistance, module_has("hullblend.resistance", "resistance"), ("hydrostatics",)))
