"""Study files: what the genetic algorithm searches, for what, under which limits.

A study is a TOML file (read with :mod:`tomllib`) validated completely *before*
any evaluation; every error is a :class:`~hullblend.errors.HullInputError`
whose one-line message names the file and the key (the CLI exits 2). The
layout (``optimise/studies/doctors-bulb.toml`` is a commented example; one
parser per table in :mod:`~hullblend.optimise.tables`)::

    name, description, plugins          top level
    [hull]       parents, base, fix, length, volume, refine
    [blend.P]    value = c  |  min, max [, per_axis]        blend factor of parent P
    [vessel]     type, s_over_l (value or {min, max}), distortion, distortion_model,
                 kyy, lcg_over_l (value or {min, max}), kg (value or {min, max}), kxx, kzz,
                 roll_damping
    [condition]  fn | speed, heading_deg, freq_nd = [A, B, N], interaction,
                 n_sections, n_segments, sea = {hs, tp, spectrum}, resistance_fn
    [[objectives]]  kind, name, band, position, point, heading_deg, direction, fn
    [constraints]   gm_t_min, b_over_t_min/max, l_over_b_min/max, ...
    [ga]         population, generations, seed, crossover_prob, crossover_eta,
                 mutation_prob, mutation_eta, mutation_indpb, tournament_size, elite

The genome is the flat vector of the free quantities (``genes``), each with
bounds; Doctors (1996) blends parents with factors that may exceed [0, 1], so
the bounds are the user's. Genomes are rounded to
``TOL.optimise.genome_decimals`` decimals before evaluation (:func:`round_genome`);
the rounded genome is the cache and archive key (:func:`genome_key`).

The studies shipped with hullblend are in ``optimise/studies/`` of a source
checkout, and in ``hullblend/_studies`` of an installed wheel (:func:`studies_dir`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..conventions import TOL
from ..errors import HullInputError
from .registry import ObjectiveSpec, load_parents
from .tables import (
    AXES,
    Checker,
    GASettings,
    Gene,
    parse_blend,
    parse_condition,
    parse_constraints,
    parse_ga,
    parse_hull,
    parse_objectives,
    parse_top,
    parse_vessel,
)

__all__ = [
    "Gene",
    "ObjectiveSpec",
    "GASettings",
    "Study",
    "load_study",
    "study_from_dict",
    "default_study_path",
    "studies_dir",
    "round_genome",
    "genome_key",
]


#: Largest study file read, bytes: a study is a few kB of settings; the TOML parser holds the whole text.
MAX_STUDY_BYTES = 1_000_000


def studies_dir() -> Path:
    """The folder of the studies shipped with hullblend (source checkout or installed package)."""
    here = Path(__file__).resolve().parent.parent  # the hullblend package
    for cand in (here.parent / "optimise" / "studies", here / "_studies"):
        if cand.is_dir() and any(cand.glob("*.toml")):
            return cand
    raise HullInputError("the packaged studies were not found (no optimise/studies/*.toml)")


def default_study_path() -> Path:
    """Path of the default study, Doctors' platypus-bow problem (``doctors-bulb.toml`` in :func:`studies_dir`)."""
    return studies_dir() / "doctors-bulb.toml"


def round_genome(genome: np.ndarray | list[float]) -> np.ndarray:
    """The genome rounded to ``TOL.optimise.genome_decimals`` decimals (what is evaluated and cached)."""
    return np.round(np.asarray(genome, dtype=float), TOL.optimise.genome_decimals) + 0.0  # +0.0: no negative zeros


def genome_key(genome: np.ndarray | list[float]) -> str:
    """Cache/archive key of a genome: its rounded values, comma-separated."""
    return ",".join(f"{v:.{TOL.optimise.genome_decimals}f}" for v in round_genome(genome))


@dataclass(frozen=True)
class Study:
    """A validated study (picklable, so it travels to worker processes and Dask workers).

    Attributes
    ----------
    parents : tuple of str
        Parent names or hull-file paths (resolved to absolute paths).
    base : str or None
        The parent whose factor is 1 minus the sum of the others (per axis), as in
        Doctors' mergers "Parent 1 + alpha (Parent 4 - Parent 1)"; None: every parent has a factor.
    fixed_factors : dict
        Parent -> (ax, ay, az) for parents that are not genes.
    genes : tuple of Gene
    vessel, condition, constraints : dict
        Validated settings (see the module docstring).
    objectives : tuple of ObjectiveSpec
    ga : GASettings
    """

    name: str
    description: str
    source: str
    parents: tuple[str, ...]
    base: str | None
    fix: str
    length: float | None
    volume: float | None
    refine: tuple[int, int]
    fixed_factors: dict[str, tuple[float, float, float]]
    genes: tuple[Gene, ...]
    vessel: dict[str, Any]
    condition: dict[str, Any]
    objectives: tuple[ObjectiveSpec, ...]
    constraints: dict[str, float]
    ga: GASettings
    plugins: tuple[str, ...] = ()
    parent_labels: tuple[str, ...] = ()
    raw: dict[str, Any] = field(default_factory=dict, repr=False)

    # ------------------------------------------------------------------ genome
    @property
    def n_genes(self) -> int:
        """Length of the genome."""
        return len(self.genes)

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper gene bounds, each shape (n_genes,)."""
        return (np.array([g.low for g in self.genes]), np.array([g.high for g in self.genes]))

    @property
    def catamaran(self) -> bool:
        """True for a catamaran study (the hull is the port demihull)."""
        return self.vessel["type"] == "catamaran"

    @property
    def multi_objective(self) -> bool:
        """True when the study has several objectives (NSGA-II)."""
        return len(self.objectives) > 1

    def decode(self, genome: np.ndarray | list[float]) -> dict[str, Any]:
        """Genome -> blend factors (n_parents, 3) and the vessel quantities.

        Parameters
        ----------
        genome : array_like, shape (n_genes,)

        Returns
        -------
        dict
            ``alpha`` (n_parents, 3) in the order of :attr:`parents`; ``s_over_l``,
            ``lcg_over_l``, ``kg`` (None where the study leaves them to the defaults).
        """
        g = np.asarray(genome, dtype=float)
        if g.shape != (self.n_genes,):
            raise HullInputError(f"genome of length {g.size}, the study has {self.n_genes} genes")
        values = {gene.name: float(v) for gene, v in zip(self.genes, g)}
        alpha = np.zeros((len(self.parents), 3))
        labels = self.parent_labels or self.parents
        for k, (p, lab) in enumerate(zip(self.parents, labels)):
            if p == self.base:
                continue
            if p in self.fixed_factors:
                alpha[k] = self.fixed_factors[p]
            elif f"blend.{lab}" in values:
                alpha[k] = values[f"blend.{lab}"]
            else:
                alpha[k] = [values[f"blend.{lab}.{a}"] for a in AXES]
        if self.base is not None:
            kb = self.parents.index(self.base)
            alpha[kb] = 1.0 - alpha.sum(axis=0)
        out: dict[str, Any] = {"alpha": alpha}
        for key in ("s_over_l", "lcg_over_l", "kg"):
            out[key] = values.get(key, self.vessel.get(key))
        return out

    def parent_genomes(self) -> list[tuple[str, np.ndarray]]:
        """The genome of each parent alone (its factor 1, the others' 0) that lies inside the gene bounds.

        The base design comes first: the base parent (every blend gene 0), or the first parent
        when the study has no base; then the other parents in their order. A vessel gene takes
        the middle of its bounds. A parent whose genome would leave the bounds, or that fixed
        factors of other parents keep from standing alone, is left out.

        Returns
        -------
        list of (label, genome)
            ``label`` is the parent's label; ``genome`` is rounded (:func:`round_genome`), shape (n_genes,).
        """
        labels = self.parent_labels or self.parents
        first = self.base if self.base is not None else self.parents[0]
        order = [first] + [p for p in self.parents if p != first]
        low, high = self.bounds
        out: list[tuple[str, np.ndarray]] = []
        for p in order:
            if any(q != p and any(f) for q, f in self.fixed_factors.items()) or (
                    p in self.fixed_factors and tuple(self.fixed_factors[p]) != (1.0, 1.0, 1.0)):
                continue
            lab = labels[self.parents.index(p)]
            own = {f"blend.{lab}"} | {f"blend.{lab}.{a}" for a in AXES}
            g = np.array([(1.0 if gene.name in own else 0.0) if gene.name.startswith("blend.")
                          else 0.5 * (gene.low + gene.high) for gene in self.genes])
            if np.all(g >= low) and np.all(g <= high):
                out.append((lab, round_genome(g)))
        return out

    def _parent_geometry(self) -> list[str]:
        """SHA-256 of each parent's grid and waterline, in the order of :attr:`parents`."""
        return [hashlib.sha256(np.ascontiguousarray(h.points).tobytes() + repr(h.waterline_z).encode()).hexdigest()
                for h in load_parents(self.parents)]

    def fingerprint(self) -> str:
        """SHA-256 of everything that changes an evaluation (not the GA settings), for the archive."""
        payload = {k: v for k, v in self.raw.items() if k not in ("ga", "name", "description")}
        # the parents' geometry too: a changed parent file invalidates the archived evaluations
        payload["parent_geometry"] = self._parent_geometry()
        text = json.dumps(payload, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()

    def settings(self) -> dict[str, Any]:
        """Every validated setting that changes the run's results, flat: dotted study key -> JSON value.

        The values are the validated ones (defaults filled in), so writing a default out changes
        nothing. Left out: ``name``, ``description`` and ``ga.generations`` (more generations
        extend a run: its first generations are the same), and whatever is not a study key
        (workers, scheduler, progress bar). ``hull.parent_geometry[i]`` is the SHA-256 of parent
        i's grid. The archive stores this dict; ``--resume`` compares it key by key
        (:meth:`~hullblend.optimise.archive.Archive.check_settings`).
        """
        labels = self.parent_labels or self.parents
        ga = {k: v for k, v in dataclasses.asdict(self.ga).items() if k != "generations"}
        tree = {
            "plugins": list(self.plugins),
            "hull": {"parents": list(self.parents), "base": self.base, "fix": self.fix, "length": self.length,
                     "volume": self.volume, "refine": list(self.refine),
                     "parent_geometry": dict(zip(labels, self._parent_geometry()))},
            "blend": {**{labels[self.parents.index(p)]: {"value": list(f)} for p, f in self.fixed_factors.items()},
                      **{g.name[len("blend."):]: {"min": g.low, "max": g.high}
                         for g in self.genes if g.name.startswith("blend.")}},
            "vessel": {**self.vessel, **{g.name: {"min": g.low, "max": g.high}
                                         for g in self.genes if not g.name.startswith("blend.")}},
            "condition": self.condition,
            "objectives": [{"kind": o.kind, "name": o.name, "direction": o.direction, **o.options}
                           for o in self.objectives],
            "constraints": self.constraints,
            "ga": ga,
        }
        return _flat(json.loads(json.dumps(tree, default=str)))


def _flat(value: Any, key: str = "") -> dict[str, Any]:
    """A nested JSON value as {dotted key: leaf}; tables give ``a.b``, arrays of tables ``a[i].b``."""
    if isinstance(value, dict):
        out: dict[str, Any] = {}
        for k, v in value.items():
            out.update(_flat(v, f"{key}.{k}" if key else str(k)))
        return out
    if isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
        out = {}
        for i, v in enumerate(value):
            out.update(_flat(v, f"{key}[{i}]"))
        return out
    return {key: value}


# ---------------------------------------------------------------------- loading
def load_study(path: str | Path | None = None, overrides: dict[str, Any] | None = None) -> Study:
    """Read and validate a study file.

    Parameters
    ----------
    path : str or Path, optional
        The TOML file; None: the default study (:func:`default_study_path`).
    overrides : dict, optional
        GA settings that replace the file's (``population``, ``generations``, ``seed``),
        as the CLI flags do.

    Returns
    -------
    Study

    Raises
    ------
    HullInputError
        A missing or unreadable file, bad TOML, or any invalid key (the message names it).
    """
    p = default_study_path() if path is None else Path(path)
    if p.is_dir():
        raise HullInputError(f"study '{p}': is a folder, not a study file")
    if not p.is_file():
        raise HullInputError(f"study '{p}': no such file")
    if p.stat().st_size > MAX_STUDY_BYTES:
        raise HullInputError(f"study '{p}': {p.stat().st_size} bytes, more than a study file's limit of "
                             f"{MAX_STUDY_BYTES} (a study is a few kB of settings)")
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise HullInputError(f"study '{p}': not valid TOML ({exc})") from None
    except RecursionError:
        raise HullInputError(f"study '{p}': not valid TOML (arrays or tables nested too deep)") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise HullInputError(f"study '{p}': cannot be read ({exc})") from None
    return study_from_dict(data, source=str(p), base_dir=p.parent, overrides=overrides)


def study_from_dict(data: dict[str, Any], source: str = "study", base_dir: str | Path = ".",
                    overrides: dict[str, Any] | None = None) -> Study:
    """Validate a study given as a dictionary (the parsed TOML), table by table; see :func:`load_study`.

    Parameters
    ----------
    data : dict
        The parsed TOML.
    source : str
        The study's name in error messages (its file).
    base_dir : str or Path
        Hull-file parents are relative to this folder (the study file's).
    overrides : dict, optional
        GA settings that replace the study's.
    """
    ck = Checker(source)
    name, description, plugins = parse_top(data, ck)
    hull = parse_hull(data, ck, Path(base_dir))
    genes, fixed = parse_blend(data, ck, hull)
    vessel, vessel_genes = parse_vessel(data, ck)
    genes += vessel_genes
    if not genes:
        raise ck.fail("blend", "gives no free gene: give at least one parent bounds (min, max) or a vessel gene")
    condition = parse_condition(data, ck)
    objectives = parse_objectives(data, ck, condition, vessel)
    constraints = parse_constraints(data, ck, vessel)
    ga = parse_ga(data, ck, overrides, len(objectives))
    raw = json.loads(json.dumps(data, default=str))
    raw["hull"]["parents"] = list(hull.parents)
    return Study(
        name=name, description=description, source=source, parents=hull.parents, base=hull.base, fix=hull.fix,
        length=hull.length, volume=hull.volume, refine=hull.refine, fixed_factors=fixed, genes=tuple(genes),
        vessel=vessel, condition=condition, objectives=objectives, constraints=constraints, ga=ga,
        plugins=plugins, parent_labels=hull.labels, raw=raw,
    )
