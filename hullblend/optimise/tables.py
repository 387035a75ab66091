"""The tables of a study file: one parser per TOML table, each raising errors that name the key.

Every parser takes the parsed TOML (a dict) and a :class:`Checker`, validates
its table completely and returns plain values; :func:`~hullblend.optimise.study.study_from_dict`
calls them in file order and assembles the :class:`~hullblend.optimise.study.Study`.
Every error is a :class:`~hullblend.errors.HullInputError` whose one-line message
names the study and the key (``study 'x.toml': key 'ga.population' must be ...``).
Every size and magnitude a study can set has an upper limit derived from the memory and
time its largest value costs (``MAX_*`` below, the formula beside each).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .. import parents as library
from ..errors import HullInputError
from ..hydrodynamics.strips import MAX_FREQUENCIES, MAX_SECTIONS, MAX_SEGMENTS, check_strip_size
from ..resistance.michell import MIN_FROUDE
from .registry import OBJECTIVES, ObjectiveSpec, check_objective, import_plugins

__all__ = [
    "AXES",
    "Checker",
    "Gene",
    "GASettings",
    "HullTable",
    "parse_top",
    "parse_hull",
    "parse_blend",
    "parse_vessel",
    "parse_condition",
    "parse_objectives",
    "parse_constraints",
    "parse_ga",
    "NOT_IMPLEMENTED_INTERACTIONS",
    "MAX_POPULATION",
    "MAX_GENERATIONS",
    "MAX_EVALUATIONS",
    "MAX_REFINE",
    "MAX_BLEND_FACTOR",
    "MAX_LENGTH",
    "MAX_VOLUME",
    "MAX_KG",
    "MAX_FN",
    "MAX_SPEED",
    "MAX_FREQ_ND",
]

#: The blend-factor axes, in the order of a factor triple (a_x, a_y, a_z).
AXES = ("x", "y", "z")
_TOP_KEYS = {"name", "description", "plugins", "hull", "blend", "vessel", "condition", "objectives", "constraints", "ga"}
_HULL_KEYS = {"parents", "base", "fix", "length", "volume", "refine"}
_BLEND_KEYS = {"value", "min", "max", "per_axis"}
_VESSEL_KEYS = {"type", "s_over_l", "distortion", "distortion_model", "kyy", "lcg_over_l", "kg", "kxx", "kzz",
                "roll_damping"}
_CONDITION_KEYS = {
    "fn", "speed", "heading_deg", "freq_nd", "interaction", "n_sections", "n_segments", "sea", "resistance_fn",
}
_SEA_KEYS = ("hs", "tp", "spectrum", "gamma")
_OBJECTIVE_KEYS = {"kind", "name", "band", "position", "direction", "fn", "heading_deg", "point"}
_CONSTRAINT_KEYS = {
    "gm_t_min", "b_over_t_min", "b_over_t_max", "l_over_b_min", "l_over_b_max", "max_lateral_shift_max",
    "volume_change_max", "flagged_frequencies_max",
}
_GA_KEYS = {
    "population", "generations", "seed", "crossover_prob", "crossover_eta", "mutation_prob", "mutation_eta",
    "mutation_indpb", "tournament_size", "elite",
}


# ---------------------------------------------------------------------------------------------- limits
# Upper limits of what a study can ask for, each from the memory and time its largest value costs (the
# formula beside it), checked when the study is read, before anything is allocated or evaluated.
#: Most individuals per generation (ga.population). DEAP's NSGA-II non-dominated sort compares every pair of
#: the 2 P parents and offspring in Python, M (2 P)^2 comparisons per generation (1.6e7 at P = 2000, ~10 s).
MAX_POPULATION = 2000
#: Most generations (ga.generations); the evaluations' product below is the binding limit.
MAX_GENERATIONS = 10_000
#: Most evaluations of a run, ga.population x ga.generations. Time: P G t_eval / workers, t_eval ~ 0.2 s for the
#: default study (20 sections x 20 segments x 36 frequencies): 5.6 h on one core at the limit. Memory: the
#: archive holds ~5 kB per evaluation (0.5 GB) and the run keeps every record in memory (~10 kB each, 1 GB).
MAX_EVALUATIONS = 100_000
#: Most subdivisions per grid interval (hull.refine, each axis). A refined parent has
#: (r_g (n_g - 1) + 1) (r_l (n_l - 1) + 1) points (24 B each; 0.8 MB at r = 10 on the 15 x 25 library grids,
#: 8 GB at r = 1000) and every blend, cut and hydrostatic sum of an evaluation is linear in them.
MAX_REFINE = 10
#: Largest magnitude of a blend factor's bounds (blend.P.min/max). A factor a adds a times the parent's difference
#: from the base (Doctors 1996 uses -1 to 2); beyond 10 the blend is a tenfold extrapolation, not a design
#: (and 1e300 overflows the offsets).
MAX_BLEND_FACTOR = 10.0
#: Largest length and volume targets (hull.length m, hull.volume m^3): 20x the longest ship afloat, 1000x the
#: largest displacement; keep every derived quantity finite.
MAX_LENGTH, MAX_VOLUME = 10_000.0, 1e9
#: Largest KG, m above the keel (vessel.kg and its bounds): above any hull's depth; keeps GM finite.
MAX_KG = 1000.0
#: Largest Froude number (condition.fn, condition.resistance_fn, an objective's fn) and speed (condition.speed,
#: m/s): strip theory and Michell's thin-ship theory are for Fn below about 1.5 (planing begins near 1-1.5);
#: 10 keeps every wave number g / U^2 representable on the section and offsets grids.
MAX_FN, MAX_SPEED = 10.0, 300.0
#: Largest non-dimensional frequency omega0 sqrt(L/g) (condition.freq_nd): a wave of length L / (100^2 / 2 pi),
#: 1/1600 of the ship, far below what 200 sections resolve.
MAX_FREQ_ND = 100.0


@dataclass(frozen=True)
class Gene:
    """One free quantity of the genome.

    Parameters
    ----------
    name : str
        ``blend.P`` (all axes of parent P), ``blend.P.x`` (one axis), ``s_over_l``,
        ``lcg_over_l`` (LCG forward of the LCB over L) or ``kg`` (m above the keel).
    low, high : float
        Bounds (inclusive), low < high.
    """

    name: str
    low: float
    high: float


@dataclass(frozen=True)
class GASettings:
    """Genetic-algorithm settings (DEAP; SBX crossover, polynomial mutation, Deb 2001)."""

    population: int = 16
    generations: int = 8
    seed: int = 1
    crossover_prob: float = 0.9
    crossover_eta: float = 15.0
    mutation_prob: float = 0.9
    mutation_eta: float = 20.0
    mutation_indpb: float | None = None
    tournament_size: int = 2
    elite: int = 1


@dataclass(frozen=True)
class HullTable:
    """The validated ``[hull]`` table.

    Attributes
    ----------
    parents : tuple of str
        Library names or absolute hull-file paths.
    labels : tuple of str
        Short names of the parents (``[blend.LABEL]``), one per parent.
    aliases : dict
        Every way the study may name a parent (as written, or its label) -> its entry in ``parents``.
    base : str or None
        The base parent (an entry of ``parents``), or None.
    fix, length, volume, refine
        As in the study file.
    """

    parents: tuple[str, ...]
    labels: tuple[str, ...]
    aliases: dict[str, str]
    base: str | None
    fix: str
    length: float | None
    volume: float | None
    refine: tuple[int, int]


class Checker:
    """Checks of single values that raise errors naming the study (``source``) and the key."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, msg: str) -> HullInputError:
        """The error for a bad key (returned, for the caller to raise)."""
        return HullInputError(f"study '{self.source}': key '{key}' {msg}")

    def keys(self, table: dict[str, Any], key: str, allowed: set[str] | tuple[str, ...]) -> None:
        """Refuse a key of ``table`` (at ``key``) that is not in ``allowed``."""
        for k in table:
            if k not in allowed:
                raise self.fail(f"{key}.{k}" if key else k,
                                f"is not known (expected one of: {', '.join(sorted(allowed))})")

    def table(self, data: dict[str, Any], key: str, allowed: set[str]) -> dict[str, Any]:
        """The sub-table ``key`` of ``data`` (empty if absent), with only ``allowed`` keys."""
        val = data.get(key.rsplit(".", 1)[-1], {})
        if not isinstance(val, dict):
            raise self.fail(key, "must be a table")
        self.keys(val, key, allowed)
        return val

    def number(self, value: Any, key: str, low: float | None = None, high: float | None = None,
               strict_low: bool = False) -> float:
        """A finite number in [low, high] (or (low, high] with ``strict_low``)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise self.fail(key, f"must be a finite number, got {value!r}")
        v = float(value)
        if low is not None and (v < low or (strict_low and v <= low)):
            raise self.fail(key, f"must be {'>' if strict_low else '>='} {low:g}, got {v:g}")
        if high is not None and v > high:
            raise self.fail(key, f"must be <= {high:g}, got {v:g}")
        return v

    def integer(self, value: Any, key: str, low: int, high: int | None = None, why: str = "") -> int:
        """A whole number >= low (and <= high; ``why`` says what the upper limit bounds)."""
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(key, f"must be a whole number, got {value!r}")
        if value < low:
            raise self.fail(key, f"must be >= {low}, got {value}")
        if high is not None and value > high:
            raise self.fail(key, f"must be <= {high}{f' ({why})' if why else ''}, got {value}")
        return int(value)

    def choice(self, value: Any, key: str, options: tuple[str, ...]) -> str:
        """One of ``options``."""
        if value not in options:
            raise self.fail(key, f"must be one of {', '.join(options)}, got {value!r}")
        return str(value)

    def flag(self, value: Any, key: str) -> bool:
        """true or false."""
        if not isinstance(value, bool):
            raise self.fail(key, "must be true or false")
        return value

    def bounds(self, value: dict[str, Any], key: str, low: float | None = None,
               high: float | None = None) -> tuple[float, float]:
        """A ``{min, max}`` table with min < max, both in [low, high]."""
        for k in value:
            if k not in ("min", "max"):
                raise self.fail(f"{key}.{k}", "is not known (expected min, max)")
        if "min" not in value or "max" not in value:
            raise self.fail(key, "needs both 'min' and 'max'")
        lo = self.number(value["min"], f"{key}.min", low, high)
        hi = self.number(value["max"], f"{key}.max", low, high)
        if not lo < hi:
            raise self.fail(key, f"has reversed or empty bounds (min {lo:g} >= max {hi:g})")
        return lo, hi


# ---------------------------------------------------------------------------------------------- top level
def parse_top(data: dict[str, Any], ck: Checker) -> tuple[str, str, tuple[str, ...]]:
    """The top-level keys: (name, description, plugins); imports the plugins (they register objectives)."""
    ck.keys(data, "", _TOP_KEYS)
    name = str(data.get("name", Path(ck.source).stem))
    description = str(data.get("description", ""))
    plugins = data.get("plugins", [])
    if not isinstance(plugins, list) or not all(isinstance(m, str) for m in plugins):
        raise ck.fail("plugins", "must be a list of module names")
    import_plugins(tuple(plugins), ck.fail)
    return name, description, tuple(plugins)


# ---------------------------------------------------------------------------------------------- [hull]
def _label(text: str) -> str:
    """Short label of a parent: its library name, or a hull file's name without ``.hull.json``."""
    name = Path(text).name
    for suffix in (".hull.json", ".json"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return name


def _resolve_parent(text: Any, key: str, base_dir: Path, ck: Checker) -> str:
    """A parent name from the library, or a hull-file path (made absolute)."""
    if not isinstance(text, str) or not text:
        raise ck.fail(key, f"must be a parent name or a hull file, got {text!r}")
    cand = Path(text)
    if cand.suffix == ".json" or "/" in text:
        full = cand if cand.is_absolute() else (base_dir / cand)
        if not full.is_file():
            raise ck.fail(key, f"names hull file '{text}', which does not exist")
        return str(full.resolve())
    try:
        names = library.parent_names()
    except HullInputError:
        names = []
    if text not in names:
        raise ck.fail(key, f"names parent '{text}', which is not in the library (parents: {', '.join(names) or 'none'})")
    return text


def parse_hull(data: dict[str, Any], ck: Checker, base_dir: Path) -> HullTable:
    """``[hull]``: the parents (library names or hull files relative to ``base_dir``), base, fix, targets, refine."""
    hull = ck.table(data, "hull", _HULL_KEYS)
    plist = hull.get("parents")
    if not isinstance(plist, list) or not plist:
        raise ck.fail("hull.parents", "must be a non-empty list of parent names or hull files")
    parents = tuple(_resolve_parent(t, f"hull.parents[{i}]", base_dir, ck) for i, t in enumerate(plist))
    if len(set(parents)) != len(parents):
        raise ck.fail("hull.parents", "lists a parent twice")
    labels = tuple(_label(t) for t in plist)
    if len(set(labels)) != len(labels):
        raise ck.fail("hull.parents", "has two parents with one name (rename a hull file)")
    aliases = {**dict(zip(plist, parents)), **dict(zip(labels, parents))}
    base = hull.get("base")
    if base is not None:
        if base not in aliases:
            raise ck.fail("hull.base", f"names '{base}', which is not in hull.parents")
        base = aliases[base]
    fix = ck.choice(hull.get("fix", "length-displacement"), "hull.fix",
                    ("none", "beam-draft", "length-displacement", "waterline-length-displacement"))
    length = ck.number(hull["length"], "hull.length", 0.0, MAX_LENGTH, strict_low=True) if "length" in hull else None
    volume = ck.number(hull["volume"], "hull.volume", 0.0, MAX_VOLUME, strict_low=True) if "volume" in hull else None
    ref = hull.get("refine", [1, 1])
    if not (isinstance(ref, list) and len(ref) == 2):
        raise ck.fail("hull.refine", "must be [girth, longitudinal] whole numbers >= 1")
    why = "a refined grid has r_g r_l times the points: memory and time of every evaluation"
    refine = (ck.integer(ref[0], "hull.refine[0]", 1, MAX_REFINE, why),
              ck.integer(ref[1], "hull.refine[1]", 1, MAX_REFINE, why))
    return HullTable(parents=parents, labels=labels, aliases=aliases, base=base, fix=fix, length=length,
                     volume=volume, refine=refine)


# ---------------------------------------------------------------------------------------------- [blend.P]
def _blend_entry(spec: Any, key: str, label: str, ck: Checker) -> tuple[float, float, float] | list[Gene]:
    """One ``[blend.P]`` table: a fixed factor triple, or the gene(s) of its bounds."""
    if not isinstance(spec, dict):
        raise ck.fail(key, "must be a table with 'value' or 'min' and 'max'")
    ck.keys(spec, key, _BLEND_KEYS)
    if "value" in spec:
        if "min" in spec or "max" in spec:
            raise ck.fail(key, "has both 'value' and bounds")
        v = spec["value"]
        vals = v if isinstance(v, list) else [v, v, v]
        if len(vals) != 3:
            raise ck.fail(f"{key}.value", "must be a number or [ax, ay, az]")
        ax, ay, az = (ck.number(x, f"{key}.value", -MAX_BLEND_FACTOR, MAX_BLEND_FACTOR) for x in vals)
        return ax, ay, az
    lo, hi = ck.bounds({k: spec[k] for k in ("min", "max") if k in spec}, key, -MAX_BLEND_FACTOR, MAX_BLEND_FACTOR)
    if ck.flag(spec.get("per_axis", False), f"{key}.per_axis"):
        return [Gene(f"blend.{label}.{a}", lo, hi) for a in AXES]
    return [Gene(f"blend.{label}", lo, hi)]


def parse_blend(data: dict[str, Any], ck: Checker, hull: HullTable
                ) -> tuple[list[Gene], dict[str, tuple[float, float, float]]]:
    """``[blend.P]`` for every parent but the base: (genes, fixed factors {parent: (ax, ay, az)})."""
    blend = data.get("blend", {})
    if not isinstance(blend, dict):
        raise ck.fail("blend", "must be a table of parents")
    for label in blend:
        if label not in hull.aliases:
            raise ck.fail(f"blend.{label}", "names a parent that is not in hull.parents")
        if hull.aliases[label] == hull.base:
            raise ck.fail(f"blend.{label}", "is the base parent, whose factor is 1 minus the others'")
    given = {hull.aliases[k]: k for k in blend}
    genes: list[Gene] = []
    fixed: dict[str, tuple[float, float, float]] = {}
    for label, p in zip(hull.labels, hull.parents):
        if p == hull.base:
            continue
        key = f"blend.{label}"
        if p not in given:
            raise ck.fail(key, "is missing: every parent but the base needs a factor (value) or bounds (min, max)")
        entry = _blend_entry(blend[given[p]], key, label, ck)
        if isinstance(entry, list):
            genes.extend(entry)
        else:
            fixed[p] = entry
    return genes, fixed


# ---------------------------------------------------------------------------------------------- [vessel]
def parse_vessel(data: dict[str, Any], ck: Checker) -> tuple[dict[str, Any], list[Gene]]:
    """``[vessel]``: (settings, genes); a quantity given as ``{min, max}`` is a gene and None in the settings."""
    vessel_in = ck.table(data, "vessel", _VESSEL_KEYS)
    vtype = ck.choice(vessel_in.get("type", "catamaran"), "vessel.type", ("catamaran", "monohull"))
    vessel: dict[str, Any] = {"type": vtype}
    genes: list[Gene] = []
    for key, low, high, default in (("s_over_l", 0.0, 2.0, 0.3 if vtype == "catamaran" else None),
                                    ("lcg_over_l", -0.5, 0.5, None), ("kg", 0.0, MAX_KG, None)):
        val = vessel_in.get(key, default)
        if key == "s_over_l" and vtype == "monohull" and key in vessel_in:
            raise ck.fail("vessel.s_over_l", "is given for a monohull (set vessel.type = \"catamaran\")")
        if isinstance(val, dict):
            lo, hi = ck.bounds(val, f"vessel.{key}")
            ck.number(lo, f"vessel.{key}.min", low, high)
            ck.number(hi, f"vessel.{key}.max", low, high)
            if key == "s_over_l" and lo <= 0:
                raise ck.fail("vessel.s_over_l.min", "must be > 0")
            genes.append(Gene(key, lo, hi))
            vessel[key] = None
        elif val is None:
            vessel[key] = None
        else:
            vessel[key] = ck.number(val, f"vessel.{key}", low, high, strict_low=(key != "lcg_over_l"))
    distortion = ck.flag(vessel_in.get("distortion", False), "vessel.distortion")
    if distortion and vtype != "catamaran":
        raise ck.fail("vessel.distortion", "needs a catamaran (the effective-hull distortion is for demihulls)")
    vessel["distortion"] = distortion
    vessel["distortion_model"] = ck.choice(vessel_in.get("distortion_model", "thin-ship"),
                                           "vessel.distortion_model", ("thin-ship", "panel"))
    vessel["kyy"] = ck.number(vessel_in.get("kyy", 0.25), "vessel.kyy", 0.0, 2.0, strict_low=True)
    vessel["kxx"] = ck.number(vessel_in.get("kxx", 0.4), "vessel.kxx", 0.0, 2.0, strict_low=True)
    kzz = vessel_in.get("kzz")
    vessel["kzz"] = None if kzz is None else ck.number(kzz, "vessel.kzz", 0.0, 2.0, strict_low=True)
    damping = vessel_in.get("roll_damping")
    vessel["roll_damping"] = None if damping is None else ck.number(damping, "vessel.roll_damping", 0.0, 1.0)
    return vessel, genes


# ---------------------------------------------------------------------------------------------- [condition]
def _frequencies(fr: Any, ck: Checker) -> tuple[float, float, int]:
    """``condition.freq_nd = [A, B, N]``: N frequencies omega0 sqrt(L/g) from A to B."""
    if not (isinstance(fr, list) and len(fr) == 3):
        raise ck.fail("condition.freq_nd", "must be [A, B, N]: N frequencies omega0 sqrt(L/g) from A to B")
    a = ck.number(fr[0], "condition.freq_nd[0]", 0.0, MAX_FREQ_ND, strict_low=True)
    b = ck.number(fr[1], "condition.freq_nd[1]", 0.0, MAX_FREQ_ND, strict_low=True)
    n = ck.integer(fr[2], "condition.freq_nd[2]", 2, MAX_FREQUENCIES, "one solve of every section per frequency")
    if not a < b:
        raise ck.fail("condition.freq_nd", f"has reversed bounds ({a:g} >= {b:g})")
    return a, b, n


def heading(value: Any, key: str, ck: Checker) -> float:
    """A wave heading in [0, 360) deg (180 head seas, ``docs/conventions.md``)."""
    h = ck.number(value, key, 0.0, 360.0)
    if h >= 360.0:
        raise ck.fail(key, f"must be < 360 deg (0 following seas, 180 head seas), got {h:g}")
    return h


def _sea(sea: Any, ck: Checker) -> dict[str, Any] | None:
    """``condition.sea = {hs, tp, spectrum, gamma}``: the sea state (None if absent)."""
    if sea is None:
        return None
    if not isinstance(sea, dict):
        raise ck.fail("condition.sea", "must be a table {hs, tp, spectrum}")
    for k in sea:
        if k not in _SEA_KEYS:
            raise ck.fail(f"condition.sea.{k}", f"is not known (expected {', '.join(_SEA_KEYS)})")
    spectrum = ck.choice(sea.get("spectrum", "bretschneider"), "condition.sea.spectrum",
                         ("bretschneider", "ittc", "pierson-moskowitz", "jonswap"))
    if "hs" not in sea or ("tp" not in sea and spectrum != "pierson-moskowitz"):
        raise ck.fail("condition.sea", "needs 'hs' (m) and 'tp' (s)")
    return {
        "hs": ck.number(sea["hs"], "condition.sea.hs", 0.0, strict_low=True),
        "tp": ck.number(sea["tp"], "condition.sea.tp", 0.0, strict_low=True) if "tp" in sea else None,
        "spectrum": spectrum,
        "gamma": ck.number(sea.get("gamma", 3.3), "condition.sea.gamma", 1.0),
    }


#: Interaction schemes the seakeeping names but does not compute yet, refused when the study is loaded.
#: schemes the seakeeping names but does not compute yet (refused when a study loads); none at present
NOT_IMPLEMENTED_INTERACTIONS: dict[str, str] = {}


def _interaction(value: Any, ck: Checker) -> str:
    """``condition.interaction``: a scheme the seakeeping accepts (``hullblend.seakeeping.INTERACTIONS``) and computes."""
    from ..seakeeping import INTERACTIONS

    scheme = ck.choice(value, "condition.interaction", tuple(INTERACTIONS))
    if scheme in NOT_IMPLEMENTED_INTERACTIONS:
        usable = ", ".join(s for s in INTERACTIONS if s not in NOT_IMPLEMENTED_INTERACTIONS)
        raise ck.fail("condition.interaction", f"'{scheme}': {NOT_IMPLEMENTED_INTERACTIONS[scheme]} (use {usable})")
    return scheme


def parse_condition(data: dict[str, Any], ck: Checker) -> dict[str, Any]:
    """``[condition]``: speed (``fn`` or ``speed``), heading, frequencies, interaction, discretisation, sea."""
    cond_in = ck.table(data, "condition", _CONDITION_KEYS)
    condition: dict[str, Any] = {}
    if "fn" in cond_in and "speed" in cond_in:
        raise ck.fail("condition.speed", "is given together with condition.fn (give one)")
    if "speed" in cond_in:
        condition["speed"] = ck.number(cond_in["speed"], "condition.speed", 0.0, MAX_SPEED)
        condition["fn"] = None
    else:
        condition["fn"] = ck.number(cond_in.get("fn", 0.5), "condition.fn", 0.0, MAX_FN)
        condition["speed"] = None
    condition["heading_deg"] = heading(cond_in.get("heading_deg", 180.0), "condition.heading_deg", ck)
    condition["freq_nd"] = _frequencies(cond_in.get("freq_nd", [0.5, 4.0, 36]), ck)
    condition["interaction"] = _interaction(cond_in.get("interaction", "2d"), ck)
    condition["n_sections"] = ck.integer(cond_in.get("n_sections", 20), "condition.n_sections", 3, MAX_SECTIONS,
                                         "n_sections x n_freq section solves")
    condition["n_segments"] = ck.integer(cond_in.get("n_segments", 20), "condition.n_segments", 3, MAX_SEGMENTS,
                                         "a dense (4 M)^2 system per section and frequency")
    try:
        check_strip_size(condition["freq_nd"][2], condition["n_sections"], condition["n_segments"],
                         names=("condition.freq_nd[2]", "condition.n_sections", "condition.n_segments"))
    except HullInputError as exc:
        raise HullInputError(f"study '{ck.source}': {exc}") from None
    condition["sea"] = _sea(cond_in.get("sea"), ck)
    if "resistance_fn" in cond_in:
        condition["resistance_fn"] = ck.number(cond_in["resistance_fn"], "condition.resistance_fn", MIN_FROUDE, MAX_FN)
    return condition


# ---------------------------------------------------------------------------------------------- [[objectives]]
def parse_objectives(data: dict[str, Any], ck: Checker, condition: dict[str, Any], vessel: dict[str, Any]
                     ) -> tuple[ObjectiveSpec, ...]:
    """``[[objectives]]``: each a registered kind whose options and stages are checked (:func:`check_objective`)."""
    objs_in = data.get("objectives")
    if not isinstance(objs_in, list) or not objs_in:
        raise ck.fail("objectives", "must be a non-empty array of tables ([[objectives]] kind = ...)")
    objectives: list[ObjectiveSpec] = []
    for i, o in enumerate(objs_in):
        key = f"objectives[{i}]"
        if not isinstance(o, dict):
            raise ck.fail(key, "must be a table")
        ck.keys(o, key, _OBJECTIVE_KEYS)
        kind = o.get("kind")
        if kind not in OBJECTIVES:
            raise ck.fail(f"{key}.kind", f"'{kind}' is not an objective (known: {', '.join(sorted(OBJECTIVES))})")
        direction = ck.choice(o.get("direction", "min"), f"{key}.direction", ("min", "max"))
        opts = {k: v for k, v in o.items() if k not in ("kind", "name", "direction")}
        spec = ObjectiveSpec(kind=kind, name=str(o.get("name", kind)), direction=direction, options=opts)
        check_objective(spec, key, condition, vessel, ck.fail)
        if "fn" in opts:
            ck.number(opts["fn"], f"{key}.fn", MIN_FROUDE, MAX_FN)  # MIN_FROUDE: Michell's lowest
        objectives.append(spec)
    names = [o.name for o in objectives]
    if len(set(names)) != len(names):
        raise ck.fail("objectives", "has two objectives with one name (set 'name' to tell them apart)")
    return tuple(objectives)


# ---------------------------------------------------------------------------------------------- [constraints]
#: The range of each constraint (low, strictly above low): ratios are > 0, a count, a shift or a change >= 0.
_CONSTRAINT_RANGE: dict[str, tuple[float | None, bool]] = {
    "gm_t_min": (None, False), "b_over_t_min": (0.0, True), "b_over_t_max": (0.0, True),
    "l_over_b_min": (0.0, True), "l_over_b_max": (0.0, True), "max_lateral_shift_max": (0.0, False),
    "volume_change_max": (0.0, False), "flagged_frequencies_max": (0.0, False),
}


def _constraint(key: str, value: Any, ck: Checker) -> float:
    """One ``[constraints]`` limit in its range; ``flagged_frequencies_max`` a whole count >= 0."""
    if key == "flagged_frequencies_max":
        return float(ck.integer(value, f"constraints.{key}", 0))
    low, strict = _CONSTRAINT_RANGE[key]
    return ck.number(value, f"constraints.{key}", low, strict_low=strict)


def parse_constraints(data: dict[str, Any], ck: Checker, vessel: dict[str, Any]) -> dict[str, float]:
    """``[constraints]``: limit per key; a min/max pair must not be reversed; distortion limits need distortion."""
    cons_in = ck.table(data, "constraints", _CONSTRAINT_KEYS)
    constraints = {k: _constraint(k, v, ck) for k, v in cons_in.items()}
    for lo_k, hi_k in (("b_over_t_min", "b_over_t_max"), ("l_over_b_min", "l_over_b_max")):
        if lo_k in constraints and hi_k in constraints and constraints[lo_k] >= constraints[hi_k]:
            raise ck.fail(f"constraints.{lo_k}", f"is not below constraints.{hi_k} (reversed bounds)")
    if not vessel["distortion"]:
        for k in ("max_lateral_shift_max", "volume_change_max"):
            if k in constraints:
                raise ck.fail(f"constraints.{k}", "needs vessel.distortion = true")
    return constraints


# ---------------------------------------------------------------------------------------------- [ga]
def parse_ga(data: dict[str, Any], ck: Checker, overrides: dict[str, Any] | None, n_objectives: int) -> GASettings:
    """``[ga]``, with ``overrides`` (the CLI's --population, --generations, --seed; None entries ignored)."""
    ga_in = dict(ck.table(data, "ga", _GA_KEYS))
    for k, v in (overrides or {}).items():
        if v is not None:
            ga_in[k] = v
    ga = GASettings(
        population=ck.integer(ga_in.get("population", 16), "ga.population", 2, MAX_POPULATION,
                              "NSGA-II sorts M (2 P)^2 pairs per generation"),
        generations=ck.integer(ga_in.get("generations", 8), "ga.generations", 1, MAX_GENERATIONS),
        seed=ck.integer(ga_in.get("seed", 1), "ga.seed", 0),
        crossover_prob=ck.number(ga_in.get("crossover_prob", 0.9), "ga.crossover_prob", 0.0, 1.0),
        crossover_eta=ck.number(ga_in.get("crossover_eta", 15.0), "ga.crossover_eta", 0.0, strict_low=True),
        mutation_prob=ck.number(ga_in.get("mutation_prob", 0.9), "ga.mutation_prob", 0.0, 1.0),
        mutation_eta=ck.number(ga_in.get("mutation_eta", 20.0), "ga.mutation_eta", 0.0, strict_low=True),
        mutation_indpb=(ck.number(ga_in["mutation_indpb"], "ga.mutation_indpb", 0.0, 1.0)
                        if "mutation_indpb" in ga_in else None),
        tournament_size=ck.integer(ga_in.get("tournament_size", 2), "ga.tournament_size", 1),
        elite=ck.integer(ga_in.get("elite", 1), "ga.elite", 0),
    )
    if ga.population * ga.generations > MAX_EVALUATIONS:
        raise ck.fail("ga.population", f"x ga.generations = {ga.population} x {ga.generations} = "
                      f"{ga.population * ga.generations} evaluations: must be <= {MAX_EVALUATIONS} (time P G t_eval "
                      f"/ workers, ~5.6 h on one core at the limit; archive ~5 kB and memory ~10 kB per evaluation)")
    if ga.elite >= ga.population:
        raise ck.fail("ga.elite", f"must be below ga.population ({ga.population})")
    if n_objectives > 1 and ga.population % 4:
        raise ck.fail("ga.population", f"must be a multiple of 4 for NSGA-II (several objectives), got {ga.population}")
    return ga
