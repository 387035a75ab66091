"""The ``hullblend optimise`` command: the genetic-algorithm loop over blended hulls.

``hullblend optimise [STUDY.toml] -o RUNDIR [--generations G] [--population P] [--seed S] [--workers N]
[--scheduler ADDRESS | --scheduler-file FILE] [--scheduler-timeout S] [--resume] [--no-progress] [--no-figures]
[--json]`` (contract, plus the last three, and the scheduler file and timeout: docs/cluster.md).
Without STUDY the default study (Doctors' platypus-bow problem,
``optimise/studies/doctors-bulb.toml``, installed with the package) runs. The study is validated
completely before any evaluation; bad input exits 2 with one line.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Callable

from ..errors import HullInputError
from ..optimise.tables import MAX_GENERATIONS, MAX_POPULATION
from ._common import checked, emit_json, whole_number


def _positive_int(flag: str) -> Callable[[str], int]:
    return checked(flag, int, lambda v: v >= 1, ">= 1")


_seed = checked("--seed", int, lambda v: v >= 0, ">= 0")
_positive_seconds = checked("--scheduler-timeout", float, lambda v: v > 0 and v < float("inf"), "> 0")
#: A Dask scheduler address: [tcp|tls|ucx]://HOST:PORT or HOST:PORT (HOST a name, an IPv4 or a bracketed IPv6).
_ADDRESS = re.compile(r"(?:(?:tcp|tls|ucx)://)?(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9._-]+):([0-9]{1,5})")


def _scheduler_address(text: str) -> str:
    """An argparse type for --scheduler: the address's form checked before Dask is imported or reached."""
    m = _ADDRESS.fullmatch(text)
    if not m or not 1 <= int(m.group(2)) <= 65535:
        raise argparse.ArgumentTypeError(
            f"--scheduler '{text}': not a scheduler address (expected tcp://HOST:PORT or tls://HOST:PORT, "
            "port 1-65535)")
    return text


def register(sub: argparse._SubParsersAction, common: argparse.ArgumentParser) -> None:
    """Add the ``optimise`` sub-command."""
    p = sub.add_parser("optimise", help="genetic-algorithm search over blends of parent hulls",
                       description="Run (or resume) a study's genetic algorithm; the study file format is "
                                   "in optimise/studies/README.md.")
    p.add_argument("study", nargs="?", default=None, metavar="STUDY.toml",
                   help="study file (default: the packaged doctors-bulb study)")
    p.add_argument("-o", "--output", required=True, metavar="RUNDIR", help="run folder (archive, best hull, report)")
    p.add_argument("--generations", type=whole_number("--generations", 1, MAX_GENERATIONS),
                   help="override ga.generations")
    p.add_argument("--population", type=whole_number("--population", 2, MAX_POPULATION),
                   help="override ga.population")
    p.add_argument("--seed", type=_seed, help="override ga.seed")
    p.add_argument("--workers", type=_positive_int("--workers"), default=None,
                   help="local worker processes (default: number of cores; 1 = in this process)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS", type=_scheduler_address,
                       help="evaluate on the Dask scheduler at tcp://HOST:PORT or tls://HOST:PORT (needs hullblend[dask])")
    where.add_argument("--scheduler-file", metavar="FILE",
                       help="evaluate on the Dask scheduler named in FILE (written by dask scheduler --scheduler-file)")
    p.add_argument("--scheduler-timeout", type=_positive_seconds, default=None, metavar="SECONDS",
                   help="seconds to reach the scheduler, to wait for its first worker, and at most without any "
                        "worker during the run (default 30, hullblend.optimise.cluster.DEFAULT_TIMEOUT)")
    p.add_argument("--resume", action="store_true", help="continue the run whose archive is in RUNDIR")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on standard error")
    p.add_argument("--no-figures", action="store_true", help="skip the figures (report.html without images)")
    p.add_argument("--json", action="store_true", help="print the run summary as one JSON object")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from ..optimise import load_study, run_study, write_outputs

    study = load_study(args.study, overrides={"generations": args.generations, "population": args.population,
                                              "seed": args.seed})
    result = run_study(study, args.output, resume=args.resume, workers=args.workers, scheduler=args.scheduler,
                       progress=not args.no_progress, scheduler_file=args.scheduler_file,
                       scheduler_timeout=args.scheduler_timeout)
    summary = write_outputs(result, figures=not args.no_figures)
    if args.json:
        emit_json(summary)
        return 0
    _print_summary(summary, args.output)
    return 0


def _print_summary(summary: dict, rundir: str) -> None:
    out = sys.stdout
    share = summary.get("valid_share")
    out.write(f"study {summary['study']}: {summary['evaluations_total']} evaluations "
              f"({summary['evaluations_new']} new, {summary['evaluations_failed']} invalid, valid share "
              f"{'-' if share is None else f'{100 * share:.0f} %'}; {summary.get('screened_out', 0)} screened out "
              f"before evaluation) in {summary['elapsed_s']:.1f} s on the {summary['evaluator']} evaluator\n")
    conv = summary.get("convergence") or {}
    if conv.get("last_changes_percent"):
        vals = ", ".join("-" if v is None else f"{v:.2f} %" for v in conv["last_changes_percent"])
        out.write(f"convergence ({conv['measure']}, last generations): {vals}; converged: {conv['converged']}\n")
    best = summary["best"]
    if best is None:
        out.write("no valid design found\n")
        raise HullInputError("optimise: no candidate satisfied the constraints (see the archive's failure reasons)")
    base = summary.get("base") or {}
    out.write("chosen design against the base design:\n")
    for k, v in best["genome"].items():
        out.write(f"  {k:<28} {v:.6g}\n")
    rows = {**best["objectives"], **best.get("peaks", {})}
    ref = {**(base.get("objectives") or {}), **(base.get("peaks") or {})}
    for k in ("length_wetted", "volume"):
        rows[k], ref[k] = best["particulars"].get(k), (base.get("particulars") or {}).get(k)
    for k, v in rows.items():
        r = ref.get(k)
        extra = f"  (base {r:.5g}, {100 * (v - r) / abs(r):+.1f} %)" if r and v is not None else ""
        out.write(f"  {k:<28} {'-' if v is None else f'{v:.5g}'}{extra}\n")
    out.write(f"{summary['finding']['text']}\n")
    if len(summary.get("front", [])) > 1:
        out.write(f"Pareto front: {len(summary['front'])} designs over the whole archive (report.html; hulls and "
                  f"offsets in front/)\n")
    names = ", ".join(summary["files"][k] for k in ("best_hull", "best_offsets", "history", "report") if k in summary["files"])
    out.write(f"written to {rundir}: {names}\n")
