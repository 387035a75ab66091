"""Strip theory with forward speed: heave and pitch of monohulls and catamarans in regular waves.

The method is that of Salvesen, Tuck & Faltinsen (1970, "Ship motions and sea
loads", Trans. SNAME 78; "STF"), as used for catamarans by Pien & Lee (1972,
Table 1) and Doctors (1996), with the twin-hull section coefficients of
:mod:`hullblend.hydrodynamics` (Frank close-fit; interaction schemes S0 "none"
and S2 "2d" of van 't Veer & Siregar 1995).

Conventions (``docs/conventions.md``)
-------------------------------------
x forward, y to port, z up; heading beta = 180 deg head seas, 0 following,
90 beam seas from starboard; time factor e^{+i omega_e t}. Heave eta3 is up;
pitch eta5 is the rotation about +y (port), i.e. **bow down** positive, so the
vertical displacement at x is ``eta3 - (x - x_G) eta5``. The incident wave
``zeta = A exp(i(omega_e t - k xi cos beta - k y sin beta))``, xi = x - x_G, has
its crest at the centre of gravity at t = 0: phases are relative to it.
The encounter frequency is ``omega_e = omega0 - k U cos beta`` (k = omega0^2/g).

Modules
-------
evaluation   :func:`seakeeping`, a sequence of named steps: checks, vessel, frequencies,
             section hydrodynamics, the heave-pitch motions, result
condition    what every set of modes shares: the vessel (hull, hydrostatics, sections,
             spacing, mass properties) and the wave and encounter frequencies
heave_pitch  the heave-pitch set of modes: section terms -> strip integrals, excitation,
             equations of motion -> motions
strip        STF strip integrals of the sectional added mass and damping, transom terms
excitation   Froude-Krylov and diffraction (STF/Haskind) exciting force
equations    restoring, supplemental damping and the solve of the coupled equations
response     :class:`MotionResponse`, the immutable result
"""

from __future__ import annotations

from .equations import restoring_coefficients, solve_heave_pitch
from .evaluation import INTERACTIONS, seakeeping, seakeeping_headings
from .excitation import diffraction_sectional, froude_krylov_sectional, sectional_excitation
from .response import MotionResponse
from .strip import strip_coefficients

__all__ = [
    "MotionResponse",
    "seakeeping",
    "seakeeping_headings",
    "strip_coefficients",
    "restoring_coefficients",
    "solve_heave_pitch",
    "froude_krylov_sectional",
    "diffraction_sectional",
    "sectional_excitation",
    "INTERACTIONS",
]
