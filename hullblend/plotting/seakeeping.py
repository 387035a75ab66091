"""Seakeeping figures: heave and pitch RAOs and acceleration responses against omega0 sqrt(L/g).

The four panels follow Doctors' (1996) response curves: heave
|eta3|/A, pitch |eta5|/(kA), and the non-dimensional accelerations
omega_e^2 |eta3| L/(gA) and omega_e^2 |eta5| L/(gkA). Flagged frequencies
(resonance, near-zero encounter frequency) are marked with open circles. For a
catamaran whose twin-interaction scheme (``interaction_used``) changes along the
frequency axis, a dotted vertical line marks each change, labelled with the
scheme that follows; frequencies where the scheme changes between neighbouring
sections with a step in the sectional coefficients (``interaction_flagged``) get
a cross. The legend (first panel) names the curves and every kind of mark drawn.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from . import pyplot, save

if TYPE_CHECKING:  # pragma: no cover
    from ..seakeeping import MotionResponse

__all__ = ["plot_response", "response_figure"]

_PANELS = (
    ("heave_rao", r"heave $|\eta_3|/A$"),
    ("pitch_rao", r"pitch $|\eta_5|/(kA)$"),
    ("heave_acc_nd", r"heave acc. $\omega_e^2|\eta_3|L/(gA)$"),
    ("pitch_acc_nd", r"pitch acc. $\omega_e^2|\eta_5|L/(gkA)$"),
)


def response_figure(responses: MotionResponse | Sequence[MotionResponse], labels: Sequence[str] | None = None) -> Any:
    """A 2 x 2 figure of the heave/pitch RAOs and accelerations of one or more responses.

    Parameters
    ----------
    responses : MotionResponse or sequence of them
    labels : sequence of str, optional
        Legend entries (default: Fn, S/L and interaction of each).

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = pyplot()
    resp = response_list(responses)
    if labels is None:
        labels = [
            f"Fn {r.fn:.2f}" + (f", S/L {r.s_over_l:.2f} ({r.interaction})" if r.s_over_l else ", monohull")
            for r in resp
        ]
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.5), sharex=True)
    for ax, (key, title) in zip(axes.ravel(), _PANELS):
        for r, lab in zip(resp, labels):
            x = np.asarray(r.freq_nd)
            y = np.asarray(getattr(r, key))
            line = flagged_curve(ax, x, y, np.asarray(r.flagged, bool), lab)
            _scheme_marks(ax, r, x, y, line.get_color(), label=ax is axes[0, 0])
        ax.set_title(title, fontsize=10)
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel(r"$\omega_0\sqrt{L/g}$")
    _marker_legend(axes[0, 0], resp)
    head = resp[0]
    fig.suptitle(f"strip theory, heading {head.heading_deg:g} deg", fontsize=11)
    fig.tight_layout()
    return fig


def response_list(responses: MotionResponse | Sequence[MotionResponse]) -> list[MotionResponse]:
    """One response or a sequence of them, as a list."""
    return [responses] if not isinstance(responses, Sequence) else list(responses)


def flagged_curve(ax: Any, x: np.ndarray, y: np.ndarray, flagged: np.ndarray, label: str,
                  flag_label: str | None = None) -> Any:
    """The curve y(x) and open rings, in its colour, at its flagged frequencies; returns the curve's line."""
    (line,) = ax.plot(x, y, "-", label=label)
    if np.any(flagged):
        ax.plot(x[flagged], y[flagged], "o", mfc="none", color=line.get_color(), label=flag_label)
    return line


def _marker_legend(ax: Any, resp: Sequence[MotionResponse]) -> None:
    """The curves' legend, with an entry for each kind of mark drawn (flagged, scheme change, scheme step)."""
    from matplotlib.lines import Line2D

    handles, labels = ax.get_legend_handles_labels()
    marks = (
        (any(np.any(r.flagged) for r in resp), Line2D([], [], ls="none", marker="o", mfc="none", color="0.3"),
         "flagged: resonance, ill-conditioned, near-zero encounter frequency"),
        (any(_scheme_changes(r) for r in resp), Line2D([], [], ls=":", lw=0.8, color="0.3"),
         "interaction scheme changes (scheme after it named)"),
        (any(np.any(np.asarray(getattr(r, "interaction_flagged", ()), bool)) for r in resp),
         Line2D([], [], ls="none", marker="x", color="0.3"), "scheme step between sections"),
    )
    for drawn, handle, text in marks:
        if drawn:
            handles.append(handle)
            labels.append(text)
    ax.legend(handles, labels, fontsize=7)


def _scheme_changes(r: MotionResponse) -> list[int]:
    """Indices i where the interaction scheme differs from frequency i - 1's."""
    used = list(getattr(r, "interaction_used", ()) or ())
    return [i for i in range(1, min(len(used), np.asarray(r.freq_nd).size)) if used[i] != used[i - 1]]


def _scheme_marks(ax: Any, r: MotionResponse, x: np.ndarray, y: np.ndarray, color: str, label: bool) -> None:
    """Dotted lines where the interaction scheme changes between frequencies; crosses at scheme-flagged ones."""
    used = list(getattr(r, "interaction_used", ()) or ())
    for i in _scheme_changes(r):
        xm = 0.5 * (x[i - 1] + x[i])
        ax.axvline(xm, color=color, ls=":", lw=0.8)
        if label:
            ax.annotate(used[i], (xm, 1.0), xycoords=("data", "axes fraction"), rotation=90, fontsize=6,
                        va="top", ha="right", color=color)
    jumps = np.asarray(getattr(r, "interaction_flagged", np.zeros(0, bool)), bool)
    if jumps.size == x.size and jumps.any():
        ax.plot(x[jumps], y[jumps], "x", color=color)


def plot_response(
    responses: MotionResponse | Sequence[MotionResponse], path: str | os.PathLike[str],
    labels: Sequence[str] | None = None,
) -> None:
    """Write :func:`response_figure` to ``path`` (PNG), atomically."""
    save(response_figure(responses, labels), path)
