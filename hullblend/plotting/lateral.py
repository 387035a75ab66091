"""Oblique-sea figures: sway, roll and yaw RAOs against omega0 sqrt(L/g), and a polar plot over headings.

The per-mode panels are sway |eta2|/A, roll |eta4|/(kA) and yaw |eta6|/(kA)
(the contract's ``sway_rao``, ``roll_rao``, ``yaw_rao``), flagged frequencies
marked with open circles and named in the legend. The polar plot shows one value
per heading (peak roll, or an RMS acceleration at a point in a sea state) on the
upper half-plane, 0 deg following seas to 180 deg head seas (``docs/conventions.md``).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from . import pyplot, save
from .seakeeping import flagged_curve, response_list

if TYPE_CHECKING:  # pragma: no cover
    from ..seakeeping import MotionResponse

__all__ = ["lateral_figure", "plot_lateral", "polar_figure", "plot_polar"]

_PANELS = (
    ("sway_rao", r"sway $|\eta_2|/A$"),
    ("roll_rao", r"roll $|\eta_4|/(kA)$"),
    ("yaw_rao", r"yaw $|\eta_6|/(kA)$"),
)


def lateral_figure(responses: MotionResponse | Sequence[MotionResponse], labels: Sequence[str] | None = None) -> Any:
    """A 1 x 3 figure of the sway, roll and yaw RAOs of one or more responses.

    Parameters
    ----------
    responses : MotionResponse or sequence of them
        Responses solved with their lateral modes.
    labels : sequence of str, optional
        Legend entries (default: heading, Fn and S/L of each).

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = pyplot()
    resp = response_list(responses)
    if labels is None:
        labels = [f"{r.heading_deg:g} deg, Fn {r.fn:.2f}" + (f", S/L {r.s_over_l:.2f}" if r.s_over_l else "")
                  for r in resp]
    fig, axes = plt.subplots(1, 3, figsize=(12.0, 3.8), sharex=True)
    for ax, (key, title) in zip(axes, _PANELS):
        flagged_shown = False
        for r, lab in zip(resp, labels):
            f = np.asarray(r.lateral_flagged, bool)
            flagged_curve(ax, np.asarray(r.freq_nd), np.asarray(getattr(r, key)), f, lab,
                          None if flagged_shown else "flagged frequency")
            flagged_shown = flagged_shown or bool(np.any(f))
        ax.set_title(title)
        ax.set_xlabel(r"$\omega_0\sqrt{L/g}$")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    return fig


def plot_lateral(responses: MotionResponse | Sequence[MotionResponse], path: str | os.PathLike,
                 labels: Sequence[str] | None = None) -> None:
    """Write :func:`lateral_figure` to ``path`` (PNG, SVG or PDF by its extension)."""
    save(lateral_figure(responses, labels), path)


def polar_figure(headings_deg: Sequence[float], values: Sequence[float], label: str, title: str = "") -> Any:
    """A polar plot of one value per heading, 0 (following seas) to 180 deg (head seas).

    Parameters
    ----------
    headings_deg : sequence of float
        Wave headings, deg (``docs/conventions.md``).
    values : sequence of float
        The value at each heading (e.g. the peak roll RAO).
    label : str
        What the value is, with its unit (the radial axis and the legend).
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = pyplot()
    fig = plt.figure(figsize=(5.5, 4.2))
    ax = fig.add_subplot(111, projection="polar")
    order = np.argsort(np.asarray(headings_deg, float))
    theta = np.radians(np.asarray(headings_deg, float)[order])
    ax.plot(theta, np.asarray(values, float)[order], "o-", label=label)
    ax.set_thetamin(0.0)
    ax.set_thetamax(180.0 if max(headings_deg) <= 180.0 + 1e-9 else 360.0)
    ax.set_theta_zero_location("E")
    from matplotlib.ticker import MaxNLocator

    ax.yaxis.set_major_locator(MaxNLocator(4))
    ax.set_rlabel_position(80.0)
    ax.tick_params(axis="y", labelsize=7)
    ax.set_xlabel("heading, deg (180 head seas)")
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, -0.25), fontsize=8)
    ax.set_title(title or label)
    fig.tight_layout()
    return fig


def plot_polar(headings_deg: Sequence[float], values: Sequence[float], path: str | os.PathLike, label: str,
               title: str = "") -> None:
    """Write :func:`polar_figure` to ``path``."""
    save(polar_figure(headings_deg, values, label, title), path)
