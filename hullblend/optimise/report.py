"""What a run leaves in RUNDIR besides the archive.

``best.hull.json`` (the analysed best (demi)hull), ``best-offsets.txt`` (the
yard's offset table, :func:`hullblend.export.write_offsets`), ``history.csv``
(one row per generation), ``summary.json`` (the best design, its objectives
against the first parent's, and the contribution of the bulbs and of the
effective-hull distortion), the figures (``convergence.png``, ``pareto.png``,
``body-plans.png``, ``responses.png``) and a self-contained ``report.html``
(figures embedded as base64 PNG).

The comparison base is the first parent of the study blended alone (factor 1),
at the same fixed length and displacement, separation and centre of gravity
as the best design: Doctors' "base vessel" (Doctors 1996, Figures 5-8).
"""

from __future__ import annotations

import base64
import csv
import dataclasses
import html
import io
import json
import logging
from pathlib import Path
from typing import Any

import numpy as np

from ..conventions import TOL
from ..geometry import Hull, atomic_write_text, write_hull
from .archive import ARCHIVE_NAME, Archive
from .front import base_key, converged, improvements
from .pipeline import STAGES, build_candidate, evaluate, stages_for
from .runner import RunResult
from .study import Study

log = logging.getLogger(__name__)

__all__ = ["write_outputs", "reference_decoded", "contributions", "PARTICULARS", "particular_scope"]

#: What each particular of a design refers to, and its unit. ``demihull``: the (demi)hull's own
#: hydrostatics (one hull of a catamaran); ``catamaran``: the two hulls together (GM_T about the
#: catamaran's centreplane, totals, the spacing); ``vessel``: the loading and the response (G, the
#: flagged frequencies), the same for a monohull; ``study``: the study's nominal length L_N.
PARTICULARS: dict[str, tuple[str, str]] = {
    **dict.fromkeys(("length_wl", "length_wetted", "beam_wl", "draft", "lcb", "kb", "bm_t", "bm_l",
                     "max_lateral_shift"), ("demihull", "m")),
    "volume": ("demihull", "m^3"), "displacement": ("demihull", "kg"), "wetted_surface": ("demihull", "m^2"),
    **dict.fromkeys(("lcb_over_l", "cb", "cp", "cm", "cwp", "l_over_b", "b_over_t"), ("demihull", "-")),
    "volume_change": ("demihull", "fraction"),
    "gm_t": ("catamaran", "m"), "s_over_l": ("catamaran", "-"), "separation": ("catamaran", "m"),
    "total_volume": ("catamaran", "m^3"), "total_wetted_surface": ("catamaran", "m^2"),
    "kg": ("vessel", "m"), "lcg": ("vessel", "m"), "n_flagged_frequencies": ("vessel", "count"),
    "length_nominal": ("study", "m"),
}


def particular_scope(key: str, catamaran: bool) -> tuple[str, str]:
    """(what ``key`` refers to, its unit): see :data:`PARTICULARS`; for a monohull "demihull" and
    "catamaran" both read "hull" (GM_T is then the hull's own); unknown keys (a plugin's) give ("", "")."""
    scope, unit = PARTICULARS.get(key, ("", ""))
    if not catamaran and scope in ("demihull", "catamaran"):
        scope = "hull"
    return scope, unit


def _labelled(key: str, catamaran: bool) -> str:
    """``key (what it refers to, unit)`` for a table row."""
    scope, unit = particular_scope(key, catamaran)
    return f"{key} ({', '.join(v for v in (scope, unit) if v)})" if scope or unit else key


def reference_decoded(study: Study, best_decoded: dict[str, Any] | None = None, parent_index: int = 0) -> dict[str, Any]:
    """Decoded quantities of a parent alone (factor 1 on every axis), with the best design's vessel settings."""
    alpha = np.zeros((len(study.parents), 3))
    alpha[parent_index] = 1.0
    dec = {"alpha": alpha, "s_over_l": study.vessel.get("s_over_l"), "lcg_over_l": study.vessel.get("lcg_over_l"),
           "kg": study.vessel.get("kg")}
    if best_decoded is not None:
        for k in ("s_over_l", "lcg_over_l", "kg"):
            dec[k] = best_decoded.get(k)
    return dec


def _with_distortion(study: Study, on: bool) -> Study:
    return dataclasses.replace(study, vessel={**study.vessel, "distortion": on})


def contributions(study: Study, genome: list[float]) -> list[dict[str, Any]]:
    """Objectives of the base design (the first parent alone) and of the chosen blend, with and without distortion.

    Returns one row per variant (``design``, ``distortion``, ``objectives``, ``ok``,
    ``failure``); the distortion rows only for a catamaran whose distortion stage
    can run here. Shows how much the bulbs (blend vs parent) and the
    effective-hull distortion (on vs off) each contribute.
    """
    best_dec = study.decode(genome)
    rows = []
    flags = [False]
    if study.catamaran and STAGES["distortion"].available() is None:
        flags.append(True)
    for design, dec in (("base design", reference_decoded(study, best_decoded=best_dec)), ("chosen", best_dec)):
        for flag in flags:
            rec = evaluate(_with_distortion(study, flag), genome, decoded=dec)
            rows.append({"design": design, "distortion": flag, "objectives": rec["objectives"], "ok": rec["ok"],
                         "failure": rec["failure"], "curves": rec["curves"]})
    return rows


def _front_extremes(front: list[dict[str, Any]], study: Study, best: dict[str, Any] | None) -> list[tuple[str, Any]]:
    """The front members best on each objective but the first (labels 'best <name>'), other than ``best``."""
    out: list[tuple[str, Any]] = []
    seen = {best["key"]} if best else set()
    for o in study.objectives[1:]:
        sign = 1.0 if o.direction == "min" else -1.0
        cand = min(front, key=lambda r: (sign * r["objectives"][o.name], r["key"]), default=None)
        if cand is not None and cand["key"] not in seen:
            seen.add(cand["key"])
            out.append((f"best {o.name}", cand))
    return out


def _fig_b64(path: Path) -> str:
    return base64.b64encode(path.read_bytes()).decode("ascii")


def _write_history(history: list[dict[str, Any]], path: Path) -> None:
    keys: list[str] = []
    for row in history:
        for k in row:
            if k not in keys:
                keys.append(k)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=keys, lineterminator="\n")
    w.writeheader()
    for row in history:
        w.writerow({k: ("" if row.get(k) is None else row.get(k)) for k in keys})
    atomic_write_text(path, buf.getvalue())


def _write_offsets(hull: Hull, path: Path) -> str:
    """Offsets via hullblend.export (the toolkit's yard table)."""
    from ..export import write_offsets

    write_offsets(hull, path)
    return "hullblend.export.write_offsets"


def _pct(new: float | None, ref: float | None) -> float | None:
    if new is None or ref is None or ref == 0:
        return None
    return 100.0 * (new - ref) / abs(ref)


def _hull_of(study: Study, genome: list[float], decoded: dict[str, Any] | None = None) -> Hull | None:
    """The analysed (demi)hull of a genome: the blend (and distortion) stages only, no seakeeping."""
    stages = [s for s in stages_for(study) if s in ("blend", "distortion")]
    try:
        return build_candidate(study, genome, stages, decoded=decoded).get("demihull")
    except Exception:  # noqa: BLE001 - a design that does not build has no hull to write
        return None


def _base_record(study: Study, records: list[dict[str, Any]], best: dict[str, Any] | None) -> tuple[
        dict[str, Any] | None, dict[str, Any] | None]:
    """The base design's record (from the archive; evaluated here when it lies outside the bounds) and its decoding."""
    key = base_key(study)
    rec = next((r for r in records if r["key"] == key), None) if key else None
    if rec is not None:
        return rec, study.decode(rec["genome"])
    if best is None:
        return None, None
    dec = reference_decoded(study, study.decode(best["genome"]))
    return evaluate(study, best["genome"], decoded=dec), dec


def _peaks(rec: dict[str, Any]) -> dict[str, float]:
    """Peak heave and pitch acceleration over the whole band from a record's curves (Doctors 1996, Figs 5-8),
    for the motions the record's objectives do not already give (keys ``peak_heave_acc (whole band)``)."""
    c = rec.get("curves") or {}
    return {f"peak_{m}_acc (whole band)": float(np.max(c[f"{m}_acc_nd"])) for m in ("heave", "pitch")
            if c.get(f"{m}_acc_nd") and f"peak_{m}_acc" not in (rec.get("objectives") or {})}


def _design(study: Study, rec: dict[str, Any], decoded: dict[str, Any]) -> dict[str, Any]:
    """One design of the summary: genome, blend factors, objectives, constraints, particulars, gene positions."""
    genes = []
    for g, v in zip(study.genes, rec["genome"]):
        genes.append({"gene": g.name, "low": g.low, "value": v, "high": g.high,
                      "position": (v - g.low) / (g.high - g.low)})
    alpha = {lab: [float(x) for x in a] for lab, a in zip(study.parent_labels, decoded["alpha"])}
    return {"key": rec["key"], "genome": dict(zip([g.name for g in study.genes], rec["genome"])), "genes": genes,
            "alpha": alpha, "extrapolated": sorted(lab for lab, a in alpha.items() if min(a) < 0 or max(a) > 1),
            "ok": rec["ok"], "failure": rec["failure"], "objectives": rec["objectives"],
            "peaks": _peaks(rec), "constraints": rec["constraints"], "particulars": rec["particulars"]}


def _finding(study: Study, records: list[dict[str, Any]], base: dict[str, Any] | None,
             best: dict[str, Any] | None) -> dict[str, Any]:
    """What the search found against the base design: one sentence, and the counts behind it."""
    valid = [r for r in records if r["ok"]]
    if best is None:
        return {"dominates_base": False, "text": "No evaluated design is valid, so there is no answer to compare."}
    if base is None or not base.get("ok"):
        return {"dominates_base": None, "text": "The base design is not valid here, so nothing is compared with it."}
    names = [o.name for o in study.objectives]
    better = [r for r in valid if r["key"] != base["key"] and all(v > 0 for v in improvements(r, base, study).values())]
    # designs better than the base in every objective that a constraint or a stage rejected
    rejected: dict[str, int] = {}
    for r in records:
        if not r["ok"] and set(names) <= set(r.get("objectives") or {}) and all(
                v > 0 for v in improvements(r, base, study).values()):
            why = (r["failure"] or "").split(" (")[0]
            rejected[why] = rejected.get(why, 0) + 1
    imp = improvements(best, base, study)
    change = ", ".join(f"{n} {-v:+.1f} %" for n, v in imp.items())
    edge = [f"{g.name} at its {'upper' if g.high - v <= v - g.low else 'lower'} bound"
            for g, v in zip(study.genes, best["genome"])
            if min(v - g.low, g.high - v) <= TOL.optimise.at_bound * (g.high - g.low)]
    at_edge = f" ({', '.join(edge)}: a better design may lie beyond the bounds)" if edge else ""
    if best["key"] != base["key"] and all(v > 0 for v in imp.values()):
        text = (f"The search found {len(better)} of {len(valid)} valid designs better than the base in every objective; "
                f"the chosen design changes {change} at the base's wetted length and displacement{at_edge}.")
        return {"dominates_base": True, "n_better": len(better), "rejected_better": rejected, "text": text,
                "at_bound": edge}
    why = ("every valid design that lowers one objective raises another (the bulbs trade one motion for the other)"
           if len(names) > 1 else "no valid design lowers the objective")
    if rejected:
        why += "; the designs that would lower all of them were rejected: " + ", ".join(
            f"{n} by {k}" for k, n in sorted(rejected.items()))
    text = (f"No evaluated design dominates the base: of {len(valid)} valid designs none is better in every "
            f"objective, because {why}." + (f" The chosen design changes {change}." if best["key"] != base["key"] else ""))
    return {"dominates_base": False, "n_better": 0, "rejected_better": rejected, "text": text}


def write_outputs(result: RunResult, figures: bool = True) -> dict[str, Any]:
    """Write the run's files into ``result.rundir``; returns the summary (also in ``summary.json``).

    Parameters
    ----------
    result : RunResult
    figures : bool
        Draw the figures (and embed them in ``report.html``).

    Returns
    -------
    dict
        ``best`` and ``base`` (designs), ``reference`` (the base's objectives), ``change_percent``,
        ``finding``, ``convergence``, ``contributions``, ``front``, ``files``, ``particulars_of`` (what each
        of the best design's particulars refers to: :func:`particular_scope`).
    """
    study, rundir = result.study, Path(result.rundir)
    files: dict[str, str] = {}
    _write_history(result.history, rundir / "history.csv")
    files["history"] = "history.csv"
    with Archive(rundir / ARCHIVE_NAME, study.fingerprint(), resume=True) as arc:
        records = list(arc.evaluations())
    n_failed = sum(1 for r in records if not r["ok"])
    summary: dict[str, Any] = {
        "study": study.name, "source": study.source, "seed": study.ga.seed, "population": study.ga.population,
        "generations": study.ga.generations, "evaluations_total": len(records), "evaluations_new": result.n_new,
        "evaluations_failed": n_failed, "valid_share": (len(records) - n_failed) / len(records) if records else None,
        "screened_out": sum(int(h.get("n_screened") or 0) for h in result.history),
        "evaluator": result.evaluator, "elapsed_s": result.elapsed, "stages": stages_for(study),
        "stage_time_totals_s": result.stage_time_totals, "genes": [g.name for g in study.genes],
        "fix": study.fix, "convergence": _convergence(study, result.history),
        "best": None, "base": None, "reference": None, "change_percent": None, "finding": None,
        "contributions": [], "front": [], "particulars_of": None,
    }
    best = result.ga.best
    base, base_dec = _base_record(study, records, best)
    hulls: dict[str, Hull | None] = {"best": None, "parent": None}
    if base is not None:
        summary["base"] = _design(study, base, base_dec)
        summary["reference"] = {"parent": study.parent_labels[0], "objectives": base["objectives"],
                                "ok": base["ok"], "failure": base["failure"]}
        hulls["parent"] = _hull_of(study, base["genome"], decoded=base_dec)
    if best is not None:
        summary["best"] = _design(study, best, study.decode(best["genome"]))
        cat = "separation" in summary["best"]["particulars"]
        summary["particulars_of"] = {k: particular_scope(k, cat)[0] for k in summary["best"]["particulars"]}
        ref = base["objectives"] if base is not None else {}
        summary["change_percent"] = {k: _pct(v, ref.get(k)) for k, v in best["objectives"].items()}
        hulls["best"] = _write_design(study, best, rundir, "best", files)
        if "seakeeping" in stages_for(study):
            summary["contributions"] = contributions(study, best["genome"])
    summary["finding"] = _finding(study, records, base, best)
    summary["front"] = _write_front(study, result.ga.front, base, rundir, files)
    if figures:
        _draw_figures(result, records, summary, hulls, files)
    for c in summary["contributions"]:
        c.pop("curves", None)
    summary["files"] = files
    atomic_write_text(rundir / "summary.json", json.dumps(summary, indent=1, default=_json_default) + "\n")
    _write_html(summary, study, result, rundir, files)
    files["report"] = "report.html"
    return summary


def _convergence(study: Study, history: list[dict[str, Any]]) -> dict[str, Any]:
    """Whether the answer stopped moving: the last generations' change in % and the verdict."""
    col = "hv_change_percent" if study.multi_objective else "best_change_percent"
    last = [h.get(col) for h in history[-TOL.optimise.converged_generations:]]
    return {"measure": col, "last_changes_percent": last, "below_percent": TOL.optimise.converged_change_percent,
            "converged": converged(history, col)}


def _write_design(study: Study, rec: dict[str, Any], rundir: Path, stem: str, files: dict[str, str],
                  key: str | None = None) -> Hull | None:
    """Write ``STEM.hull.json`` and ``STEM-offsets.txt`` of one design; return its hull."""
    hull = _hull_of(study, rec["genome"])
    if hull is None:
        return None
    name = Path(stem).name
    hull = hull.with_points(hull.points, name=f"{study.name}-{name}", description=f"design {rec['key']} of study {study.name}")
    (rundir / stem).parent.mkdir(parents=True, exist_ok=True)
    write_hull(hull, rundir / f"{stem}.hull.json")
    files[f"{key or stem}_hull"] = f"{stem}.hull.json"
    files["offsets_writer"] = _write_offsets(hull, rundir / f"{stem}-offsets.txt")
    files[f"{key or stem}_offsets"] = f"{stem}-offsets.txt"
    return hull


def _write_front(study: Study, front: list[dict[str, Any]], base: dict[str, Any] | None, rundir: Path,
                 files: dict[str, str]) -> list[dict[str, Any]]:
    """The front's rows (objectives, change against the base) with each design's hull and offsets in ``front/``."""
    rows = []
    for i, r in enumerate(front):
        stem = f"front/{i:02d}"
        _write_design(study, r, rundir, stem, files, key=f"front_{i:02d}")
        rows.append({"key": r["key"], "genome": r["genome"], "objectives": r["objectives"],
                     "change_percent": ({k: -v for k, v in improvements(r, base, study).items()}
                                        if base is not None and base.get("ok") else None),
                     "hull": f"{stem}.hull.json", "offsets": f"{stem}-offsets.txt"})
    return rows


def _draw_figures(result: RunResult, records: list[dict[str, Any]], summary: dict[str, Any],
                  hulls: dict[str, Hull | None], files: dict[str, str]) -> None:
    """Convergence, Pareto, body plans and responses into RUNDIR (names added to ``files``)."""
    from ..plotting.optimise import plot_body_plans, plot_convergence, plot_pareto, plot_responses

    study, rundir, best = result.study, Path(result.rundir), result.ga.best
    ref_obj = (summary["reference"] or {}).get("objectives")
    names = [o.name for o in study.objectives]
    plot_convergence(result.history, names, rundir / "convergence.png", reference=ref_obj)
    files["convergence"] = "convergence.png"
    plot_pareto(records, result.ga.front, names, rundir / "pareto.png", ref_obj, chosen=best)
    files["pareto"] = "pareto.png"
    extra = _front_extremes(result.ga.front, study, best)  # several objectives: the front's ends too
    if hulls["best"] is not None and hulls["parent"] is not None:
        shown = [(lab, _hull_of(study, r["genome"])) for lab, r in extra]
        shown = [(lab, h) for lab, h in shown if h is not None]
        plot_body_plans([hulls["parent"], hulls["best"]] + [h for _, h in shown],
                        ["base design", "chosen"] + [lab for lab, _ in shown], rundir / "body-plans.png")
        files["body_plans"] = "body-plans.png"
    curves = [(c["design"] + (" + distortion" if c["distortion"] else ""), c["curves"])
              for c in summary["contributions"] if c["curves"]]
    curves += [(lab, r["curves"]) for lab, r in extra if r.get("curves")]
    if curves:
        plot_responses([c for _, c in curves], [lab for lab, _ in curves], rundir / "responses.png",
                       title=f"{study.name}: heave and pitch acceleration at the condition of the study")
        files["responses"] = "responses.png"


def _json_default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    return str(o)


def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.5g}"
    return html.escape(str(v))


def _table(rows: list[list[Any]], head: list[str]) -> str:
    h = "".join(f"<th>{html.escape(c)}</th>" for c in head)
    body = "".join("<tr>" + "".join(f"<td>{_fmt(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><tr>{h}</tr>{body}</table>"


def _change_rows(keys: list[str], base: dict[str, Any], best: dict[str, Any]) -> list[list[Any]]:
    return [[k, base.get(k), best.get(k), _pct(best.get(k), base.get(k))] for k in keys]


def _design_tables(summary: dict[str, Any], study: Study) -> list[str]:
    """Base against chosen: objectives, both peaks, constraints, lengths and displacement, genes in their bounds."""
    best, base = summary["best"], summary["base"] or {}
    head = ["", "base design", "chosen", "change %"]
    parts = [f"<p><b>{html.escape(summary['finding']['text'])}</b></p>", "<h3>Objectives and motions</h3>"]
    objs = dict(base.get("objectives") or {}, **(base.get("peaks") or {}))
    mine = dict(best["objectives"], **best["peaks"])
    parts.append(_table(_change_rows(list(mine), objs, mine), head))
    cons = list(best["constraints"])
    if cons:
        parts.append("<h3>Constraints</h3>")
        bc = {k: c["value"] for k, c in (base.get("constraints") or {}).items()}
        parts.append(_table([[f"{k} (limit {best['constraints'][k]['limit']:g})", *r[1:]]
                             for k, r in zip(cons, _change_rows(cons, bc, {k: c["value"] for k, c in
                                                                          best["constraints"].items()}))], head))
    parts.append(f"<h3>Lengths and displacement (fix: {html.escape(summary['fix'])})</h3>")
    keys = ["length_wetted", "length_wl", "volume", "displacement", "beam_wl", "draft", "lcb_over_l", "gm_t"]
    bp, cp = base.get("particulars") or {}, best["particulars"]
    cat = "separation" in cp
    parts.append(_table([[_labelled(r[0], cat), *r[1:]] for r in _change_rows([k for k in keys if k in cp], bp, cp)],
                        head))
    parts.append("<p>length_wetted: the submerged extent, bulb included (the length Doctors holds); "
                 "length_wl: the waterline's extent.</p><h3>Genes in their bounds</h3>")
    parts.append(_table([[g["gene"], g["low"], g["value"], g["high"], f"{100 * g['position']:.0f} %"]
                         for g in best["genes"]], ["gene", "min", "chosen", "max", "position"]))
    marks = set(best["extrapolated"])
    parts.append(_table([[lab + (" (extrapolated)" if lab in marks else ""), *a] for lab, a in best["alpha"].items()],
                        ["parent factor", "alpha_x", "alpha_y", "alpha_z"]))
    return parts


def _write_html(summary: dict[str, Any], study: Study, result: RunResult, rundir: Path, files: dict[str, str]) -> None:
    conv = summary["convergence"]
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        f"<title>hullblend optimise: {html.escape(study.name)}</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:1em auto}table{border-collapse:collapse;"
        "margin:0.5em 0}td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}th{background:#eee}"
        "img{max-width:100%}</style></head><body>",
        f"<h1>Study {html.escape(study.name)}</h1><p>{html.escape(study.description)}</p>",
        f"<p>Study file: {html.escape(study.source)}; seed {study.ga.seed}; population {study.ga.population}; "
        f"generations {study.ga.generations}; {summary['evaluations_total']} evaluations in the archive "
        f"({summary['evaluations_failed']} invalid, valid share {_fmt(summary['valid_share'])}; "
        f"{summary['screened_out']} gene vectors screened out before evaluation), {summary['evaluations_new']} "
        f"in this session on the {html.escape(result.evaluator)} evaluator in {result.elapsed:.1f} s. Stages: "
        f"{html.escape(', '.join(summary['stages']))}. Convergence ({html.escape(conv['measure'])} over the last "
        f"generations: {', '.join(_fmt(v) for v in conv['last_changes_percent'])}; below {conv['below_percent']:g} %: "
        f"{_fmt(conv['converged'])}).</p>",
    ]
    if summary["best"] is None:
        parts.append("<p><b>No valid design was found.</b></p>")
    else:
        parts.append("<h2>Chosen design against the base design</h2>")
        parts.extend(_design_tables(summary, study))
        if summary["contributions"]:
            names = [o.name for o in study.objectives]
            parts.append("<h3>Contributions (bulbs: chosen vs base; distortion: on vs off)</h3>")
            parts.append(_table([[c["design"], "on" if c["distortion"] else "off",
                                  *[c["objectives"].get(n) for n in names], c["failure"] or ""]
                                 for c in summary["contributions"]], ["design", "distortion", *names, "failure"]))
        particulars = summary["best"]["particulars"]
        cat = "separation" in particulars
        parts.append("<h3>Particulars of the chosen design</h3><p>demihull: one hull of the catamaran; catamaran: "
                     "both hulls (GM_T about its centreplane); vessel: the loading and the response.</p>"
                     if cat else "<h3>Particulars of the chosen design</h3>")
        parts.append(_table([[k, *particular_scope(k, cat), v] for k, v in particulars.items()],
                            ["particular", "of", "unit", "value"]))
    if len(summary["front"]) > 1:
        names = [o.name for o in study.objectives]
        parts.append("<h2>Pareto front (every valid evaluation of the archive)</h2>")
        parts.append(_table([[f["key"], *[f["objectives"][n] for n in names],
                              *[(f["change_percent"] or {}).get(n) for n in names], f["hull"]] for f in summary["front"]],
                            ["genome", *names, *[f"{n} change %" for n in names], "hull file"]))
    parts.append("<h2>History</h2>")
    hk = ["generation", "evaluations", "best", "mean", "n_valid", "n_failed", "n_new", "n_cached", "n_screened",
          "hypervolume", "hv_change_percent", "best_change_percent"]
    hk = [k for k in hk if any(k in h for h in result.history)]
    parts.append(_table([[h.get(k) for k in hk] for h in result.history], hk))
    for key, title in (("convergence", "Convergence"), ("pareto", "Evaluations"), ("body_plans", "Body plans"),
                       ("responses", "Heave and pitch acceleration responses")):
        if key in files:
            parts.append(f"<h2>{title}</h2><img alt='{key}' src='data:image/png;base64,{_fig_b64(rundir / files[key])}'>")
    parts.append("</body></html>\n")
    atomic_write_text(rundir / "report.html", "\n".join(parts))
