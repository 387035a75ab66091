"""The result of a strip-theory evaluation: heave, pitch, sway, roll and yaw of a vessel in regular waves.

Phases are relative to the wave crest at the centre of gravity G, pitch positive
bow down, roll positive port side up (starboard down), yaw positive bow to port
(``docs/conventions.md``): a point (x, y, z) of the hull frame moves up by
``eta3 + y eta4 - (x - x_G) eta5`` and sideways (to port) by
``eta2 - (z - z_G) eta4 + (x - x_G) eta6`` (G on the centreline), and the incident
wave at the centreplane is ``zeta = A exp(i(omega_e t - k (x - x_G) cos beta))``.
Surge is not computed (strip theory has no surge force of its own).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from ..conventions import GRAVITY
from ..geometry import read_only

__all__ = ["MotionResponse"]


@dataclass(frozen=True, eq=False)
class MotionResponse:
    """Heave and pitch of a vessel in regular waves over a frequency grid (immutable).

    Arrays have shape (n_freq,) and are read-only. Amplitudes are per unit wave
    amplitude; phases (deg) relative to the wave crest at the centre of gravity,
    pitch positive bow down (module docstring).

    Attributes
    ----------
    omega, omega_e, freq_nd : wave frequency (rad/s), encounter frequency (rad/s), omega sqrt(L/g).
    heave_rao : |eta3|/A.
    pitch_rao : |eta5|/(k A).
    heave_phase_deg, pitch_phase_deg : phases, deg.
    heave_acc_nd, pitch_acc_nd : omega_e^2 |eta3| L/(g A), omega_e^2 |eta5| L/(g k A).
    heave_complex, pitch_complex : complex eta3/A (m/m) and eta5/A (rad/m).
    coefficients : A33 B33 A35 B35 A53 B53 A55 B55 (whole vessel, about G, SI), F3_abs (N/m), F5_abs (N m/m).
    flagged : bool per frequency (resonance, singular system, near-zero encounter frequency).
    length, speed, fn, heading_deg, s_over_l, separation, interaction, lcg, kg, zg, kyy, mass, inertia,
    draft, x_aft, x_fwd : particulars (m, m/s, kg, kg m^2).
    settings : mapping of the solver settings.
    interaction_used : tuple of str per frequency, the twin scheme applied ("none", "2d", "one-way" or, with
        ``auto``, "mixed" where no scheme has half the weight; :mod:`.evaluation`).
    interaction_flagged : bool per frequency, the scheme changes between neighbouring sections with a step in
        the sectional coefficients (also in ``flagged``).
    lateral : whether sway, roll and yaw were solved (else their arrays are zero).
    sway_complex, roll_complex, yaw_complex : complex eta2/A (m/m), eta4/A and eta6/A (rad/m), about G.
    lateral_flagged : bool per frequency, the lateral system ill-conditioned or a section flagged (also in
        ``flagged``).
    gm_t : transverse metacentric height of the whole vessel, m (NaN without lateral motions).
    kxx_m, roll_inertia, yaw_inertia : roll radius of gyration (m) and the roll and yaw inertias about G (kg m^2).
    waterline_z : z of the design waterline in the hull frame, m.
    """

    omega: np.ndarray
    omega_e: np.ndarray
    freq_nd: np.ndarray
    heave_rao: np.ndarray
    pitch_rao: np.ndarray
    heave_phase_deg: np.ndarray
    pitch_phase_deg: np.ndarray
    heave_acc_nd: np.ndarray
    pitch_acc_nd: np.ndarray
    heave_complex: np.ndarray
    pitch_complex: np.ndarray
    coefficients: Mapping[str, np.ndarray]
    flagged: np.ndarray
    length: float
    speed: float
    fn: float
    heading_deg: float
    s_over_l: float | None
    separation: float | None
    interaction: str
    lcg: float
    kg: float
    zg: float
    kyy: float
    mass: float
    inertia: float
    draft: float
    x_aft: float
    x_fwd: float
    settings: Mapping[str, Any] = field(default_factory=dict)
    interaction_used: tuple[str, ...] = ()
    interaction_flagged: np.ndarray | None = None
    lateral: bool = False
    sway_complex: np.ndarray | None = None
    roll_complex: np.ndarray | None = None
    yaw_complex: np.ndarray | None = None
    lateral_flagged: np.ndarray | None = None
    gm_t: float = float("nan")
    kxx_m: float = float("nan")
    roll_inertia: float = float("nan")
    yaw_inertia: float = float("nan")
    waterline_z: float = float("nan")

    def __post_init__(self) -> None:
        n = np.shape(self.omega)[0]
        object.__setattr__(self, "interaction_used", tuple(self.interaction_used) or (self.interaction,) * n)
        for name in ("interaction_flagged", "lateral_flagged"):
            if getattr(self, name) is None:
                object.__setattr__(self, name, np.zeros(n, bool))
        for name in ("sway_complex", "roll_complex", "yaw_complex"):
            if getattr(self, name) is None:
                object.__setattr__(self, name, np.zeros(n, complex))
        for name in (
            "omega", "omega_e", "freq_nd", "heave_rao", "pitch_rao", "heave_phase_deg", "pitch_phase_deg",
            "heave_acc_nd", "pitch_acc_nd", "heave_complex", "pitch_complex", "flagged", "interaction_flagged",
            "sway_complex", "roll_complex", "yaw_complex", "lateral_flagged",
        ):
            object.__setattr__(self, name, read_only(getattr(self, name)))
        object.__setattr__(self, "coefficients", MappingProxyType({k: read_only(v) for k, v in self.coefficients.items()}))
        object.__setattr__(self, "settings", MappingProxyType(dict(self.settings)))

    @property
    def wave_number(self) -> np.ndarray:
        """k = omega^2/g, rad/m."""
        return self.omega**2 / float(self.settings.get("g", GRAVITY))

    @property
    def sway_rao(self) -> np.ndarray:
        """|eta2|/A, m/m."""
        return np.abs(self.sway_complex)

    @property
    def roll_rao(self) -> np.ndarray:
        """|eta4|/(k A), roll over the wave slope."""
        return np.abs(self.roll_complex) / self.wave_number

    @property
    def yaw_rao(self) -> np.ndarray:
        """|eta6|/(k A), yaw over the wave slope."""
        return np.abs(self.yaw_complex) / self.wave_number

    def phase_deg(self, mode: str) -> np.ndarray:
        """Phase of a mode ("heave", "pitch", "sway", "roll", "yaw"), deg, relative to the wave crest at G."""
        return np.degrees(np.angle(np.asarray(getattr(self, f"{mode}_complex"))))

    def point_motion(self, x: float, y: float = 0.0, z: float | None = None) -> dict[str, np.ndarray]:
        """Vertical and lateral displacement, velocity and acceleration at a point (x, y, z) of the hull frame.

        ``s_z = eta3 + y eta4 - (x - x_G) eta5`` (up) and ``s_y = eta2 - (z - z_G) eta4 + (x - x_G) eta6``
        (to port), complex per unit wave amplitude; velocity ``i omega_e s``, acceleration
        ``-omega_e^2 s`` (rigid-body kinematics, small angles; y from the vessel's centreline,
        z default the waterline).

        Parameters
        ----------
        x, y, z : float
            The point, m (hull frame: x forward, y to port from the centreline, z up).

        Returns
        -------
        dict
            ``vertical``, ``lateral`` (m/m), ``vertical_velocity``, ``lateral_velocity`` (m/s per m),
            ``vertical_acceleration``, ``lateral_acceleration`` (m/s^2 per m), each complex (n_freq,).
        """
        zz = self.waterline_z if z is None else float(z)
        xi = float(x) - self.lcg
        vertical = self.heave_complex + float(y) * self.roll_complex - xi * self.pitch_complex
        lateral = self.sway_complex - (zz - self.zg) * self.roll_complex + xi * self.yaw_complex
        iw, w2 = 1j * self.omega_e, self.omega_e**2
        return {
            "vertical": vertical, "lateral": lateral, "vertical_velocity": iw * vertical,
            "lateral_velocity": iw * lateral, "vertical_acceleration": -w2 * vertical,
            "lateral_acceleration": -w2 * lateral,
        }

    def to_dict(self) -> dict[str, Any]:
        """The contract's JSON keys of ``hullblend seakeeping --json`` (plus particulars)."""
        return {
            "omega": self.omega.tolist(),
            "omega_e": self.omega_e.tolist(),
            "freq_nd": self.freq_nd.tolist(),
            "heave_rao": self.heave_rao.tolist(),
            "pitch_rao": self.pitch_rao.tolist(),
            "heave_phase_deg": self.heave_phase_deg.tolist(),
            "pitch_phase_deg": self.pitch_phase_deg.tolist(),
            "heave_acc_nd": self.heave_acc_nd.tolist(),
            "pitch_acc_nd": self.pitch_acc_nd.tolist(),
            "coefficients": {k: np.asarray(v).tolist() for k, v in self.coefficients.items()},
            "flagged": self.flagged.tolist(),
            "length": self.length,
            "speed": self.speed,
            "fn": self.fn,
            "heading_deg": self.heading_deg,
            "s_over_l": self.s_over_l,
            "separation": self.separation,
            "interaction": self.interaction,
            "interaction_used": list(self.interaction_used),
            "interaction_flagged": self.interaction_flagged.tolist(),
            "sway_rao": self.sway_rao.tolist(),
            "roll_rao": self.roll_rao.tolist(),
            "yaw_rao": self.yaw_rao.tolist(),
            "sway_phase_deg": self.phase_deg("sway").tolist(),
            "roll_phase_deg": self.phase_deg("roll").tolist(),
            "yaw_phase_deg": self.phase_deg("yaw").tolist(),
            "lateral": self.lateral,
            "lateral_flagged": self.lateral_flagged.tolist(),
            "gm_t": None if not math.isfinite(self.gm_t) else self.gm_t,
            "kxx_m": None if not math.isfinite(self.kxx_m) else self.kxx_m,
            "lcg": self.lcg,
            "kg": self.kg,
            "kyy": self.kyy,
            "mass": self.mass,
            "inertia": self.inertia,
            "settings": dict(self.settings),
        }

    def vertical_motion(self, x: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Absolute vertical displacement, velocity and acceleration at station x (hull frame, m).

        ``s = eta3 - (x - x_G) eta5`` (pitch bow down), ``v = i omega_e s``, ``a = -omega_e^2 s``,
        complex per unit wave amplitude, each shape (n_freq,) (Pien & Lee 1972, "absolute and relative vertical motion").
        """
        s = self.heave_complex - (float(x) - self.lcg) * self.pitch_complex
        return s, 1j * self.omega_e * s, -(self.omega_e**2) * s

    def relative_motion(self, x: float) -> np.ndarray:
        """Relative vertical motion to the incident wave at station x on the centreplane (Pien & Lee 1972).

        ``r = s(x) - e^{-ik (x - x_G) cos beta}`` per unit wave amplitude, complex (n_freq,):
        positive when the hull rises above the undisturbed wave surface.
        """
        s, _, _ = self.vertical_motion(x)
        zeta = np.exp(-1j * self.wave_number * (float(x) - self.lcg) * math.cos(math.radians(self.heading_deg)))
        return s - zeta
