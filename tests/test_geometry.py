"""The hull surface model: immutability, refinement honouring continuity codes, cutting, hull files."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hulls import box, wigley

from hullblend.errors import HullInputError
from hullblend.geometry import Hull, cached_per_hull, cut_section, cut_sections, read_hull, refine, write_hull


def test_hull_is_immutable_and_transformations_return_new_hulls() -> None:
    h = wigley()
    with pytest.raises(ValueError):
        h.points[0, 0, 0] = 1.0
    s = h.scaled(2.0, 1.0, 1.0)
    assert s is not h and np.ptp(s.x) == pytest.approx(2 * np.ptp(h.x))
    assert np.ptp(h.x) == pytest.approx(2.5)  # unchanged
    m = h.mirrored()
    assert np.allclose(m.points, h.points)  # symmetric hull is its own mirror image
    assert h.is_symmetric


def test_refine_keeps_original_points_and_knuckles() -> None:
    """Refinement keeps every input point; a chine (girth knuckle) stays a sharp corner."""
    b = box(n_stations=5, n_half=7)
    r = refine(b, 3, 2)
    assert r.topology == ((5 - 1) * 2 + 1, (13 - 1) * 3 + 1)
    assert np.allclose(r.points[::2, ::3], b.points)
    # the bilge stays square: every refined point of the bottom is at z = 0, of the side at |y| = 1
    sec = cut_section(r, 5.0, 1.0)
    on_bottom = np.isclose(sec.z, 0.0)
    on_side = np.isclose(np.abs(sec.y), 1.0)
    assert np.all(on_bottom | on_side | np.isclose(sec.z, 1.0))
    assert sec.knuckle.sum() == 2  # the two bilge corners


def test_refined_wigley_matches_its_formula_between_lines() -> None:
    """Spline refinement of the 15 x 13 grid reproduces the Wigley formula between the input lines within 0.5 % of the beam."""
    h = wigley()
    r = refine(h, 4, 4)
    xi = 2 * r.x / 2.5 - 1
    zeta = np.clip((0.139 - r.z) / 0.139, 0, None)
    eta = (1 - zeta**2) * (1 - xi**2) * (1 + 0.2 * xi**2) + zeta**2 * (1 - zeta**8) * (1 - xi**2) ** 4
    err = np.abs(np.abs(r.y) - 0.351 / 2 * eta)
    assert err.max() < 0.005 * 0.351


def test_section_cut_wigley_midship() -> None:
    """Midship section of the Wigley: area = CM B T with CM = 0.9090 (seed 002), within 0.3 %."""
    h = refine(wigley(), 4, 4)
    s = cut_section(h, 1.25)
    assert s.area == pytest.approx(0.9090 * 0.351 * 0.139, rel=3e-3)
    assert s.beam == pytest.approx(0.351, rel=1e-3)
    assert s.depth == pytest.approx(0.139, rel=1e-9)
    assert s.y[0] < 0 < s.y[-1]  # starboard waterline first, port waterline last
    yh, zh = s.half()
    assert yh[0] == pytest.approx(0.0, abs=1e-12) and np.all(yh >= -1e-12)
    assert zh[-1] == pytest.approx(0.139)


def test_cut_at_transom_and_outside() -> None:
    b = box()
    s0, s_out = cut_sections(b, [0.0, 11.0])
    assert s0.area == pytest.approx(2.0, rel=1e-6)  # the vertical transom's section
    assert s_out.is_empty and s_out.area == 0.0


def test_hull_file_roundtrip(tmp_path) -> None:
    h = wigley()
    p = tmp_path / "w.hull.json"
    write_hull(h, p)
    g = read_hull(p)
    assert np.array_equal(g.points, h.points) and g.waterline_z == h.waterline_z
    assert np.array_equal(g.girth_knuckle, h.girth_knuckle)


@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda d: d.pop("points"), "missing field 'points'"),
        (lambda d: d.update(points=[[[0, 0, "a"]]]), "points"),
        (lambda d: d.update(waterline_z="deep"), "waterline_z"),
        (lambda d: d.update(format="stl"), "format"),
    ],
)
def test_bad_hull_files_name_the_field(tmp_path, mutate, message) -> None:
    d = json.loads(json.dumps(__import__("hullblend.geometry", fromlist=["x"]).hull_to_dict(wigley())))
    mutate(d)
    p = tmp_path / "bad.hull.json"
    p.write_text(json.dumps(d))
    with pytest.raises(HullInputError, match=message):
        read_hull(p)


def test_truncated_and_nonfinite_files(tmp_path) -> None:
    p = tmp_path / "t.hull.json"
    write_hull(wigley(), p)
    text = p.read_text()
    p.write_text(text[: len(text) // 2])
    with pytest.raises(HullInputError, match="truncated"):
        read_hull(p)
    pts = np.array(wigley().points)
    pts[3, 4, 1] = np.nan
    with pytest.raises(HullInputError, match="station 3"):
        Hull(pts, 0.139, None, None)


def test_cached_per_hull_memoises_per_hull_object_and_arguments():
    """The per-hull cache: one call per (hull object, arguments with defaults applied); another hull
    object with the same surface, other arguments and unhashable arguments are computed anew."""
    calls = []

    @cached_per_hull
    def product(hull, n=3, extra=None):
        calls.append((id(hull), n))
        return object()

    h = wigley()
    first = product(h)
    assert product(h) is first and product(h, 3) is first and product(h, n=3) is first
    assert len(calls) == 1
    assert product(h, 4) is not first and len(calls) == 2
    other = h.with_points(h.points)
    assert product(other) is not first and len(calls) == 3
    product(h, extra=[1])  # unhashable: not cached, still computed
    product(h, extra=[1])
    assert len(calls) == 5
    with pytest.raises(TypeError):  # a bad call fails as the function would
        product(h, 1, 2, 3)
