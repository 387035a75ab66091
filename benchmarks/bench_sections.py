"""Benchmark of the strip sections and the Frank close-fit section solver (plain script, run by hand).

    python benchmarks/bench_sections.py [--sections 20] [--segments 20] [--freqs 36] [--repeat 3]

Prints, for a Wigley catamaran demihull (L 2.5 m, B 0.351 m, T 0.139 m, S/L 0.3, the model of
van 't Veer & Siregar 1995): time to cut the sections, and per backend (numba, numpy with the table of
K(q), numpy-exact with scipy's exp1) and interaction scheme (none = S0, 2d = S2) the wall and CPU time per call,
per section-frequency, and per catamaran evaluation (both schemes, heave). CPU time is printed beside
wall time because the machine may be shared.
"""

from __future__ import annotations

import importlib.util
import inspect
import time

import numpy as np
from _timing import strip_arguments, timed

from hullblend.geometry import hull_from_half
from hullblend.hydrodynamics import section_coefficients, section_hydrodynamics
from hullblend.sections import strip_sections


def solver_options(backend: str) -> dict:
    """Keyword arguments selecting a backend ("numba", "numpy", "numpy-exact"), also for the older API (``method``)."""
    if "backend" in inspect.signature(section_coefficients).parameters:
        return {"backend": "numpy", "green": "exact"} if backend == "numpy-exact" else {"backend": backend}
    return {"method": {"numba": "fast", "numpy": "table", "numpy-exact": "exact"}[backend]}


def wigley(length=2.5, beam=0.351, draft=0.139, ns=41, m=21):
    x = np.linspace(-length / 2, length / 2, ns)
    z = np.linspace(-draft, 0.5 * draft, m)
    xx, zz = np.meshgrid(x, z, indexing="ij")
    yy = 0.5 * beam * (1 - (2 * xx / length) ** 2) * (1 - (np.minimum(zz, 0.0) / draft) ** 2)
    return hull_from_half(np.stack([xx, yy, zz], axis=-1), 0.0, name="wigley")


def main() -> None:
    ap = strip_arguments(__doc__.splitlines()[0])
    ap.add_argument("--backends", default="numba,numpy,numpy-exact")
    ap.add_argument("--parent", default=None, help="benchmark a library parent instead of the Wigley")
    ap.add_argument("--s-over-l", type=float, default=0.3)
    args = ap.parse_args()

    if args.parent:
        from hullblend.parents import load_parent

        hull = load_parent(args.parent)
    else:
        hull = wigley()
    length = strip_sections(hull, 4, 2).length
    sep = args.s_over_l * length
    print(f"hull '{hull.name}': wetted length {length:.4g} m, S/L {args.s_over_l}, {args.freqs} frequencies")
    omega = np.linspace(0.5, 4.0, args.freqs) * np.sqrt(9.81 / length)
    secs, w, c = timed(lambda: strip_sections(hull.with_points(hull.points), args.sections, args.segments),
                       args.repeat)  # a new hull object: strip sections are cached per hull
    print(f"strip_sections: {args.sections} sections x {args.segments} segments/side: "
          f"{w * 1e3:.1f} ms wall, {c * 1e3:.1f} ms CPU")
    nsf = args.sections * args.freqs
    methods = [m for m in args.backends.split(",") if m != "numba" or importlib.util.find_spec("numba")]
    if "numba" in methods:  # compile (cached on disk afterwards)
        t0 = time.perf_counter()
        section_hydrodynamics(secs, omega[:2], separation=sep, **solver_options("numba"))
        print(f"numba compile / cache load: {time.perf_counter() - t0:.2f} s (once per process)")
    for method in methods:
        rep = 1 if method == "numpy-exact" else args.repeat
        per_eval_w, per_eval_c = 0.0, 0.0
        for scheme in ("none", "2d"):
            res, w, c = timed(
                lambda scheme=scheme, method=method: section_hydrodynamics(
                    secs, omega, separation=sep, interaction=scheme, **solver_options(method)
                ),
                rep,
            )
            per_eval_w += w
            per_eval_c += c
            print(
                f"{method:11s} {scheme:4s}: {w * 1e3:8.1f} ms wall {c * 1e3:8.1f} ms CPU per call; "
                f"{w / nsf * 1e6:7.1f} us wall / {c / nsf * 1e6:7.1f} us CPU per section-frequency; "
                f"flagged {int(res.flagged.sum())}"
            )
        print(f"{method:11s} per catamaran evaluation (S0 + S2, heave): "
              f"{per_eval_w * 1e3:.1f} ms wall, {per_eval_c * 1e3:.1f} ms CPU")
    for modes in (("heave",), ("sway", "heave", "roll")):
        _, w, c = timed(lambda modes=modes: section_hydrodynamics(secs, omega, separation=sep, modes=modes), args.repeat)
        print(f"default backend, 2d, modes {modes}: {w * 1e3:.1f} ms wall, {c * 1e3:.1f} ms CPU")


if __name__ == "__main__":
    main()
