#!/usr/bin/env python3
"""Blend two parent hulls, check the blend's particulars, and export its offset table.

What it shows, step by step, as a designer would script it:

1. load two parents of one topology from the library (``chine-transom``, Doctors' (1996) hard-chine
   transom demihull, and ``bulb-deep``, his deep "platypus" bulbous bow);
2. blend them (Doctors 1996: x = sum a_i x_i, the same for y and z) at the first parent's wetted
   length and displaced volume (``fix="length-displacement"``: the overall factors k_y = k_z keep
   the sections' shape);
3. compare the blend's hydrostatic particulars with the parent's and check that what was to be
   held (wetted length, volume) was held;
4. write the hull file, the offset table a loftsman reads (millimetres, stations over the whole
   hull, the design waterline one of the waterlines, keel, chine and sheer heights) and the same
   numbers as CSV (metres, one row per station and waterline).

Run:  python3 examples/blend_and_offsets.py [-o OUTDIR] [--bulb 0.5] [--stations 21]

Writes ``OUTDIR/blend.hull.json``, ``OUTDIR/offsets.txt``, ``OUTDIR/offsets.csv`` and
``OUTDIR/particulars.json`` (default OUTDIR ``./example-output/blend-and-offsets``).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path
from typing import Any

from hullblend.blending import blend
from hullblend.export import write_offsets, write_offsets_csv
from hullblend.geometry import Hull, atomic_write_text, write_hull
from hullblend.hydrostatics import Hydrostatics, hydrostatics
from hullblend.parents import load_parent

log = logging.getLogger("examples.blend_and_offsets")

PARENTS = ("chine-transom", "bulb-deep")
#: particulars compared, with their units
PARTICULARS = (("length_wetted", "m"), ("length_wl", "m"), ("beam_wl", "m"), ("draft", "m"), ("volume", "m^3"),
               ("displacement", "kg"), ("wetted_surface", "m^2"), ("lcb", "m"), ("cb", "-"), ("cp", "-"),
               ("cwp", "-"))
#: the blend holds the wetted length and volume of the first parent to this relative tolerance
HELD_TOLERANCE = 1e-3


def make_blend(bulb: float) -> tuple[Hull, Hull]:
    """The first parent and the blend ``(1 - bulb) chine-transom + bulb bulb-deep`` at its length and volume."""
    parents = [load_parent(n) for n in PARENTS]
    hull = blend(parents, [1.0 - bulb, bulb], fix="length-displacement", name=f"chine-transom+{bulb:g}bulb-deep")
    return parents[0], hull


def compare(parent: Hydrostatics, hull: Hydrostatics) -> list[dict[str, Any]]:
    """One row per particular: parent's value, blend's, change in percent."""
    rows = []
    for key, unit in PARTICULARS:
        a, b = getattr(parent, key), getattr(hull, key)
        rows.append({"particular": key, "unit": unit, "parent": a, "blend": b,
                     "change_pct": 100.0 * (b - a) / a if a else None})
    return rows


def check_held(rows: list[dict[str, Any]]) -> None:
    """Raise if the blend did not keep the wetted length and the volume it was asked to hold."""
    for r in rows:
        if r["particular"] in ("length_wetted", "volume") and abs(r["change_pct"]) > 100 * HELD_TOLERANCE:
            raise RuntimeError(f"{r['particular']} changed by {r['change_pct']:.3f} %: the blend should hold it")


def main(argv: list[str] | None = None) -> int:
    """Blend, check, export; returns the exit status."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--outdir", type=Path, default=Path("example-output") / "blend-and-offsets",
                    help="output folder (created)")
    ap.add_argument("--bulb", type=float, default=0.5, help="blend factor of bulb-deep (default 0.5)")
    ap.add_argument("--stations", type=int, default=21, help="stations of the offset table (default 21)")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(name)s: %(message)s")
    args.outdir.mkdir(parents=True, exist_ok=True)

    parent, hull = make_blend(args.bulb)
    log.info("blended %s", hull.name)
    rows = compare(hydrostatics(parent), hydrostatics(hull))
    check_held(rows)
    for r in rows:
        log.info("%-15s %-4s parent %10.4g  blend %10.4g  (%+.2f %%)", r["particular"], r["unit"], r["parent"],
                 r["blend"], r["change_pct"] or 0.0)

    write_hull(hull, args.outdir / "blend.hull.json")
    table = write_offsets(hull, args.outdir / "offsets.txt", n_stations=args.stations)
    write_offsets_csv(hull, args.outdir / "offsets.csv", n_stations=args.stations)
    atomic_write_text(args.outdir / "particulars.json",
                      json.dumps({"hull": hull.name, "particulars": rows}, indent=1) + "\n")

    vol = next(r for r in rows if r["particular"] == "volume")
    print(f"{hull.name}: volume {vol['blend']:.4g} m^3 ({vol['change_pct']:+.3f} % of {PARENTS[0]}), "
          f"offsets at {table.x.size} stations x {table.z.size} waterlines (DWL z = {table.design_waterline:.4g} m) "
          f"written to {args.outdir}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
