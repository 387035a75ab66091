#!/usr/bin/env python3
"""A small hull-optimisation study from Python: Doctors' bulb blends searched by a genetic algorithm.

What it shows:

1. a study written as a Python dictionary (the same tables as a study TOML file, see
   ``optimise/studies/doctors-bulb.toml``) and validated by :func:`hullblend.optimise.study_from_dict`:
   the genes are the blend factors of Doctors' (1996) two "platypus" bulbous bows (``bulb-wide``,
   ``bulb-deep``) added to his chine-transom demihull at fixed wetted length and displacement,
   the vessel a catamaran at S/L 0.3, Fn 0.5 in head seas, the objective the peak non-dimensional
   pitch acceleration omega_e^2 |eta5| L/(g k A) (Doctors' Figs 5-8), with stability and
   proportion constraints;
2. the run (:func:`hullblend.optimise.run_study`: a seeded, deterministic DEAP GA whose every
   evaluation goes into an SQLite archive in the output folder, so a second run resumes);
3. the outputs (:func:`hullblend.optimise.write_outputs`): the best hull and its offsets,
   ``history.csv``, ``summary.json`` and ``report.html`` with the figures.

The defaults are tiny so that it runs in well under a minute (population 4, 2 generations, 8
frequencies, 10 strips x 10 segments); raise them (``--population``, ``--generations``) for an
answer worth quoting: the shipped study uses 32 x 12 on the full 20 x 20 x 36 discretisation.

Run:  python3 examples/optimisation_study.py [-o OUTDIR] [--population 4] [--generations 2] [--seed 1]

Writes into OUTDIR (default ``./example-output/optimisation-study``; an existing run there with
the same study is resumed).
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path
from typing import Any

from hullblend.optimise import Study, run_study, study_from_dict, write_outputs

log = logging.getLogger("examples.optimisation_study")


def study(population: int, generations: int, seed: int) -> Study:
    """The study: two blend-factor genes, one objective, three constraints, a small discretisation."""
    data: dict[str, Any] = {
        "name": "example-bulbs",
        "description": "chine-transom + platypus bows at fixed wetted length and displacement: min peak pitch acc.",
        "hull": {"parents": ["chine-transom", "bulb-wide", "bulb-deep"], "base": "chine-transom",
                 "fix": "length-displacement"},
        "blend": {"bulb-wide": {"min": 0.0, "max": 1.5}, "bulb-deep": {"min": 0.0, "max": 1.5}},
        "vessel": {"type": "catamaran", "s_over_l": 0.3, "kyy": 0.25, "distortion": False},
        "condition": {"fn": 0.5, "heading_deg": 180.0, "freq_nd": [0.5, 4.0, 8], "interaction": "none",
                      "n_sections": 10, "n_segments": 10},
        "objectives": [{"kind": "peak_pitch_acc"}],
        "constraints": {"gm_t_min": 1.0, "l_over_b_min": 6.0, "b_over_t_max": 4.0},
        "ga": {"population": population, "generations": generations, "seed": seed},
    }
    return study_from_dict(data, source="examples/optimisation_study.py")


def main(argv: list[str] | None = None) -> int:
    """Run the study and write its report; returns the exit status."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--outdir", type=Path, default=Path("example-output") / "optimisation-study",
                    help="run folder (created; an existing run of this study is resumed)")
    ap.add_argument("--population", type=int, default=4, help="GA population (default 4)")
    ap.add_argument("--generations", type=int, default=2, help="GA generations (default 2)")
    ap.add_argument("--seed", type=int, default=1, help="GA seed (default 1)")
    ap.add_argument("--no-figures", action="store_true", help="skip the figures of report.html")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s")

    st = study(args.population, args.generations, args.seed)
    resume = (args.outdir / "archive.sqlite").exists()
    log.info("study %s: genes %s, %s %s", st.name, [g.name for g in st.genes], "resuming in" if resume else "into",
             args.outdir)
    result = run_study(st, args.outdir, resume=resume, workers=1, progress=False)
    summary = write_outputs(result, figures=not args.no_figures)
    log.info("%d evaluations (%d new), %d failed", summary["evaluations_total"], summary["evaluations_new"],
             summary["evaluations_failed"])

    best = summary["best"]
    if best is None:
        print(f"no feasible design in {summary['evaluations_total']} evaluations; see {args.outdir}/report.html")
        return 0
    change = summary["change_percent"]["peak_pitch_acc"]
    genes = ", ".join(f"{g['gene']} {g['value']:.3g}" for g in best["genes"])
    print(f"best of {summary['evaluations_total']} evaluations: {genes}: peak pitch acceleration "
          f"{best['objectives']['peak_pitch_acc']:.4g} ({change:+.1f} % against chine-transom); "
          f"report {args.outdir}/report.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())
