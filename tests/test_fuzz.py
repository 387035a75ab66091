"""Fuzz suite of the command line: hundreds of bad inputs, each refused cleanly (issue 15).

Every case runs in-process through :func:`hullblend.cli.main` and must give exit status 2,
exactly one line on standard error naming the culprit (the flag or the file), no traceback and
no file left behind. Three families are generated: bad hull files (encodings, other file
kinds, JSON depth, types, shapes, non-finite and implausible numbers) given to every command
that reads a hull, bad flag values for every command, and bad output paths for every flag
that writes a file. The optimiser adds three more: bad study keys and files (refused when the study is
read: no evaluation, no run folder), bad ``optimise`` flags, and run archives spoiled row by row
(invalid JSON, bad genomes, bad RNG states), which ``--resume`` refuses naming the archive and leaves
as they are. The size cases (runaway frequencies, sections, panels, ...) run under a
memory and time guard, so that a missing limit fails the test instead of the machine.

The first bad-hull-file family runs through ``info`` only in the fast suite; the cross product
with every other command is marked slow (``--runslow``).
"""

from __future__ import annotations

import contextlib
import gzip
import json
import os
import resource
import signal
import struct
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from hulls import wigley

from hullblend.cli import main
from hullblend.geometry import hull_to_dict, write_hull

#: Memory head-room (bytes of address space beyond the current) and time (s) allowed to one case.
MEMORY_HEADROOM = 3 * 1024**3
TIME_LIMIT = 60


# ------------------------------------------------------------------ bad hull files
def _good() -> dict:
    return json.loads(json.dumps(hull_to_dict(wigley())))


def _mutated(**changes: object) -> bytes:
    d = _good()
    for k, v in changes.items():
        if v is _DROP:
            d.pop(k)
        else:
            d[k] = v
    return json.dumps(d).encode()


_DROP = object()


def _points(f: Callable[[list], object]) -> bytes:
    d = _good()
    d["points"] = f(d["points"])
    return json.dumps(d).encode()


def _set_point(value: object) -> Callable[[list], list]:
    def f(p: list) -> list:
        p[3][4][1] = value
        return p
    return f


def _binary_stl() -> bytes:
    tri = struct.pack("<12fH", *([0.0] * 3 + [0, 0, 0, 1, 0, 0, 0, 1, 0]), 0)
    return b"binary STL header".ljust(80, b"\0") + struct.pack("<I", 2) + tri * 2


def _nested(depth: int) -> bytes:
    return b"[" * depth + b"]" * depth


def _nested_in_points(depth: int) -> bytes:
    text = json.dumps(_good())
    return text.replace('"points": [', '"points": ' + "[" * depth + "[", 1).replace(
        '"girth_knuckle"', "]" * depth + ', "girth_knuckle"', 1).encode()


def _scaled(factor: float) -> Callable[[list], list]:
    return lambda p: [[[c * factor for c in q] for q in s] for s in p]


_GOOD_TEXT = json.dumps(_good())


def _replace_first_coordinate(token: str) -> bytes:
    """The good hull file with one coordinate replaced by a raw JSON token (NaN, -Infinity, 1e400)."""
    d = _good()
    d["points"][2][3][0] = "@@"
    return json.dumps(d).replace('"@@"', token).encode()

#: (case id, file name, content) of the bad hull files.
BAD_HULL_FILES: list[tuple[str, str, bytes]] = [
    ("utf16", "u16.hull.json", _GOOD_TEXT.encode("utf-16")),
    ("utf16-be-nobom", "u16be.hull.json", _GOOD_TEXT.encode("utf-16-be")),
    ("utf32", "u32.hull.json", _GOOD_TEXT.encode("utf-32")),
    ("latin1", "latin.hull.json", _mutated(name="caf\u00e9").replace(b"\\u00e9", b"\xe9")),
    ("random-binary", "rand.hull.json", bytes(range(256)) * 8),
    ("nul-bytes", "nul.hull.json", b"\0" * 4096),
    ("binary-stl", "hull.stl", _binary_stl()),
    ("ascii-stl", "mesh.stl", b"solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n  endloop\n endfacet\nendsolid x\n"),
    ("obj", "hull.obj", b"# obj\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
    ("png", "hull.png", b"\x89PNG\r\n\x1a\n" + b"\0" * 64),
    ("gzip", "hull.json.gz", gzip.compress(_GOOD_TEXT.encode())),
    ("zip", "hull.zip", b"PK\x03\x04" + b"\0" * 64),
    ("csv", "sections.csv", b"station,y,z\n0,0,0\n1,0.1,0.1\n"),
    ("empty", "empty.hull.json", b""),
    ("blank", "blank.hull.json", b"  \n\t\n"),
    ("null", "null.hull.json", b"null"),
    ("list", "list.hull.json", b"[1, 2, 3]"),
    ("number", "num.hull.json", b"5"),
    ("string", "str.hull.json", b'"hull"'),
    ("truncated", "trunc.hull.json", _GOOD_TEXT[: len(_GOOD_TEXT) // 2].encode()),
    ("nested-deep", "deep.hull.json", _nested(200_000)),
    ("nested-in-points", "deeppts.hull.json", _nested_in_points(100_000)),
    ("no-format", "nofmt.hull.json", _mutated(format=_DROP)),
    ("wrong-format", "wfmt.hull.json", _mutated(format="stl")),
    ("format-version", "fver.hull.json", _mutated(format_version=99)),
    ("format-version-str", "fvers.hull.json", _mutated(format_version="one")),
    ("features-int", "feat5.hull.json", _mutated(features=5)),
    ("features-str", "feats.hull.json", _mutated(features="bulb")),
    ("features-ints", "featl.hull.json", _mutated(features=[1, 2])),
    ("features-dict", "featd.hull.json", _mutated(features={"a": 1})),
    ("metadata-list", "metal.hull.json", _mutated(metadata=[1, 2])),
    ("metadata-str", "metas.hull.json", _mutated(metadata="notes")),
    ("metadata-int", "metai.hull.json", _mutated(metadata=7)),
    ("name-list", "namel.hull.json", _mutated(name=["a"])),
    ("name-dict", "named.hull.json", _mutated(name={"a": 1})),
    ("description-list", "descl.hull.json", _mutated(description=[1])),
    ("version-list", "verl.hull.json", _mutated(version=[1])),
    ("no-points", "nopts.hull.json", _mutated(points=_DROP)),
    ("no-waterline", "nowl.hull.json", _mutated(waterline_z=_DROP)),
    ("points-null", "ptsnull.hull.json", _mutated(points=None)),
    ("points-scalar", "ptsnum.hull.json", _mutated(points=5)),
    ("points-string", "ptsstr.hull.json", _mutated(points="abc")),
    ("points-empty", "ptsempty.hull.json", _mutated(points=[])),
    ("points-2d", "pts2d.hull.json", _mutated(points=[[0, 0, 0], [1, 0, 0]])),
    ("points-ragged", "ptsrag.hull.json", _points(lambda p: p[:-1] + [p[-1][:-1]])),
    ("points-4-coords", "pts4.hull.json", _points(lambda p: [[q + [0] for q in s] for s in p])),
    ("points-one-station", "pts1.hull.json", _points(lambda p: p[:1])),
    ("points-even-girth", "ptseven.hull.json", _points(lambda p: [s[:-1] for s in p])),
    ("points-text-value", "ptstxt.hull.json", _points(_set_point("a"))),
    ("points-null-value", "ptsnv.hull.json", _points(_set_point(None))),
    ("points-bool-value", "ptsbool.hull.json", _points(_set_point(True))),
    ("points-nan", "ptsnan.hull.json", _replace_first_coordinate("NaN")),
    ("points-inf", "ptsinf.hull.json", _replace_first_coordinate("-Infinity")),
    ("points-1e308", "pts308.hull.json", _points(_set_point(1e308))),
    ("points-1e400", "pts400.hull.json", _replace_first_coordinate("1e400")),
    ("points-huge-int", "ptsbig.hull.json", _points(_set_point(10**400))),
    ("points-long-int", "ptslong.hull.json", _replace_first_coordinate("1" + "0" * 5000)),
    ("points-x1e300", "ptsx300.hull.json", _points(_scaled(1e300))),
    ("points-x1e-300", "ptsxm300.hull.json", _points(_scaled(1e-300))),
    ("points-all-zero", "ptszero.hull.json", _points(_scaled(0.0))),
    ("points-x-decreasing", "ptsdec.hull.json", _points(lambda p: p[::-1])),
    ("waterline-str", "wlstr.hull.json", _mutated(waterline_z="deep")),
    ("waterline-null", "wlnull.hull.json", _mutated(waterline_z=None)),
    ("waterline-list", "wllist.hull.json", _mutated(waterline_z=[0.1])),
    ("waterline-nan", "wlnan.hull.json", _mutated(waterline_z=float("nan"))),
    ("waterline-1e308", "wl308.hull.json", _mutated(waterline_z=1e308)),
    ("waterline-bool", "wlbool.hull.json", _mutated(waterline_z=True)),
    ("knuckle-shape", "gkshape.hull.json", _mutated(girth_knuckle=[[0, 1]])),
    ("knuckle-str", "gkstr.hull.json", _mutated(girth_knuckle="yes")),
    ("knuckle-nested", "lknest.hull.json", _mutated(long_knuckle=[[[0]]])),
    ("knuckle-values", "lkval.hull.json", _mutated(long_knuckle=[[2] * 13] * 15)),
]

#: Commands that read a hull: FILE stands for the bad hull file, OUT for an output path.
HULL_COMMANDS: dict[str, list[str]] = {
    "info": ["info", "FILE"],
    "plot": ["plot", "FILE", "-o", "OUT/p.png"],
    "plot-compare": ["plot", "wigley", "--compare", "FILE", "-o", "OUT/p.png"],
    "export": ["export", "FILE", "--format", "csv", "-o", "OUT/x.csv"],
    "seakeeping": ["seakeeping", "FILE", "--fn", "0.3", "--freq-nd", "1:2:3", "--sections", "6"],
    "resistance": ["resistance", "FILE", "--fn", "0.3"],
    "distort": ["distort", "FILE", "--s-over-l", "0.3", "-o", "OUT/d.hull.json"],
    "blend": ["blend", "FILE=1", "-o", "OUT/b.hull.json"],
    "demo": ["demo", "-o", "OUT/demo", "FILE=0.5", "wigley=0.5"],
}


# ------------------------------------------------------------------ bad flag values
W = "wigley"
#: (argv, culprit) of the bad flag values; OUT stands for the case's output folder.
BAD_FLAGS: list[tuple[list[str], str]] = []
for _cmd in (["info", W], ["seakeeping", W, "--fn", "0.3", "--freq-nd", "1:2:3", "--sections", "6"],
             ["resistance", W, "--fn", "0.3"], ["parents"], ["blend", "wigley=1", "-o", "OUT/b.hull.json"]):
    for _flag in ("--rho", "--g"):
        for _v in ("nan", "0", "-1025", "inf", "-inf", "abc", "", "1e308"):
            BAD_FLAGS.append((_cmd + [_flag, _v], _flag))
for _v in ("inf", "nan", "90", "-90", "45", "-45", "1e308", "abc"):
    BAD_FLAGS.append((["info", W, "--trim-deg", _v], "--trim-deg"))
for _v in ("0", "-1", "nan", "inf", "abc"):
    BAD_FLAGS.append((["info", W, "--draft", _v], "--draft"))
    BAD_FLAGS.append((["info", W, "--s-over-l", _v], "--s-over-l"))
BAD_FLAGS.append((["info", W, "--draft", "9"], "--draft"))
SK = ["seakeeping", W, "--fn", "0.3"]
for _v in ("1:2:1e9", "1:2:0", "1:2:-3", "1:2:3.5", "1:inf:3", "nan:2:3", "1:2", "a:b:c", "1:2:3:4", "",
           "1:2:nan", "1:2:inf"):
    BAD_FLAGS.append((SK + ["--freq-nd", _v], "--freq-nd"))
for _v in ("1", "2", "0", "-5", "100000", "abc", "1e3"):
    BAD_FLAGS.append((SK + ["--sections", _v], "--sections"))
for _v in ("1", "0", "-2", "100000", "abc"):
    BAD_FLAGS.append((SK + ["--segments", _v], "--segments"))
for _v in ("nan", "inf", "abc"):
    BAD_FLAGS.append((SK + ["--fn", _v], "--fn"))
for _v in ("0", "-1", "nan", "inf"):
    BAD_FLAGS.append((SK + ["--kyy", _v], "--kyy"))
    BAD_FLAGS.append((SK + ["--clearance", _v], "--clearance"))
BAD_FLAGS += [(SK + ["--interaction", "full"], "--interaction"), (SK + ["--positions", "nan,1"], "--positions"),
              (SK + ["--positions", "a,b"], "--positions"), (SK + ["--sea", "x"], "--sea")]
RS = ["resistance", W]
for _v in ("0.1:0.5:1e9", "0.1:0.5:0", "0.1:nan:3", "inf", "nan", "abc", "0.1:0.5:2.5", ""):
    BAD_FLAGS.append((RS + ["--fn", _v], "--fn"))
for _flag in ("--nx", "--nz"):
    for _v in ("100001", "4", "1", "0", "-3", "abc", "1e9"):
        BAD_FLAGS.append((RS + ["--fn", "0.3", _flag, _v], _flag))
for _flag in ("--stagger", "--form-factor", "--ca"):
    for _v in ("nan", "inf", "abc"):
        BAD_FLAGS.append((RS + ["--fn", "0.3", _flag, _v], _flag))
for _v in ("0", "-1", "nan", "inf"):
    BAD_FLAGS.append((RS + ["--fn", "0.3", "--nu", _v], "--nu"))
    BAD_FLAGS.append((RS + ["--fn", "0.3", "--s-over-l", _v], "--s-over-l"))
DS = ["distort", W, "--s-over-l", "0.3", "-o", "OUT/d.hull.json"]
for _v in ("200000", "0", "-1", "abc", "1e9", "2.5"):
    BAD_FLAGS.append((DS + ["--n-panels", _v], "--n-panels"))
for _v in ("0", "nan", "-1", "inf", "abc"):
    BAD_FLAGS.append((["distort", W, "--s-over-l", _v, "-o", "OUT/d.hull.json"], "--s-over-l"))
BAD_FLAGS.append((DS + ["--model", "magic"], "--model"))
EX = ["export", W, "--format", "csv", "-o", "OUT/x.csv"]
for _flag in ("--stations", "--waterlines"):
    for _v in ("2000000", "1", "0", "-4", "abc", "1e9"):
        BAD_FLAGS.append((EX + [_flag, _v], _flag))
BAD_FLAGS += [
    (["export", W, "--format", "xyz", "-o", "OUT/x.xyz"], "--format"),
    (EX + ["--s-over-l", "0"], "--s-over-l"),
    (["plot", W, "--kind", "side", "-o", "OUT/p.png"], "--kind"),
    (["blend", "wigley=nan", "-o", "OUT/b.hull.json"], "wigley=nan"),
    (["blend", "wigley=x", "-o", "OUT/b.hull.json"], "wigley=x"),
    (["blend", "wigley", "-o", "OUT/b.hull.json"], "wigley"),
    (["blend", "--per-axis", "wigley=1,2", "-o", "OUT/b.hull.json"], "--per-axis"),
    (["blend", "--per-axis", "wigley=1,nan,1", "-o", "OUT/b.hull.json"], "--per-axis"),
    (["blend", "wigley=1", "--length", "0", "--fix", "length-displacement", "-o", "OUT/b.hull.json"], "--length"),
    (["blend", "wigley=1", "--volume", "nan", "--fix", "length-displacement", "-o", "OUT/b.hull.json"], "--volume"),
    (["blend", "wigley=1", "--fix", "all", "-o", "OUT/b.hull.json"], "--fix"),
    (["import", "OUT/none.csv", "-o", "OUT/i.hull.json"], "none.csv"),
    (["info", "no-such-parent"], "no-such-parent"),
    (["info", "OUT/missing.hull.json"], "missing.hull.json"),
]

#: Bad inputs whose fix belongs to another part of issue 15 (physics packages, blending): (argv, culprit, slow).
BAD_FLAGS += [(SK + ["--lcg", "nan"], "--lcg"), (SK + ["--kg", "nan"], "--kg"), (SK + ["--lcg", "1e300"], "--lcg"),
              (["blend", "wigley=0", "series64=0", "-o", "OUT/b.hull.json"], "blend")]
#: Michell's integral below its lowest Froude number (about 0.0036: the node count grows as 1 / Fn^2).
BAD_FLAGS += [(RS + ["--fn", "1e-4"], "--fn"), (RS + ["--fn", "1e-4", "--s-over-l", "0.3"], "--fn"),
              (RS + ["--fn", "0.001:0.5:5"], "--fn"), (RS + ["--fn", "0.0035"], "--fn")]


# ------------------------------------------------------------------ bad output paths
#: Commands with an output flag; OUTPUT stands for the bad path.
OUTPUT_COMMANDS: list[tuple[str, list[str], str]] = [
    ("blend", ["blend", "wigley=1", "-o", "OUTPUT"], "-o"),
    ("export", ["export", W, "--format", "csv", "-o", "OUTPUT"], "-o"),
    ("export-stl", ["export", W, "--format", "stl", "-o", "OUTPUT"], "-o"),
    ("plot", ["plot", W, "-o", "OUTPUT"], "-o"),
    ("distort", ["distort", W, "--s-over-l", "0.3", "-o", "OUTPUT"], "-o"),
    ("distort-plot", ["distort", W, "--s-over-l", "0.3", "-o", "OUT/d.hull.json", "--plot", "OUTPUT"], "--plot"),
    ("seakeeping-plot", ["seakeeping", W, "--fn", "0.3", "--freq-nd", "1:2:3", "--sections", "6", "--plot",
                         "OUTPUT"], "--plot"),
    ("resistance-plot", ["resistance", W, "--fn", "0.3", "--plot", "OUTPUT"], "--plot"),
    ("resistance-spectrum", ["resistance", W, "--fn", "0.3", "--spectrum-plot", "OUTPUT"], "--spectrum-plot"),
    ("demo", ["demo", "-o", "OUTPUT"], "-o"),
]
#: (case id, bad path, is it a plot-only case); OUT is the case folder holding "afile" and "adir".
BAD_OUTPUTS: list[tuple[str, str, bool]] = [
    ("nodir", "OUT/nodir/x.png", False),
    ("under-a-file", "OUT/afile/x.png", False),
    ("proc", "/proc/x.png", False),
    ("long-name", "OUT/" + "n" * 300 + ".png", False),
    ("a-folder", "OUT/adir", False),
    ("empty", "", False),
    ("plot-extension", "OUT/p.xyz", True),
    ("plot-no-extension", "OUT/plot", True),
]


# ------------------------------------------------------------------ the runner
@contextlib.contextmanager
def _guard() -> Iterator[None]:
    """Bound one in-process case: MEMORY_HEADROOM more address space, TIME_LIMIT seconds."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    with open("/proc/self/statm") as fh:
        used = int(fh.read().split()[0]) * resource.getpagesize()
    limit = used + MEMORY_HEADROOM if hard == resource.RLIM_INFINITY else min(hard, used + MEMORY_HEADROOM)

    def timeout(signum: int, frame: object) -> None:
        raise TimeoutError(f"case ran over {TIME_LIMIT} s")

    old = signal.signal(signal.SIGALRM, timeout)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    signal.alarm(TIME_LIMIT)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def _tree(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*")}


def _subst(argv: list[str], out: Path, **more: str) -> list[str]:
    res = []
    for a in argv:
        for key, val in more.items():
            a = a.replace(key, val)
        res.append(a.replace("OUT", str(out)))
    return res


def _check_refused(argv: list[str], culprit: str, root: Path, capsys: pytest.CaptureFixture[str]) -> str:
    """Run ``argv``; require exit 2, one stderr line naming ``culprit``, no traceback, no new file under root.

    Returns the line."""
    before = _tree(root)
    capsys.readouterr()
    with _guard():
        try:
            rc = main(argv)
        except SystemExit as exc:
            rc = exc.code
        except BaseException as exc:  # noqa: BLE001 - a traceback is the failure being counted
            capsys.readouterr()
            pytest.fail(f"traceback: {type(exc).__name__}: {str(exc)[:200]}")
    _, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert rc == 2, f"exit {rc} (accepted or failed otherwise): {err[:300]}"
    assert len(lines) == 1, f"{len(lines)} lines on stderr: {err[:300]}"
    assert "Traceback" not in err
    assert culprit in lines[0], f"message does not name {culprit!r}: {lines[0]}"
    left = _tree(root) - before
    assert not left, f"left behind: {sorted(left)}"
    return lines[0]


@pytest.fixture
def case_dir(tmp_path: Path) -> Path:
    (tmp_path / "afile").write_text("x\n")
    (tmp_path / "adir").mkdir()
    return tmp_path


def _write_bad(case_dir: Path, name: str, content: bytes) -> Path:
    p = case_dir / name
    p.write_bytes(content)
    return p


@pytest.mark.parametrize("cid, name, content", BAD_HULL_FILES, ids=[c[0] for c in BAD_HULL_FILES])
def test_bad_hull_file_info(cid, name, content, case_dir, capsys) -> None:
    p = _write_bad(case_dir, name, content)
    _check_refused(["info", str(p)], name, case_dir, capsys)


@pytest.mark.slow
@pytest.mark.parametrize("command", [c for c in HULL_COMMANDS if c != "info"])
@pytest.mark.parametrize("cid, name, content", BAD_HULL_FILES, ids=[c[0] for c in BAD_HULL_FILES])
def test_bad_hull_file_every_command(command, cid, name, content, case_dir, capsys) -> None:
    p = _write_bad(case_dir, name, content)
    _check_refused(_subst(HULL_COMMANDS[command], case_dir, FILE=str(p)), name, case_dir, capsys)


@pytest.mark.parametrize("sample", ["utf16", "binary-stl", "features-int", "metadata-list", "points-1e308",
                                    "nested-deep", "points-all-zero"])
@pytest.mark.parametrize("command", ["plot", "export", "distort", "blend", "seakeeping", "resistance"])
def test_bad_hull_file_sample_of_commands(command, sample, case_dir, capsys) -> None:
    cid, name, content = next(c for c in BAD_HULL_FILES if c[0] == sample)
    p = _write_bad(case_dir, name, content)
    _check_refused(_subst(HULL_COMMANDS[command], case_dir, FILE=str(p)), name, case_dir, capsys)


def _flag_id(case: tuple[list[str], str]) -> str:
    argv, culprit = case
    return f"{argv[0]}:{culprit}={argv[argv.index(culprit) + 1] if culprit in argv[:-1] else '-'}"


@pytest.mark.parametrize("argv, culprit", BAD_FLAGS, ids=[f"{i}-{_flag_id(c)}" for i, c in enumerate(BAD_FLAGS)])
def test_bad_flag_value(argv, culprit, case_dir, capsys) -> None:
    _check_refused(_subst(argv, case_dir), culprit, case_dir, capsys)


def test_michell_far_apart_in_bounded_memory(case_dir, capsys) -> None:
    """S/L 1e8 (35.6 GiB before) is computed under the memory guard as twice one demihull: interference 1."""
    capsys.readouterr()
    with _guard():
        rc = main(RS + ["--fn", "0.3", "--s-over-l", "1e8", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["interference"] == [1.0] and out["rw"] == out["rw_isolated"]


@pytest.mark.parametrize("oid, path, plot_only", BAD_OUTPUTS, ids=[o[0] for o in BAD_OUTPUTS])
@pytest.mark.parametrize("cmd, argv, flag", OUTPUT_COMMANDS, ids=[c[0] for c in OUTPUT_COMMANDS])
def test_bad_output_path(cmd, argv, flag, oid, path, plot_only, case_dir, capsys) -> None:
    is_plot = flag != "-o" or cmd in ("plot",)
    if plot_only and not is_plot:
        pytest.skip("extension rule is for plots only")
    if cmd == "demo" and oid == "a-folder":
        pytest.skip("demo -o names a folder")
    _check_refused(_subst(argv, case_dir, OUTPUT=_subst([path], case_dir)[0]), flag, case_dir, capsys)


def test_demo_refuses_an_existing_file(case_dir, capsys) -> None:
    _check_refused(["demo", "-o", str(case_dir / "afile")], "-o", case_dir, capsys)


def test_distort_plot_into_missing_folder_writes_no_hull(case_dir, capsys) -> None:
    out = case_dir / "d.hull.json"
    _check_refused(["distort", W, "--s-over-l", "0.3", "-o", str(out), "--plot", str(case_dir / "nodir/p.png")],
                   "--plot", case_dir, capsys)
    assert not out.exists()


def test_written_files_are_world_readable(case_dir, capsys) -> None:
    out = case_dir / "w.hull.json"
    write_hull(wigley(), out)
    assert (os.stat(out).st_mode & 0o777) == 0o644


def test_case_count() -> None:
    """The suite holds at least 300 generated cases (issue 15)."""
    n = (len(BAD_HULL_FILES) * len(HULL_COMMANDS) + len(BAD_FLAGS) + len(BAD_OUTPUTS) * len(OUTPUT_COMMANDS))
    assert n >= 300, n


# ------------------------------------------------------------------ bad study files, flags and run archives
def _default_study() -> str:
    from hullblend.optimise import default_study_path

    return default_study_path().read_text()


_FIX = 'fix = "length-displacement"'


def _hull_key(line: str) -> tuple[str, str]:
    """The edit that adds ``line`` to the default study's [hull] table."""
    return _FIX, f"{_FIX}\n{line}"


#: (case id, (text to replace, replacement[, text, replacement]) in the default study, culprit key). Each is
#: refused when the study is read: nothing is evaluated and no run folder is made.
BAD_STUDIES: list[tuple[str, tuple[str, ...], str]] = [
    ("population-float", ("population = 32", "population = 1e11"), "ga.population"),
    ("population-huge", ("population = 32", "population = 100000000000"), "ga.population"),
    ("population-above-limit", ("population = 32", "population = 2004"), "ga.population"),
    ("population-zero", ("population = 32", "population = 0"), "ga.population"),
    ("population-text", ("population = 32", 'population = "many"'), "ga.population"),
    ("population-bool", ("population = 32", "population = true"), "ga.population"),
    ("generations-huge", ("generations = 12", "generations = 100000000000"), "ga.generations"),
    ("evaluations-product", ("population = 32\ngenerations = 12", "population = 2000\ngenerations = 100"),
     "ga.population"),
    ("seed-negative", ("seed = 1", "seed = -1"), "ga.seed"),
    ("crossover-nan", ("crossover_prob = 0.9", "crossover_prob = nan"), "ga.crossover_prob"),
    ("refine-huge", _hull_key('refine = [1000, 1000]'),
     "hull.refine[0]"),
    ("refine-one-axis", _hull_key('refine = [1, 11]'),
     "hull.refine[1]"),
    ("refine-zero", _hull_key('refine = [0, 1]'), "hull.refine[0]"),
    ("refine-short", _hull_key('refine = [2]'), "hull.refine"),
    ("bounds-1e300", ("min = 0.0\nmax = 2.0", "min = -1e300\nmax = 1e300"), "blend.bulb-wide.min"),
    ("bounds-max-1e300", ("min = 0.0\nmax = 2.0", "min = 0.0\nmax = 1e300"), "blend.bulb-wide.max"),
    ("bounds-inf", ("min = 0.0\nmax = 2.0", "min = -inf\nmax = 2.0"), "blend.bulb-wide.min"),
    ("bounds-nan", ("min = 0.0\nmax = 2.0", "min = nan\nmax = 2.0"), "blend.bulb-wide.min"),
    ("bounds-reversed", ("min = 0.0\nmax = 2.0", "min = 2.0\nmax = 0.0"), "blend.bulb-wide"),
    ("bounds-text", ("min = 0.0\nmax = 2.0", 'min = "zero"\nmax = 2.0'), "blend.bulb-wide.min"),
    ("flagged-negative", ("flagged_frequencies_max = 3", "flagged_frequencies_max = -3"),
     "constraints.flagged_frequencies_max"),
    ("flagged-fraction", ("flagged_frequencies_max = 3", "flagged_frequencies_max = 1.5"),
     "constraints.flagged_frequencies_max"),
    ("l-over-b-negative", ("l_over_b_min = 6.0", "l_over_b_min = -6.0"), "constraints.l_over_b_min"),
    ("b-over-t-zero", ("b_over_t_max = 4.0", "b_over_t_max = 0.0"), "constraints.b_over_t_max"),
    ("gm-inf", ("gm_t_min = 1.0", "gm_t_min = inf"), "constraints.gm_t_min"),
    ("fn-1e300", ("fn = 0.5", "fn = 1e300"), "condition.fn"),
    ("fn-negative", ("fn = 0.5", "fn = -0.5"), "condition.fn"),
    ("freq-1e300", ("freq_nd = [0.5, 4.0, 36]", "freq_nd = [0.5, 1e300, 36]"), "condition.freq_nd[1]"),
    ("freq-one", ("freq_nd = [0.5, 4.0, 36]", "freq_nd = [0.5, 4.0, 1]"), "condition.freq_nd[2]"),
    ("freq-1e8", ("freq_nd = [0.5, 4.0, 36]", "freq_nd = [0.5, 4.0, 100000000]"), "condition.freq_nd[2]"),
    ("sections-huge", ("n_sections = 20 ", "n_sections = 100000 "), "condition.n_sections"),
    ("segments-huge", ("n_segments = 20", "n_segments = 100000"), "condition.n_segments"),
    ("strip-layout", ("n_sections = 20 ", "n_sections = 200 ", "n_segments = 20", "n_segments = 100"),
     "condition.n_sections x condition.n_segments^2"),
    ("strip-work", ("n_sections = 20 ", "n_sections = 200 ", "freq_nd = [0.5, 4.0, 36]", "freq_nd = [0.5, 4.0, 1000]"),
     "condition.freq_nd[2] x condition.n_sections x condition.n_segments^2"),
    ("length-1e300", _hull_key('length = 1e300'), "hull.length"),
    ("volume-negative", _hull_key('volume = -1.0'), "hull.volume"),
    ("s-over-l-1e300", ("s_over_l = 0.3 ", "s_over_l = 1e300 "), "vessel.s_over_l"),
    ("kg-bounds-1e300", ("s_over_l = 0.3 ", "kg = {min = 0.0, max = 1e300}\ns_over_l = 0.3 "), "vessel.kg.max"),
    ("kyy-inf", ("kyy = 0.25", "kyy = inf"), "vessel.kyy"),
    ("unknown-key", ("[ga]", "[ga]\npopulatoin = 8"), "ga.populatoin"),
    ("interaction-unknown", ('interaction = "auto"', 'interaction = "full"'), "condition.interaction"),
]
#: Whole study files that are not a study: (case id, file name, bytes).
BAD_STUDY_FILES: list[tuple[str, str, bytes]] = [
    ("utf16", "u16.toml", "name = 'x'\n".encode("utf-16")),
    ("binary", "bin.toml", bytes(range(256)) * 4),
    ("not-toml", "bad.toml", b"[hull\nparents = \n"),
    ("nested-deep", "deep.toml", b"a = " + b"[" * 100_000 + b"]" * 100_000 + b"\n"),
    ("empty", "empty.toml", b""),
    ("json", "s.json.toml", json.dumps({"hull": {"parents": ["wigley"]}}).encode()),
    ("too-big", "big.toml", b"# " + b"x" * 1_100_000 + b"\n"),
]
#: Bad optimise flags: (argv after "optimise STUDY", culprit); STUDY is the default study.
BAD_OPTIMISE_FLAGS: list[tuple[list[str], str]] = [
    (["--scheduler", "not-an-address"], "--scheduler"),
    (["--scheduler", "tcp://127.0.0.1"], "--scheduler"),
    (["--scheduler", "tcp://127.0.0.1:99999"], "--scheduler"),
    (["--scheduler", ""], "--scheduler"),
    (["--population", "100000000000"], "--population"),
    (["--population", "1"], "--population"),
    (["--generations", "0"], "--generations"),
    (["--generations", "1e3"], "--generations"),
    (["--seed", "-1"], "--seed"),
    (["--workers", "0"], "--workers"),
    (["--scheduler-timeout", "0"], "--scheduler-timeout"),
    (["--scheduler-timeout", "inf"], "--scheduler-timeout"),
    (["--resume"], "--resume"),
]


def _optimise(study: Path, out: Path, *more: str) -> list[str]:
    return ["optimise", str(study), "-o", str(out / "run"), "--no-progress", "--no-figures", "--workers", "1", *more]


@pytest.mark.parametrize("cid, edit, key", BAD_STUDIES, ids=[c[0] for c in BAD_STUDIES])
def test_bad_study_key(cid, edit, key, case_dir, capsys) -> None:
    text = _default_study()
    for old, new in zip(edit[::2], edit[1::2]):  # one or more (old, new) pairs
        assert old in text, f"the default study no longer has {old!r}"
        text = text.replace(old, new, 1)
    study = case_dir / f"{cid}.toml"
    study.write_text(text)
    line = _check_refused(_optimise(study, case_dir), key if " x " in key else f"key '{key}'", case_dir, capsys)
    assert study.name in line


@pytest.mark.parametrize("cid, name, content", BAD_STUDY_FILES, ids=[c[0] for c in BAD_STUDY_FILES])
def test_bad_study_file(cid, name, content, case_dir, capsys) -> None:
    study = _write_bad(case_dir, name, content)
    _check_refused(_optimise(study, case_dir), name, case_dir, capsys)


@pytest.mark.parametrize("more, culprit", BAD_OPTIMISE_FLAGS, ids=[f"{c[0][0]}={c[0][1:]}" for c in BAD_OPTIMISE_FLAGS])
def test_bad_optimise_flag(more, culprit, case_dir, capsys) -> None:
    from hullblend.optimise import default_study_path

    _check_refused(_optimise(default_study_path(), case_dir, *more), culprit, case_dir, capsys)


#: A small study over library parents whose objective needs only the hydrostatics (quick to run and to resume).
SMALL_STUDY = """name = "small"
[hull]
parents = ["chine-transom", "bulb-wide"]
base = "chine-transom"
fix = "none"
[blend.bulb-wide]
min = 0.0
max = 1.0
[vessel]
type = "monohull"
[[objectives]]
kind = "wetted_surface"
[ga]
population = 4
generations = 2
seed = 1
"""


def test_failed_fresh_run_leaves_nothing(case_dir, capsys) -> None:
    """A fresh run whose bounds hold no valid hull fails before its first evaluation: no run folder stays."""
    study = case_dir / "none-valid.toml"
    study.write_text(SMALL_STUDY.replace("[ga]", "[constraints]\nl_over_b_min = 1000.0\n[ga]"))
    _check_refused(_optimise(study, case_dir), "none-valid.toml", case_dir, capsys)


@pytest.fixture(scope="module")
def small_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """A finished run of :data:`SMALL_STUDY`: (study file, run folder)."""
    root = tmp_path_factory.mktemp("small-run")
    study = root / "small.toml"
    study.write_text(SMALL_STUDY)
    rc = main(_optimise(study, root, "--json"))
    assert rc == 0
    return study, root / "run"


_BAD_EVAL = "UPDATE evaluations SET {} WHERE id = (SELECT min(id) FROM evaluations)"
_BAD_GEN = "UPDATE generations SET {} WHERE generation = {}"
#: (case id, SQL that spoils the finished run's archive); --resume must refuse it naming the archive.
BAD_ARCHIVES: list[tuple[str, str]] = [
    ("genome-bad-json", _BAD_EVAL.format("genome = '[0.1,'")),
    ("genome-deep-json", _BAD_EVAL.format("genome = '" + "[" * 100_000 + "]" * 100_000 + "'")),
    ("objectives-bad-json", _BAD_EVAL.format("objectives = '{\"wetted_surface\": '")),
    ("curves-bad-json", _BAD_EVAL.format("curves = 'not json'")),
    ("particulars-bad-json", _BAD_EVAL.format("particulars = '{'")),
    ("genome-too-long", _BAD_EVAL.format("genome = '[0.1, 0.2, 0.3]'")),
    ("genome-empty", _BAD_EVAL.format("genome = '[]'")),
    ("genome-nan", _BAD_EVAL.format("genome = '[NaN]'")),
    ("genome-inf", _BAD_EVAL.format("genome = '[Infinity]'")),
    ("genome-string", _BAD_EVAL.format("genome = '[\"a\"]'")),
    ("genome-number", _BAD_EVAL.format("genome = '0.5'")),
    ("genome-null", _BAD_EVAL.format("genome = 'null'")),
    ("genome-bool", _BAD_EVAL.format("genome = '[true]'")),
    ("genome-not-its-key", _BAD_EVAL.format("genome = '[0.123456]'")),
    ("ok-five", _BAD_EVAL.format("ok = 5")),
    ("objectives-text", _BAD_EVAL.format("objectives = '{\"wetted_surface\": \"big\"}'")),
    ("objectives-list", _BAD_EVAL.format("objectives = '[1, 2]'")),
    ("generation-negative", _BAD_EVAL.format("generation = -4")),
    ("rng-bad-json", _BAD_GEN.format("rng_state = '{\"bit'", 1)),
    ("rng-string", _BAD_GEN.format("rng_state = '\"abc\"'", 1)),
    ("rng-empty", _BAD_GEN.format("rng_state = '{}'", 0)),
    ("rng-text-state", _BAD_GEN.format("rng_state = json_set(rng_state, '$.state.state', 'x')", 1)),
    ("rng-other-seed", _BAD_GEN.format("rng_state = json_set(rng_state, '$.state.state', 12345)", 0)),
    ("population-not-keys", _BAD_GEN.format("population = '[1, 2]'", 1)),
    ("meta-settings-bad-json", "UPDATE meta SET value = '{' WHERE key = 'settings'"),
    ("meta-format", "UPDATE meta SET value = 'something else' WHERE key = 'format'"),
    ("no-evaluations-table", "DROP TABLE evaluations"),
]


@pytest.mark.parametrize("cid, sql", BAD_ARCHIVES, ids=[c[0] for c in BAD_ARCHIVES])
def test_bad_archive_on_resume(cid, sql, small_run, case_dir, capsys) -> None:
    import shutil
    import sqlite3

    from hullblend.optimise.archive import ARCHIVE_NAME

    study, run = small_run
    shutil.copytree(run, case_dir / "run")
    con = sqlite3.connect(case_dir / "run" / ARCHIVE_NAME)
    with con:
        assert con.execute(sql).rowcount != 0 or sql.startswith("DROP")
    con.close()
    spoiled = (case_dir / "run" / ARCHIVE_NAME).read_bytes()
    line = _check_refused(_optimise(study, case_dir, "--resume"), ARCHIVE_NAME, case_dir, capsys)
    assert (case_dir / "run" / ARCHIVE_NAME).read_bytes() == spoiled, "the archive was changed"
    assert "Error" not in line.split(":")[0]


#: Seakeeping sizes beyond the section solver's limits: (--freq-nd N, --sections, --segments, the product named).
SEAKEEPING_SIZES: list[tuple[int, int, int, str]] = [
    (36, 200, 100, "--sections x --segments^2 = 200 x 100^2"),
    (3, 51, 100, "--sections x --segments^2 = 51 x 100^2"),
    (1000, 200, 20, "--freq-nd N x --sections x --segments^2 = 1000 x 200 x 20^2"),
    (1000, 21, 50, "--freq-nd N x --sections x --segments^2 = 1000 x 21 x 50^2"),
]


@pytest.mark.parametrize("n_freq, n_sections, n_segments, named", SEAKEEPING_SIZES)
def test_seakeeping_size_limits(n_freq, n_sections, n_segments, named) -> None:
    """The combined size check the seakeeping command applies before allocating: one line with the formula and
    the limit; the default size and the largest accepted products pass."""
    from hullblend.cli._common import check_seakeeping_size, error_message
    from hullblend.errors import HullInputError

    with pytest.raises(HullInputError) as exc:
        check_seakeeping_size(n_freq, n_sections, n_segments)
    line = error_message(exc.value)
    assert line.startswith(named) and "\n" not in line and "limit" in line
    check_seakeeping_size(36, 20, 20)
    check_seakeeping_size(1, 200, 50)  # 500 000: the memory limit itself
    check_seakeeping_size(500, 200, 20)  # 40 000 000 < 50 000 000


def test_archive_case_count() -> None:
    """The study, flag and archive cases add to the suite's count (issue 15)."""
    assert len(BAD_STUDIES) + len(BAD_STUDY_FILES) + len(BAD_OPTIMISE_FLAGS) + len(BAD_ARCHIVES) >= 80
