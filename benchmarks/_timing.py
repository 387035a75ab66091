"""Timing and command-line helpers shared by the benchmark scripts (run as ``python benchmarks/<name>.py``)."""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable
from typing import Any


def timed(fn: Callable[[], Any], repeat: int) -> tuple[Any, float, float]:
    """Best wall and CPU time of ``repeat`` calls of ``fn``: returns (last result, wall s, CPU s)."""
    best_wall, best_cpu, out = math.inf, math.inf, None
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        best_wall = min(best_wall, time.perf_counter() - w0)
        best_cpu = min(best_cpu, time.process_time() - c0)
    return out, best_wall, best_cpu


def strip_arguments(description: str) -> argparse.ArgumentParser:
    """A parser with the strip-theory benchmarks' common sizes: --sections, --segments, --freqs and --repeat."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--sections", type=int, default=20)
    ap.add_argument("--segments", type=int, default=20)
    ap.add_argument("--freqs", type=int, default=36)
    ap.add_argument("--repeat", type=int, default=3)
    return ap
