"""The PNG drawings keep their words (issue 14): station numbers on the body plan, profile and plan, a legend
on every drawing (with ``--compare``'s hulls on the profile and plan), the seakeeping plot's marks in its legend,
and a 3D view whose tick labels do not overlap. Checked on matplotlib's text artists, not on pixels."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hullblend.plotting as plotting
from hullblend.conventions import GRAVITY
from hullblend.parents import load_parent
from hullblend.plotting import body_plan, overlapping_tick_labels, plan, profile, pyplot, view_3d
from hullblend.plotting.seakeeping import response_figure


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    pyplot().close("all")


def _station_numbers(ax) -> set[str]:
    return {t.get_text() for t in ax.texts if t.get_gid() == "station"}


def _legend_texts(ax) -> list[str]:
    leg = ax.get_legend()
    assert leg is not None, "no legend"
    return [t.get_text() for t in leg.get_texts()]


def test_body_plan_numbers_its_stations_and_has_a_legend():
    hull = load_parent("wigley")
    ax = body_plan(hull)
    numbers = _station_numbers(ax)
    assert {"0", "10", "20"} <= numbers and numbers <= {str(i) for i in range(21)}
    assert len(numbers) >= 15  # the Wigley's sections are spread out: nearly all numbered
    legend = _legend_texts(ax)
    assert "wigley" in legend and "design waterline" in legend
    assert any(t.startswith("stations 0 (x 0 m) to 20 (x 2.5 m)") for t in legend)


@pytest.mark.parametrize("draw", [profile, plan], ids=["profile", "plan"])
def test_profile_and_plan_number_stations_and_show_the_compared_hull(draw):
    hull, other = load_parent("chine-transom"), load_parent("bulb-deep")
    ax = draw(hull, compare=[other])
    assert _station_numbers(ax) == {str(i) for i in range(21)}
    legend = _legend_texts(ax)
    assert "design waterline" in legend
    assert "chine-transom" in legend and any(t.startswith("bulb-deep") for t in legend)
    assert "station" in ax.get_title()


@pytest.mark.parametrize("kind", ["profile", "plan"])
def test_plot_command_passes_compare_to_profile_and_plan(kind, monkeypatch, tmp_path):
    """``hullblend plot --kind profile|plan --compare`` used to ignore the compared hulls."""
    figures = []
    monkeypatch.setattr(plotting, "save", lambda fig, path: figures.append(fig))
    plotting.plot_hull(load_parent("chine-transom"), kind, tmp_path / "x.png", compare=[load_parent("bulb-deep")])
    (fig,) = figures
    assert any(t.startswith("bulb-deep") for t in _legend_texts(fig.axes[0]))


def _response(flagged: np.ndarray, used: tuple[str, ...], steps: np.ndarray):
    from hullblend.seakeeping import MotionResponse

    w = np.linspace(0.5, 3.0, flagged.size)
    one = np.ones_like(w)
    return MotionResponse(
        omega=w, omega_e=w, freq_nd=w * math.sqrt(10.0 / GRAVITY), heave_rao=one, pitch_rao=one,
        heave_phase_deg=0 * w, pitch_phase_deg=0 * w, heave_acc_nd=w, pitch_acc_nd=w,
        heave_complex=one + 0j, pitch_complex=one + 0j, coefficients={}, flagged=flagged,
        length=10.0, speed=1.0, fn=0.1, heading_deg=180.0, s_over_l=0.3, separation=3.0, interaction="auto",
        lcg=5.0, kg=1.0, zg=1.0, kyy=0.25, mass=1.0, inertia=1.0, draft=0.5, x_aft=0.0, x_fwd=10.0,
        settings={"g": GRAVITY}, interaction_used=used, interaction_flagged=steps,
    )


def test_seakeeping_plot_legend_names_the_marks():
    n = 6
    flagged = np.zeros(n, bool)
    flagged[2] = True
    steps = np.zeros(n, bool)
    steps[4] = True
    fig = response_figure(_response(flagged, ("2d",) * 3 + ("one-way",) * 3, steps))
    legend = _legend_texts(fig.axes[0])
    assert legend[0].startswith("Fn 0.10")
    assert any(t.startswith("flagged") for t in legend)
    assert any("scheme changes" in t for t in legend) and any("scheme step" in t for t in legend)
    # nothing flagged, one scheme: only the curve
    plain = response_figure(_response(np.zeros(n, bool), ("none",) * n, np.zeros(n, bool)))
    assert len(_legend_texts(plain.axes[0])) == 1


@pytest.mark.parametrize("name", ["chine-transom", "wigley"])
def test_3d_view_tick_labels_do_not_overlap(name):
    """The true-aspect box of a long hull made the breadth and height ticks print on top of each other."""
    fig = pyplot().figure(figsize=(10, 5))
    ax = view_3d(load_parent(name), fig=fig)
    assert overlapping_tick_labels(ax) == {"x": 0, "y": 0, "z": 0}  # counts the labels drawn (inside the limits)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        lo, hi = sorted(axis.get_view_interval())
        assert sum(lo <= t.get_loc() <= hi and bool(t.label1.get_text()) for t in axis.get_major_ticks()) >= 2
    assert "design waterline" in _legend_texts(ax)
