r"""Where a catamaran's radiated waves go at forward speed, and the S0/S2/S3 weights of the ``auto`` scheme.

A section of one demihull that oscillates at the encounter frequency :math:`\omega_e` while
the ship advances at speed :math:`U` (x forward, ``docs/conventions.md``) radiates waves
that cross the gap and reach the twin hull *downstream* of the section that made them: the
waves are swept aft (van 't Veer & Siregar 1995, Fig. 1 and §1, "waves generated at a
particular section of the hull will interact on the other hull at a more aftly positioned
section"). This module computes where, for every frequency and section, and from it how much
of each interaction scheme the strip theory should use. It imports only ``geometry``,
``sections``, ``errors`` and ``conventions``; the solve itself belongs to ``hydrodynamics``.

The reduced frequency
---------------------
.. math:: \tau = U \omega_e / g

(van 't Veer & Siregar 1995 §5.2: the ratio of the ship speed to the velocity
:math:`V = g/\omega_e` of the waves radiated at :math:`\omega_e`; Becker 1958; Wehausen &
Laitone 1960).

Geometry of the first interaction wave
--------------------------------------
The waves of a section at ``x_s`` on the port demihull (centre plane y = +S/2, inner
waterline half-breadth ``b(x_s)``) travel straight across the gap in the hull-fixed frame
along a ray that is turned aft of the transverse direction; per metre travelled across, the
ray drifts aft by the *sweep* :math:`\kappa(\tau)`. Across the gap between the two inner
waterlines at the section, ``d(x) = S - 2 b(x)``, it meets the twin's inner waterline
(y = -S/2 + b) at ``x_a``; read the other way, the section at ``x_j`` is reached by the wave
of the twin's section at ``x_src`` ahead of it:

.. math:: x_a(x_s) = x_s - \kappa(\tau)\,\bigl(S - 2b(x_s)\bigr), \qquad
          x_{src}(x_j) = x_j + \kappa(\tau)\,\bigl(S - 2b(x_j)\bigr)   \tag{1}

(van 't Veer & Siregar 1995 §§2.2, 5.2 use the midship gap H - B for the whole hull). The
wave passes behind the stern when ``x_a < x_aft``; no wave reaches section j when
``x_src > x_fwd`` (the bow): these are the "sections in the forward part of the hull" for
which §2.2 uses S0. Only this first crossing is kept (§2.1: the second and later interaction
waves, Fig. 2, are of second order). The lateral distance is taken at the section considered,
not at both ends of the ray (``S - b(x_s) - b(x_a)``): on a wall-sided hull the two are the
same and the two maps of (1) are inverses; on a fine hull they differ by
:math:`O(\kappa\, d\, |db/dx|)`, and the two-ended form folds where
:math:`\kappa |db/dx| \ge 1` (a Wigley bow at :math:`\kappa \gtrsim 3.6`), where its nearest
root jumps: (1) cannot fold, so ``x_src`` is continuous in U, S and :math:`\omega_e`.

Three sweeps are offered (``kinematics``):

``"phase"`` (default; van 't Veer & Siregar 1995 §5.2)
    :math:`\kappa = \tau`: the wave crosses at its phase velocity :math:`V = g/\omega_e`
    while the ship advances :math:`U`, so it drifts aft by :math:`U/V = \tau` per metre across.
    This is the rule behind their S3 results: with it the bow's wave just reaches the stern
    when :math:`\tau (H - B) = L`, which for their Wigley catamaran at Fn 0.45, H/B 3.14
    (L 2.5 m, B 0.351 m, H the centre spacing) is :math:`\omega_e\sqrt{L/g} = 7.40`, the
    "7.4" above which they find no interaction (§5.2, Fig. 12; ``tests/test_interaction.py``).
``"group"``
    :math:`\kappa = 2\tau`: the same 2D beam wave (wavenumber :math:`k = \omega_e^2/g`), its
    energy crossing at the deep-water group velocity :math:`c_g = g/(2\omega_e)`, half the phase
    velocity (Newman 1977, *Marine Hydrodynamics*, ch. 6).
``"wedge"``
    the edge of the far-field wave pattern of a translating pulsating source (Becker 1958;
    Wehausen & Laitone 1960, the oscillating moving source; Newman 1977 ch. 6). In the hull frame a wave of wavenumber
    :math:`k` travelling at angle :math:`\beta` to +x is seen at
    :math:`\omega_e = \sqrt{gk} - U k \cos\beta` (Doppler) and its energy moves at
    :math:`\mathbf{v} = c_g(\cos\beta, \sin\beta) - (U, 0)`, :math:`c_g = g/(2\sqrt{gk})`.
    With :math:`s = \sqrt{k U^2/g}` the dispersion relation gives
    :math:`\cos\beta = (s - \tau)/s^2` and the aft drift per metre across is
    :math:`(U - c_g\cos\beta)/(c_g\sin\beta) = (2s - \cos\beta)/\sin\beta`; the nearest
    arrival is its minimum over the waves that exist,

    .. math:: \kappa_w(\tau) = \max\Bigl(0,\ \min_{s > s_0} \frac{2s - c}{\sqrt{1 - c^2}}\Bigr),
              \quad c = \frac{s-\tau}{s^2},\quad s_0 = \tfrac12\bigl(\sqrt{1+4\tau} - 1\bigr)  \tag{2}

    For :math:`\tau < 1/4` ring waves run in every direction, upstream too; for
    :math:`\tau > 1/4` the waves with :math:`\cos\beta > 1/(4\tau)` do not exist and the pattern
    is confined to a downstream wedge (Becker 1958). The wedge still reaches ahead of the
    transverse until its edge ray is transverse, :math:`\mathbf{v}_x = 0` at a double root of
    :math:`s - \tau = 2s^3`: :math:`s = 1/\sqrt6`, :math:`\tau^* = 2/(3\sqrt6) = \sqrt6/9 \approx 0.2722`.
    So :math:`\kappa_w = 0` (the wave reaches the opposite section) for
    :math:`\tau \le \tau^*` and grows continuously beyond it, like :math:`\approx 3.2\sqrt\tau`
    at large :math:`\tau` (the Doppler-shifted long waves that run aft), far less than the 2D
    wave's :math:`\tau` or :math:`2\tau`. Its half-angle about the downstream axis is
    :func:`wedge_half_angle`.

The chooser for ``auto`` (issue 11 item 3)
------------------------------------------
van 't Veer & Siregar (1995, §§5-6): S2 predicts the transfer functions best at low speed
(Fn 0.15, H/B 1.04, where "waves are going almost to the opposite section"), S0 at high speed
(Fn 0.45, H/B 3.14), and S3 gives the best coefficients in between, where the waves of one
section land further aft on the twin. Southampton SSR 93 (Molland et al. 1995) shows why 2D
(two-way) interaction over-predicts the standing-wave peaks at speed: the reflected waves do
not return to the section that made them. The chooser follows where the wave lands. For the
section ``j`` at ``x_j`` reached from ``x_src`` (above), with the blend length ``l`` (default
the mean strip length, the resolution of the strip model) and the C1 ramp
:math:`r(t) = 3t^2 - 2t^3` on [0, 1] (0 below, 1 above):

.. math::
    a = r\bigl((x_{src} - x_j)/l\bigr), \qquad
    q = r\bigl((x_{fwd} - x_{src})/(x_{fwd} - x_{n-1})\bigr)
    \quad (l/2 \text{ for } x_{fwd} - x_{n-1} \text{ when the bow is a section}),

    w_{S2} = 1 - a, \qquad w_{S3} = a\,q, \qquad w_{S0} = a\,(1 - q), \qquad w_{S2}+w_{S3}+w_{S0} = 1.

``a`` says how far downstream of its own section the wave lands, in strip lengths: below one
strip the model cannot tell the arrival from the opposite section, the wave bounces back to
where it came from and the two-way S2 is the right 2D limit (U = 0 gives exactly S2); ``q``
fades the one-way coupling out over the foremost half strip as the origin of the wave passes
the bow (no wave reaches the section: S0). ``x_src`` moves continuously with U, S and
:math:`\omega_e` (1), so the weights do too, and a response built as below is continuous:
no curve jumps where the dominant scheme changes (``tests/test_interaction.py`` measures it).

Two limits of the rule, to settle in the validation, not by fitting: the default ``l`` ties
the extent of S2 to the number of strips (more strips, less S2), and S2 stands for every
reflection landing where it started, which on a nearly prismatic midbody holds well beyond
one strip (the later reflections keep meeting the same section shape); a longer ``l`` (a
fraction of L) gives more S2 at low speed, where the seed finds S2 best (Fn 0.15, H/B 1.04).
And none of the sweeps spreads the wave: with ``"wedge"`` the ring waves reach the opposite
section for every :math:`\tau \le \tau^*`, at any spacing, so that sweep returns S2 there even
at S/L 1000; ``"phase"`` and ``"group"`` return S0 once :math:`\kappa (S - 2b)` exceeds the
length ahead of the section.

How S3 uses this
----------------
For the engineer who builds the one-way solve into the hydrodynamics package.

*The system.* Frank's twin-section system (Lee, Jones & Bedel 1971; van 't Veer & Siregar
1995, eq. 1) for the port section A (N segments) and its twin B is

.. math:: \begin{pmatrix} G_{AA} & G_{AB} \\ G_{BA} & G_{BB} \end{pmatrix}
          \begin{pmatrix}\sigma_A\\ \sigma_B\end{pmatrix} =
          \begin{pmatrix} r_A\\ r_B\end{pmatrix}.

S2 solves it as one 2N x 2N system (or, for the symmetric and antisymmetric twin motions, two
N x N systems :math:`(G_{AA} \pm G_{AB}^{mirror})\sigma = r`). S3 (eq. 2) keeps one
off-diagonal block and zeroes the other: B does not feel A's waves (they are swept aft of B),
A feels B's,

.. math:: \begin{pmatrix} G_{AA} & G_{AB} \\ 0 & G_{BB} \end{pmatrix}, \qquad
          G_{BB}\,\sigma_B = r_B, \qquad G_{AA}\,\sigma_A = r_A - G_{AB}\,\sigma_B,

block-triangular: two N x N solves. Since the twin B is the mirror of A, :math:`G_{BB}\sigma_B
= r_B` *is* the S0 (monohull) problem of the section, solved anyway for S0: the incoming
hull's source strengths are the S0 strengths, mirrored, with the sign of the motion (+ for
heave/pitch and the symmetric diffraction part, - for sway/roll/yaw and the antisymmetric part).

*Which section.* With the sweep, the wave that reaches section j left the twin at
``source_index[f, j]`` (fractional; :class:`SchemeWeights`). So at receiving section j:

1. take the S0 source strengths :math:`\sigma^{0}` of the sections ``floor(i)`` and
   ``ceil(i)`` (i = ``source_index``), mirrored to the twin hull (y -> -y about y = 0, the
   twin's centre at -S/2), with the sign of the twin motion: + for the symmetric motions
   (heave, pitch) and the symmetric half of diffraction, - for the antisymmetric ones (sway,
   roll, yaw) and the antisymmetric half;
2. put them, panel for panel, on the twin's contour *of section j* (centre -S/2): eq. 2 is
   the system of the twin section j, so its block :math:`G_{AB}` is S2's off-diagonal block of
   that section (the same pulsating 2D Green function at :math:`\omega_e`), with one complex
   factor c per (section, frequency, mode) that makes the wave these strengths send towards A
   (their Kochin function, Newman 1977 sec. 6.17) equal to the wave of the origin section's own
   twin: the arriving wave keeps the amplitude and phase it left with, only its local near
   field is that of section j's twin (c = 1 at zero speed). Against the exact field of the
   origin's own contour laid in one 2D plane (the earlier form, Kim 1972's beam wave) the
   Wigley peaks moved by 0.1-0.5 % (heave and pitch, Fn 0.3 and 0.45, S/L 0.2 and 0.3); without
   c, by up to 13 %, and the bulb hulls' neck sections took the bulb's strengths;
3. right-hand side :math:`r_j - G_{AB}\,\sigma_B`, with :math:`\sigma_B` the strengths of
   ``floor(i)`` and ``ceil(i)`` weighted linearly in the fractional part (so it is continuous in
   U and S), solved with the LU factors of section j's own S0 matrix :math:`G_{jj}` (factorised
   for S0 anyway): S3 adds one matrix-vector product and one pair of triangular solves, no
   factorisation, and its :math:`G_{AB}` is the block S2 builds;
4. diffraction alike: the incident wave gives :math:`r`, the twin's S0 diffraction strengths
   at the origin section (with the incident wave's phase :math:`e^{i k x_i}` there, not at
   :math:`x_j`) give the one-way term.

Only the first interaction wave is kept (§2.1), so A's response never feeds back into B.

*Cost.* :math:`G_{AA}` (from the port half when the section is symmetric) and :math:`G_{AB}`
are the two blocks S2 evaluates, and S3 factorises :math:`G_{AA}` once for S0 and S3 (a
back-substitution for the second). A symmetric section's :math:`G_{AA} = [[A, B], [B, A]]`
over its port and starboard halves is factorised as :math:`A + B` and :math:`A - B`, two
systems of half the size (a quarter of the work of one). ``auto`` then costs about what
``2d`` costs on the seakeeping benchmark (``benchmarks/bench_seakeeping.py``: 0.9-1.1 times
in the same run; 1.3-1.5 times with the whole :math:`G_{AA}` factorised).

*Pitch.* The one-way term at x_j is driven by the motion of the origin section x_i: under
pitch its amplitude is :math:`-x_i\eta_5`, not :math:`-x_j\eta_5`. Strip integrals that form
the pitch coefficients as x-moments of sectional heave coefficients (Salvesen, Tuck &
Faltinsen 1970) take the S3 part at x_j with the lever x_i of its source; van 't Veer &
Siregar's modified strip theory (Journée 1992) treats it as a sectional coefficient.

*Combining.* Per frequency f and section j, every sectional quantity Q (added mass,
damping, exciting force per mode) is

.. math:: Q = w_{S2}\,Q_{S2} + w_{S3}\,Q_{S3} + w_{S0}\,Q_{S0}

with the weights of :func:`scheme_weights`. Where a weight is 0 that scheme need not be
solved (S2 only where ``two_way > 0``, S3 where ``one_way > 0``): at speed most sections need
S0 plus S3 only, two N x N solves. The strip integrals then take the blended sectional
coefficients as van 't Veer & Siregar's modified strip theory does when the schemes differ
along the hull (§2). ``dominant()`` gives the scheme per frequency and section for the
``interaction_used`` report.

References
----------
Becker, E. (1958), Das Wellenbild einer unter der Oberfläche eines Stromes schwerer
Flüssigkeit pulsierenden Quelle, ZAMM 38. Newman, J.N. (1977), *Marine
Hydrodynamics*, MIT Press, ch. 6. Wehausen, J.V. & Laitone, E.V. (1960), Surface waves,
*Handbuch der Physik* 9. van 't Veer, A.P. & Siregar, F.R.T. (1995), The interaction
effects on a catamaran travelling with forward speed in waves, FAST'95. Lee, C.M., Jones, H.
& Bedel, J.W. (1971), NSRDC Report 3695. Kim, C.H. (1972), Stevens SIT-OE-72-10.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .conventions import GRAVITY
from .errors import HullInputError, check_number
from .geometry import check_separation, read_only
from .sections import StripSections

__all__ = [
    "KINEMATICS",
    "SCHEMES",
    "TAU_RING",
    "TAU_CROSS",
    "WaveArrival",
    "SchemeWeights",
    "sweep",
    "wedge_half_angle",
    "inner_half_breadths",
    "wave_arrival",
    "scheme_weights",
    "choose_schemes",
]

#: the sweeps of the first interaction wave (module docstring)
KINEMATICS = ("phase", "group", "wedge")
#: the interaction schemes, in the order of :meth:`SchemeWeights.stack`
SCHEMES = ("2d", "one-way", "none")
#: Becker (1958): above it the waves of a translating pulsating source lie in a downstream wedge
TAU_RING = 0.25
#: the wedge's edge ray is transverse at tau* = 2 / (3 sqrt 6) (module docstring, eq. 2)
TAU_CROSS = 2.0 / (3.0 * np.sqrt(6.0))

# points of the grid on which eq. (2) is minimised before the golden-section refinement
_N_GRID = 96
_N_GOLDEN = 36


def _ramp(t: np.ndarray) -> np.ndarray:
    """The C1 ramp 3t^2 - 2t^3 on [0, 1], 0 below and 1 above (smoothstep)."""
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _wedge_drift(s: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """(2s - c) / sqrt(1 - c^2), c = (s - tau)/s^2: aft drift per metre across of wave s (eq. 2)."""
    c = (s - tau) / (s * s)
    return (2.0 * s - c) / np.sqrt(np.clip(1.0 - c * c, 1e-300, None))


def _wedge_sweep(tau: np.ndarray) -> np.ndarray:
    """kappa_w(tau) of eq. (2) for tau > tau*, by a log grid in s - s0 and golden-section refinement."""
    s0 = 0.5 * (np.sqrt(1.0 + 4.0 * tau) - 1.0)
    # the minimum lies near s ~ 0.4-1.3 sqrt(tau); the grid spans it with room on both sides
    u = np.geomspace(1e-9, 1.0, _N_GRID)[None, :] * (20.0 * (1.0 + np.sqrt(tau)))[:, None]
    v = _wedge_drift(s0[:, None] + u, tau[:, None])
    rows = np.arange(tau.size)
    k = np.clip(np.argmin(v, axis=1), 1, _N_GRID - 2)
    lo, hi = u[rows, k - 1], u[rows, k + 1]
    g = (np.sqrt(5.0) - 1.0) / 2.0
    for _ in range(_N_GOLDEN):
        m1, m2 = hi - g * (hi - lo), lo + g * (hi - lo)
        left = _wedge_drift(s0 + m1, tau) < _wedge_drift(s0 + m2, tau)
        hi, lo = np.where(left, m2, hi), np.where(left, lo, m1)
    return np.minimum(_wedge_drift(s0 + 0.5 * (lo + hi), tau), v[rows, k])


def sweep(tau: np.ndarray | float, kinematics: str = "phase") -> np.ndarray:
    """Aft drift kappa of the first interaction wave per metre it travels across the gap (dimensionless).

    Parameters
    ----------
    tau : float or array_like
        Reduced frequency U omega_e / g, >= 0, any shape.
    kinematics : {"phase", "group", "wedge"}
        ``"phase"``: kappa = tau (van 't Veer & Siregar 1995 §5.2); ``"group"``: kappa = 2 tau
        (Newman 1977 ch. 6); ``"wedge"``: eq. (2) of the module docstring, 0 for
        tau <= :data:`TAU_CROSS` (Becker 1958).

    Returns
    -------
    ndarray, the shape of ``tau``
    """
    if kinematics not in KINEMATICS:
        raise HullInputError(f"kinematics {kinematics!r}: choose from {', '.join(KINEMATICS)}", parameter="kinematics")
    tau = np.asarray(tau, dtype=float)
    if np.any(~np.isfinite(tau)) or np.any(tau < 0):
        raise HullInputError("tau: the reduced frequency must be finite and >= 0", parameter="tau")
    if kinematics == "phase":
        return tau.copy()
    if kinematics == "group":
        return 2.0 * tau
    flat = tau.ravel()
    out = np.zeros_like(flat)
    over = flat > TAU_CROSS
    if np.any(over):
        out[over] = np.maximum(_wedge_sweep(flat[over]), 0.0)
    return out.reshape(tau.shape)


def wedge_half_angle(tau: np.ndarray | float) -> np.ndarray:
    """Half-angle about the downstream axis of the sector the waves of a translating pulsating source fill, rad.

    pi (every direction: ring waves, Becker 1958) for tau <= 1/4; for tau > 1/4 the edge of
    the wedge, ``arctan(1 / min_s drift)`` of eq. (2) beyond the transverse ray's
    tau* = sqrt(6)/9, and ``pi - arctan`` of the upstream edge below it (found as the largest
    ray angle, atan2(v_y, -v_x), over the same grid in s).

    Parameters
    ----------
    tau : float or array_like
        Reduced frequency U omega_e / g, >= 0.

    Returns
    -------
    ndarray, the shape of ``tau``, in (0, pi]
    """
    tau = np.asarray(tau, dtype=float)
    flat = tau.ravel()
    out = np.full(flat.shape, np.pi)
    over = flat > TAU_RING
    if np.any(over):
        t = flat[over][:, None]
        s0 = 0.5 * (np.sqrt(1.0 + 4.0 * t) - 1.0)
        s = s0 + np.geomspace(1e-9, 1.0, 20 * _N_GRID)[None, :] * (20.0 * (1.0 + np.sqrt(t)))
        c = (s - t) / (s * s)
        cg = 0.5 / s
        ang = np.arctan2(cg * np.sqrt(np.clip(1.0 - c * c, 0.0, None)), 1.0 - cg * c)
        out[over] = ang.max(axis=1)
    return out.reshape(tau.shape)


@dataclass(frozen=True)
class WaveArrival:
    """Where the first interaction wave of each section lands on the twin hull (immutable).

    Attributes
    ----------
    omega_e : ndarray, shape (n_freq,)
        Encounter frequencies, rad/s.
    speed, separation : float
        Ship speed U, m/s, and demihull centre spacing S, m.
    kinematics : str
        The sweep used (:data:`KINEMATICS`).
    tau, kappa : ndarray, shape (n_freq,)
        Reduced frequency U omega_e / g and the sweep (aft drift per metre across).
    x, inner_half_breadth : ndarray, shape (n_sec,)
        Section positions (aft -> fore) and inner half-breadths, m.
    x_aft, x_fwd : float
        Ends of the wetted length, m.
    x_arrival : ndarray, shape (n_freq, n_sec)
        Where the wave of section i meets the twin's inner waterline (eq. 1), m; below ``x_aft``
        when it passes behind the stern.
    arrival_index : ndarray, shape (n_freq, n_sec)
        ``x_arrival`` as a fractional section index (interpolated in ``x``, clamped to
        [0, n_sec - 1] inside the hull), NaN when the wave passes behind the stern.
    x_source : ndarray, shape (n_freq, n_sec)
        Where on the twin the wave that reaches section j came from, m (>= ``x``; beyond
        ``x_fwd`` when none does).
    source_index : ndarray, shape (n_freq, n_sec)
        ``x_source`` as a fractional section index, NaN when no wave reaches section j.
    """

    omega_e: np.ndarray
    speed: float
    separation: float
    kinematics: str
    tau: np.ndarray
    kappa: np.ndarray
    x: np.ndarray
    inner_half_breadth: np.ndarray
    x_aft: float
    x_fwd: float
    x_arrival: np.ndarray
    arrival_index: np.ndarray
    x_source: np.ndarray
    source_index: np.ndarray

    @property
    def reaches(self) -> np.ndarray:
        """(n_freq, n_sec) bool: the wave of section i lands on the twin (not behind the stern)."""
        return ~np.isnan(self.arrival_index)

    @property
    def reached(self) -> np.ndarray:
        """(n_freq, n_sec) bool: some section's wave lands on section j."""
        return ~np.isnan(self.source_index)


def _index(xq: np.ndarray, x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Fractional section index of positions ``xq`` (clamped to the end sections), NaN outside [lo, hi]."""
    idx = np.interp(xq, x, np.arange(x.size, dtype=float))
    return np.where((xq < lo) | (xq > hi), np.nan, idx)


def wave_arrival(
    omega_e: np.ndarray,
    speed: float,
    separation: float,
    x: np.ndarray,
    inner_half_breadth: np.ndarray,
    *,
    x_aft: float | None = None,
    x_fwd: float | None = None,
    kinematics: str = "phase",
    g: float = GRAVITY,
) -> WaveArrival:
    """Where the first interaction wave of every section lands on the twin, and where each section's came from.

    Eq. (1) of the module docstring with the sweep :func:`sweep`, vectorised over frequencies
    and sections.

    Parameters
    ----------
    omega_e : array_like, shape (n_freq,)
        Encounter frequencies, rad/s (> 0).
    speed : float
        Ship speed U, m/s (>= 0).
    separation : float
        Demihull centre spacing S, m.
    x : array_like, shape (n_sec,)
        Section positions, strictly increasing (aft -> fore), m.
    inner_half_breadth : array_like, shape (n_sec,)
        How far each section reaches toward the twin from its own centre plane, m
        (:func:`inner_half_breadths`).
    x_aft, x_fwd : float, optional
        Ends of the wetted length, m (default: the first and last section).
    kinematics : {"phase", "group", "wedge"}
    g : float
        Gravity, m/s^2.

    Returns
    -------
    WaveArrival
    """
    om = np.atleast_1d(np.asarray(omega_e, dtype=float))
    if om.ndim != 1 or np.any(~np.isfinite(om)) or np.any(om <= 0):
        raise HullInputError("omega_e: encounter frequencies must be a 1D array of finite values > 0",
                             parameter="omega_e")
    speed = check_number(speed, "speed", minimum=0.0)
    xs = np.asarray(x, dtype=float)
    b = np.asarray(inner_half_breadth, dtype=float)
    if xs.ndim != 1 or xs.shape != b.shape or xs.size < 1 or np.any(~np.isfinite(xs)) or np.any(np.diff(xs) <= 0):
        raise HullInputError("x: section positions must be a finite, strictly increasing 1D array the shape of "
                             "inner_half_breadth", parameter="x")
    if np.any(~np.isfinite(b)) or np.any(b < 0):
        raise HullInputError("inner_half_breadth: must be finite and >= 0", parameter="inner_half_breadth")
    sep = check_separation(separation, float(b.max()), where="wave_arrival")
    lo = float(xs[0]) if x_aft is None else check_number(x_aft, "x_aft", maximum=float(xs[0]))
    hi = float(xs[-1]) if x_fwd is None else check_number(x_fwd, "x_fwd", minimum=float(xs[-1]))
    tau = speed * om / g  # van 't Veer & Siregar 1995 §5.2
    kappa = sweep(tau, kinematics)
    drift = kappa[:, None] * (sep - 2.0 * b)[None, :]  # eq. (1): aft drift across the local gap
    x_source = xs[None, :] + drift
    x_arrival = xs[None, :] - drift
    return WaveArrival(
        omega_e=read_only(om), speed=speed, separation=sep, kinematics=kinematics, tau=read_only(tau),
        kappa=read_only(kappa), x=read_only(xs), inner_half_breadth=read_only(b), x_aft=lo, x_fwd=hi,
        x_arrival=read_only(x_arrival), arrival_index=read_only(_index(x_arrival, xs, lo, hi)),
        x_source=read_only(x_source), source_index=read_only(_index(x_source, xs, lo, hi)),
    )


@dataclass(frozen=True)
class SchemeWeights:
    """How much of S2, S3 and S0 each (frequency, section) takes in the ``auto`` scheme (immutable).

    Attributes
    ----------
    arrival : WaveArrival
        The wave geometry the weights come from.
    blend_length : float
        The length l over which S2 hands over to S3, m.
    two_way, one_way, none : ndarray, shape (n_freq, n_sec)
        Weights of S2, S3 and S0 (module docstring); each in [0, 1], summing to 1.
    source_index : ndarray, shape (n_freq, n_sec)
        Fractional index of the twin's section whose S0 sources drive S3 at section j,
        clamped to [0, n_sec - 1]; NaN where ``one_way`` is 0.
    """

    arrival: WaveArrival
    blend_length: float
    two_way: np.ndarray
    one_way: np.ndarray
    none: np.ndarray
    source_index: np.ndarray

    def stack(self) -> np.ndarray:
        """(3, n_freq, n_sec) weights in the order of :data:`SCHEMES`."""
        return np.stack([self.two_way, self.one_way, self.none])

    def dominant(self) -> np.ndarray:
        """(n_freq, n_sec) the scheme of largest weight, as names of :data:`SCHEMES` (for ``interaction_used``)."""
        return np.asarray(SCHEMES)[np.argmax(self.stack(), axis=0)]


def scheme_weights(arrival: WaveArrival, *, blend_length: float | None = None) -> SchemeWeights:
    """The continuous S2/S3/S0 weights of the ``auto`` scheme (module docstring, "The chooser").

    Parameters
    ----------
    arrival : WaveArrival
    blend_length : float, optional
        l, m: S2 hands over to S3 as the arrival moves from 0 to l downstream of the opposite
        section (default: the mean strip length ``(x_fwd - x_aft) / n_sec``, or the section
        spacing when the ends coincide with the end sections).

    Returns
    -------
    SchemeWeights
    """
    x = arrival.x
    n = x.size
    if blend_length is None:
        span = arrival.x_fwd - arrival.x_aft
        blend_length = span / n if span > 0 else 1.0
    ell = check_number(blend_length, "blend_length", minimum=0.0, strict=True)
    a = _ramp((arrival.x_source - x[None, :]) / ell)
    # the one-way coupling fades out over the foremost half strip (or l/2 when x_fwd is a section)
    bow = arrival.x_fwd - x[-1] if arrival.x_fwd > x[-1] else 0.5 * ell
    q = _ramp((arrival.x_fwd - arrival.x_source) / bow)
    one_way = a * q
    src = np.interp(arrival.x_source, x, np.arange(n, dtype=float))
    return SchemeWeights(
        arrival=arrival, blend_length=ell, two_way=read_only(1.0 - a), one_way=read_only(one_way),
        none=read_only(a * (1.0 - q)), source_index=read_only(np.where(one_way > 0, src, np.nan)),
    )


def inner_half_breadths(sections: StripSections) -> np.ndarray:
    """How far each section of the port demihull reaches toward its twin, m: ``-min(y)`` of its contour.

    The same measure as :func:`hullblend.geometry.check_separation` (``docs/conventions.md``:
    the inner side is y < 0 in the demihull's own frame); 0 for an empty section.

    Returns
    -------
    ndarray, shape (n_sec,)
    """
    return np.clip(-np.min(sections.y_nodes, axis=1), 0.0, None)


def choose_schemes(
    omega_e: np.ndarray,
    speed: float,
    separation: float,
    sections: StripSections,
    *,
    kinematics: str = "phase",
    blend_length: float | None = None,
    g: float = GRAVITY,
) -> SchemeWeights:
    """The ``auto`` weights for strip sections of the port demihull: :func:`wave_arrival` then :func:`scheme_weights`.

    Parameters
    ----------
    omega_e : array_like, shape (n_freq,)
        Encounter frequencies, rad/s.
    speed : float
        Ship speed, m/s.
    separation : float
        Demihull centre spacing, m.
    sections : StripSections
        The demihull's sections (positions, contours, wetted extent).
    kinematics, blend_length, g
        As in :func:`wave_arrival` and :func:`scheme_weights`.

    Returns
    -------
    SchemeWeights
    """
    arrival = wave_arrival(omega_e, speed, separation, sections.x, inner_half_breadths(sections),
                           x_aft=sections.x_aft, x_fwd=sections.x_fwd, kinematics=kinematics, g=g)
    return scheme_weights(arrival, blend_length=blend_length)
