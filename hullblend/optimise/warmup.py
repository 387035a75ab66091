"""Compile the numba kernels once, in the parent process, before the worker pool starts.

The section solver's kernels are numba functions compiled on their first call
and cached on disk (``cache=True``, in the kernel modules' ``__pycache__``). With
a cold cache every worker of a pool would compile them at once, silently, for a
minute or more. :func:`warm_kernels` instead evaluates the study's base design
over two wave frequencies in this process first, which compiles (or loads) every
kernel an evaluation uses and writes the on-disk cache that the workers then
load in a fraction of a second. When the cache is cold (:func:`cache_is_cold`:
a kernel module of hullblend without its numba index files, or with index files
older than its source), a one-line note says so on standard error before the
call, and a line follows every ``TOL.optimise.warmup_heartbeat`` s until the
kernels are compiled; a warm call that is slow on a loaded machine writes the
same heartbeat lines, never more than 5 s without output.
"""

from __future__ import annotations

import dataclasses
import re
import sys
import threading
import time
from pathlib import Path
from typing import Any, TextIO

from ..conventions import TOL
from .pipeline import evaluate, stages_for
from .study import Study

__all__ = ["warm_kernels", "cache_is_cold", "kernel_modules"]

_KERNEL = re.compile(r"jit\(([^)]*)cache=True")


def kernel_modules(package: Path | None = None) -> list[Path]:
    """The source files of hullblend that define numba kernels cached on disk (a jit decorator with the cache on)."""
    root = Path(__file__).resolve().parents[1] if package is None else Path(package)
    return [f for f in sorted(root.rglob("*.py")) if _KERNEL.search(f.read_text(encoding="utf-8", errors="replace"))]


def cache_is_cold(package: Path | None = None) -> bool:
    """True when a kernel module has no numba cache index (``__pycache__/<module>.*.nbi``) newer than its source."""
    for src in kernel_modules(package):
        index = list((src.parent / "__pycache__").glob(f"{src.stem}.*.nbi"))
        if not index or min(i.stat().st_mtime for i in index) < src.stat().st_mtime:
            return True
    return False


def _small(study: Study) -> Study:
    """The study over two wave frequencies of its band (same types, so the same compiled kernels)."""
    a, b, _ = study.condition["freq_nd"]
    return dataclasses.replace(study, condition={**study.condition, "freq_nd": (a, b, 2)})


def warm_kernels(study: Study, stream: TextIO | None = None, heartbeat: bool = True) -> dict[str, Any]:
    """Evaluate the base design at two frequencies in this process, with a note while kernels compile.

    With the ``auto`` or ``one-way`` scheme the base design is evaluated with ``2d`` too: frequencies that a
    generation solves with S2 alone (and refined bulb sections) go through the plain twin solve, whose
    compiled kernels the one-way path does not use.

    Parameters
    ----------
    study : Study
    stream : text stream, optional
        Where the note goes (default: standard error).
    heartbeat : bool
        Also write a line every ``TOL.optimise.warmup_heartbeat`` s while compiling.

    Returns
    -------
    dict
        ``elapsed`` (s), ``compiled`` (True when the cache was cold and the note was written),
        ``ran`` (False when the study runs no seakeeping and nothing was warmed).
    """
    if "seakeeping" not in stages_for(study):
        return {"elapsed": 0.0, "compiled": False, "ran": False}
    out = sys.stderr if stream is None else stream
    genomes = study.parent_genomes()
    genome = genomes[0][1] if genomes else 0.5 * (study.bounds[0] + study.bounds[1])
    small = _small(study)
    done = threading.Event()
    t0 = time.perf_counter()

    def run() -> None:
        try:
            evaluate(small, genome)
            if small.condition.get("interaction") in ("auto", "one-way"):
                # the plain twin solve (S2 alone at a frequency, refined bulb sections) has kernels of its own
                evaluate(dataclasses.replace(small, condition={**small.condition, "interaction": "2d"}), genome)
        finally:
            done.set()

    worker = threading.Thread(target=run, daemon=True, name="hullblend-warm-kernels")
    worker.start()
    compiled = cache_is_cold()
    if compiled:
        out.write("hullblend: compiling the numba section-solver kernels (first run with a cold cache, about a "
                  "minute on 2 cores); the workers then load them from the on-disk cache\n")
        out.flush()
    word = "compiling the kernels" if compiled else "preparing the first evaluation"
    while not done.wait(TOL.optimise.warmup_heartbeat):
        if heartbeat:
            out.write(f"hullblend: still {word} ({time.perf_counter() - t0:.0f} s)\n")
            out.flush()
    worker.join()
    elapsed = time.perf_counter() - t0
    if compiled:
        out.write(f"hullblend: kernels compiled in {elapsed:.0f} s\n")
        out.flush()
    return {"elapsed": elapsed, "compiled": compiled, "ran": True}
