"""Irregular seas: wave spectra, encounter spectra, short-term statistics, MSI, slamming.

Modules
-------
spectra      Bretschneider (ITTC), Pierson-Moskowitz and JONSWAP spectra, their periods and
             moments; :class:`SeaState` and :func:`parse_sea`
encounter    encounter frequency and the wave spectrum over the encounter frequency
points       :func:`lateral_statistics`: sway, roll, yaw and the motions at points off the centreline
statistics   response moments, RMS and significant values, motion-sickness incidence
             (O'Hanlon & McCauley 1974), water contacts (Rice 1944) and slams (Ochi 1964);
             :func:`sea_statistics`, the glue to a :class:`hullblend.seakeeping.MotionResponse`

All spectra are one-sided wave-elevation spectra S(omega0) in m^2 s/rad over the
wave (earth-frame) frequency omega0, m0 = Hs^2/16; response statistics integrate
over omega0, never over the encounter frequency (St. Denis & Pierson 1953).
"""

from __future__ import annotations

from .encounter import encounter_frequency, encounter_spectrum
from .points import LateralStatistics, PointStatistics, lateral_statistics
from .spectra import (
    SPECTRA,
    SeaState,
    bretschneider,
    jonswap,
    parse_sea,
    pierson_moskowitz,
    pierson_moskowitz_peak_period,
    spectral_moments,
    t1_over_tp,
    tp_from_tz,
    tz_over_tp,
    wave_spectrum,
)
from .statistics import (
    PositionStatistics,
    SeaStatistics,
    crossing_rate_per_hour,
    iso2631_msi10_acceleration,
    keel_point,
    motion_sickness_incidence,
    ochi_threshold_velocity,
    response_moments,
    sea_statistics,
    slamming_rate_per_hour,
)

__all__ = [
    "LateralStatistics",
    "PointStatistics",
    "lateral_statistics",
    "SPECTRA",
    "bretschneider",
    "pierson_moskowitz",
    "jonswap",
    "wave_spectrum",
    "tz_over_tp",
    "t1_over_tp",
    "tp_from_tz",
    "pierson_moskowitz_peak_period",
    "encounter_frequency",
    "encounter_spectrum",
    "spectral_moments",
    "response_moments",
    "motion_sickness_incidence",
    "iso2631_msi10_acceleration",
    "crossing_rate_per_hour",
    "slamming_rate_per_hour",
    "keel_point",
    "ochi_threshold_velocity",
    "SeaState",
    "PositionStatistics",
    "SeaStatistics",
    "sea_statistics",
    "parse_sea",
]
