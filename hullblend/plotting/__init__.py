"""Every figure of the toolkit; the only package that imports matplotlib.

Hull drawings live here (body plan in Doctors' split view, profile, plan, 3D);
the stage-specific figures are in the sibling modules (``seakeeping``,
``resistance``, ``effective_hull``, ``optimise``). matplotlib is imported lazily
with the non-interactive Agg backend, so importing this package costs nothing.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..errors import HullInputError
from ..geometry import Hull, analysis_hull, clip_triangles_below, cut_contours, surface_triangles

__all__ = ["pyplot", "plot_hull", "body_plan", "profile", "plan", "view_3d", "save", "KINDS", "thin_3d_ticks",
           "overlapping_tick_labels"]

KINDS = ("body-plan", "profile", "plan", "3d")


def pyplot():  # -> module matplotlib.pyplot
    """matplotlib.pyplot with the Agg backend (imported on first use)."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def save(fig: Any, path: str | os.PathLike[str]) -> None:
    """Save a figure atomically (temporary file, then rename) and close it."""
    from pathlib import Path

    p = Path(path)
    tmp = p.with_name(f".{p.stem}.tmp{p.suffix or '.png'}")
    try:
        fig.savefig(tmp, dpi=130, bbox_inches="tight")
        os.replace(tmp, p)
    finally:
        if tmp.exists():
            tmp.unlink()
        pyplot().close(fig)


def _stations(hull: Hull, n: int) -> np.ndarray:
    x = hull.x
    lo, hi = float(x.min()), float(x.max())
    return np.linspace(lo, hi, n)


def _station_note(xs: np.ndarray) -> str:
    """'stations 0 (aft, x = a m) to n (fwd, x = b m), every d m' for a legend or title."""
    step = (xs[-1] - xs[0]) / max(xs.size - 1, 1)
    return f"stations 0 (x {xs[0]:.3g} m) to {xs.size - 1} (x {xs[-1]:.3g} m), every {step:.3g} m"


def _number_stations(ax: Any, xs: np.ndarray, every: int = 1) -> None:
    """Station lines (thin, vertical) and their numbers along the bottom of a profile or plan view."""
    tr = ax.get_xaxis_transform()
    for i, x in enumerate(xs):
        ax.axvline(x, color="0.85", lw=0.4, zorder=0)
        if i % every == 0 or i == xs.size - 1:
            ax.text(x, 0.01, str(i), transform=tr, fontsize=6, ha="center", va="bottom", color="0.3", gid="station")


def body_plan(
    hulls: Hull | Sequence[Hull],
    ax: Any = None,
    n_stations: int = 21,
    labels: Sequence[str] | None = None,
    split: bool | None = None,
) -> Any:
    """Draw the body plan: sections at equally spaced stations, numbered.

    Doctors' (1996) split view (Figure 1): the forebody's stations on the port
    side (right), the afterbody's on the starboard side (left). An asymmetric hull
    is drawn with both sides of every station (``split=False``). Several hulls are
    overlaid in different colours. The first hull's stations are numbered at their
    top end (0 aft to ``n_stations - 1`` forward); the legend names each hull, its
    design waterline and the stations' positions.

    Parameters
    ----------
    hulls : Hull or sequence of Hull
    ax : matplotlib Axes, optional
    n_stations : int
        Stations over each hull's length (default 21, as Doctors).
    labels : sequence of str, optional
    split : bool, optional
        Split view (default: True if every hull is symmetric).
    """
    plt = pyplot()
    hs = [hulls] if isinstance(hulls, Hull) else list(hulls)
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 5))
    if split is None:
        split = all(h.is_symmetric for h in hs)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    tops: list[tuple[int, float, float]] = []
    for k, h in enumerate(hs):
        fine = analysis_hull(h)
        xs = _stations(fine, n_stations)
        mid = 0.5 * (xs[0] + xs[-1])
        c = colours[k % len(colours)]
        lab: str | None = labels[k] if labels else h.name
        for i, (y, z, _) in enumerate(cut_contours(fine, xs)):
            if y.size < 2:
                continue
            if split:
                keep = (y >= -1e-12) if xs[i] >= mid else (y <= 1e-12)
                yy, zz = y[keep], z[keep]
            else:
                yy, zz = y, z
            ax.plot(yy, zz, color=c, lw=1.0, label=lab)
            lab = None
            if k == 0 and yy.size:
                tops.append((i, float(yy[np.argmax(zz)]), float(zz.max())))
        if k == 0:
            _number_sections(ax, tops, n_stations, c)
        ax.axhline(h.waterline_z, color=c, ls="--", lw=0.8, label="design waterline" if k == 0 else None)
        if k == 0:
            ax.plot([], [], " ", label=_station_note(xs))
    ax.axvline(0.0, color="0.5", lw=0.6)
    ax.set_aspect("equal")
    ax.set_xlabel("y [m] (port to the right)")
    ax.set_ylabel("z [m]")
    title = "Body plan" + (" (afterbody left, forebody right)" if split else "")
    ax.set_title(title)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2)
    return ax


def _number_sections(ax: Any, tops: Sequence[tuple[int, float, float]], n_stations: int, colour: str) -> None:
    """Station numbers at the top end of the body plan's sections, ``tops`` = (station, y, z) of each.

    Sections that run close together (a parallel middle body) would print their numbers on top of each
    other: a number closer than 3 % of the drawing's breadth to the last one printed on its side is left
    out, except the end and middle stations.
    """
    if not tops:
        return
    span = max(t[1] for t in tops) - min(t[1] for t in tops) or 1.0
    must = {0, n_stations - 1, (n_stations - 1) // 2}
    last: dict[bool, list[float]] = {}
    for i, y, z in sorted(tops, key=lambda t: (t[0] not in must, t[0])):
        fore = 2 * i >= n_stations - 1  # forebody numbers left-aligned, afterbody ones right-aligned
        if i not in must and any(abs(y - v) < 0.03 * span for v in last.get(fore, [])):
            continue
        last.setdefault(fore, []).append(y)
        ax.annotate(str(i), (y, z), xytext=(1 if fore else -1, 2), textcoords="offset points", fontsize=6,
                    ha="left" if fore else "right", va="bottom", color=colour, gid="station")


def profile(hull: Hull, ax: Any = None, compare: Sequence[Hull] = (), n_stations: int = 21) -> Any:
    """Draw the profile (x-z): every longitudinal line projected, keel and sheer bold, the waterline dashed.

    Numbered station lines (0 aft to ``n_stations - 1`` forward, as the body plan's) and a legend; the
    hulls in ``compare`` are overlaid as their outline (keel, sheer and ends) in colour.
    """
    plt = pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=(9, 3.5))
    fine = analysis_hull(hull)
    k = fine.keel_index
    for j in range(k, fine.n_girth):
        ax.plot(fine.x[:, j], fine.z[:, j], color="0.75", lw=0.5)
    _outline(ax, fine, "k", hull.name, lambda f: (f.x, f.z))
    ax.axhline(hull.waterline_z, color="tab:blue", ls="--", lw=0.8, label="design waterline")
    _overlay(ax, compare, lambda f: (f.x, f.z))
    xs = _stations(fine, n_stations)
    _number_stations(ax, xs)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (forward to the right)")
    ax.set_ylabel("z [m]")
    ax.set_title(f"Profile: {hull.name} ({_station_note(xs)})", fontsize=10)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return ax


def _outline(ax: Any, fine: Hull, colour: str, label: str | None, view: Any) -> None:
    """A hull's keel, sheer and end stations (port half) in one colour; ``view(hull) -> (h, v)`` arrays."""
    h, v = view(fine)
    k = fine.keel_index
    for line in (h[0, k:], v[0, k:]), (h[-1, k:], v[-1, k:]), (h[:, k], v[:, k]), (h[:, -1], v[:, -1]):
        ax.plot(*line, color=colour, lw=1.2, label=label)
        label = None


def _overlay(ax: Any, compare: Sequence[Hull], view: Any, waterline: bool = False) -> None:
    """The hulls in ``compare`` in the colour cycle (after the first colour), labelled by name."""
    colours = pyplot().rcParams["axes.prop_cycle"].by_key()["color"]
    for n, other in enumerate(compare):
        c = colours[(n + 1) % len(colours)]
        if waterline:
            seg = _waterline_segments(other)
            for i, sg in enumerate(seg):
                ax.plot(sg[:, 0], sg[:, 1], color=c, lw=1.2, label=f"{other.name} (waterline)" if i == 0 else None)
        else:
            _outline(ax, analysis_hull(other), c, other.name, view)


def _waterline_segments(hull: Hull) -> np.ndarray:
    tri, _ = surface_triangles(analysis_hull(hull))
    _, seg = clip_triangles_below(tri, hull.waterline_z)
    return seg


def plan(hull: Hull, ax: Any = None, compare: Sequence[Hull] = (), n_stations: int = 21) -> Any:
    """Draw the plan view (x-y): longitudinal lines projected, the design waterline bold.

    Numbered station lines and a legend as :func:`profile`; the hulls in ``compare`` are overlaid as
    their design waterlines in colour.
    """
    plt = pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=(9, 3.5))
    fine = analysis_hull(hull)
    for j in range(fine.n_girth):
        ax.plot(fine.x[:, j], fine.y[:, j], color="0.75", lw=0.5, label=hull.name if j == 0 else None)
    seg = _waterline_segments(hull)
    for s in seg:
        ax.plot(s[:, 0], s[:, 1], color="tab:blue", lw=1.4)
    ax.plot([], [], color="tab:blue", lw=1.4, label="design waterline")
    _overlay(ax, compare, lambda f: (f.x, f.y), waterline=True)
    xs = _stations(fine, n_stations)
    _number_stations(ax, xs)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m] (port up)")
    ax.set_title(f"Plan: {hull.name} ({_station_note(xs)})", fontsize=10)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return ax


def view_3d(hull: Hull, fig: Any = None) -> Any:
    """Draw a 3D view of the surface (the spline-refined grid)."""
    plt = pyplot()
    if fig is None:
        fig = plt.figure(figsize=(9, 5))
    ax = fig.add_subplot(projection="3d")
    fine = analysis_hull(hull)
    ax.plot_surface(fine.x, fine.y, fine.z, color="0.8", edgecolor="0.4", lw=0.2, rstride=1, cstride=1, shade=True)
    seg = _waterline_segments(hull)
    for s in seg:
        ax.plot(s[:, 0], s[:, 1], s[:, 2], color="tab:blue", lw=1.0)
    span = np.ptp(fine.points.reshape(-1, 3), axis=0)
    ax.set_box_aspect(np.maximum(span, 1e-3 * span.max()))
    ax.plot([], [], color="tab:blue", lw=1.0, label="design waterline")
    ax.legend(fontsize=8, loc="upper left")
    ax.set_xlabel("x [m]", labelpad=12)
    ax.set_ylabel("y [m]", labelpad=2)
    ax.set_zlabel("z [m]", labelpad=14)
    ax.set_title(f"{hull.name}")
    thin_3d_ticks(ax)
    return ax


def overlapping_tick_labels(ax: Any) -> dict[str, int]:
    """Pairs of overlapping tick labels per axis of a drawn 3D Axes (``{"x": n, "y": n, "z": n}``).

    Only the ticks inside the view limits count (those are drawn); the figure is drawn first.
    """
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    out = {}
    for name in "xyz":
        axis = getattr(ax, f"{name}axis")
        lo, hi = sorted(axis.get_view_interval())
        boxes = [t.label1.get_window_extent(renderer) for t in axis.get_major_ticks()
                 if lo <= t.get_loc() <= hi and t.label1.get_visible() and t.label1.get_text()]
        out[name] = sum(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:])
    return out


def thin_3d_ticks(ax: Any, max_bins: int = 8) -> None:
    """Fewer ticks on each axis of a 3D view until its tick labels no longer overlap.

    A hull's true-aspect box is long and flat, so the breadth and height axes are short on screen:
    each axis starts with bins in proportion to its box length (at most ``max_bins``), halved while
    its labels overlap; an axis still crowded with one bin keeps two round labels near its ends.
    """
    from matplotlib.ticker import FixedLocator, MaxNLocator

    aspect = np.asarray(ax.get_box_aspect(), dtype=float)
    bins = {n: max(1, int(round(max_bins * a / aspect.max()))) for n, a in zip("xyz", aspect)}
    for name in "xyz":
        getattr(ax, f"{name}axis").set_major_locator(MaxNLocator(bins[name]))
        ax.tick_params(axis=name, labelsize=7, pad=1)
    for _ in range(4):
        crowded = [n for n, k in overlapping_tick_labels(ax).items() if k]
        if not crowded:
            return
        for name in crowded:
            axis = getattr(ax, f"{name}axis")
            if bins[name] > 1:
                bins[name] //= 2
                axis.set_major_locator(MaxNLocator(bins[name]))
            else:
                lo, hi = sorted(axis.get_view_interval())
                ticks = [t for t in MaxNLocator(4).tick_values(lo, hi) if lo <= t <= hi]
                axis.set_major_locator(FixedLocator([ticks[0], ticks[-1]] if len(ticks) > 1 else [lo, hi]))


def plot_hull(hull: Hull, kind: str, path: str | os.PathLike[str], compare: Sequence[Hull] = ()) -> None:
    """Draw one kind of hull drawing (``body-plan``, ``profile``, ``plan``, ``3d``) into a PNG.

    The hulls in ``compare`` are overlaid on the body plan, profile and plan (not on the 3D view).
    """
    plt = pyplot()
    if kind not in KINDS:
        raise HullInputError(f"--kind '{kind}': one of {', '.join(KINDS)}")
    if kind == "body-plan":
        fig, ax = plt.subplots(figsize=(7, 5))
        body_plan([hull, *compare], ax=ax)
    elif kind == "profile":
        fig, ax = plt.subplots(figsize=(10, 3.5))
        profile(hull, ax=ax, compare=compare)
    elif kind == "plan":
        fig, ax = plt.subplots(figsize=(10, 3.5))
        plan(hull, ax=ax, compare=compare)
    else:
        fig = plt.figure(figsize=(10, 5))
        view_3d(hull, fig=fig)
    save(fig, path)
