"""Two-dimensional section hydrodynamics: Frank's (1967) close-fit method, single and twin sections.

Method
------
The radiation potential of a section oscillating in deep water (time factor
e^{+i omega t}, z up, nu = omega^2 / g) is represented by constant-strength
pulsating sources on the straight segments of the wetted contour (Frank 1967)::

    phi(P) = sum_j sigma_j  int_{segment j} G(P, Q) ds_Q

with the free-surface Green function in closed form (Wehausen & Laitone 1960
eq. 13.17 in 2D), X = z + zeta <= 0, Y = y - eta, q = nu (X + i Y),
H(q) = e^q E1(q)::

    G = ln r - ln r1 - 2 Re H(q) + 2 pi e^{nu X} [sin(nu |Y|) + i cos(nu Y)]

It satisfies G_z = nu G on z = 0 and radiates outgoing waves
2 pi i e^{nu X} e^{-i nu |y|}. Writing -2 Re H = 2 ln r1 + (a bounded rest), the
Rankine part ln r + ln r1 is integrated over each segment in closed form (with
its gradient), and the rest R = -2 Re[H(q) + ln q] + 2 ln nu + 2 pi e^{nu X}
[sin + i cos] (bounded, with gradients dR/dz = -2 nu Re H + nu W,
dR/dy = 2 nu Im H + W_y) by Gauss-Legendre quadrature. Collocation at the
segment midpoints; the self-influence of a segment on its own midpoint is +pi
along the outward normal.

Twin sections (Lee, Jones & Bedel 1971; van 't Veer & Siregar 1995): the given
contour is the port demihull in its own frame, placed at y = +S/2, and its
mirror image at y = -S/2 carries the mirrored source strengths times epsilon =
+1 (symmetric twin motion: heave) or -1 (antisymmetric: sway, roll about the
twin's centre). The mirror hull's influence is folded into the one hull's
matrix (van 't Veer & Siregar: "the influence coefficients A->B can be taken
into account in the diagonal blocks"), so the unknowns are those of one
demihull. Coefficients are per demihull section; the pair's are twice these.
A symmetric single section is solved the same way on its port half with its
mirror in y = 0. That is the two-way scheme S2; S0 ignores the twin; the
one-way scheme S3 (van 't Veer & Siregar 1995 eq. 2) is block-triangular: the
twin's S0 strengths of the section its wave comes from, on the twin block of the
port section's own system, move to its right-hand side, and the same LU factors
solve S0 and S3 (:mod:`.one_way`, compiled in :mod:`.numba_one_way`); and
``auto`` blends the three per section and frequency (:mod:`.strips`).

Irregular frequencies are removed with a waterline lid (van 't Veer & Siregar
1995; Ohmatsu 1975 and the extended boundary condition of Kleinman 1982 / Lee &
Sclavounos 1989): extra source segments on the interior waterline z = 0 with
the condition d phi / dz = 0 there (collocated at the lid segment midpoints,
approached from below), on the sections whose frequencies reach 0.6 of a
rigorous lower bound of their first irregular frequency
(:func:`irregular_frequency_bound`). The interior potential then has phi = 0 on
the hull and d phi/dz = 0 on the lid only in the trivial solution, so the system
is uniquely solvable at every frequency (phi = 0 on the lid instead clashes
with the hull potential at the waterline corners: measured 6-11 % off at 24
segments). A fully submerged (closed) section gets no lid.

Forces: F_jk = int phi_k n_j ds over the wetted contour (n outward, into the
fluid), a_jk = -rho Re F_jk, b_jk = rho omega Im F_jk (pressure
p = -rho i omega phi for unit velocity amplitude). Energy (Newman 1977 sec.
6.17): b_kk = rho omega (|A+|^2 + |A-|^2) / 2 for one body, A+- the far-field
amplitudes of phi ~ A+- e^{nu z - i nu |y|} as y -> +-inf; a section that
misses it is flagged.

Quadrature of the wave part: ``n_gauss`` (4) Gauss-Legendre points for the
panel itself and its neighbours, 2 points within ``near`` = 2 panel lengths
and, at the frequencies where a panel is long on the wave scale (nu L > 0.1),
beyond; else one point at the midpoint, evaluated once for the pair (i, j) and
reused for (j, i). Measured against the uniform 4-point rule: < 3e-4 of the
largest coefficient (Wigley sections, 36 frequencies); for the twin (S2) of
benchmarks/bench_seakeeping.py 2e-6 typical, 8e-3 at worst at a twin-gap
resonance spike; the heave and pitch RAOs of that catamaran and of npl-4b move
by at most 0.14 % of their peaks; ``far_gauss=n_gauss`` restores the uniform rule.

Modules, in import order (a module imports only those above it)::

    kernel          K(q) = e^q E1(q) + ln q, exact and in a log-polar table
    layout          segments, lid, source sets (own hull, mirror), Rankine parts, quadrature entries
    backends        the backend interface and registry, the one dense solve
    backend_numpy   the numpy backend
    numba_wave      compiled wave-part kernel (numba, extra ``hullblend[fast]``)
    numba_layout    compiled layout builders
    numba_solve     compiled LAPACK solve, potentials and far-field amplitudes
    numba_one_way   compiled S3: own systems factorised once (symmetric sections in two halves), S0 and
                    the twin-wave back-substitution
    backend_numba   the numba backend (imported only when selected)
    resonances      irregular_frequency_bound, water_column_resonance
    one_way         S3: the origin sections of the twin's wave (origin_pairs) and the method
    refinement      flagged bulb sections re-solved on subdivided contours
    coefficients    section_coefficients, one_way_coefficients and their frozen results
    strips          section_hydrodynamics of strip sections: S0, S2, S3 and the auto blend; the size limits
"""

from __future__ import annotations

from .backends import BACKENDS, get_backend
from .coefficients import (
    INTERACTIONS,
    MODES,
    SectionCoefficients,
    SectionHydrodynamics,
    one_way_coefficients,
    section_coefficients,
)
from .kernel import h_plus_log
from .resonances import irregular_frequency_bound, water_column_resonance
from .strips import check_strip_size, section_hydrodynamics

__all__ = [
    "SectionHydrodynamics",
    "SectionCoefficients",
    "section_hydrodynamics",
    "check_strip_size",
    "section_coefficients",
    "one_way_coefficients",
    "h_plus_log",
    "water_column_resonance",
    "irregular_frequency_bound",
    "MODES",
    "INTERACTIONS",
    "BACKENDS",
    "get_backend",
]
