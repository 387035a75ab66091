"""Irregular-sea statistics of the lateral motions and of the motions at points off the centreline.

The transfer functions of :class:`hullblend.seakeeping.MotionResponse` (sway, roll, yaw,
and the vertical and lateral displacement of a point (x, y, z),
:meth:`~hullblend.seakeeping.MotionResponse.point_motion`) are integrated against the sea
spectrum over the wave frequency exactly as :func:`hullblend.seastate.sea_statistics` does
for heave and pitch (linear superposition, St Denis & Pierson 1953; moments in the encounter
frequency, :func:`~hullblend.seastate.response_moments`). Motion-sickness incidence at a point
is that of its vertical acceleration (O'Hanlon & McCauley 1974, as :func:`~hullblend.seastate.
msi_from_moments`); the lateral acceleration is reported as an RMS value (it is what
the ISO 2631 comfort criteria weight beside the vertical one).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..conventions import GRAVITY
from .spectra import SeaState
from .statistics import SIGNIFICANT_AMPLITUDE_FACTOR, msi_from_moments, sea_integral

if TYPE_CHECKING:  # pragma: no cover
    from ..seakeeping import MotionResponse

__all__ = ["PointStatistics", "LateralStatistics", "lateral_statistics"]


@dataclass(frozen=True)
class PointStatistics:
    """Short-term statistics at one point (x, y, z) of the hull frame (m) in one sea state.

    RMS of the vertical and lateral displacement (m), velocity (m/s) and acceleration (m/s^2),
    the significant vertical and lateral accelerations, and the MSI (%, 2 h) of the vertical one.
    """

    x: float
    y: float
    z: float
    rms_vertical: float
    rms_lateral: float
    rms_vertical_velocity: float
    rms_lateral_velocity: float
    rms_vertical_acceleration: float
    rms_lateral_acceleration: float
    significant_vertical_acceleration: float
    significant_lateral_acceleration: float
    msi_percent: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary."""
        return dict(self.__dict__)


@dataclass(frozen=True)
class LateralStatistics:
    """Statistics of sway (m), roll and yaw (deg) and of points, in one sea state."""

    sway_rms: float
    sway_significant: float
    roll_rms_deg: float
    roll_significant_deg: float
    yaw_rms_deg: float
    yaw_significant_deg: float
    points: tuple[PointStatistics, ...]

    def to_dict(self) -> dict[str, Any]:
        """The ``lateral`` object of ``hullblend seakeeping --sea --json``."""
        d = {k: v for k, v in self.__dict__.items() if k != "points"}
        d["points"] = [p.to_dict() for p in self.points]
        return d


def lateral_statistics(
    response: MotionResponse, sea: SeaState, points: Sequence[tuple[float, float, float]] = (), *,
    n_interp: int = 600, g: float | None = None,
) -> LateralStatistics:
    """Short-term statistics of the lateral motions and at points, in an irregular sea (module docstring).

    Parameters
    ----------
    response : MotionResponse
        Transfer functions (with the lateral modes; without them the lateral values are zero).
    sea : SeaState
        The irregular sea (its heading is the response's).
    points : sequence of (x, y, z)
        Points of the hull frame, m (y from the centreline).
    n_interp : int
        Integration points.
    g : float, optional
        Gravity, m/s^2 (default the response's).

    Returns
    -------
    LateralStatistics
    """
    gg = float(response.settings.get("g", GRAVITY)) if g is None else float(g)
    integral = sea_integral(response, sea, n_interp, gg)
    ms = integral.moments(np.abs(response.sway_complex) ** 2)
    mr = integral.moments(np.abs(response.roll_complex) ** 2)
    my = integral.moments(np.abs(response.yaw_complex) ** 2)
    out = []
    for x, y, z in points:
        motion = response.point_motion(x, y, z)
        mv = integral.moments(np.abs(motion["vertical"]) ** 2)
        ml = integral.moments(np.abs(motion["lateral"]) ** 2)
        out.append(PointStatistics(
            x=float(x), y=float(y), z=float(z), rms_vertical=math.sqrt(mv[0]), rms_lateral=math.sqrt(ml[0]),
            rms_vertical_velocity=math.sqrt(mv[2]), rms_lateral_velocity=math.sqrt(ml[2]),
            rms_vertical_acceleration=math.sqrt(mv[4]), rms_lateral_acceleration=math.sqrt(ml[4]),
            significant_vertical_acceleration=SIGNIFICANT_AMPLITUDE_FACTOR * math.sqrt(mv[4]),
            significant_lateral_acceleration=SIGNIFICANT_AMPLITUDE_FACTOR * math.sqrt(ml[4]),
            msi_percent=msi_from_moments(mv, gg)[0],
        ))
    k = SIGNIFICANT_AMPLITUDE_FACTOR
    return LateralStatistics(
        sway_rms=math.sqrt(ms[0]), sway_significant=k * math.sqrt(ms[0]),
        roll_rms_deg=math.degrees(math.sqrt(mr[0])), roll_significant_deg=math.degrees(k * math.sqrt(mr[0])),
        yaw_rms_deg=math.degrees(math.sqrt(my[0])), yaw_significant_deg=math.degrees(k * math.sqrt(my[0])),
        points=tuple(out),
    )
