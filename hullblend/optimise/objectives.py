"""The built-in objective kinds and their load-time option checks.

Registered on import (``kind``: what it is):

- ``peak_heave_acc``, ``peak_pitch_acc``: peak over the band of the non-dimensional heave
  acceleration omega_e^2 |eta3| L/(g A) and pitch acceleration omega_e^2 |eta5| L/(g k A)
  (Doctors 1996, Figs 5-8);
- ``mean_heave_acc``, ``mean_pitch_acc``: their band averages (trapezoidal rule over omega0 sqrt(L/g));
- ``rms_vertical_acc`` (m/s^2) and ``msi`` (%, O'Hanlon & McCauley 1974) at a position on the
  centreline (``position`` x/L) or at a ``point = [x/L, y, z]`` (y from the centreline and z above the
  design waterline, m: a seat at the deck edge sees the roll) in the study's sea state
  (:func:`hullblend.seastate.sea_statistics`, :func:`hullblend.seastate.lateral_statistics`);
- ``rms_lateral_acc`` (m/s^2) at a ``point`` in the sea state;
- ``peak_roll``: peak over the band of the roll RAO |eta4|/(kA);
- ``peak_roll`` and the sea-state objectives take ``heading_deg`` (a number or a list; default the
  condition's): over several headings the objective is the worst (largest) value;
- ``total_resistance``: the vessel's calm-water R_T at a Froude number, N;
- the hydrostatic particulars ``wetted_surface``, ``gm_t``, ``bm_t``, ``cb``, ``cp``, ``l_over_b``, ``b_over_t``.

A band ``[low, high]`` holds the grid frequencies within ``TOL.optimise.band_edge``
of its ends.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.integrate import trapezoid

from ..conventions import TOL
from .registry import Fail, Objective, ObjectiveSpec, module_has, register_objective
from .stages import frequency_grid, objective_headings, resistance_froude
from .study import Study

__all__ = ["band_mask"]

Compute = Callable[[dict[str, Any], ObjectiveSpec, Study], float]


def band_mask(freq: np.ndarray, band: list[float] | None) -> np.ndarray:
    """The frequencies (shape (N,)) inside ``band = [low, high]`` (all when None), as a boolean mask."""
    if band is None:
        return np.ones(freq.shape, bool)
    edge = TOL.optimise.band_edge
    return (freq >= band[0] - edge) & (freq <= band[1] + edge)


def _only_options(spec: ObjectiveSpec, key: str, allowed: tuple[str, ...], fail: Fail) -> None:
    """Refuse an option of ``spec`` that its kind does not take."""
    takes = f": {', '.join(allowed)}" if allowed else " none"
    for k in spec.options:
        if k not in allowed:
            raise fail(f"{key}.{k}", f"is not an option of objective '{spec.kind}' (it takes{takes})")


# ---------------------------------------------------------------------------------------------- accelerations
def _peak(field_name: str) -> Compute:
    """Peak over the band of a curve of the seakeeping stage (on Doctors' nominal length L_N)."""
    def compute(ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
        c = ctx["curves"]
        v = np.asarray(c[field_name], float)
        sel = band_mask(np.asarray(c["freq_nd"], float), spec.options.get("band"))
        return float(np.max(v[sel]))

    return compute


def _band_mean(field_name: str) -> Compute:
    """Band average of a curve of the seakeeping stage (on Doctors' nominal length L_N)."""
    def compute(ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
        c = ctx["curves"]
        f = np.asarray(c["freq_nd"], float)
        v = np.asarray(c[field_name], float)
        sel = band_mask(f, spec.options.get("band"))
        fs, vs = f[sel], v[sel]
        return float(trapezoid(vs, fs) / (fs[-1] - fs[0])) if fs.size > 1 else float(vs.mean())

    return compute


def _check_band(spec: ObjectiveSpec, key: str, condition: dict[str, Any], vessel: dict[str, Any], fail: Fail) -> None:
    _only_options(spec, key, ("band",), fail)
    band = spec.options.get("band")
    if band is None:
        return
    a, b, _ = condition["freq_nd"]
    if not (isinstance(band, list) and len(band) == 2 and all(isinstance(v, (int, float)) for v in band)):
        raise fail(f"{key}.band", "must be [low, high] in omega0 sqrt(L/g)")
    if not band[0] < band[1]:
        raise fail(f"{key}.band", f"has reversed bounds ({band[0]:g} >= {band[1]:g})")
    if np.count_nonzero(band_mask(frequency_grid(condition), band)) < 1:
        raise fail(f"{key}.band", f"holds no frequency of condition.freq_nd ({a:g} to {b:g})")


def _worst(compute: Callable[[Any, dict[str, Any], ObjectiveSpec, Study], float]) -> Compute:
    """The largest value of ``compute(response, ...)`` over the objective's headings."""
    def over_headings(ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
        by_heading = ctx["motions_by_heading"]
        return max(compute(by_heading[h], ctx, spec, study) for h in objective_headings(spec, study.condition))

    return over_headings


def _peak_roll(resp: Any, ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
    """Peak over the band of the roll RAO |eta4|/(kA) at one heading."""
    sel = band_mask(np.asarray(ctx["curves"]["freq_nd"], float), spec.options.get("band"))
    return float(np.max(np.asarray(resp.roll_rao, float)[sel]))


def _check_headings(spec: ObjectiveSpec, key: str, fail: Fail) -> None:
    """``heading_deg``: a heading in [0, 360) or a non-empty list of them."""
    h = spec.options.get("heading_deg")
    if h is None:
        return
    values = h if isinstance(h, list) else [h]
    if not values or not all(not isinstance(v, bool) and isinstance(v, (int, float)) and 0 <= v < 360 for v in values):
        raise fail(f"{key}.heading_deg", "must be a heading in [0, 360) deg or a non-empty list of them")


def _check_band_headings(spec: ObjectiveSpec, key: str, condition: dict[str, Any], vessel: dict[str, Any],
                         fail: Fail) -> None:
    _check_band(_without(spec, "heading_deg"), key, condition, vessel, fail)
    _check_headings(spec, key, fail)


def _without(spec: ObjectiveSpec, *keys: str) -> ObjectiveSpec:
    """The spec without some options (for a check that does not know them)."""
    return ObjectiveSpec(kind=spec.kind, name=spec.name, direction=spec.direction,
                         options={k: v for k, v in spec.options.items() if k not in keys})


# ---------------------------------------------------------------------------------------------- sea state
def _sea_state(study: Study) -> Any:
    """The study's sea state as a :class:`hullblend.seastate.SeaState`."""
    from .. import seastate

    sea = study.condition["sea"]
    return seastate.SeaState(hs=sea["hs"], tp=sea.get("tp"), spectrum=sea["spectrum"], gamma=sea["gamma"])


def _point_statistics(resp: Any, ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> Any:
    """Short-term statistics at the objective's position or point, at one heading (cached per candidate).

    The response spectrum |H(omega0)|^2 S(omega0) is integrated over the wave frequency (linear
    superposition, St Denis & Pierson 1953), the same statistics ``hullblend seakeeping --sea`` prints:
    :func:`hullblend.seastate.sea_statistics` on the centreline (``position`` x/L from the aft end of
    the waterline), :func:`hullblend.seastate.lateral_statistics` at a ``point = [x/L, y, z]``.
    """
    from .. import seastate

    cache = ctx.setdefault("sea_statistics", {})
    point = spec.options.get("point")
    where = ("point", *map(float, point)) if point is not None else ("position", float(spec.options.get("position", 0.5)))
    key = (float(resp.heading_deg), where)
    if key not in cache:
        x = ctx["hydrostatics"].x_aft + where[1] * ctx["particulars"]["length_wl"]
        if point is None:
            stats = seastate.sea_statistics(resp, _sea_state(study), positions=[x]).positions[0]
            cache[key] = {"vertical": stats.rms_acceleration, "lateral": float("nan"), "msi": stats.msi_percent}
        else:
            z = resp.waterline_z + where[3]
            p = seastate.lateral_statistics(resp, _sea_state(study), [(x, where[2], z)]).points[0]
            cache[key] = {"vertical": p.rms_vertical_acceleration, "lateral": p.rms_lateral_acceleration,
                          "msi": p.msi_percent}
    return cache[key]


def _rms_vertical_acc(resp: Any, ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
    """RMS absolute vertical acceleration at the position or point, m/s^2."""
    return float(_point_statistics(resp, ctx, spec, study)["vertical"])


def _rms_lateral_acc(resp: Any, ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
    """RMS lateral acceleration at the point, m/s^2."""
    return float(_point_statistics(resp, ctx, spec, study)["lateral"])


def _msi(resp: Any, ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
    """Motion-sickness incidence at the position or point, % in 2 h (O'Hanlon & McCauley 1974)."""
    return float(_point_statistics(resp, ctx, spec, study)["msi"])


def _check_sea(spec: ObjectiveSpec, key: str, condition: dict[str, Any], vessel: dict[str, Any], fail: Fail) -> None:
    _only_options(spec, key, ("position", "point", "heading_deg"), fail)
    if condition.get("sea") is None:
        raise fail(f"{key}.kind", f"'{spec.kind}' needs a sea state: set condition.sea = {{hs = ..., tp = ...}}")
    _check_headings(spec, key, fail)
    point = spec.options.get("point")
    if point is not None:
        if "position" in spec.options:
            raise fail(f"{key}.point", "is given together with position (give one)")
        if not (isinstance(point, list) and len(point) == 3 and all(
                not isinstance(v, bool) and isinstance(v, (int, float)) and abs(v) < 1e4 for v in point)):
            raise fail(f"{key}.point", "must be [x/L from the aft end, y from the centreline (m), z above the "
                                       "waterline (m)]")
        if not 0.0 <= point[0] <= 1.0:
            raise fail(f"{key}.point", "x/L (its first entry) must lie in [0, 1]")
    elif spec.kind == "rms_lateral_acc":
        raise fail(f"{key}.point", "is needed: the lateral acceleration is at a point [x/L, y, z]")
    pos = spec.options.get("position", 0.5)
    if isinstance(pos, bool) or not isinstance(pos, (int, float)) or not 0.0 <= pos <= 1.0:
        raise fail(f"{key}.position", "must be x/L from the aft end of the waterline, in [0, 1]")
    reason = module_has("hullblend.seastate", "sea_statistics")()
    if reason:
        raise fail(f"{key}.kind", f"'{spec.kind}' cannot be computed here: {reason}")


# ---------------------------------------------------------------------------------------------- resistance
def _total_resistance(ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
    return ctx["resistance"][float(resistance_froude(spec, study.condition) or 0.0)]


def _check_resistance(spec: ObjectiveSpec, key: str, condition: dict[str, Any], vessel: dict[str, Any],
                      fail: Fail) -> None:
    _only_options(spec, key, ("fn",), fail)
    fn = resistance_froude(spec, condition)
    if fn is None:
        raise fail(f"{key}.fn", "is needed when the condition gives a speed (resistance is computed at a Froude number)")
    if isinstance(fn, bool) or not isinstance(fn, (int, float)) or not fn > 0:
        raise fail(f"{key}.fn", f"must be a Froude number > 0, got {fn!r}")


# ---------------------------------------------------------------------------------------------- hydrostatics
def _hydro(name: str) -> Compute:
    def compute(ctx: dict[str, Any], spec: ObjectiveSpec, study: Study) -> float:
        return float(ctx["particulars"][name])

    return compute


def _no_options(spec: ObjectiveSpec, key: str, condition: dict[str, Any], vessel: dict[str, Any], fail: Fail) -> None:
    _only_options(spec, key, (), fail)


for _kind, _field, _doc in (("heave_acc", "heave_acc_nd", "heave acceleration omega_e^2 |eta3| L/(g A)"),
                            ("pitch_acc", "pitch_acc_nd", "pitch acceleration omega_e^2 |eta5| L/(g k A)")):
    register_objective(Objective(f"peak_{_kind}", ("seakeeping",), _peak(_field), _check_band,
                                 f"peak over the band of the non-dimensional {_doc} (Doctors 1996, Figs 5-8)"))
    register_objective(Objective(f"mean_{_kind}", ("seakeeping",), _band_mean(_field), _check_band,
                                 f"band average (trapezoidal, over omega0 sqrt(L/g)) of the {_doc}"))
register_objective(Objective("rms_vertical_acc", ("seakeeping",), _worst(_rms_vertical_acc), _check_sea,
                             "RMS vertical acceleration at a position (x/L from aft) or point in the study's sea "
                             "state, m/s^2"))
register_objective(Objective("rms_lateral_acc", ("seakeeping",), _worst(_rms_lateral_acc), _check_sea,
                             "RMS lateral acceleration at a point [x/L, y, z] in the study's sea state, m/s^2"))
register_objective(Objective("msi", ("seakeeping",), _worst(_msi), _check_sea,
                             "motion-sickness incidence (%) at a position or point in the study's sea state"))
register_objective(Objective("peak_roll", ("seakeeping",), _worst(_peak_roll), _check_band_headings,
                             "peak over the band of the roll RAO |eta4|/(kA), the worst over its headings"))
register_objective(Objective("total_resistance", ("resistance",), _total_resistance, _check_resistance,
                             "total calm-water resistance R_T of the vessel at a Froude number, N"))
for _name in ("wetted_surface", "gm_t", "bm_t", "cb", "cp", "l_over_b", "b_over_t"):
    register_objective(Objective(_name, ("hydrostatics",), _hydro(_name), _no_options,
                                 f"hydrostatic particular {_name}"))
