"""Pien & Lee (1972) effective-hull streamline distortion of a monohull into a catamaran demihull.

Concept (seed 000, part 2, "Concept of an effective hull form"): a monohull in a
straight uniform flow is the *effective hull* of a demihull in the curved flow
beside its twin if the flow relative to the hull is the same in both cases. To
keep the effective hull's flow, the demihull must be distorted; Pien & Lee find
the distortion by tracing streamlines ("Developing the geometry of a demihull
from its effective hull form").

Our reading of the procedure, as implemented here:

1. The effective hull (a monohull) is represented by its source distribution in
   a uniform stream U along +x without free surface: a double body (the hull and
   its mirror image in the waterplane z = waterline). Two models share the
   :class:`SourceModel` protocol (``velocity(points)`` = perturbation velocity):
   Hess & Smith constant-strength source panels on the wetted surface
   (:mod:`hullblend.panels`, the "Douglas program" of the paper), or a
   thin-ship centreplane source sheet: to first order Michell's density
   sigma = 2 U d(eta)/dx (outflow per unit area; i.e. (U / 2 pi) d(eta)/dx in
   the potential phi = -int sigma / r dA; Michell 1898, Tuck 1989 eq. 2), by
   default carried to third order in the thickness (see "Default model").
2. The twin demihull carries the same source distribution ("two singularity
   distributions, one for each demihull, are placed the desired distance
   apart"), mirrored: in the port demihull's own frame the catamaran
   centreline is at y = -S/2 and the twin is the mirror image of the effective
   hull in that plane, centred at y = -S (S = s_over_l * L_WL).
3. The field traced is the uniform stream plus the velocity induced by the
   *twin only*. The paper says that, in the absence of the other demihull,
   "all streamlines are parallel in a uniform flow ... and the station section
   defined by these points will not be distorted", so the hull's own
   disturbance is not in the traced field: the distortion is the deflection of
   the stream by the flow curvature the twin creates.
4. Every point of a station's girth line is placed at the midship section
   x_mid (the middle of the waterline length) at its own (y, z) and traced with
   x as the independent variable, dy/dx = v/u, dz/dx = w/u, to the x of that
   point; the end points form the demihull's station. Aft of midship this is
   tracing downstream; forward of it Pien & Lee reverse the stream at infinity.
   Reversing U reverses the whole potential flow (source strengths change sign
   with U), so the reversed flow has the same streamlines: the same ODE is
   integrated forward in x. The midship section is unchanged.
5. Bow and stern: with the twin's field only, u = U + u_twin stays close to U
   (the twin is at least the gap S - B away; u/U >= 0.99 for the parents at
   S/L 0.2), so the trace never stalls at a stagnation point and needs no
   cut-off; both sides of a stem line (y = 0) start on the same streamline and
   so stay together, and the ends close exactly as in the effective hull. A
   trace where u/U falls below :data:`MIN_AXIAL_SPEED` (hulls almost touching)
   or whose RK4 error does not meet the tolerance raises
   :class:`HullInputError` naming the station.
6. Topsides (points above the waterline) have no flow of their own in the
   double-body model: each is moved sideways by the shift of the waterline
   streamline at its own y (a streamline on the waterline stays on it, w = 0 on
   the plane of symmetry), so the topsides keep their shape.

The panel model closes an immersed transom with a prism continuing it aft, tapering shut
(:data:`TRANSOM_WAKE` wetted lengths, the dry-transom wake of a fast hull),
which is what the thin-ship sheet's open stern represents; with the transom
closed flat the two models disagree by up to 75 % of the shift near the stern.

Default model: ``panel``. It resolves the twin's near field (converged to
0.2 % between 256 and 1024 panels on the Wigley at S/L 0.2). The thin-ship
sheet carries the thickness expansion of the body condition to third order
(:func:`thin_ship_model`); measured against the panel model, as the largest
difference of the inner and outer shifts over the maximum shift:

==============  =================  =================  =================
S/L 0.2/0.3/0.4 first order        second order       third (default)
==============  =================  =================  =================
Wigley B/L .14  18.9 / 10.0 / 7.1  11.6 / 4.3 / 2.1   7.8 / 3.5 / 2.2
npl-4b          7.2 / 5.0 / 4.4    2.8 / 1.6 / 1.2    2.4 / 1.6 / 1.5
series64        5.5 / 5.8 / 6.4    2.1 / 1.9 / 2.5    3.5 / 1.6 / 1.5
chine-transom   4.5 / 2.4 / 2.0    2.3 / 1.0 / 0.6    1.7 / 0.9 / 0.6
==============  =================  =================  =================

(per cent; 128 sheet cells, 256 panels). The first-order (Michell) sheet
misses the finite-beam part of the twin's near field when the gap is under
half a beam; the higher orders recover most of it. ``thin-ship`` is 2-3
times faster than ``panel`` and is the choice inside an optimiser's inner loop.

The twin's velocity is smooth over the first hull (its sources are at least
the gap away), so by default it is sampled once on a box grid around the hull
and interpolated with cubic B-splines (``field="grid"``); ``field="direct"``
evaluates the source model at every RK4 stage (the check in the tests).
"""

from __future__ import annotations

import functools
import logging
import math
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np
from scipy import ndimage

from .errors import HullInputError
from .geometry import Hull, analysis_hull, cut_sections, read_only
from .hydrostatics import hydrostatics
from .panels import FAR_FACTOR, PanelMesh, PanelModel, _wetted_x_range, hull_panels, panel_geometry, panel_velocity

__all__ = [
    "SourceModel",
    "ThinShipModel",
    "PanelModel",
    "Distortion",
    "source_model",
    "panel_model",
    "thin_ship_model",
    "twin_velocity",
    "catamaran_velocity",
    "GriddedField",
    "trace_streamlines",
    "distort",
    "MODELS",
    "DEFAULT_MODEL",
    "MIN_AXIAL_SPEED",
    "THIN_SHIP_ORDER",
]

log = logging.getLogger(__name__)

#: The source models ``distort`` knows.
MODELS = ("panel", "thin-ship")
#: The default model (see the module docstring: it resolves the twin's near field).
DEFAULT_MODEL = "panel"
#: Smallest axial speed u/U accepted along a streamline.
MIN_AXIAL_SPEED = 0.2
#: Order of the thin-ship thickness expansion (:func:`thin_ship_model`).
THIN_SHIP_ORDER = 3
#: Default panel counts on the wetted surface (below the waterline), per model.
DEFAULT_PANELS = {"panel": 256, "thin-ship": 128}
#: Length of the dry-transom wake prism of the panel model, in wetted lengths (see :func:`panel_model`).
TRANSOM_WAKE = 2.0
#: Grid node spacing for the twin's field, as fractions of the gap S - B between the demihulls
#: (across the beam and in depth) and along the length.
GRID_GAP_FACTOR = 0.35
GRID_LENGTH_FACTOR = 0.7
#: ... and at most (length, beam, draft) / these.
GRID_MAX_DIVISIONS = (20.0, 4.0, 3.0)


@runtime_checkable
class SourceModel(Protocol):
    """A source representation of a hull in a uniform stream ``speed`` (m/s) along +x."""

    name: str
    speed: float

    def velocity(self, points: np.ndarray) -> np.ndarray:
        """Perturbation velocity (stream excluded) at points (m, 3) -> (m, 3), m/s."""
        ...


# ------------------------------------------------------------ source models
@dataclass(frozen=True, eq=False)
class ThinShipModel:
    """Thin-ship source sheet on the centreplane y = 0 (with its image above the waterline).

    Attributes
    ----------
    mesh : PanelMesh
        Rectangular cells of the sheet below the waterline (normals +y).
    sigma : ndarray, shape (n,)
        Outflow per unit area of each cell, m/s: 2 U d(eta)/dx to first order (Michell 1898;
        Tuck 1989 eq. 2), with the higher-order terms of :func:`thin_ship_model`.
    speed : float
        Uniform stream U, m/s.
    image_z : float
        Waterline height (the double body's symmetry plane), m.
    """

    mesh: PanelMesh
    sigma: np.ndarray
    speed: float
    image_z: float
    far_factor: float = FAR_FACTOR
    name: str = "thin-ship"

    def velocity(self, points: np.ndarray) -> np.ndarray:
        """Perturbation velocity (stream excluded) at points (m, 3) -> (m, 3), m/s."""
        mesh = self.mesh.concatenated(self.mesh.mirrored_z(self.image_z))
        return panel_velocity(points, mesh, np.concatenate([self.sigma, self.sigma]), self.far_factor)

    @property
    def net_outflow(self) -> float:
        """sum sigma A below the waterline, m^3/s (zero for a hull closed at both ends)."""
        return float(np.sum(self.sigma * self.mesh.areas))


def _breadth_table(hull: Hull, xs: np.ndarray, zs: np.ndarray) -> np.ndarray:
    """Half-breadth eta(x, z) = half the wetted breadth of the section at x at height z, m; shape (nx, nz)."""
    out = np.zeros((xs.size, zs.size))
    for k, sec in enumerate(cut_sections(hull, xs)):
        if sec.is_empty:
            continue
        y = np.append(sec.y, sec.y[0])
        z = np.append(sec.z, sec.z[0])
        za, zb = z[:-1, None], z[1:, None]
        cross = (za - zs[None, :]) * (zb - zs[None, :]) <= 0
        cross &= za != zb
        with np.errstate(divide="ignore", invalid="ignore"):
            f = (zs[None, :] - za) / (zb - za)
            yc = y[:-1, None] + f * (y[1:, None] - y[:-1, None])
        hi = np.where(cross, yc, -np.inf).max(axis=0)
        lo = np.where(cross, yc, np.inf).min(axis=0)
        out[k] = np.where(np.isfinite(hi) & np.isfinite(lo), 0.5 * (hi - lo), 0.0)
    return out


def _face_values(c: np.ndarray, axis: int, low: str, high: str) -> np.ndarray:
    """Cell-centred values (n_x, n_z) at the cell faces along ``axis`` (n + 1 along it).

    Interior faces take the mean of their two cells; an end face is extrapolated
    linearly (``"linear"``) or is zero (``"zero"``: the waterline, plane of symmetry of
    the double body).
    """
    c = np.moveaxis(c, axis, 0)
    f = np.empty((c.shape[0] + 1,) + c.shape[1:])
    f[1:-1] = 0.5 * (c[1:] + c[:-1])
    for end, rule, inner, nxt in ((0, low, 0, 1), (-1, high, -1, -2)):
        if rule == "zero":
            f[end] = 0.0
        else:
            f[end] = 1.5 * c[inner] - 0.5 * c[nxt]
    return np.moveaxis(f, 0, axis)


def thin_ship_model(
    hull: Hull, n_panels: int | None = None, speed: float = 1.0, order: int | None = None
) -> ThinShipModel:
    """Thin-ship source sheet of a hull on its centreplane (double body), to first, second or third order.

    The sheet covers the wetted length x_aft..x_fwd and the draft in cells of
    constant strength. First order (Michell 1898; Tuck 1989, J. Austral. Math.
    Soc. B 30, eq. 2): sigma_1 = 2 U d(eta)/dx, eta the half-breadth at the
    cell's mid-depth. Higher orders transfer the exact body condition
    (U + u) eta_x - v + w eta_z = 0 on y = eta(x, z) to the sheet by Taylor
    expansion in eta (Van Dyke 1975, *Perturbation methods in fluid mechanics*,
    sec. 3.3, the thin-airfoil expansion), with v(0+) = sigma / 2, continuity
    v_y = -(u_x + w_z) and irrotationality u_y = v_x, w_y = v_z; in conservative
    form, with div the divergence in the (x, z) plane of the sheet,

        sigma_2 / 2 = div[eta (U + u_1, w_1)]
        sigma_3 / 2 = div[eta (U + u_2, w_2)] + div(eta^2 grad sigma_1) / 4

    where (u_k, w_k) is the in-plane velocity the order-k sheet induces on
    itself (at the cell centres, image included). The expansion is in the
    thickness ratio: the third order brings the Wigley (B/L 0.14) at S/L 0.2 from
    19 % (first order) and 12 % (second) to 7-8 % of the maximum shift of the
    panel model (see the module docstring). A transom stern leaves a net outflow
    (the open wake of thin-ship theory).

    Parameters
    ----------
    hull : Hull
    n_panels : int, optional
        Number of sheet cells below the waterline (default 128: 26 x 5).
    speed : float
        Stream U, m/s.
    order : {1, 2, 3}, optional
        Order of the thickness expansion (default :data:`THIN_SHIP_ORDER`).
    """
    wl = hull.check_waterline()
    n = DEFAULT_PANELS["thin-ship"] if n_panels is None else int(n_panels)
    if n < 8:
        raise HullInputError(f"thin-ship model of '{hull.name}': need at least 8 sheet cells, got {n}")
    k_order = THIN_SHIP_ORDER if order is None else int(order)
    if k_order not in (1, 2, 3):
        raise HullInputError(f"thin-ship model of '{hull.name}': order must be 1, 2 or 3, got {order!r}")
    n_z = max(2, round(math.sqrt(n / 5.0)))
    n_x = max(4, round(n / n_z))
    x_lo, x_hi = _wetted_x_range(hull, wl)
    z_lo = hull.keel_z
    if not (x_hi > x_lo and wl > z_lo):
        raise HullInputError(f"hull '{hull.name}': no wetted surface below z = {wl:.4g} m")
    xe = np.linspace(x_lo, x_hi, n_x + 1)
    ze = np.linspace(z_lo, wl, n_z + 1)
    zm = 0.5 * (ze[:-1] + ze[1:])
    ah = analysis_hull(hull)
    eta = _breadth_table(ah, xe, zm)  # (n_x+1, n_z): on the x-faces of the cells
    dx = np.diff(xe)[:, None]
    dz = np.diff(ze)[None, :]
    sigma = 2.0 * speed * np.diff(eta, axis=0) / dx  # (n_x, n_z)
    X0, Z0 = np.meshgrid(xe[:-1], ze[:-1], indexing="ij")
    X1, Z1 = np.meshgrid(xe[1:], ze[1:], indexing="ij")
    zero = np.zeros_like(X0)
    quads = np.stack(
        [
            np.stack([X0, zero, Z0], -1),
            np.stack([X0, zero, Z1], -1),
            np.stack([X1, zero, Z1], -1),
            np.stack([X1, zero, Z0], -1),
        ],
        axis=-2,
    ).reshape(-1, 4, 3)
    mesh = panel_geometry(quads)

    def sheet(sig: np.ndarray) -> ThinShipModel:
        s = np.ascontiguousarray(sig.reshape(-1))
        s.setflags(write=False)
        return ThinShipModel(mesh, s, float(speed), wl)

    if k_order >= 2:
        eta_z = _breadth_table(ah, 0.5 * (xe[:-1] + xe[1:]), ze)  # (n_x, n_z+1): on the z-faces

        def transferred(sig: np.ndarray) -> np.ndarray:
            """2 div[eta (U + u, w)] with (u, w) the sheet's own in-plane velocity."""
            vel = sheet(sig).velocity(mesh.centroids).reshape(n_x, n_z, 3)
            u_f = _face_values(vel[..., 0], 0, "linear", "linear")
            w_f = _face_values(vel[..., 2], 1, "linear", "zero")
            return 2.0 * (np.diff(eta * (speed + u_f), axis=0) / dx + np.diff(eta_z * w_f, axis=1) / dz)

        first = sigma
        sigma = transferred(first)
        if k_order == 3:
            gx = np.zeros((n_x + 1, n_z))
            gx[1:-1] = np.diff(first, axis=0) / (0.5 * (dx[1:] + dx[:-1]))
            gx[0], gx[-1] = gx[1], gx[-2]
            gz = np.zeros((n_x, n_z + 1))
            gz[:, 1:-1] = np.diff(first, axis=1) / (0.5 * (dz[:, 1:] + dz[:, :-1]))
            gz[:, 0] = gz[:, 1]  # gz[:, -1] = 0: the waterline is a plane of symmetry
            diffusion = 0.5 * (np.diff(eta**2 * gx, axis=0) / dx + np.diff(eta_z**2 * gz, axis=1) / dz)
            sigma = transferred(sigma) + diffusion
    return sheet(sigma)


def panel_model(hull: Hull, n_panels: int | None = None, speed: float = 1.0, transom_wake: float | None = None) -> PanelModel:
    """Hess-Smith source-panel model of the hull's wetted surface as a double body.

    Parameters
    ----------
    hull : Hull
        Meshed through :func:`hullblend.geometry.analysis_hull` (the spline-refined surface).
    n_panels : int, optional
        Panels on the hull (default 256), split into ~ n_panels / n_girth sections
        of n_girth panels around the girth (n_girth = sqrt(n_panels / 1.5), even).
    speed : float
        Stream U, m/s.
    transom_wake : float, optional
        Length (in wetted lengths) of the prism continuing an immersed transom aft
        (default :data:`TRANSOM_WAKE`): the dry-transom wake of a fast hull, the
        counterpart of the thin-ship sheet's open stern. 0 closes the transom flat.
    """
    n = DEFAULT_PANELS["panel"] if n_panels is None else int(n_panels)
    if n < 32:
        raise HullInputError(f"panel model of '{hull.name}': need at least 32 panels, got {n}")
    n_girth = max(8, 2 * round(math.sqrt(n / 1.5) / 2))
    n_sections = max(4, round(n / n_girth) + 1)
    tw = TRANSOM_WAKE if transom_wake is None else float(transom_wake)
    mesh = hull_panels(analysis_hull(hull), n_sections=n_sections, n_girth=n_girth, transom_wake=tw)
    model = PanelModel.solve(mesh, image_z=hull.waterline_z, speed=speed)
    log.debug("panel model of %s: %d panels, net outflow %.3g m^3/s", hull.name, mesh.n_panels, model.net_outflow)
    return model


def source_model(hull: Hull, model: str = DEFAULT_MODEL, n_panels: int | None = None, speed: float = 1.0):
    """The source model ``model`` ('panel' or 'thin-ship') of ``hull`` in a stream ``speed`` (m/s)."""
    if model == "panel":
        return panel_model(hull, n_panels, speed)
    if model == "thin-ship":
        return thin_ship_model(hull, n_panels, speed)
    raise HullInputError(f"--model '{model}': expected one of {', '.join(MODELS)}")


# ------------------------------------------------------------ catamaran field
_MIRROR_Y = np.array([1.0, -1.0, 1.0])


def twin_velocity(model: SourceModel, points: np.ndarray, separation: float, side: str = "port") -> np.ndarray:
    """Velocity induced near the first demihull by its twin (the mirror image at centre spacing S).

    For the port demihull (``side='port'``) the twin's centre is at y = -S in the
    demihull's own frame: the twin's flow is the mirror image, in the plane
    y = -S/2, of the model's flow, so v_twin(x, y, z) = M v(x, -S - y, z), M = diag(1, -1, 1).
    For ``side='starboard'`` the twin is at y = +S.

    Parameters
    ----------
    model : SourceModel
        The effective hull's source model (each demihull carries it).
    points : array_like, shape (m, 3)
        Field points in the first demihull's frame, m.
    separation : float
        Centre spacing S, m.
    side : {'port', 'starboard'}
        Which demihull the points belong to.

    Returns
    -------
    ndarray, shape (m, 3)
        Perturbation velocity due to the twin, m/s.
    """
    p = np.array(points, dtype=float, ndmin=2)
    sign = -1.0 if side == "port" else 1.0
    q = p.copy()
    q[:, 1] = sign * separation - p[:, 1]
    return model.velocity(q) * _MIRROR_Y


def catamaran_velocity(model: SourceModel, points: np.ndarray, separation: float, side: str = "port") -> np.ndarray:
    """Total velocity (stream + own hull + twin) near the first demihull, (m, 3) -> (m, 3), m/s."""
    p = np.array(points, dtype=float, ndmin=2)
    v = model.velocity(p) + twin_velocity(model, p, separation, side)
    v[:, 0] += model.speed
    return v


@dataclass(frozen=True, eq=False)
class GriddedField:
    """A velocity field sampled on a box grid and interpolated with cubic B-splines.

    Made for the twin's field over the first hull: harmonic and smooth there.
    Points above the symmetry plane z = ``fold_z`` of a double body are folded
    below it (u, v even, w odd in z - fold_z).
    """

    origin: np.ndarray
    spacing: np.ndarray
    coefficients: tuple[np.ndarray, np.ndarray, np.ndarray]
    shape: tuple[int, int, int]
    fold_z: float | None

    @classmethod
    def sample(
        cls,
        field,
        lower: np.ndarray,
        upper: np.ndarray,
        spacing: np.ndarray | float,
        fold_z: float | None,
        max_nodes: int = 60000,
    ) -> GriddedField:
        """Sample ``field(points (m, 3)) -> (m, 3)`` on a box grid.

        Parameters
        ----------
        field : callable
        lower, upper : array_like, shape (3,)
            Corners of the box, m.
        spacing : float or array_like, shape (3,)
            Largest node spacing along x, y, z, m.
        fold_z : float or None
            Symmetry plane of a double body (points above are folded below).
        max_nodes : int
            Cap on the node count (the spacing grows to meet it).
        """
        lower = np.asarray(lower, float)
        upper = np.asarray(upper, float)
        n = np.maximum(np.ceil((upper - lower) / spacing).astype(int) + 1, 4)
        while np.prod(n) > max_nodes:
            n = np.maximum((n * 0.9).astype(int), 4)
        h = (upper - lower) / (n - 1)
        axes = [lower[k] + h[k] * np.arange(n[k]) for k in range(3)]
        pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
        vals = np.asarray(field(pts)).reshape(*n, 3)
        coef = tuple(ndimage.spline_filter(vals[..., k], order=3, mode="nearest") for k in range(3))
        for c in coef:
            c.setflags(write=False)
        org = lower.copy()
        org.setflags(write=False)
        h.setflags(write=False)
        return cls(org, h, coef, tuple(int(v) for v in n), fold_z)

    def __call__(self, points: np.ndarray) -> np.ndarray:
        """Interpolated velocity at points (m, 3) -> (m, 3)."""
        p = np.array(points, dtype=float, ndmin=2)
        flip = np.zeros(p.shape[0], bool)
        if self.fold_z is not None:
            flip = p[:, 2] > self.fold_z
            p[flip, 2] = 2.0 * self.fold_z - p[flip, 2]
        idx = ((p - self.origin) / self.spacing).T
        out = np.stack([ndimage.map_coordinates(c, idx, order=3, mode="nearest", prefilter=False) for c in self.coefficients], -1)
        out[flip, 2] *= -1.0
        return out

    def contains(self, points: np.ndarray) -> np.ndarray:
        """True for points inside the sampled box (after folding)."""
        p = np.array(points, dtype=float, ndmin=2)
        if self.fold_z is not None:
            p[:, 2] = np.where(p[:, 2] > self.fold_z, 2.0 * self.fold_z - p[:, 2], p[:, 2])
        t = (p - self.origin) / self.spacing
        return np.all((t >= -1e-9) & (t <= np.array(self.shape) - 1 + 1e-9), axis=1)


# ------------------------------------------------------------ streamlines
def _rk4(field, speed: float, x0: float, yz0: np.ndarray, x_end: np.ndarray, n_steps: int):
    """RK4 in x for dy/dx = v/u, dz/dx = w/u on all streamlines at once; returns (yz, min u/U)."""
    dx = (x_end - x0) / n_steps
    yz = yz0.copy()
    umin = np.full(yz.shape[0], np.inf)

    def rhs(x: np.ndarray, yz_: np.ndarray) -> np.ndarray:
        v = field(np.column_stack([x, yz_]))
        u = speed + v[:, 0]
        np.minimum(umin, u / speed, out=umin)
        u_safe = np.where(np.abs(u) > 1e-12 * speed, u, 1e-12 * speed)
        return v[:, 1:] / u_safe[:, None]

    x = np.full(yz.shape[0], float(x0))
    for _ in range(n_steps):
        k1 = rhs(x, yz)
        k2 = rhs(x + 0.5 * dx, yz + 0.5 * dx[:, None] * k1)
        k3 = rhs(x + 0.5 * dx, yz + 0.5 * dx[:, None] * k2)
        k4 = rhs(x + dx, yz + dx[:, None] * k3)
        yz = yz + dx[:, None] / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        x = x + dx
    return yz, umin


def trace_streamlines(
    field,
    speed: float,
    x_start: float,
    starts: np.ndarray,
    x_end: np.ndarray,
    tolerance: float,
    n_steps: int = 4,
    max_steps: int = 1024,
) -> tuple[np.ndarray, float, float, np.ndarray]:
    """Trace many streamlines at once with x as the independent variable (classical RK4).

    Each streamline starts at (x_start, y0, z0) and is integrated to its own end
    x (forward or backward in x): dy/dx = v/u, dz/dx = w/u with (u, v, w) =
    (speed, 0, 0) + ``field``. The step count doubles until the Richardson error
    estimate |yz_n - yz_n/2| / 15 is below ``tolerance`` everywhere.

    Parameters
    ----------
    field : callable
        Perturbation velocity, points (m, 3) -> (m, 3), m/s.
    speed : float
        Stream U along +x, m/s.
    x_start : float
        Start plane, m.
    starts : ndarray, shape (m, 2)
        Start (y, z), m.
    x_end : ndarray, shape (m,)
        End x of each streamline, m.
    tolerance : float
        Absolute tolerance on y and z, m.
    n_steps, max_steps : int
        First and largest number of RK4 steps per streamline.

    Returns
    -------
    yz : ndarray, shape (m, 2)
        (y, z) where each streamline crosses its end plane, m.
    error : float
        Estimated largest integration error, m.
    min_axial_speed : float
        Smallest u/U met on any streamline.
    per_point_error : ndarray, shape (m,)
        Error estimate of each streamline, m (inf where the tolerance was not met).
    """
    starts = np.asarray(starts, float)
    x_end = np.asarray(x_end, float)
    n = max(2, int(n_steps))
    prev, _ = _rk4(field, speed, x_start, starts, x_end, n // 2)
    while True:
        yz, umin = _rk4(field, speed, x_start, starts, x_end, n)
        err = np.max(np.abs(yz - prev), axis=1) / 15.0
        if np.all(err <= tolerance) or 2 * n > max_steps:
            return yz, float(err.max(initial=0.0)), float(umin.min(initial=np.inf)), err
        prev = yz
        n *= 2


# ------------------------------------------------------------ the distortion
@dataclass(frozen=True, eq=False)
class Distortion:
    """Result of :func:`distort`: the demihull and how it differs from its effective hull.

    Attributes
    ----------
    hull : Hull
        The distorted demihull (PORT demihull in its own frame, inner side = starboard, y < 0).
    effective_hull : Hull
        The input monohull.
    s_over_l, separation : float
        Centre spacing over waterline length, and the spacing S, m.
    model : str
        Source model used ('panel' or 'thin-ship').
    x_stations : ndarray, shape (n,)
        Stations along the waterline length, m.
    inner_shift, outer_shift : ndarray, shape (n,)
        Lateral (y) shift of the waterline's inner (starboard) and outer (port)
        points at each station, m; positive to port, i.e. away from the twin.
    max_lateral_shift : float
        Largest |y shift| of any wetted grid point or waterline point, m.
    volume_change : float
        Displaced volume of the demihull over that of the effective hull, minus 1.
    lcb_change : float
        LCB of the demihull minus that of the effective hull, m.
    x_midship : float
        The undistorted midship section, m.
    trace_error : float
        Estimated largest streamline integration error, m.
    min_axial_speed : float
        Smallest u/U met along the streamlines.
    n_sources : int
        Source panels (or sheet cells) of the model, below the waterline.
    """

    hull: Hull
    effective_hull: Hull
    s_over_l: float
    separation: float
    model: str
    x_stations: np.ndarray
    inner_shift: np.ndarray
    outer_shift: np.ndarray
    max_lateral_shift: float
    volume_change: float
    lcb_change: float
    x_midship: float = float("nan")
    trace_error: float = 0.0
    min_axial_speed: float = 1.0
    n_sources: int = 0
    effective_volume: float = float("nan")
    volume: float = float("nan")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary: the contract keys ``max_lateral_shift`` (m), ``volume_change`` (fraction) and extras."""
        return {
            "max_lateral_shift": self.max_lateral_shift,
            "volume_change": self.volume_change,
            "lcb_change": self.lcb_change,
            "s_over_l": self.s_over_l,
            "separation": self.separation,
            "model": self.model,
            "effective_volume": self.effective_volume,
            "volume": self.volume,
            "x_midship": self.x_midship,
            "x_stations": self.x_stations.tolist(),
            "inner_shift": self.inner_shift.tolist(),
            "outer_shift": self.outer_shift.tolist(),
            "max_inner_shift": float(np.max(np.abs(self.inner_shift), initial=0.0)),
            "max_outer_shift": float(np.max(np.abs(self.outer_shift), initial=0.0)),
            "trace_error": self.trace_error,
            "min_axial_speed": self.min_axial_speed,
            "n_sources": self.n_sources,
            "name": self.hull.name,
        }


_ro = functools.partial(read_only, dtype=float)


def distort(
    hull: Hull,
    s_over_l: float,
    *,
    model: str = DEFAULT_MODEL,
    n_panels: int | None = None,
    n_stations: int = 21,
    field: str = "grid",
    side: str = "port",
    tolerance: float | None = None,
    max_steps: int = 256,
    source: SourceModel | None = None,
) -> Distortion:
    """Distort an effective hull (a monohull) into the demihull that keeps its flow beside its twin.

    Pien & Lee (1972), seed 000 part 2; see the module docstring for the
    reading of the procedure (stream + twin's field traced from the midship
    section, x as the independent variable).

    Parameters
    ----------
    hull : Hull
        The effective hull (its own frame; usually symmetric).
    s_over_l : float
        Centre spacing over waterline length, S / L_WL (> beam / L).
    model : {'panel', 'thin-ship'}
        Source model of each demihull (default 'panel').
    n_panels : int, optional
        Source panels (sheet cells) below the waterline (defaults in :data:`DEFAULT_PANELS`).
    n_stations : int
        Stations (over the waterline length, ends included) at which the
        waterline shifts are reported.
    field : {'grid', 'direct'}
        Twin velocity interpolated from a grid (fast) or evaluated exactly at every RK4 stage.
    side : {'port', 'starboard'}
        Which demihull to produce (the result's frame: twin at y = -S for port, +S for starboard).
    tolerance : float, optional
        Streamline integration tolerance, m (default 1e-6 L_WL).
    max_steps : int
        Largest number of RK4 steps per streamline before the trace is declared non-convergent.
    source : SourceModel, optional
        A ready source model of ``hull`` (skips building one; ``model`` then only labels the result).

    Returns
    -------
    Distortion

    Raises
    ------
    HullInputError
        Overlapping demihulls (S too small), no wetted surface, a trace that
        does not converge or meets reversed flow (the station is named).
    """
    if model not in MODELS:
        raise HullInputError(f"--model '{model}': expected one of {', '.join(MODELS)}")
    if field not in ("grid", "direct"):
        raise HullInputError(f"field '{field}': expected 'grid' or 'direct'")
    if side not in ("port", "starboard"):
        raise HullInputError(f"side '{side}': expected 'port' or 'starboard'")
    try:
        s_over_l = float(s_over_l)
    except (TypeError, ValueError):
        raise HullInputError(f"--s-over-l '{s_over_l}': not a number") from None
    if not (math.isfinite(s_over_l) and s_over_l > 0):
        raise HullInputError(f"--s-over-l {s_over_l}: must be a finite number > 0")
    wl = hull.check_waterline()
    hs0 = hydrostatics(hull, n_sections=0)
    vol0, lcb0 = hs0.volume, hs0.lcb
    x_aft, x_fwd, L = hs0.x_aft, hs0.x_fwd, hs0.length_wl
    S = s_over_l * L
    pts = np.asarray(hull.points)
    wet = pts[..., 2] <= wl + 1e-12
    # inner (toward the twin) and outer extremes of the wetted hull
    sgn = -1.0 if side == "port" else 1.0
    y_wet = pts[..., 1][wet]
    inner = float(np.max(sgn * y_wet))  # distance of the innermost wetted point from the centre plane
    outer_mirror = inner  # the twin's innermost point is the mirror image
    gap = S - inner - outer_mirror
    if gap <= 0:
        raise HullInputError(
            f"--s-over-l {s_over_l:g}: the demihulls overlap (centre spacing {S:.4g} m, "
            f"but each reaches {inner:.4g} m toward the other; need S/L > {2 * inner / L:.4g})"
        )
    tol = 1e-6 * L if tolerance is None else float(tolerance)
    src = source if source is not None else source_model(hull, model, n_panels)
    U = src.speed
    x_mid = 0.5 * (x_aft + x_fwd)

    def twin(p: np.ndarray) -> np.ndarray:
        return twin_velocity(src, p, S, side)

    # starting points: every grid point (its own x) and the waterline inner/outer points at the stations
    x_st = np.linspace(x_aft, x_fwd, int(n_stations))
    secs = cut_sections(hull, x_st, wl)
    wl_in = np.array([(s.y[0] if sgn < 0 else s.y[-1]) if not s.is_empty else 0.0 for s in secs])
    wl_out = np.array([(s.y[-1] if sgn < 0 else s.y[0]) if not s.is_empty else 0.0 for s in secs])
    flat = pts.reshape(-1, 3)
    # points above the waterline (topsides) are traced from their own y on the waterline: a
    # streamline there stays on it (w = 0 on the double body's plane of symmetry), and the
    # topsides are carried sideways with the waterline beneath them, their shape unchanged
    start_z = np.minimum(flat[:, 2], wl)
    starts = np.concatenate(
        [
            np.column_stack([flat[:, 1], start_z]),
            np.column_stack([wl_in, np.full_like(wl_in, wl)]),
            np.column_stack([wl_out, np.full_like(wl_out, wl)]),
        ]
    )
    x_end = np.concatenate([flat[:, 0], x_st, x_st])

    if field == "grid":
        span = pts.reshape(-1, 3)
        zz = np.minimum(span[:, 2], wl)
        # node spacing: a fraction of the gap across (the twin's sources are at least the gap away),
        # coarser along the length; the box has a margin of two nodes and reaches 3 nodes above the
        # waterline so that the fold there sits inside the spline
        beam = float(np.ptp(span[:, 1]))
        cap = np.array([L, beam, wl - hull.keel_z]) / np.array(GRID_MAX_DIVISIONS)
        h = np.minimum(np.array([GRID_LENGTH_FACTOR, GRID_GAP_FACTOR, GRID_GAP_FACTOR]) * gap, cap)
        # extra room across for the lateral shifts themselves (a fraction of the smaller of gap and beam)
        room = np.array([0.0, 0.05 * min(gap, beam), 0.0])
        lower = np.array([span[:, 0].min(), span[:, 1].min(), zz.min()]) - 2 * h - room
        upper = np.array([span[:, 0].max(), span[:, 1].max(), wl]) + 2 * h + room
        upper[2] = wl + 3 * h[2]
        velocity = GriddedField.sample(twin, lower, upper, h, fold_z=wl)
    else:
        velocity = twin

    yz, err, umin, perr = trace_streamlines(velocity, U, x_mid, starts, x_end, tol, max_steps=max_steps)
    n_grid = flat.shape[0]
    if umin < MIN_AXIAL_SPEED or not np.all(np.isfinite(yz)) or err > tol:
        bad = int(np.argmax(np.where(np.isfinite(perr), perr, np.inf)))
        where = (
            f"station {bad // hull.n_girth} (girth point {bad % hull.n_girth}, x = {x_end[bad]:.4g} m)"
            if bad < n_grid
            else f"x = {x_end[bad]:.4g} m"
        )
        reason = (
            f"the axial flow falls to u/U = {umin:.3g}"
            if umin < MIN_AXIAL_SPEED
            else f"the streamline trace did not converge (error {err:.3g} m > {tol:.3g} m)"
        )
        raise HullInputError(f"distort '{hull.name}' at S/L {s_over_l:g}: {reason} at {where}")
    if field == "grid" and not np.all(velocity.contains(np.column_stack([x_end, yz]))):
        raise HullInputError(f"distort '{hull.name}' at S/L {s_over_l:g}: a streamline left the sampled field")

    new = flat.copy()
    new[:, 1] = yz[:n_grid, 0]
    new[:, 2] = np.where(flat[:, 2] > wl, flat[:, 2], yz[:n_grid, 1])
    new_pts = new.reshape(pts.shape)
    # the midship section and anything at x_mid stays put exactly (it is the trace's start)
    meta = dict(hull.metadata)
    meta.update(
        {
            "effective_hull": hull.name,
            "distortion": {
                "method": "Pien & Lee (1972) streamline tracing",
                "model": model if source is None else getattr(src, "name", model),
                "s_over_l": s_over_l,
                "separation": S,
                "side": side,
            },
        }
    )
    demi = hull.with_points(
        new_pts,
        name=f"{hull.name}-demihull",
        description=f"{side} demihull of {hull.name} at S/L {s_over_l:g} (Pien & Lee effective-hull distortion)",
        metadata=meta,
    )
    inner_shift = yz[n_grid : n_grid + x_st.size, 0] - wl_in
    outer_shift = yz[n_grid + x_st.size :, 0] - wl_out
    if side == "starboard":  # positive = away from the twin
        inner_shift, outer_shift = -inner_shift, -outer_shift
    dy = np.abs(new_pts[..., 1] - pts[..., 1])[wet]
    max_shift = float(max(dy.max(initial=0.0), np.abs(inner_shift).max(), np.abs(outer_shift).max()))
    hs1 = hydrostatics(demi, n_sections=0)
    vol1, lcb1 = hs1.volume, hs1.lcb
    log.info(
        "distort %s S/L %.3g (%s): max lateral shift %.3g m, volume change %.3g %%",
        hull.name,
        s_over_l,
        model,
        max_shift,
        100 * (vol1 / vol0 - 1),
    )
    return Distortion(
        hull=demi,
        effective_hull=hull,
        s_over_l=s_over_l,
        separation=S,
        model=model if source is None else getattr(src, "name", model),
        x_stations=_ro(x_st),
        inner_shift=_ro(inner_shift),
        outer_shift=_ro(outer_shift),
        max_lateral_shift=max_shift,
        volume_change=float(vol1 / vol0 - 1.0),
        lcb_change=float(lcb1 - lcb0),
        x_midship=float(x_mid),
        trace_error=err,
        min_axial_speed=umin,
        n_sources=int(src.mesh.n_panels),
        effective_volume=vol0,
        volume=vol1,
    )
