"""The ``hullblend seakeeping`` command: strip-theory heave, pitch, sway, roll and yaw in regular waves (contract).

``--interaction auto|none|2d|one-way`` (contract: ``auto`` the default for a
catamaran; a monohull has no twin: ``none``); the JSON gives ``interaction_used``
(the scheme per frequency) and ``interaction_flagged``. Flags beyond the
contract: ``--lcg X`` and ``--kg Z`` (centre of gravity: x in
the hull frame, height above the keel), ``--no-lid``, ``--transom-terms``,
``--damping FRACTION`` (supplemental damping, fraction of critical),
``--sea Hs,Tp[,spectrum[,gamma]]`` (irregular-sea statistics; spectrum
bretschneider|ittc|jonswap|pierson-moskowitz), ``--positions X1,X2,..``
(stations for the statistics), ``--clearance C`` (cross-deck height for water
contacts) and ``--threshold-velocity W`` (slamming, default Ochi's). Oblique seas:
``--kxx K`` (roll radius of gyration over the overall beam, or ``2.1m`` absolute),
``--kzz K`` (yaw, over L), ``--roll-damping FRACTION`` (added roll damping,
fraction of critical), ``--allow-negative-gm``, ``--lateral``/``--no-lateral``
(default: solved when the heading is not head or following seas) and
``--point X,Y,Z`` (repeatable: motions and accelerations at a point of the hull
frame, e.g. a seat at the deck edge).
"""

from __future__ import annotations

import argparse
import math
import os

import numpy as np

from ..errors import HullInputError
from ._common import (
    MAX_SECTIONS,
    MAX_SEGMENTS,
    MIN_SECTIONS,
    MIN_SEGMENTS,
    bounded_float,
    check_seakeeping_size,
    emit_json,
    load_hull_arg,
    output_path,
    parse_range,
    positive_float,
    whole_number,
)

#: the most headings of one sweep (each costs the excitation and the equations of one evaluation)
MAX_HEADINGS = 73


def register(sub: argparse._SubParsersAction, common: argparse.ArgumentParser) -> None:
    """Add the ``seakeeping`` sub-command."""
    p = sub.add_parser(
        "seakeeping", parents=[common], help="strip-theory heave, pitch, sway, roll and yaw RAOs in regular waves",
        description="Strip-theory (Salvesen-Tuck-Faltinsen) motions of a monohull or catamaran in regular waves.",
    )
    p.add_argument("hull", metavar="HULL", help="hull file or parent name (a demihull with --s-over-l)")
    p.add_argument("--fn", type=float, required=True, help="Froude number U/sqrt(gL) (>= 0)")
    p.add_argument("--s-over-l", type=positive_float("--s-over-l"), default=None,
                   help="demihull centre spacing over L (catamaran); default a monohull")
    p.add_argument("--heading", type=float, default=180.0, help="wave heading, deg (180 head seas, default)")
    p.add_argument("--freq-nd", default="0.5:4:36", metavar="A:B:N",
                   help="wave frequencies omega0 sqrt(L/g) (default 0.5:4:36)")
    p.add_argument("--kyy", type=positive_float("--kyy"), default=0.25, help="pitch radius of gyration / L (0.25)")
    p.add_argument("--kxx", default="0.4", metavar="K|Km",
                   help="roll radius of gyration over the overall waterline beam (0.4), or absolute with 'm' (2.1m)")
    p.add_argument("--kzz", type=positive_float("--kzz"), default=None,
                   help="yaw radius of gyration / L (default --kyy)")
    p.add_argument("--roll-damping", type=float, default=None, metavar="FRACTION",
                   help="roll damping added to the potential damping, fraction of critical (any hull)")
    p.add_argument("--viscous-roll", dest="viscous_roll", action="store_true", default=None,
                   help="add Ikeda's viscous roll damping (default for a monohull; Ikeda is for monohulls)")
    p.add_argument("--no-viscous-roll", dest="viscous_roll", action="store_false",
                   help="potential roll damping only (plus --roll-damping)")
    p.add_argument("--roll-amplitude", type=positive_float("--roll-amplitude", 45.0, " deg"), default=10.0,
                   metavar="DEG", help="roll amplitude at which the viscous damping is linearised, deg (10)")
    p.add_argument("--bilge-keel", default=None, metavar="LENGTH,BREADTH",
                   help="each of the two bilge keels, m (Ikeda's bilge-keel damping)")
    p.add_argument("--allow-negative-gm", action="store_true",
                   help="accept GM_T <= 0 (roll flagged) instead of refusing it")
    lat = p.add_mutually_exclusive_group()
    lat.add_argument("--lateral", dest="lateral", action="store_true", default=None,
                     help="solve sway, roll and yaw at any heading (default: when the heading is oblique)")
    lat.add_argument("--no-lateral", dest="lateral", action="store_false", help="heave and pitch only")
    p.add_argument("--point", action="append", default=None, metavar="X,Y,Z",
                   help="a point (hull frame, m; y from the centreline) for motions and accelerations; repeatable")
    p.add_argument("--lcg", type=bounded_float("--lcg", 1e5, " m"), default=None,
                   help="x of the centre of gravity, m (default the LCB)")
    p.add_argument("--kg", type=bounded_float("--kg", 1e5, " m"), default=None,
                   help="centre of gravity above the keel, m (default at the VCB)")
    p.add_argument("--interaction", choices=("auto", "none", "2d", "one-way"), default=None,
                   help="twin-hull interaction of the sections (van 't Veer & Siregar 1995): auto (default for a "
                        "catamaran: S2, S3 or S0 per frequency and section by where the waves go), none (S0), "
                        "2d (S2, two-way), one-way (S3)")
    p.add_argument("--sections", type=whole_number("--sections", MIN_SECTIONS, MAX_SECTIONS),
                   default=20, help="strips along the length (default 20)")
    p.add_argument("--segments", type=whole_number("--segments", MIN_SEGMENTS, MAX_SEGMENTS),
                   default=20, help="segments per side of a section (default 20)")
    p.add_argument("--no-lid", action="store_true", help="no waterline lid (irregular frequencies stay)")
    p.add_argument("--transom-terms", action="store_true", help="include STF's transom (end) terms")
    p.add_argument("--damping", type=float, default=None, metavar="FRACTION",
                   help="supplemental heave and pitch damping, fraction of critical")
    p.add_argument("--sea", default=None, metavar="Hs,Tp[,spectrum]",
                   help="irregular-sea statistics (spectrum bretschneider|ittc|jonswap|pierson-moskowitz)")
    p.add_argument("--positions", default=None, metavar="X1,X2,..",
                   help="stations x (hull frame, m) for the statistics (default bow, 0.15 L aft of it, CG)")
    p.add_argument("--clearance", type=positive_float("--clearance"), default=None,
                   help="cross-deck clearance above the water, m (water contacts per hour)")
    p.add_argument("--threshold-velocity", type=positive_float("--threshold-velocity"), default=None,
                   help="slamming threshold velocity, m/s (default 0.093 sqrt(gL), Ochi)")
    p.add_argument("--headings", default=None, metavar="B1,B2,..|A:B:N",
                   help="a sweep over wave headings, deg (the section solutions shared): a table of peak values")
    p.add_argument("--polar", type=output_path("--polar", plot=True), default=None, metavar="FILE.png",
                   help="with --headings: a polar plot of the peak roll RAO (or, with --sea and --point, the RMS "
                        "lateral acceleration at the first point) over the headings")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plot", type=output_path("--plot", plot=True), default=None, metavar="FILE.png",
                   help="write the RAO and acceleration curves")
    p.set_defaults(func=_run)


def _positions(text: str | None, flag: str = "--positions") -> list[float] | None:
    if text is None:
        return None
    try:
        vals = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise HullInputError(f"{flag} '{text}': expected numbers separated by commas") from None
    if not vals or not all(math.isfinite(v) for v in vals):
        raise HullInputError(f"{flag} '{text}': expected finite numbers separated by commas")
    return vals


def _kxx(text: str) -> tuple[float, float | None]:
    """``--kxx``: (fraction of the overall beam, None) or (0.4, absolute radius in m) for a value ending in 'm'."""
    t = str(text).strip()
    absolute = t.endswith("m")
    try:
        value = float(t[:-1] if absolute else t)
    except ValueError:
        raise HullInputError(f"--kxx '{text}': expected a number (over the beam) or a length like 2.1m") from None
    if not (math.isfinite(value) and value > 0):
        raise HullInputError(f"--kxx '{text}': the roll radius of gyration must be > 0")
    return (0.4, value) if absolute else (value, None)


def _numbers(text: str, count: int, low: float, high: float) -> tuple[float, ...] | None:
    """``count`` comma-separated numbers, each finite and in (low, high), else None."""
    try:
        vals = tuple(float(v) for v in text.split(","))
    except ValueError:
        return None
    return vals if len(vals) == count and all(math.isfinite(v) and low < v < high for v in vals) else None


def _bilge_keel(text: str | None) -> tuple[float, float] | None:
    """``--bilge-keel LENGTH,BREADTH`` (m)."""
    if text is None:
        return None
    vals = _numbers(text, 2, 0.0, 1e4)
    if vals is None:
        raise HullInputError(f"--bilge-keel '{text}': expected LENGTH,BREADTH in m, both > 0")
    return vals


def _points(items: list[str] | None) -> list[tuple[float, float, float]]:
    """``--point X,Y,Z`` values (hull frame, m)."""
    out = []
    for text in items or []:
        vals = _numbers(text, 3, -1e5, 1e5)
        if vals is None:
            raise HullInputError(f"--point '{text}': expected three finite coordinates X,Y,Z in m")
        out.append(vals)
    return out


def _point_motions(resp, points: list[tuple[float, float, float]]) -> list[dict]:
    """Amplitudes per unit wave amplitude at each point: displacement (m/m) and acceleration (m/s^2 per m)."""
    out = []
    for x, y, z in points:
        m = resp.point_motion(x, y, z)
        out.append({"x": x, "y": y, "z": z,
                    **{f"{k}_amplitude": np.abs(v).tolist() for k, v in m.items()},
                    "vertical_phase_deg": np.degrees(np.angle(m["vertical"])).tolist(),
                    "lateral_phase_deg": np.degrees(np.angle(m["lateral"])).tolist()})
    return out


def _run(args: argparse.Namespace) -> int:
    from ..seakeeping import seakeeping
    from ..seastate import lateral_statistics, parse_sea, sea_statistics

    hull = load_hull_arg(args.hull)
    freq = parse_range(args.freq_nd, "--freq-nd")
    check_seakeeping_size(freq.size, args.sections, args.segments)
    if args.headings is not None:  # the sweep's shared solve: at most REUSE_GRID x the frequencies
        from ..seakeeping.evaluation import REUSE_GRID

        check_seakeeping_size(REUSE_GRID * freq.size, args.sections, args.segments)
    sea = parse_sea(args.sea) if args.sea is not None else None
    positions = _positions(args.positions)
    if args.sections < 1:
        raise HullInputError(f"--sections {args.sections}: must be >= 1")
    if args.segments < 2:
        raise HullInputError(f"--segments {args.segments}: must be >= 2")
    interaction = args.interaction or ("auto" if args.s_over_l is not None else "none")
    kxx, kxx_m = _kxx(args.kxx)
    points = _points(args.point)
    resp = seakeeping(
        hull, args.fn, s_over_l=args.s_over_l, heading_deg=args.heading, freq_nd=freq, kyy=args.kyy,
        lcg=args.lcg, kg=args.kg, interaction=interaction, n_sections=args.sections,
        n_segments=args.segments, lid=not args.no_lid, transom_terms=args.transom_terms,
        supplemental_damping=args.damping, rho=args.rho, g=args.g, kxx=kxx, kxx_m=kxx_m, kzz=args.kzz,
        lateral=args.lateral, roll_damping=args.roll_damping, allow_negative_gm=args.allow_negative_gm,
        viscous_roll_damping=args.viscous_roll, roll_amplitude_deg=args.roll_amplitude,
        bilge_keel=_bilge_keel(args.bilge_keel),
    )
    stats = lateral = None
    if sea is not None:
        stats = sea_statistics(resp, sea, positions, clearance=args.clearance, hull=hull,
                               threshold_velocity=args.threshold_velocity)
        if resp.lateral or points:
            lateral = lateral_statistics(resp, sea, points)
    sweep = _sweep(args, hull, freq, interaction, kxx, kxx_m, sea, points) if args.headings is not None else None
    if args.plot:
        from ..plotting.seakeeping import plot_response

        plot_response(resp, args.plot)
        if resp.lateral:
            from ..plotting.lateral import plot_lateral

            stem, ext = os.path.splitext(args.plot)
            plot_lateral(resp, f"{stem}-lateral{ext}")
    if args.json:
        out = resp.to_dict()
        if points:
            out["points"] = _point_motions(resp, points)
        if stats is not None:
            out["sea"] = stats.to_dict()
            if lateral is not None:
                out["sea"]["lateral"] = lateral.to_dict()
        if sweep is not None:
            out["headings"] = sweep
        emit_json(out)
        return 0
    _print_table(resp)
    if resp.lateral:
        _print_lateral(resp)
    for pt in _point_motions(resp, points):
        _print_point(resp, pt)
    if stats is not None:
        _print_sea(stats)
    if lateral is not None:
        _print_lateral_sea(lateral)
    if sweep is not None:
        _print_sweep(sweep)
    return 0


def _sweep(args: argparse.Namespace, hull, freq, interaction: str, kxx: float, kxx_m: float | None, sea,
           points: list) -> list[dict]:
    """``--headings``: the peak RAOs (and sea-state values at the first point) per heading; ``--polar``."""
    from ..seakeeping import seakeeping_headings
    from ..seastate import lateral_statistics

    text = args.headings
    headings = (list(parse_range(text, "--headings", MAX_HEADINGS)) if ":" in text
                else _positions(text, "--headings"))
    if len(headings) > MAX_HEADINGS:
        raise HullInputError(f"--headings '{text}': at most {MAX_HEADINGS} headings")

    resps = seakeeping_headings(
        hull, args.fn, headings, s_over_l=args.s_over_l, freq_nd=freq, kyy=args.kyy, lcg=args.lcg, kg=args.kg,
        interaction=interaction, n_sections=args.sections, n_segments=args.segments, lid=not args.no_lid,
        transom_terms=args.transom_terms, supplemental_damping=args.damping, rho=args.rho, g=args.g, kxx=kxx,
        kxx_m=kxx_m, kzz=args.kzz, lateral=True, roll_damping=args.roll_damping,
        allow_negative_gm=args.allow_negative_gm, viscous_roll_damping=args.viscous_roll,
        roll_amplitude_deg=args.roll_amplitude, bilge_keel=_bilge_keel(args.bilge_keel),
    )
    rows = []
    for h, r in zip(headings, resps):
        row = {"heading_deg": float(h), **{f"peak_{m}_rao": float(np.max(getattr(r, f"{m}_rao")))
                                            for m in ("heave", "pitch", "sway", "roll", "yaw")},
               "flagged": int(np.sum(r.flagged))}
        if sea is not None and points:
            p = lateral_statistics(r, sea, points[:1]).points[0]
            row.update(rms_vertical_acceleration=p.rms_vertical_acceleration,
                       rms_lateral_acceleration=p.rms_lateral_acceleration, msi_percent=p.msi_percent)
        rows.append(row)
    if args.polar:
        from ..plotting.lateral import plot_polar

        key, label = (("rms_lateral_acceleration", "RMS lateral acceleration at the point, m/s^2")
                      if sea is not None and points else ("peak_roll_rao", r"peak roll $|\eta_4|/(kA)$"))
        plot_polar([r["heading_deg"] for r in rows], [r[key] for r in rows], args.polar, label)
    return rows


def _print_sweep(rows: list[dict]) -> None:
    print("headings: peak RAOs (heave |eta3|/A, pitch, roll, yaw over kA; sway |eta2|/A)")
    extra = "rms_lateral_acceleration" in rows[0]
    print(f"{'heading':>8} {'heave':>8} {'pitch':>8} {'sway':>8} {'roll':>8} {'yaw':>8} {'flagged':>7}"
          + (f" {'rms az':>8} {'rms ay':>8} {'MSI %':>7}" if extra else ""))
    for r in rows:
        line = (f"{r['heading_deg']:8.4g} {r['peak_heave_rao']:8.4g} {r['peak_pitch_rao']:8.4g} "
                f"{r['peak_sway_rao']:8.4g} {r['peak_roll_rao']:8.4g} {r['peak_yaw_rao']:8.4g} {r['flagged']:7d}")
        if extra:
            line += (f" {r['rms_vertical_acceleration']:8.4g} {r['rms_lateral_acceleration']:8.4g} "
                     f"{r['msi_percent']:7.3g}")
        print(line)
    if extra:
        print("  (rms az, ay: vertical and lateral acceleration at the first --point, m/s^2)")


def _print_lateral_sea(s) -> None:
    print(f"  sway RMS {s.sway_rms:.4g} m, roll RMS {s.roll_rms_deg:.4g} deg (significant "
          f"{s.roll_significant_deg:.4g} deg), yaw RMS {s.yaw_rms_deg:.4g} deg")
    for p in s.points:
        print(f"  point ({p.x:g}, {p.y:g}, {p.z:g}) m: RMS vertical acc. {p.rms_vertical_acceleration:.4g} m/s^2, "
              f"lateral {p.rms_lateral_acceleration:.4g} m/s^2, MSI {p.msi_percent:.3g} %")


def _print_table(r) -> None:
    kind = f"catamaran S/L {r.s_over_l:g} ({r.interaction})" if r.s_over_l else "monohull"
    print(f"seakeeping: {kind}, Fn {r.fn:g} (U {r.speed:.4g} m/s), heading {r.heading_deg:g} deg, L {r.length:.4g} m")
    print(f"{'w0*sqrt(L/g)':>12} {'omega':>8} {'omega_e':>8} {'heave':>8} {'ph3 deg':>8} {'pitch':>8} "
          f"{'ph5 deg':>8} {'heave_acc':>9} {'pitch_acc':>9}")
    for i in range(r.freq_nd.size):
        flag = "  *" if r.flagged[i] else ""
        print(f"{r.freq_nd[i]:12.4g} {r.omega[i]:8.4g} {r.omega_e[i]:8.4g} {r.heave_rao[i]:8.4g} "
              f"{r.heave_phase_deg[i]:8.1f} {r.pitch_rao[i]:8.4g} {r.pitch_phase_deg[i]:8.1f} "
              f"{r.heave_acc_nd[i]:9.4g} {r.pitch_acc_nd[i]:9.4g}{flag}")
    if np.any(r.flagged):
        print("  * flagged: resonance, ill-conditioned system, near-zero encounter frequency or a step where the "
              "interaction scheme changes between sections")
    if r.s_over_l and len(set(r.interaction_used)) > 1:
        changes = [f"{r.freq_nd[i]:.3g}: {r.interaction_used[i - 1]} -> {r.interaction_used[i]}"
                   for i in range(1, r.freq_nd.size) if r.interaction_used[i] != r.interaction_used[i - 1]]
        print("  interaction scheme changes at w0*sqrt(L/g) " + "; ".join(changes))


def _print_lateral(r) -> None:
    print(f"lateral: GM_T {r.gm_t:.4g} m, kxx {r.kxx_m:.4g} m (roll about G; roll and yaw over the wave slope kA)")
    print(f"{'w0*sqrt(L/g)':>12} {'sway':>8} {'ph2 deg':>8} {'roll':>8} {'ph4 deg':>8} {'yaw':>8} {'ph6 deg':>8}")
    sway, roll, yaw = r.sway_rao, r.roll_rao, r.yaw_rao
    ph2, ph4, ph6 = (r.phase_deg(m) for m in ("sway", "roll", "yaw"))
    for i in range(r.freq_nd.size):
        flag = "  *" if r.lateral_flagged[i] else ""
        print(f"{r.freq_nd[i]:12.4g} {sway[i]:8.4g} {ph2[i]:8.1f} {roll[i]:8.4g} {ph4[i]:8.1f} {yaw[i]:8.4g} "
              f"{ph6[i]:8.1f}{flag}")
    c, i = r.coefficients, int(np.argmax(roll))
    total, potential = float(c["B44"][i]), float(c["B44_potential"][i])
    viscous = float(c["B44_viscous"][i]) if "B44_viscous" in c else 0.0
    def share(v: float) -> float:
        return 100.0 * v / total if total > 0 else 0.0

    print(f"  roll damping at the roll peak (w0*sqrt(L/g) {r.freq_nd[i]:.3g}): B44 {total:.4g} N m s/rad = "
          f"potential {share(potential):.0f} % + viscous (Ikeda) {share(viscous):.0f} % + "
          f"fraction of critical {share(total - potential - viscous):.0f} %")


def _print_point(r, pt: dict) -> None:
    print(f"point x {pt['x']:g} m, y {pt['y']:g} m, z {pt['z']:g} m: amplitudes per m of wave amplitude")
    print(f"{'w0*sqrt(L/g)':>12} {'vert m/m':>9} {'lat m/m':>9} {'vert acc':>9} {'lat acc':>9}  (acc in m/s^2 per m)")
    for i in range(r.freq_nd.size):
        print(f"{r.freq_nd[i]:12.4g} {pt['vertical_amplitude'][i]:9.4g} {pt['lateral_amplitude'][i]:9.4g} "
              f"{pt['vertical_acceleration_amplitude'][i]:9.4g} {pt['lateral_acceleration_amplitude'][i]:9.4g}")


def _print_sea(s) -> None:
    sea = s.sea
    print(f"irregular sea: {sea.spectrum}, Hs {sea.hs:g} m, Tp {sea.peak_period:.4g} s "
          f"(grid captures {100 * s.wave_m0_captured:.1f} % of the wave energy)")
    print(f"  heave RMS {s.heave_rms:.4g} m, significant {s.heave_significant:.4g} m")
    print(f"  pitch RMS {s.pitch_rms_deg:.4g} deg, significant {s.pitch_significant_deg:.4g} deg")
    print(f"{'x m':>9} {'keel y m':>9} {'keel z m':>9} {'rms disp':>9} {'rms acc':>9} {'rms rel':>9} {'MSI %':>7} "
          f"{'contacts/h':>10} {'slams/h':>9}")
    for p in s.positions:
        wc = "-" if p.water_contacts_per_hour is None else f"{p.water_contacts_per_hour:.4g}"
        ky, kz, sl = ("-" if v is None else f"{v:.4g}" for v in (p.keel_y, p.keel_z, p.slams_per_hour))
        print(f"{p.x:9.4g} {ky:>9} {kz:>9} {p.rms_displacement:9.4g} {p.rms_acceleration:9.4g} "
              f"{p.rms_relative_motion:9.4g} {p.msi_percent:7.3g} {wc:>10} {sl:>9}")
    print("  slams counted at the keel point (x, keel y, keel z: hull frame) of each station; "
          "'-': keel not below the waterline")
