"""The SQLite archive of a run: every evaluation, as it completes, and every generation.

Each evaluation is committed on its own as soon as it arrives, so a run killed
at any moment (even SIGKILL) loses at most the evaluations still in flight;
``--resume`` replays the GA from its seed and looks every genome up here before
evaluating it, so nothing is lost and nothing is evaluated twice. The archive
records the study's fingerprint; resuming with a study that evaluates
differently, or from a file that is not a readable archive, is refused
(:class:`~hullblend.errors.HullInputError`, exit 2) and the file is left as it is.

Tables
------
``meta(key, value)``: format, version, study fingerprint, study name, seed, code
(:func:`~hullblend.optimise.runner.code_fingerprint`), settings (the study's validated settings,
flat JSON: :meth:`~hullblend.optimise.study.Study.settings`; ``--resume`` names the first changed key).
``evaluations``: one row per distinct genome: key, generation first asked for,
genome, ok, failure, objectives, constraints, particulars, stage_times, curves
(JSON text), elapsed (s), created (unix time).
``generations``: one row per completed generation: the numpy RNG state at its
start, the population's keys, best and mean of the first objective, counts.
"""

from __future__ import annotations

import json
import math
import sqlite3
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from ..errors import HullInputError

__all__ = ["Archive", "ARCHIVE_NAME", "ARCHIVE_FORMAT", "to_json", "as_archived", "settings_change"]

#: File name of the archive inside RUNDIR.
ARCHIVE_NAME = "archive.sqlite"
#: Value of meta 'format'.
ARCHIVE_FORMAT = "hullblend-optimise-archive"
_VERSION = "1"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evaluations (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    key TEXT NOT NULL UNIQUE,
    generation INTEGER NOT NULL,
    genome TEXT NOT NULL,
    ok INTEGER NOT NULL,
    failure TEXT,
    objectives TEXT NOT NULL,
    constraints TEXT NOT NULL,
    particulars TEXT NOT NULL,
    stage_times TEXT NOT NULL,
    curves TEXT,
    elapsed REAL NOT NULL,
    created REAL NOT NULL
);
CREATE TABLE IF NOT EXISTS generations (
    generation INTEGER PRIMARY KEY,
    rng_state TEXT NOT NULL,
    population TEXT NOT NULL,
    best REAL,
    mean REAL,
    n_new INTEGER NOT NULL,
    n_cached INTEGER NOT NULL,
    n_failed INTEGER NOT NULL,
    best_key TEXT,
    stats TEXT NOT NULL,
    created REAL NOT NULL
);
"""

_JSON_FIELDS = ("genome", "objectives", "constraints", "particulars", "stage_times", "curves")


def to_json(obj: Any) -> str:
    """JSON text of a record or one of its fields as the archive stores it (non-finite floats as null, keys sorted)."""

    def clean(v: Any) -> Any:
        if isinstance(v, float) and not math.isfinite(v):
            return None
        if isinstance(v, dict):
            return {k: clean(x) for k, x in v.items()}
        if isinstance(v, (list, tuple)):
            return [clean(x) for x in v]
        return v

    return json.dumps(clean(obj), sort_keys=True)


def as_archived(record: dict[str, Any]) -> dict[str, Any]:
    """The record as the archive returns it (JSON round trip), so fresh and archived records act the same."""
    out = json.loads(to_json(record))
    out["ok"] = bool(out["ok"])
    return out


_UNSET = object()


def settings_change(old: dict[str, Any], new: dict[str, Any]) -> str | None:
    """The first study key whose value differs between two flat settings dicts, as one phrase; None if none.

    Keys are taken in the order of ``new`` (the study file's), then those only in ``old``;
    a key present on one side only shows as "(unset)" on the other.
    """
    def shown(v: Any) -> str:
        return "(unset)" if v is _UNSET else json.dumps(v)

    for k in list(new) + [k for k in old if k not in new]:
        a, b = old.get(k, _UNSET), new.get(k, _UNSET)
        if a != b:
            return f"study key '{k}' changed from {shown(a)} to {shown(b)}"
    return None


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _row_problem(rec: dict[str, Any], n_genes: int, key_of: Callable[[list[float]], str]) -> str | None:
    """What is wrong with one decoded evaluation row (see :meth:`Archive.checked_evaluations`); None if nothing."""
    g = rec["genome"]
    if not isinstance(g, list) or len(g) != n_genes:
        size = len(g) if isinstance(g, list) else type(g).__name__
        return f"field 'genome' must be a list of {n_genes} numbers, got {size}"
    if not all(_is_number(v) for v in g):
        return f"field 'genome' must hold finite numbers, got {next(v for v in g if not _is_number(v))!r}"
    if key_of(g) != rec["key"]:
        return f"field 'genome' {g} does not give the row's key"
    if rec["ok"] not in (0, 1):
        return f"field 'ok' must be 0 or 1, got {rec['ok']!r}"
    if rec["failure"] is not None and not isinstance(rec["failure"], str):
        return "field 'failure' must be a text or null"
    if not isinstance(rec["generation"], int) or rec["generation"] < 0:
        return f"field 'generation' must be a whole number >= 0, got {rec['generation']!r}"
    obj = rec["objectives"]
    if not isinstance(obj, dict) or not all(v is None or _is_number(v) for v in obj.values()):
        return "field 'objectives' must be a table of numbers (or null)"
    if rec["ok"] and any(v is None for v in obj.values()):
        return "field 'objectives' has a null value in a valid record"
    for f in ("constraints", "particulars", "stage_times"):
        if not isinstance(rec[f], dict):
            return f"field '{f}' must be a table"
    return None


_STATE_KEYS = {"bit_generator", "state", "has_uint32", "uinteger"}


def _state_problem(state: Any, expected: dict[str, Any] | None) -> str | None:
    """What is wrong with a stored RNG state (numpy's ``bit_generator.state`` in the archive's form)."""
    if not isinstance(state, dict) or set(state) != _STATE_KEYS:
        return f"rng_state is not a numpy generator state (keys {', '.join(sorted(_STATE_KEYS))})"
    inner = state["state"]
    if not isinstance(state["bit_generator"], str) or not isinstance(inner, dict) or not inner or not all(
            isinstance(v, int) and not isinstance(v, bool) for v in inner.values()):
        return "rng_state is not a numpy generator state (bit_generator a name, state a table of integers)"
    if expected is not None and state != expected:
        return "rng_state is not the one the study's seed gives at generation 0"
    return None


class Archive:
    """An open run archive (one SQLite file; use as a context manager).

    Parameters
    ----------
    path : str or Path
        The SQLite file.
    fingerprint : str
        The study's :meth:`~hullblend.optimise.study.Study.fingerprint`.
    resume : bool
        Continue an existing archive (it must match the study); otherwise the
        file must not exist yet.
    meta : dict, optional
        Extra meta entries written into a new archive (study name, seed).
    settings : dict, optional
        The study's :meth:`~hullblend.optimise.study.Study.settings` (flat dotted keys): stored in a
        new archive (meta 'settings'); on resume compared key by key with the stored ones, and a
        changed key refused naming it (the fingerprint decides for an archive without them).
    """

    def __init__(self, path: str | Path, fingerprint: str, resume: bool = False,
                 meta: dict[str, str] | None = None, settings: dict[str, Any] | None = None) -> None:
        self.path = Path(path)
        exists = self.path.exists() and self.path.stat().st_size > 0
        if exists and not resume:
            raise HullInputError(
                f"archive '{self.path}' already exists: pass --resume to continue that run, or choose another -o RUNDIR")
        try:
            self._con = sqlite3.connect(str(self.path), timeout=30.0, isolation_level=None)
            if exists:
                self._check(fingerprint, settings)
            else:
                self._con.execute("PRAGMA journal_mode=WAL")
                self._con.executescript(_SCHEMA)
                rows = {"format": ARCHIVE_FORMAT, "version": _VERSION, "fingerprint": fingerprint, **(meta or {})}
                if settings is not None:
                    rows["settings"] = to_json(settings)
                with self._con:
                    self._con.execute("BEGIN")
                    self._con.executemany("INSERT INTO meta VALUES (?, ?)", [(k, str(v)) for k, v in rows.items()])
        except sqlite3.DatabaseError as exc:
            self._safe_close()
            raise HullInputError(f"archive '{self.path}' is corrupt or not a run archive ({exc}); it was left as it is") \
                from None

    def _safe_close(self) -> None:
        try:
            self._con.close()
        except Exception:  # noqa: BLE001 - closing a broken connection
            pass

    def _check(self, fingerprint: str, settings: dict[str, Any] | None) -> None:
        ok = self._con.execute("PRAGMA integrity_check").fetchone()
        if not ok or ok[0] != "ok":
            raise sqlite3.DatabaseError(f"integrity check: {ok[0] if ok else 'no answer'}")
        try:
            meta = dict(self._con.execute("SELECT key, value FROM meta").fetchall())
            self._con.execute("SELECT count(*) FROM evaluations").fetchone()
            self._con.execute("SELECT count(*) FROM generations").fetchone()
        except sqlite3.OperationalError as exc:
            raise sqlite3.DatabaseError(str(exc)) from None
        if meta.get("format") != ARCHIVE_FORMAT:
            raise sqlite3.DatabaseError(f"meta 'format' is {meta.get('format')!r}, not {ARCHIVE_FORMAT!r}")
        if settings is not None and "settings" in meta:
            try:
                stored = json.loads(meta["settings"])
            except json.JSONDecodeError as exc:
                raise sqlite3.DatabaseError(f"meta 'settings' is not valid JSON ({exc})") from None
            if not isinstance(stored, dict):
                raise sqlite3.DatabaseError("meta 'settings' is not a table of study keys")
            change = settings_change(stored, json.loads(to_json(settings)))
            if change:
                raise HullInputError(f"{change} since the run in '{self.path.parent}' started; "
                                     "--resume needs the run's own settings")
            return  # the validated settings decide (a default written out changes no evaluation)
        if meta.get("fingerprint") != fingerprint:
            raise HullInputError(
                f"archive '{self.path}' was written by a different study (its settings other than [ga] changed); "
                "--resume needs the same study")

    # ------------------------------------------------------------------ context
    def __enter__(self) -> Archive:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        """Close the file."""
        self._safe_close()

    # ------------------------------------------------------------- evaluations
    def add_evaluation(self, record: dict[str, Any], generation: int) -> bool:
        """Store one evaluation record (committed at once); False if its key was already there."""
        vals = (record["key"], int(generation), to_json(record["genome"]), int(bool(record["ok"])), record["failure"],
                to_json(record["objectives"]), to_json(record["constraints"]), to_json(record["particulars"]),
                to_json(record["stage_times"]), to_json(record.get("curves")), float(record.get("elapsed", 0.0)),
                time.time())
        try:
            with self._con:
                self._con.execute("BEGIN IMMEDIATE")
                cur = self._con.execute(
                    "INSERT OR IGNORE INTO evaluations (key, generation, genome, ok, failure, objectives, constraints, "
                    "particulars, stage_times, curves, elapsed, created) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    vals)
            return cur.rowcount == 1
        except sqlite3.DatabaseError as exc:
            raise HullInputError(f"archive '{self.path}': cannot write ({exc})") from None

    def evaluations(self) -> Iterator[dict[str, Any]]:
        """All stored evaluation records, in the order they were stored."""
        cur = self._con.execute(
            "SELECT key, generation, genome, ok, failure, objectives, constraints, particulars, stage_times, curves, "
            "elapsed, created FROM evaluations ORDER BY id")
        for row in cur:
            rec = dict(zip(("key", "generation", "genome", "ok", "failure", "objectives", "constraints", "particulars",
                            "stage_times", "curves", "elapsed", "created"), row))
            for f in _JSON_FIELDS:
                rec[f] = json.loads(rec[f]) if rec[f] is not None else None
            rec["ok"] = bool(rec["ok"])
            yield rec

    def checked_evaluations(self, n_genes: int, key_of: Callable[[list[float]], str]) -> list[dict[str, Any]]:
        """Every stored evaluation, each row checked before a resumed run trusts it.

        A row must hold valid JSON in its JSON fields, a genome of ``n_genes`` finite numbers whose
        ``key_of`` is the row's key, ok 0 or 1, a failure text (or null) and objectives
        ``{name: number or null}``.

        Raises
        ------
        HullInputError
            One line naming the archive, the row (its id and key) and the field; the file is left as it is.
        """
        out: list[dict[str, Any]] = []
        cur = self._con.execute(
            "SELECT id, key, generation, genome, ok, failure, objectives, constraints, particulars, stage_times, "
            "curves, elapsed, created FROM evaluations ORDER BY id")
        for row in cur:
            rec = dict(zip(("id", "key", "generation", "genome", "ok", "failure", "objectives", "constraints",
                            "particulars", "stage_times", "curves", "elapsed", "created"), row))
            where = f"archive '{self.path}': evaluation row {rec.pop('id')} (key {str(rec['key'])[:40]!r})"
            for f in _JSON_FIELDS:
                try:
                    rec[f] = json.loads(rec[f]) if rec[f] is not None else None
                except (TypeError, ValueError, RecursionError) as exc:
                    raise HullInputError(f"{where}: field '{f}' is not valid JSON ({str(exc)[:60]}); "
                                         "the archive was altered: start a new RUNDIR") from None
            problem = _row_problem(rec, n_genes, key_of)
            if problem:
                raise HullInputError(f"{where}: {problem}; the archive was altered: start a new RUNDIR")
            rec["ok"] = bool(rec["ok"])
            out.append(rec)
        return out

    def check_generations(self, first_state: dict[str, Any]) -> None:
        """Check every stored generation row: JSON fields, a numpy RNG state, a population of keys.

        ``first_state`` is the RNG state the study's seed gives at generation 0 (a resumed run
        replays from it): a stored generation 0 with another state was not written by this run.

        Raises
        ------
        HullInputError
            One line naming the archive, the generation and the field.
        """
        cur = self._con.execute("SELECT generation, rng_state, population, stats FROM generations ORDER BY generation")
        for gen, state, pop, stats in cur:
            where = f"archive '{self.path}': generation row {gen}"
            try:
                state, pop, stats = json.loads(state), json.loads(pop), json.loads(stats)
            except (TypeError, ValueError, RecursionError) as exc:
                raise HullInputError(f"{where}: not valid JSON ({str(exc)[:60]}); the archive was altered: "
                                     "start a new RUNDIR") from None
            problem = _state_problem(state, first_state if gen == 0 else None)
            if not isinstance(gen, int) or gen < 0:
                problem = f"generation {gen!r} is not a whole number >= 0"
            elif not (isinstance(pop, list) and all(isinstance(k, str) for k in pop)):
                problem = "population is not a list of genome keys"
            elif not isinstance(stats, dict):
                problem = "stats is not a table"
            if problem:
                raise HullInputError(f"{where}: {problem}; the archive was altered: start a new RUNDIR")

    def count(self) -> int:
        """Number of stored evaluations."""
        return int(self._con.execute("SELECT count(*) FROM evaluations").fetchone()[0])

    # ------------------------------------------------------------- generations
    def add_generation(self, generation: int, rng_state: dict[str, Any], population: list[str],
                       stats: dict[str, Any]) -> None:
        """Store (or replace, on a replay) one finished generation's row."""
        with self._con:
            self._con.execute("BEGIN IMMEDIATE")
            self._con.execute(
                "INSERT OR REPLACE INTO generations (generation, rng_state, population, best, mean, n_new, n_cached, "
                "n_failed, best_key, stats, created) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (int(generation), to_json(rng_state), to_json(population), stats.get("best"), stats.get("mean"),
                 int(stats.get("n_new", 0)), int(stats.get("n_cached", 0)), int(stats.get("n_failed", 0)),
                 stats.get("best_key"), to_json(stats), time.time()))

    def generations(self) -> list[dict[str, Any]]:
        """All stored generation rows (dicts with the JSON fields decoded), by generation."""
        cur = self._con.execute("SELECT generation, rng_state, population, stats FROM generations ORDER BY generation")
        return [{"generation": g, "rng_state": json.loads(r), "population": json.loads(p), "stats": json.loads(s)}
                for g, r, p, s in cur]

    def meta(self) -> dict[str, str]:
        """The meta table."""
        return dict(self._con.execute("SELECT key, value FROM meta").fetchall())
