"""Helpers shared by the command modules: hull arguments, JSON output, errors.

Every command module exposes ``register(subparsers, common)`` which adds its
sub-command with ``set_defaults(func=...)``; ``func(args)`` returns an exit code.
Bad input is reported by raising :class:`hullblend.errors.HullInputError`.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import HullInputError
from ..geometry import Hull, jsonable, read_hull
from ..hydrodynamics.strips import MAX_SECTIONS, MAX_SEGMENTS, MIN_SECTIONS, MIN_SEGMENTS, check_strip_size

__all__ = [
    "FLAGS", "error_message", "load_hull_arg", "emit_json", "parse_range", "checked", "positive_float", "print_table",
    "bounded_float", "whole_number", "output_path", "output_folder", "PLOT_EXTENSIONS", "HullInputError",
    "MAX_RANGE_POINTS", "MIN_SECTIONS", "MAX_SECTIONS",
    "MIN_SEGMENTS", "MAX_SEGMENTS", "MAX_OFFSET_STATIONS", "MAX_OFFSET_WATERLINES", "MAX_PANELS",
    "MAX_EXPORT_STATIONS", "MAX_EXPORT_WATERLINES", "MAX_RHO", "MAX_G", "MAX_TRIM_DEG", "check_seakeeping_size",
]


#: The command-line flag of each physics parameter: errors raised below the CLI name the
#: parameter (``HullInputError.parameter``), and :func:`error_message` puts the flag in its place.
FLAGS: dict[str, str] = {
    "rho": "--rho",
    "g": "--g",
    "nu": "--nu",
    "s_over_l": "--s-over-l",
    "separation": "--s-over-l",
    "fn": "--fn",
    "froude": "--fn",
    "kyy": "--kyy",
    "kxx": "--kxx",
    "kxx_m": "--kxx",
    "kzz": "--kzz",
    "roll_damping": "--roll-damping",
    "viscous_roll_damping": "--viscous-roll",
    "roll_amplitude_deg": "--roll-amplitude",
    "bilge_keel": "--bilge-keel",
    "lcg": "--lcg",
    "kg": "--kg",
    "heading_deg": "--heading",
    "interaction": "--interaction",
    "supplemental_damping": "--damping",
    "freq_nd": "--freq-nd",
    "n_sections": "--sections",
    "n_segments": "--segments",
    "form_factor": "--form-factor",
    "correlation_allowance": "--ca",
    "stagger": "--stagger",
    "model": "--model",
    "n_panels": "--n-panels",
    "trim_deg": "--trim-deg",
    "draft": "--draft",
    "sea": "--sea",
    "kind": "--kind",
    "fmt": "--format",
    "nx": "--nx",
    "nz": "--nz",
    "n_stations": "--stations",
    "n_waterlines": "--waterlines",
    "length": "--length",
    "volume": "--volume",
    "fix": "--fix",
    "units": "--units",
    "waterline_spacing": "--waterline-spacing",
    "stations": "--station-list",
    "waterlines": "--waterline-list",
    "buttocks": "--buttocks",
    "frame": "--frame",
}


def error_message(exc: HullInputError) -> str:
    """The one-line message of a :class:`HullInputError`, with a physics parameter's name replaced by its flag.

    ``"s_over_l 0.05: must be ..."`` becomes ``"--s-over-l 0.05: must be ..."``; a message that
    names its parameter otherwise (``"separation S = ..."``) gets the flag in front.
    """
    msg = " ".join(str(exc).split())  # one line, whatever the physics wrote
    param = getattr(exc, "parameter", None)
    flag = FLAGS.get(param or "")
    if not flag or msg.startswith(flag):
        return msg
    if msg.startswith(f"{param} ") or msg.startswith(f"{param}:"):
        return flag + msg[len(param):]
    return f"{flag}: {msg}"


def load_hull_arg(text: str) -> Hull:
    """Resolve a HULL argument: a hull file written by the toolkit, or a parent's name.

    An existing path, or a name ending in ``.json``, is read as a hull file (:func:`read_hull`
    checks it and names the file in every error); any other text must be a parent's name.
    """
    from .. import parents

    if not text.strip():
        raise HullInputError("HULL '': empty name (give a hull file or a parent)")
    p = Path(text)
    if p.suffix == ".json" or p.exists():
        if not p.exists():
            raise HullInputError(f"HULL '{text}': no such file")
        return read_hull(p)
    if text in parents.parent_names():
        return parents.load_parent(text)
    raise HullInputError(
        f"HULL '{text}': neither a hull file nor a parent (parents: {', '.join(parents.parent_names())})"
    )


def emit_json(obj: Any) -> None:
    """Print exactly one JSON object on standard output (NaN and inf become null)."""
    sys.stdout.write(json.dumps(jsonable(obj), indent=1) + "\n")


# --------------------------------------------------------------------------------------------------------------
# Limits of the sizes and physical values a user can set. Each size bound is chosen from the memory and time its
# largest value costs (the formula beside it) and is checked by the flag's converter, before anything is allocated.
# --------------------------------------------------------------------------------------------------------------
#: Most points of an ``A:B:N`` range (--freq-nd, --fn). Memory of the results is ~20 arrays x 16 B x N (trivial);
#: time is linear in N: one strip-theory solve of every section (seakeeping) or one Michell integral (resistance)
#: per point, ~0.05-0.5 s each at the default grids, so N = 1000 is at most a few minutes.
MAX_RANGE_POINTS = 1000
# Strips (seakeeping --sections) and segments per side (--segments): MIN_SECTIONS, MAX_SECTIONS, MIN_SEGMENTS,
# MAX_SEGMENTS are the section solver's, with their formulas, in hullblend.hydrodynamics.strips; so are the
# combined limits of --sections x --segments^2 (memory) and N x --sections x --segments^2 (time) that
# check_seakeeping_size applies.
#: Offsets table of the Michell integral (resistance --nx x --nz, odd). The amplitude sums are chunked in the
#: wave-angle nodes, so memory is ~16 n_x x 4096 B of work arrays plus the 8 n_x n_z B table; time per Froude
#: number ~ n_x n_z n_nodes: 1001 x 201 is 67x the default 121 x 25.
MAX_OFFSET_STATIONS, MAX_OFFSET_WATERLINES = 1001, 201
#: Source panels of the effective-hull distortion (distort --n-panels). The panel model is a dense N x N
#: influence system: 3 x 8 N^2 B (400 MB at N = 4096) and N^3 / 3 flops (2.3e10, ~10 s) for its solve.
MAX_PANELS = 4096
#: Offsets of an export (export --stations x --waterlines): two n_s x n_w float tables (16 n_s n_w B, 16 MB at the
#: limits) and a text of ~10 n_s n_w characters; one section cut per station.
MAX_EXPORT_STATIONS, MAX_EXPORT_WATERLINES = 2001, 501
#: Largest water density, kg/m^3 (--rho): above every liquid (mercury: 13 546 kg/m^3); keeps forces finite.
MAX_RHO = 25_000.0
#: Largest gravity, m/s^2 (--g): 30 times the Earth's; keeps speeds and forces finite.
MAX_G = 300.0
#: Largest |trim|, degrees (info --trim-deg, exclusive): at 45 deg the waterline plane cuts the hull
#: end-on and the hydrostatics of a ship afloat no longer apply.
MAX_TRIM_DEG = 45.0


def check_seakeeping_size(n_freq: int, n_sections: int, n_segments: int) -> None:
    """Refuse a seakeeping size whose section-solver memory or time is beyond its limit, naming the flags.

    The products --sections x --segments^2 (layout memory, at most
    :data:`~hullblend.hydrodynamics.strips.MAX_STRIP_LAYOUT`) and N x --sections x --segments^2 (time, at
    most :data:`~hullblend.hydrodynamics.strips.MAX_STRIP_WORK`; N the points of --freq-nd) are checked
    before anything is allocated (:func:`hullblend.hydrodynamics.check_strip_size`, the formulas there).
    """
    try:
        check_strip_size(n_freq, n_sections, n_segments, names=("--freq-nd N", "--sections", "--segments"))
    except HullInputError as exc:  # the message names the flags already
        raise HullInputError(str(exc)) from None


def parse_range(text: str, flag: str, max_points: int = MAX_RANGE_POINTS) -> np.ndarray:
    """Parse ``A:B:N`` (N points from A to B) or a single value into an array; errors name the flag.

    A and B must be finite and N a whole number from 1 to ``max_points`` (:data:`MAX_RANGE_POINTS`),
    checked before the array is made.
    """
    try:
        parts = [float(v) for v in text.split(":")]
    except ValueError:
        raise HullInputError(f"{flag} '{text}': expected A:B:N or a number") from None
    if len(parts) not in (1, 3):
        raise HullInputError(f"{flag} '{text}': expected A:B:N with a whole N >= 1")
    if not all(math.isfinite(v) for v in parts[:2]):
        raise HullInputError(f"{flag} '{text}': the values must be finite")
    if len(parts) == 1:
        return np.array(parts)
    n = parts[2]
    if not math.isfinite(n) or n < 1 or n != int(n):
        raise HullInputError(f"{flag} '{text}': expected A:B:N with a whole N >= 1")
    if n > max_points:
        raise HullInputError(f"{flag} '{text}': N must be at most {max_points} (time grows with N)")
    return np.linspace(parts[0], parts[1], int(n))


def checked(
    flag: str, parse: Callable[[str], Any], ok: Callable[[Any], bool], requirement: str
) -> Callable[[str], Any]:
    """An argparse type: ``parse`` the text (a number, else "not a number"), then require ``ok`` of the value.

    Every error names the flag and the text: "FLAG 'TEXT': must be REQUIREMENT".
    """

    def conv(text: str) -> Any:
        try:
            v = parse(text)
        except (ValueError, OverflowError):
            kind = "a whole number" if parse is int else "a number"
            raise argparse.ArgumentTypeError(f"{flag} '{text}': not {kind}") from None
        if not ok(v):
            raise argparse.ArgumentTypeError(f"{flag} '{text}': must be {requirement}")
        return v

    return conv


def positive_float(flag: str, maximum: float = math.inf, unit: str = "") -> Callable[[str], float]:
    """An argparse type: a finite number > 0 (and <= ``maximum``), with an error naming the flag."""
    if maximum == math.inf:
        return checked(flag, float, lambda v: math.isfinite(v) and v > 0, "a finite number > 0")
    return checked(flag, float, lambda v: math.isfinite(v) and 0 < v <= maximum,
                   f"a finite number > 0 and <= {maximum:g}{unit}")


def bounded_float(flag: str, limit: float, unit: str = "") -> Callable[[str], float]:
    """An argparse type: a finite number of magnitude below ``limit`` (exclusive), with an error naming the flag."""
    return checked(flag, float, lambda v: math.isfinite(v) and abs(v) < limit,
                   f"finite, with magnitude < {limit:g}{unit}")


def whole_number(flag: str, minimum: int, maximum: int, odd: bool = False) -> Callable[[str], int]:
    """An argparse type: a whole number from ``minimum`` to ``maximum`` (``odd``: odd only), naming the flag.

    ``maximum`` is one of the size limits above (memory and time); the message gives it.
    """
    kind = "an odd number" if odd else "a whole number"
    return checked(flag, int, lambda v: minimum <= v <= maximum and (not odd or v % 2 == 1),
                   f"{kind} from {minimum} to {maximum} (the limit bounds memory and time)")


#: File extensions a plot can be written as (matplotlib's Agg backend, Pillow for JPEG).
PLOT_EXTENSIONS = (".png", ".pdf", ".svg", ".eps", ".ps", ".jpg", ".jpeg")
#: Room an atomic write needs in a file name beyond the name itself ('.' + NAME + '.' + 8 random + '.tmp').
_TEMP_NAME_ROOM = 16


def _writable_place(text: str, flag: str) -> Path:
    """``text`` as a path whose folder exists and takes a new file (probed), and whose name fits the folder."""
    if not text.strip():
        raise argparse.ArgumentTypeError(f"{flag} '{text}': empty path")
    p = Path(text)
    folder = p.parent
    if not folder.exists():
        raise argparse.ArgumentTypeError(f"{flag} '{text}': folder '{folder}' does not exist")
    if not folder.is_dir():
        raise argparse.ArgumentTypeError(f"{flag} '{text}': '{folder}' is not a folder")
    try:
        name_max = os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError):
        name_max = 255
    if len(os.fsencode(p.name)) > name_max - _TEMP_NAME_ROOM:
        raise argparse.ArgumentTypeError(
            f"{flag} '{text[:40]}...': file name of {len(os.fsencode(p.name))} bytes, longer than the limit "
            f"{name_max - _TEMP_NAME_ROOM}")
    try:  # the only sure test of writability (root passes os.access, /proc refuses anyway)
        fd, probe = tempfile.mkstemp(dir=folder, prefix=".hullblend-probe.")
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise argparse.ArgumentTypeError(f"{flag} '{text}': cannot write in folder '{folder}' ({exc.strerror})") from None
    return p


def output_path(flag: str, plot: bool = False) -> Callable[[str], str]:
    """An argparse type for an output file: checked before anything is computed, errors name the flag.

    The folder must exist and take a new file, the path must not be a folder, the name must fit the
    file system's limit with room for the atomic writer's temporary name, and (``plot``) the extension
    must be one of :data:`PLOT_EXTENSIONS`. Nothing is created (the probe file is removed).
    """

    def conv(text: str) -> str:
        p = _writable_place(text, flag)
        if p.is_dir():
            raise argparse.ArgumentTypeError(f"{flag} '{text}': is a folder")
        if plot and p.suffix.lower() not in PLOT_EXTENSIONS:
            raise argparse.ArgumentTypeError(
                f"{flag} '{text}': a plot needs one of the extensions {', '.join(PLOT_EXTENSIONS)}")
        return text

    return conv


def output_folder(flag: str) -> Callable[[str], str]:
    """An argparse type for an output folder: an existing folder, or a new one in a writable folder (not a file)."""

    def conv(text: str) -> str:
        p = _writable_place(text, flag)
        if p.exists() and not p.is_dir():
            raise argparse.ArgumentTypeError(f"{flag} '{text}': exists and is not a folder")
        return text

    return conv


#: Units of the hydrostatic quantities in the text tables (``info``, ``blend``, ``import``, ``demo``).
UNITS: dict[str, str] = {
    "length_wl": "m", "length_wetted": "m", "beam_wl": "m", "draft": "m", "volume": "m^3", "displacement": "kg",
    "wetted_surface": "m^2", "waterplane_area": "m^2", "lcb": "m (x)", "lcb_over_l": "(fraction of L_WL, + forward)",
    "vcb": "m (z)", "lcf": "m (x)", "bm_t": "m", "bm_l": "m", "kb": "m", "transom_area": "m^2", "separation": "m",
    "s_over_l": "", "cb": "", "cp": "", "cm": "", "cwp": "",
}


def print_table(rows: list[tuple[str, Any]], title: str | None = None, units: dict[str, str] | None = None) -> None:
    """Print name/value rows as an aligned plain-text table, with each value's unit where ``units`` names one."""
    if title:
        print(title)
    w = max((len(r[0]) for r in rows), default=0)
    for name, val in rows:
        if isinstance(val, float):
            val = f"{val:.6g}"
        unit = (units or {}).get(name, "")
        print(f"  {name:<{w}}  {val}" + (f" {unit}" if unit else ""))
