"""Pien & Lee (1972) effective-hull distortion (hullblend.effective_hull).

References used below
---------------------
- Streamlines of a point source (volume flux m) in a stream U keep the Stokes stream function
  psi = U w^2 / 2 - (m / 4 pi) x / r constant (w the distance from the axis; Lamb 1932, sec. 94-96):
  an exact check of the tracer.
- The Wigley hull of seed 002 (Journee's formula, L 2.5 m, B 0.351 m, T 0.139 m), built with
  ``hull_from_half`` as the brief says.
- Panel (Hess-Smith) and thin-ship (Michell) source models of the same hull must give the same
  distortion within the thin-ship error; the brief asks for 10 % of the maximum shift.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from hullblend.effective_hull import (
    GriddedField,
    distort,
    source_model,
    thin_ship_model,
    trace_streamlines,
    twin_velocity,
)
from hullblend.errors import HullInputError
from hullblend.geometry import hull_from_half
from hullblend.hydrostatics import hydrostatics

L, B, T = 2.5, 0.351, 0.139


def wigley(n_st: int = 21, n_half: int = 11):
    """Journee's modified Wigley (seed 002): eta = (1-z^2)(1-x^2)(1+0.2x^2) + z^2(1-z^8)(1-x^2)^4, wall-sided above."""
    xi = -np.cos(np.linspace(0, np.pi, n_st))
    zz = np.concatenate([T * (1 - np.cos(np.linspace(0, np.pi / 2, n_half - 2))), T * np.array([1.25, 1.5])])
    X, Z = np.meshgrid(xi * L / 2, zz, indexing="ij")
    xs = np.broadcast_to(xi[:, None], X.shape)
    zeta = np.clip((T - Z) / T, 0.0, None)
    eta = (1 - zeta**2) * (1 - xs**2) * (1 + 0.2 * xs**2) + zeta**2 * (1 - zeta**8) * (1 - xs**2) ** 4
    gk = np.zeros(X.shape, bool)
    gk[:, 0] = True
    return hull_from_half(np.stack([X, B / 2 * eta, Z], -1), T, girth_knuckle=gk, name="wigley")


@pytest.fixture(scope="module")
def hull():
    return wigley()


@pytest.fixture(scope="module")
def panel(hull):
    return source_model(hull, "panel")


@pytest.fixture(scope="module")
def thin(hull):
    return source_model(hull, "thin-ship")


@dataclass(frozen=True)
class _ConstantField:
    """A stand-in source model with a constant perturbation velocity (for the no-twin and error checks)."""

    value: tuple[float, float, float]
    name: str = "constant"
    speed: float = 1.0

    def velocity(self, points):
        return np.broadcast_to(np.asarray(self.value, float), np.shape(points)).copy()

    @property
    def mesh(self):  # n_sources reporting
        @dataclass(frozen=True)
        class _M:
            n_panels: int = 0

        return _M()


def test_tracer_keeps_the_stokes_stream_function_of_a_point_source():
    """RK4 tracing in x of U + point source: psi = U w^2/2 - m x / (4 pi r) constant to 1e-9 (exact reference)."""
    m, U = 0.3, 1.0

    def field(p):
        r = np.linalg.norm(p, axis=1)
        return m / (4 * np.pi) * p / r[:, None] ** 3

    rng = np.random.default_rng(3)
    n = 50
    phi = rng.uniform(0, 2 * np.pi, n)
    w0 = rng.uniform(0.4, 1.0, n)
    starts = np.column_stack([w0 * np.cos(phi), w0 * np.sin(phi)])
    x_end = rng.uniform(-2.0, 2.0, n)
    yz, err, umin, _ = trace_streamlines(field, U, 0.0, starts, x_end, tolerance=1e-11)

    def psi(x, yz_):
        w2 = np.sum(yz_**2, axis=1)
        return 0.5 * U * w2 - m / (4 * np.pi) * x / np.sqrt(x**2 + w2)

    assert np.allclose(psi(x_end, yz), psi(np.zeros(n), starts), atol=1e-9)
    # the flow is axisymmetric: the azimuth of each streamline is kept
    assert np.allclose(np.arctan2(yz[:, 1], yz[:, 0]), phi - 2 * np.pi * (phi > np.pi), atol=1e-9)
    assert err < 1e-11 and umin > 0.5


def test_no_twin_reproduces_the_effective_hull(hull):
    """With no twin field (zero velocity) every point is reproduced exactly; at S/L = 1000 the shift is < 1e-9 m."""
    d0 = distort(hull, 0.3, source=_ConstantField((0.0, 0.0, 0.0)))
    assert np.array_equal(d0.hull.points, hull.points)
    assert d0.max_lateral_shift == 0.0 and d0.volume_change == pytest.approx(0.0, abs=1e-14)
    far = distort(hull, 1000.0, model="thin-ship")
    assert far.max_lateral_shift < 1e-9
    assert np.abs(far.hull.points - hull.points).max() < 1e-9


def test_distortion_falls_off_with_separation(hull, panel):
    """Max lateral shift decreases monotonically with S/L and decays at least like (S/L)^-2 at large spacing."""
    sl = np.array([0.2, 0.3, 0.4, 0.6, 0.8, 1.2, 1.6])
    shift = np.array([distort(hull, s, source=panel).max_lateral_shift for s in sl])
    assert np.all(np.diff(shift) < 0)
    slope = np.diff(np.log(shift)) / np.diff(np.log(sl))
    assert slope[-1] < -2.0  # a twin with no net outflow acts as a dipole far away (v ~ S^-3)


def test_port_and_starboard_demihulls_are_mirror_images(hull, panel, thin):
    """The starboard demihull (twin at y = +S) is the mirror image of the port one.

    Thin-ship (a sheet on y = 0, exactly symmetric): to 2x the integration tolerance (1e-6 L each).
    Panel: the triangulated hull surface has all its cell diagonals one way, so its sections (and the
    panel model) are slightly asymmetric; measured 2e-4 of the shift, checked to 1e-3 of the max shift.
    """
    for src, tol in ((thin, 2e-6 * L), (panel, None)):
        port = distort(hull, 0.25, source=src)
        star = distort(hull, 0.25, source=src, side="starboard")
        tol = 1e-3 * port.max_lateral_shift if tol is None else tol
        assert np.abs(star.hull.points - port.hull.mirrored().points).max() < tol
        assert np.allclose(star.inner_shift, port.inner_shift, atol=tol)
        assert np.allclose(star.outer_shift, port.outer_shift, atol=tol)
        assert star.volume_change == pytest.approx(port.volume_change, abs=1e-5)


def test_demihull_keeps_topology_midship_and_waterline(hull, panel):
    """Same topology and x; the midship section unchanged; waterline points stay on the waterline
    (the double body's w vanishes there); the result is asymmetric and bent toward the twin at the ends."""
    d = distort(hull, 0.2, source=panel)
    h = d.hull
    assert h.topology == hull.topology and not h.is_symmetric
    assert np.array_equal(h.x, hull.x)
    mid = np.isclose(hull.x, d.x_midship, atol=1e-12)
    assert mid.any() and np.abs(h.points[mid] - hull.points[mid]).max() < 1e-12
    on_wl = np.isclose(hull.z, hull.waterline_z, atol=1e-12)
    assert np.abs(h.z[on_wl] - hull.waterline_z).max() < 1e-9
    # both ends move toward the twin (y < 0): the streamlines bow round the twin
    assert d.inner_shift[0] < 0 and d.inner_shift[-1] < 0
    assert d.inner_shift[d.inner_shift.size // 2] == pytest.approx(0.0, abs=1e-12)
    # the demihull is a hull like any other
    hs = hydrostatics(h)
    assert hs.volume == pytest.approx(d.volume, rel=1e-12)
    assert d.volume_change == pytest.approx(hs.volume / hydrostatics(hull).volume - 1, abs=1e-12)
    out = d.to_dict()
    assert {"max_lateral_shift", "volume_change", "lcb_change", "inner_shift", "outer_shift"} <= set(out)


@pytest.mark.parametrize("s_over_l", [0.2, 0.4])
def test_wigley_thin_ship_and_panel_agree(hull, panel, thin, s_over_l):
    """Inner and outer waterline shifts of the two models agree within the brief's 10 % of the max shift.

    Reference: the panel model (converged to 0.2 % between 256 and 1024 panels). The default
    thin-ship sheet is the third-order thickness expansion (measured 7.8 % at S/L 0.2, 2.2 % at 0.4).
    """
    dp = distort(hull, s_over_l, source=panel)
    dt = distort(hull, s_over_l, source=thin)
    scale = dp.max_lateral_shift
    assert np.abs(dp.inner_shift - dt.inner_shift).max() < 0.10 * scale
    assert np.abs(dp.outer_shift - dt.outer_shift).max() < 0.10 * scale
    assert dp.volume_change > 0 and dt.volume_change > 0


def test_thin_ship_error_falls_with_the_order_of_the_thickness_expansion(hull, panel):
    """The Wigley (B/L 0.14) at S/L 0.2, where the gap is under half a beam: the thin-ship error against
    the panel model falls order by order, as an expansion in the thickness ratio should (measured
    18.9 %, 11.6 %, 7.8 % of the max shift for orders 1, 2, 3); first order alone misses the 10 %."""
    dp = distort(hull, 0.2, source=panel)
    errors = []
    for order in (1, 2, 3):
        dt = distort(hull, 0.2, source=thin_ship_model(hull, order=order))
        diff = max(np.abs(dp.inner_shift - dt.inner_shift).max(), np.abs(dp.outer_shift - dt.outer_shift).max())
        errors.append(diff / dp.max_lateral_shift)
    assert errors[0] > errors[1] > errors[2]
    assert errors[0] > 0.15 and errors[2] < 0.10


def test_thin_ship_order_is_checked(hull):
    with pytest.raises(HullInputError, match="order must be 1, 2 or 3"):
        thin_ship_model(hull, order=4)


def _agreement(h, s_over_l: float) -> float:
    dp = distort(h, s_over_l, model="panel")
    dt = distort(h, s_over_l, model="thin-ship")
    diff = max(np.abs(dp.inner_shift - dt.inner_shift).max(), np.abs(dp.outer_shift - dt.outer_shift).max())
    return diff / dp.max_lateral_shift


def test_transom_parent_thin_ship_and_panel_agree():
    """Chine-transom parent (transom, chines, raked stem) at S/L 0.2 and 0.4: within 10 % of the max shift
    (measured 1.7 % and 0.6 %, with the panel model's dry-transom wake prism matching thin-ship's open stern)."""
    from hullblend.parents import load_parent

    h = load_parent("chine-transom")
    for s in (0.2, 0.4):
        assert _agreement(h, s) < 0.10


@pytest.mark.slow
def test_every_parent_thin_ship_and_panel_agree():
    """Every parent at S/L 0.2, 0.3, 0.4: the two models within 10 % of the max shift (measured, third-order
    sheet: wigley (B/L 0.14) 7.8 / 3.4 / 2.2 %, npl-4b 2.4 / 1.6 / 1.5 %, series64 3.5 / 1.6 / 1.5 %,
    chine-transom 1.7 / 0.9 / 0.6 %, bulb-wide and bulb-deep 1.4 / 0.8 / 0.6 %)."""
    from hullblend.parents import load_parent, parent_names

    for name in parent_names():
        h = load_parent(name)
        for s in (0.2, 0.3, 0.4):
            assert _agreement(h, s) < 0.10, (name, s)


def test_gridded_twin_field_matches_direct_evaluation(hull):
    """The spline-interpolated twin field gives the same demihull as evaluating the sources at every RK4 stage,
    within 0.5 % of the maximum shift (thin-ship model, coarse sheet to keep the direct run fast)."""
    src = thin_ship_model(hull, n_panels=96)
    for s in (0.2, 0.5):
        dg = distort(hull, s, source=src)
        dd = distort(hull, s, source=src, field="direct")
        assert np.abs(dg.hull.points - dd.hull.points).max() < 5e-3 * dd.max_lateral_shift


def test_gridded_field_folds_the_double_body():
    """GriddedField of an analytic harmonic field (a point source below z = 0 and its image): 1e-3 relative."""
    c = np.array([0.0, -1.0, -0.5])

    def field(p):
        out = np.zeros_like(p)
        for cc in (c, c * [1, 1, -1]):
            d = p - cc
            out += d / np.linalg.norm(d, axis=1)[:, None] ** 3
        return out

    g = GriddedField.sample(field, [-1, 0.0, -0.4], [1, 1.0, 0.3], 0.08, fold_z=0.0)
    rng = np.random.default_rng(5)
    p = np.column_stack([rng.uniform(-0.8, 0.8, 200), rng.uniform(0.2, 0.8, 200), rng.uniform(-0.2, 0.2, 200)])
    ref = field(p)
    assert np.abs(g(p) - ref).max() < 1e-3 * np.abs(ref).max()


def test_twin_velocity_is_the_mirror_image(thin):
    """v_twin(x, y, z) = M v(x, -S - y, z) with M = diag(1, -1, 1): checked against the model directly."""
    p = np.array([[0.3, 0.1, 0.05], [-1.0, -0.2, 0.1]])
    S = 0.8
    q = p * [1, -1, 1] - [0, S, 0]
    assert np.allclose(twin_velocity(thin, p, S), thin.velocity(q) * [1, -1, 1], atol=1e-15)


def test_thin_ship_sheet_of_a_closed_hull_has_no_net_outflow(thin):
    """Michell sheet sigma = 2 U d(eta)/dx of a hull closed at both ends sums to zero (to 1e-12 U L T)."""
    assert abs(thin.net_outflow) < 1e-12 * L * T
    assert thin.sigma.max() > 0 > thin.sigma.min()


def test_panel_result_converges_with_panel_count(hull):
    """Max shift at S/L 0.25 with 128, 256 and 512 panels: the two finer ones within 2 %."""
    shifts = [distort(hull, 0.25, n_panels=n).max_lateral_shift for n in (128, 256, 512)]
    assert abs(shifts[1] - shifts[2]) < 0.02 * shifts[2]
    assert abs(shifts[0] - shifts[2]) < 0.05 * shifts[2]


def test_bad_input_raises(hull):
    """Overlapping hulls, no wetted surface, non-convergent and reversed-flow traces: HullInputError naming the cause."""
    with pytest.raises(HullInputError, match="overlap"):
        distort(hull, 0.12)
    with pytest.raises(HullInputError):
        distort(hull.at_waterline(-0.01), 0.3)
    with pytest.raises(HullInputError, match="station .*did not converge|did not converge.*station"):
        distort(hull, 0.3, source=thin_ship_model(hull), tolerance=1e-30, max_steps=32)
    with pytest.raises(HullInputError, match="u/U = 0.1.*station"):
        distort(hull, 0.3, source=_ConstantField((-0.9, 0.0, 0.0)))
    with pytest.raises(HullInputError, match="--model"):
        distort(hull, 0.3, model="vortex")
    with pytest.raises(HullInputError, match="--s-over-l"):
        distort(hull, -1.0)
