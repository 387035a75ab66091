"""Benchmark of the six-mode (oblique-sea) evaluation and of a sweep over headings (plain script, run by hand).

    python benchmarks/bench_lateral.py [--sections 20] [--segments 20] [--freqs 36] [--repeat 3] [--fn 0.5]

On the ``series64`` parent as a catamaran at S/L 0.2 (and as a monohull), Fn 0.5, interaction
"auto", ``--sections`` x ``--segments``, ``--freqs`` frequencies, heading 120 deg, all in one run
(best of ``--repeat``, interleaved, load average printed):

1. heave-pitch alone (``lateral=False``) against all modes (``lateral=True``): the ratio (goal <= 2);
   all modes at 180 deg too (head seas: the highest encounter frequencies, the dearest section solve);
2. a sweep of 7 headings (0, 30, ..., 180) by :func:`hullblend.seakeeping.seakeeping_headings`
   (section solutions shared; interpolated in omega_e when the headings' encounter frequencies
   number more than ``REUSE_GRID`` times the grid's) against one heading: the ratio (goal <= 3),
   and against 7 separate evaluations;
3. the sweep's interpolation error: the largest difference from the exact sweep (``reuse="exact"``)
   of each mode's RAO, as a fraction of its peak, over the 7 headings.
"""

from __future__ import annotations

import functools
import os

import numpy as np
from _timing import strip_arguments, timed

from hullblend.parents import load_parent
from hullblend.seakeeping import seakeeping, seakeeping_headings

HEADINGS = (0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0)
MODES = ("heave", "pitch", "sway", "roll", "yaw")


def main() -> None:
    ap = strip_arguments(__doc__.splitlines()[0])
    ap.add_argument("--fn", type=float, default=0.5)
    args = ap.parse_args()
    hull = load_parent("series64")
    freq = np.linspace(0.5, 4.0, args.freqs)
    for s_over_l in (0.2, None):
        kind = f"catamaran S/L {s_over_l}" if s_over_l else "monohull"
        kw = dict(s_over_l=s_over_l, freq_nd=freq, interaction="auto" if s_over_l else "none",
                  n_sections=args.sections, n_segments=args.segments, roll_damping=0.05)
        seakeeping(hull, args.fn, heading_deg=120.0, lateral=True, **kw)  # warm the compiled kernels
        rounds = {"heave-pitch": functools.partial(seakeeping, hull, args.fn, heading_deg=120.0, lateral=False, **kw),
                  "six modes": functools.partial(seakeeping, hull, args.fn, heading_deg=120.0, lateral=True, **kw),
                  "six modes 180": functools.partial(seakeeping, hull, args.fn, heading_deg=180.0, lateral=True,
                                                     **kw),
                  "sweep 7": functools.partial(seakeeping_headings, hull, args.fn, HEADINGS, **kw),
                  "sweep 7 exact": functools.partial(seakeeping_headings, hull, args.fn, HEADINGS, reuse="exact",
                                                     **kw)}
        best = {k: np.inf for k in rounds}
        results = {}
        for _ in range(args.repeat):
            for name, fn in rounds.items():
                results[name], wall, _cpu = timed(fn, 1)
                best[name] = min(best[name], wall)
        print(f"{kind}, Fn {args.fn}, {args.sections} x {args.segments}, {args.freqs} frequencies, "
              f"load average {os.getloadavg()[0]:.2f}")
        for name, t in best.items():
            print(f"  {name:14s} {t * 1e3:8.1f} ms")
        print(f"  six modes / heave-pitch           {best['six modes'] / best['heave-pitch']:.2f} (goal <= 2)")
        print(f"  sweep of 7 headings / one heading {best['sweep 7'] / best['six modes']:.2f} (goal <= 3; against "
              f"head seas, the widest encounter band, {best['sweep 7'] / best['six modes 180']:.2f}); "
              f"exact sweep {best['sweep 7 exact'] / best['six modes']:.2f}; 7 separate evaluations ~7")
        print(f"  section reuse: {results['sweep 7'][0].settings['section_reuse']}")
        errors = []
        for mode in MODES:
            err = max(np.abs(getattr(a, f"{mode}_complex") - getattr(b, f"{mode}_complex")).max()
                      / max(np.abs(getattr(a, f"{mode}_complex")).max(), 1e-30)
                      for a, b in zip(results["sweep 7 exact"], results["sweep 7"])
                      if np.abs(getattr(a, f"{mode}_complex")).max() > 1e-9)
            errors.append(f"{mode} {100 * err:.2f} %")
        print("  interpolated sweep vs exact, largest difference / peak: " + ", ".join(errors))


if __name__ == "__main__":
    main()
