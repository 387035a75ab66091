"""Benchmark of one strip-theory seakeeping evaluation against Capytaine (plain script, run by hand).

    python benchmarks/bench_seakeeping.py [--sections 20] [--segments 20] [--freqs 36] [--repeat 3]
                                          [--capytaine-freqs 3] [--no-capytaine]

Times ``hullblend.seakeeping.seakeeping`` for the Wigley catamaran of van 't Veer & Siregar (1995) (L 2.5 m, B 0.351 m,
T 0.139 m, S/L 0.3, Fn 0.3, head seas) with 20 sections x 20 segments and 36 frequencies, for each
interaction scheme (none = S0, 2d = S2, one-way = S3, auto = their blend by where the waves go),
interleaved (each scheme once per round, best of ``--repeat`` rounds, the load average printed), on a new
hull object each time (an optimiser's candidate: nothing cached), and none + 2d on one new hull (its
strip sections and hydrostatics, cached per hull object, computed once), with a per-stage breakdown;
then Capytaine (3D BEM, zero speed, lid) on the same hull, heave and pitch radiation plus diffraction,
at ``--capytaine-freqs`` of the same frequencies (every one with ``--capytaine-freqs 36``), and prints
the time per frequency of each and their ratio. Wall and CPU times are printed: the machine may be shared.
"""

from __future__ import annotations

import math
import os
import time

import numpy as np
from _timing import strip_arguments, timed

from hullblend.conventions import GRAVITY, RHO_SEA_WATER
from hullblend.geometry import hull_from_half
from hullblend.hydrostatics import hydrostatics
from hullblend.seakeeping import seakeeping
from hullblend.sections import strip_sections


def wigley(length=2.5, beam=0.351, draft=0.139, n_stations=41, n_half=13):
    """Journee's Wigley form (alpha 1), x in [-L/2, L/2], waterline z = 0 (van 't Veer & Siregar's 1995 model)."""
    xi = np.linspace(-1.0, 1.0, n_stations)
    n_wet = n_half - 2
    zeta = np.concatenate([-np.cos(0.5 * np.pi * np.linspace(0.0, 1.0, n_wet)), [0.125, 0.25]])
    zeta[n_wet - 1] = 0.0
    xx, zz = np.meshgrid(xi, zeta, indexing="ij")
    eta = (1 - zz**2) * (1 - xx**2) * (1 + 0.2 * xx**2) + zz**2 * (1 - zz**8) * (1 - xx**2) ** 4
    pts = np.stack([0.5 * length * xx, 0.5 * beam * eta, draft * zz], axis=-1)
    pts[:, 0, 1] = 0.0
    return hull_from_half(pts, 0.0, name="wigley-bench")


def capytaine_time(hull, separation, omegas):
    try:
        import capytaine as cpt
    except ImportError:
        raise SystemExit("capytaine is not installed: pip install 'hullblend[capytaine]' (or use --no-capytaine)") from None

    cpt.set_logging("ERROR")
    hs = hydrostatics(hull)
    p = np.asarray(hull.points)
    rows = np.flatnonzero(p[:, :, 2].max(axis=0) <= 1e-12)
    sub = p[:, rows[0] : rows[-1] + 1]
    ns, ng, _ = sub.shape
    idx = np.arange(ns * ng).reshape(ns, ng)
    faces = np.stack([idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]], -1).reshape(-1, 4)
    v = sub.reshape(-1, 3)
    mesh = cpt.Mesh(v + [0, separation / 2, 0], faces).join_meshes(
        cpt.Mesh(v * [1, -1, 1] - [0, separation / 2, 0], faces[:, ::-1]))
    lid = mesh.generate_lid(z=-1e-3 * hs.draft)
    cg = (hs.lcb, 0.0, hs.vcb)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, center_of_mass=cg,
                            dofs=cpt.rigid_body_dofs(only=["Heave", "Pitch"], rotation_center=cg))
    solver = cpt.BEMSolver()
    # warm-up (tabulation of the Green function) outside the timing, at a frequency not timed
    # (capytaine keeps the last influence matrices)
    solver.solve(cpt.RadiationProblem(body=body, radiating_dof="Heave", omega=0.77 * float(omegas[0])))
    times = []
    for w in omegas:
        w0, c0 = time.perf_counter(), time.process_time()
        for dof in ("Heave", "Pitch"):
            solver.solve(cpt.RadiationProblem(body=body, radiating_dof=dof, omega=float(w), rho=RHO_SEA_WATER))
        solver.solve(cpt.DiffractionProblem(body=body, wave_direction=np.pi, omega=float(w), rho=RHO_SEA_WATER))
        times.append((time.perf_counter() - w0, time.process_time() - c0))
    return mesh.nb_faces, lid.nb_faces, times


def main() -> None:
    ap = strip_arguments(__doc__.splitlines()[0])
    ap.add_argument("--capytaine-freqs", type=int, default=3)
    ap.add_argument("--no-capytaine", action="store_true")
    a = ap.parse_args()
    hull = wigley()
    s_over_l, fn = 0.3, 0.3
    fnd = np.linspace(0.5, 4.0, a.freqs)
    kw = dict(s_over_l=s_over_l, freq_nd=fnd, n_sections=a.sections, n_segments=a.segments)
    seakeeping(hull, fn, interaction="2d", **kw)  # warm-up (tables, imports)
    print(f"Wigley catamaran S/L {s_over_l}, Fn {fn}, {a.sections} sections x {a.segments} segments, {a.freqs} frequencies")
    per = {}

    def new_hull():  # the same surface as a new object: nothing cached for it yet
        return hull.with_points(hull.points)

    schemes = ("none", "2d", "one-way", "auto")
    for scheme in schemes[2:]:
        seakeeping(hull, fn, interaction=scheme, **kw)  # warm-up of the one-way kernel
    best = {s: (math.inf, math.inf) for s in schemes}
    load0 = os.getloadavg()
    for _ in range(a.repeat):  # interleaved: every scheme once per round, best of the rounds
        for scheme in schemes:
            _, wall, cpu = timed(lambda s=scheme: seakeeping(new_hull(), fn, interaction=s, **kw), 1)
            best[scheme] = (min(best[scheme][0], wall), min(best[scheme][1], cpu))
    load1 = os.getloadavg()
    for scheme in schemes:
        wall, cpu = best[scheme]
        per[scheme] = wall
        print(f"  seakeeping interaction={scheme:7s}: {wall * 1e3:8.1f} ms wall {cpu * 1e3:8.1f} ms CPU"
              f"   ({wall / a.freqs * 1e3:.2f} ms per frequency; new hull)")
    print(f"  auto / 2d: {per['auto'] / per['2d']:.2f} wall, {best['auto'][1] / best['2d'][1]:.2f} CPU "
          f"(goal <= 1.1, stretch 0.5); one-way / 2d {per['one-way'] / per['2d']:.2f} wall; interleaved, best of "
          f"{a.repeat}; load average {load0[0]:.1f} before, {load1[0]:.1f} after on {os.cpu_count()} CPUs")

    def both():
        h = new_hull()
        return [seakeeping(h, fn, interaction=s, **kw) for s in ("none", "2d")]

    _, wall, cpu = timed(both, a.repeat)
    print(f"  one catamaran evaluation, both schemes on one new hull: {wall * 1e3:8.1f} ms wall {cpu * 1e3:8.1f} ms "
          f"CPU (goal < 100 ms, stretch 50 ms); the two schemes on separate new hulls: "
          f"{(per['none'] + per['2d']) * 1e3:.1f} ms wall")
    # breakdown of the 2d evaluation: time the section solver inside the same calls
    import hullblend.hydrodynamics as hydro_mod

    solver_time = []
    original = hydro_mod.section_hydrodynamics

    def wrapped(*args, **kwargs):
        c0 = time.process_time()
        out = original(*args, **kwargs)
        solver_time.append(time.process_time() - c0)
        return out

    hydro_mod.section_hydrodynamics = wrapped
    try:
        _, _, cpu2d = timed(lambda: seakeeping(new_hull(), fn, interaction="2d", **kw), a.repeat)
    finally:
        hydro_mod.section_hydrodynamics = original
    t_solver = min(solver_time)
    length = hydrostatics(hull).length_wl
    w = fnd * math.sqrt(GRAVITY / length)
    _, _, t_hs = timed(lambda: hydrostatics(new_hull(), n_sections=0), a.repeat)
    _, _, t_sec = timed(lambda: strip_sections(new_hull(), a.sections, a.segments), a.repeat)
    print(f"  breakdown (2d, CPU): section solver {t_solver * 1e3:.1f} ms; the rest {(cpu2d - t_solver) * 1e3:.1f} ms "
          f"(of which hydrostatics {t_hs * 1e3:.1f} ms, sections {t_sec * 1e3:.1f} ms)")
    if a.no_capytaine:
        return
    idx = np.linspace(0, a.freqs - 1, min(a.capytaine_freqs, a.freqs)).round().astype(int)
    n_hull, n_lid, times = capytaine_time(hull, s_over_l * length, w[idx])
    ours = per["2d"] / a.freqs  # wall, like capytaine's
    ours_auto = per["auto"] / a.freqs
    print(f"Capytaine {__import__('capytaine').__version__}, zero speed, {n_hull} hull + {n_lid} lid panels, "
          "heave+pitch radiation and diffraction:")
    for i, (tw, tc) in zip(idx, times):
        print(f"  w sqrt(L/g) {fnd[i]:5.2f}: capytaine {tw:7.2f} s wall {tc:7.2f} s CPU; strip theory "
              f"{ours * 1e3:6.2f} ms per frequency (2d), {ours_auto * 1e3:6.2f} (auto); ratio {tw / ours:9.0f}x (2d), "
              f"{tw / ours_auto:9.0f}x (auto)")
    mean = float(np.mean([t[0] for t in times]))
    print(f"  mean ratio per frequency: {mean / ours:.0f}x (2d), {mean / ours_auto:.0f}x (auto) (goal >= 400x)")


if __name__ == "__main__":
    main()
