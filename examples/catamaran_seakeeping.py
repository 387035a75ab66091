#!/usr/bin/env python3
"""Seakeeping of a catamaran in a sea state: RAOs in regular waves, then statistics in irregular seas.

What it shows:

1. strip-theory (Salvesen, Tuck & Faltinsen 1970) heave and pitch RAOs of a catamaran of two
   ``chine-transom`` demihulls (Doctors' 1996 Parent 1, 18.5 m waterline) at S/L 0.3, Fn 0.5,
   head seas, with the twin-hull interaction chosen per frequency (``interaction="auto"``:
   van 't Veer & Siregar 1995);
2. the response in irregular seas (:mod:`hullblend.seastate`): a JONSWAP sea (Hasselmann et al.
   1973, gamma 3.3) and a Bretschneider sea (ITTC 1978) of the same Hs and Tp; for each, heave
   and pitch RMS and significant values, and at the bow, Ochi's (1964) slamming station 0.15 L
   aft of it and the centre of gravity: the significant vertical acceleration, the motion-sickness
   incidence (O'Hanlon & McCauley 1974, 2 h) and slams per hour at the keel of each station;
3. the RAO table as CSV, the statistics as JSON, the RAO and acceleration curves as PNG.

The defaults are small for speed (12 strips, 10 segments, 16 frequencies); ``--full`` uses the
toolkit's defaults (20 x 20, 36 frequencies).

Run:  python3 examples/catamaran_seakeeping.py [-o OUTDIR] [--hs 1.5] [--tp 6] [--full]

Writes ``OUTDIR/raos.csv``, ``OUTDIR/sea.json`` and ``OUTDIR/raos.png`` (default OUTDIR
``./example-output/catamaran-seakeeping``).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import logging
import sys
from pathlib import Path
from typing import Any

import numpy as np

from hullblend.conventions import GRAVITY
from hullblend.geometry import atomic_write_text
from hullblend.parents import load_parent
from hullblend.plotting.seakeeping import plot_response
from hullblend.seakeeping import MotionResponse, seakeeping
from hullblend.seastate import SeaState, SeaStatistics, sea_statistics

log = logging.getLogger("examples.catamaran_seakeeping")

DEMIHULL = "chine-transom"
S_OVER_L = 0.3
FN = 0.5
#: (sections, segments, frequencies): small for speed, or the toolkit's defaults
QUICK, FULL = (12, 10, 16), (20, 20, 36)
RAO_COLUMNS = ("freq_nd", "omega", "omega_e", "heave_rao", "heave_phase_deg", "pitch_rao", "pitch_phase_deg",
               "heave_acc_nd", "pitch_acc_nd", "flagged")


def response(full: bool) -> MotionResponse:
    """Heave and pitch of the catamaran in regular head waves, omega0 sqrt(L/g) = 0.5 ... 4."""
    n_sections, n_segments, n_freq = FULL if full else QUICK
    return seakeeping(load_parent(DEMIHULL), FN, s_over_l=S_OVER_L, heading_deg=180.0,
                      freq_nd=np.linspace(0.5, 4.0, n_freq), interaction="auto", n_sections=n_sections,
                      n_segments=n_segments)


def rao_csv(r: MotionResponse) -> str:
    """The RAO table, one row per frequency (units as ``hullblend seakeeping --json``)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(RAO_COLUMNS)
    for i in range(r.freq_nd.size):
        w.writerow([f"{float(getattr(r, c)[i]):.6g}" if c != "flagged" else int(r.flagged[i]) for c in RAO_COLUMNS])
    return buf.getvalue()


def seas(hs: float, tp: float) -> list[SeaState]:
    """A JONSWAP and a Bretschneider sea of the same Hs (m) and Tp (s)."""
    return [SeaState(hs, tp, "jonswap", 3.3), SeaState(hs, tp, "bretschneider")]


def summarise(stats: SeaStatistics) -> dict[str, Any]:
    """The figures a designer quotes for one sea: motions, and per station acceleration, MSI, slams."""
    names = ("bow", "Ochi station", "CG")
    return {
        "sea": stats.sea.to_dict(), "heave_significant_m": stats.heave_significant,
        "pitch_significant_deg": stats.pitch_significant_deg, "wave_m0_captured": stats.wave_m0_captured,
        "stations": [{"where": n, "x": p.x, "keel_y": p.keel_y, "keel_z": p.keel_z,
                      "significant_acceleration_m_s2": p.significant_acceleration,
                      "significant_acceleration_g": p.significant_acceleration / GRAVITY,
                      "msi_percent": p.msi_percent, "slams_per_hour": p.slams_per_hour}
                     for n, p in zip(names, stats.positions)],
    }


def main(argv: list[str] | None = None) -> int:
    """RAOs, statistics in two seas, outputs; returns the exit status."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--outdir", type=Path, default=Path("example-output") / "catamaran-seakeeping",
                    help="output folder (created)")
    ap.add_argument("--hs", type=float, default=1.5, help="significant wave height, m (default 1.5)")
    ap.add_argument("--tp", type=float, default=6.0, help="peak period, s (default 6)")
    ap.add_argument("--full", action="store_true", help="20 strips x 20 segments, 36 frequencies")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s")
    args.outdir.mkdir(parents=True, exist_ok=True)

    hull = load_parent(DEMIHULL)
    r = response(args.full)
    log.info("RAOs: %d frequencies, peak heave RAO %.3g at omega0 sqrt(L/g) = %.3g, interaction used: %s",
             r.freq_nd.size, float(r.heave_rao.max()), float(r.freq_nd[np.argmax(r.heave_rao)]),
             ", ".join(sorted(set(r.interaction_used))))
    atomic_write_text(args.outdir / "raos.csv", rao_csv(r))
    plot_response(r, args.outdir / "raos.png")

    results = []
    for sea in seas(args.hs, args.tp):
        st = sea_statistics(r, sea, hull=hull)
        s = summarise(st)
        results.append(s)
        for p in s["stations"]:
            slams = "- (keel not below the waterline)" if p["slams_per_hour"] is None else f"{p['slams_per_hour']:.3g}"
            log.info("%s: %-12s x %6.2f m: significant acceleration %.3g g, MSI %.3g %%, slams/h %s", sea.spectrum,
                     p["where"], p["x"], p["significant_acceleration_g"], p["msi_percent"], slams)
    atomic_write_text(args.outdir / "sea.json", json.dumps({"demihull": DEMIHULL, "s_over_l": S_OVER_L, "fn": FN,
                                                            "seas": results}, indent=1) + "\n")
    for s in results:
        bow = s["stations"][0]
        print(f"{s['sea']['spectrum']} Hs {s['sea']['hs']:g} m Tp {s['sea']['tp']:g} s: heave significant "
              f"{s['heave_significant_m']:.3g} m, pitch {s['pitch_significant_deg']:.3g} deg, bow acceleration "
              f"{bow['significant_acceleration_g']:.3g} g (significant), MSI {bow['msi_percent']:.3g} %")
    print(f"wrote {args.outdir}/raos.csv, sea.json, raos.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
