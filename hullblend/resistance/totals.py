"""Calm-water resistance of the whole vessel: ITTC-57 friction, Michell wave resistance, dry-transom drag.

C_F = 0.075 / (log10 Re - 2)^2, Re = U L_WL / nu (ITTC 1957). With a form factor k and a
correlation allowance C_A,

    C_T = (1 + k) C_F + C_W + C_A,        R_T = 0.5 rho U^2 S_wet C_T           (ITTC 1978 procedure 7.5-02-03-01.4)

on the whole vessel's static wetted surface S_wet (both demihulls). For a catamaran ``form_factor``
is the (1 + beta k) - 1 of Insel & Molland (1992) (see ``southampton_catamaran_form_factors.csv``).
C_W is Michell's (:mod:`hullblend.resistance.michell`) on the centreplane offsets
(:mod:`hullblend.resistance.offsets`). The optional transom drag of a dry transom is the
hydrostatic pressure force missing on it, R_tr = rho g A_T z_c (z_c the depth of the transom
area's centroid below the waterline; rho g B T_T^2 / 2 = rho g A_T T_T / 2 for a rectangle), as in
Doctors & Day (1997, "Resistance prediction for transom-stern vessels", FAST'97) and Molland,
Turnock & Hudson (2011, "Ship Resistance and Propulsion"); it is added to R_T and reported as C_TR
on the wetted surface. It assumes the transom runs dry, which holds above a transom Froude number
U / sqrt(g T_T) of about 3-5 (Doctors): below it the option overestimates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..conventions import GRAVITY, NU_SEA_WATER, RHO_SEA_WATER, TOL
from ..errors import HullInputError, check_number
from ..geometry import Hull, analysis_hull, check_separation, cut_sections, read_only
from ..hydrostatics import hydrostatics
from .michell import MAX_NODES_PER_SPEED, michell_wave_resistance, wave_angle_nodes
from .offsets import DEFAULT_N_X, DEFAULT_N_Z, CentreplaneOffsets, centreplane_offsets

__all__ = ["ResistanceResult", "ittc57_friction", "resistance", "catamaran_separation", "froude_numbers"]


# ----------------------------------------------------------------- friction
def ittc57_friction(reynolds: np.ndarray) -> np.ndarray:
    """ITTC-1957 model-ship correlation line C_F = 0.075 / (log10 Re - 2)^2.

    Parameters
    ----------
    reynolds : array_like
        Reynolds number U L / nu (> 100).

    Returns
    -------
    ndarray
        C_F, same shape.
    """
    re = np.asarray(reynolds, float)
    if np.any(~(re > 100.0)):
        raise HullInputError("reynolds: every Reynolds number must be > 100 (ITTC-57)", parameter="reynolds")
    return 0.075 / (np.log10(re) - 2.0) ** 2


# ------------------------------------------------------------------- result
@dataclass(frozen=True, eq=False)
class ResistanceResult:
    """Calm-water resistance of the whole vessel over Froude numbers (arrays read-only, shape (n_fn,)).

    Coefficients are on the whole vessel's static wetted surface ``wetted_surface`` (both
    demihulls of a catamaran, transom excluded), forces in N, speeds in m/s.

    Attributes
    ----------
    fn, speed, reynolds : Froude number U / sqrt(g L_WL), speed, Reynolds number U L_WL / nu.
    cw, cf, ct : wave-making (Michell), frictional (ITTC-57) and total coefficients;
        ct = (1 + form_factor) cf + cw + correlation_allowance + c_transom.
    c_transom : the dry-transom hydrostatic drag on the wetted surface (0 unless asked).
    rw, rf, r_transom, rt : wave, frictional ((1 + k) C_F q S), transom and total resistance, N.
    rw_isolated : wave resistance of the same number of hulls far apart (2 R_w of one
        demihull alone for a catamaran; = rw for a monohull), N.
    interference : rw / rw_isolated (the catamaran interference factor; 1 for a monohull).
    form_factor, correlation_allowance : k in (1 + k) and C_A used.
    wetted_surface, length : whole-vessel wetted surface (m^2) and waterline length (m).
    s_over_l, separation, stagger : catamaran spacing S/L, S (m) and stagger (m); None/0 for a monohull.
    n_hulls : 1 or 2.
    rho, nu, g : water density, kinematic viscosity and gravity used.
    """

    fn: np.ndarray
    speed: np.ndarray
    reynolds: np.ndarray
    cw: np.ndarray
    cf: np.ndarray
    ct: np.ndarray
    c_transom: np.ndarray
    rw: np.ndarray
    rf: np.ndarray
    r_transom: np.ndarray
    rt: np.ndarray
    rw_isolated: np.ndarray
    interference: np.ndarray
    form_factor: float
    correlation_allowance: float
    wetted_surface: float
    length: float
    s_over_l: float | None
    separation: float | None
    stagger: float
    n_hulls: int
    rho: float
    nu: float
    g: float
    transom_drag: bool = False
    transom_area: float = 0.0
    notes: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        for name in (
            "fn", "speed", "reynolds", "cw", "cf", "ct", "c_transom", "rw", "rf", "r_transom", "rt",
            "rw_isolated", "interference",
        ):
            object.__setattr__(self, name, read_only(getattr(self, name), float))
        object.__setattr__(self, "notes", tuple(self.notes))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary: the contract keys ``fn``, ``cw``, ``cf``, ``ct``, ``rt`` and extras."""
        arrays = {
            k: getattr(self, k).tolist()
            for k in (
                "fn", "cw", "cf", "ct", "rt", "speed", "reynolds", "rw", "rf", "r_transom", "c_transom",
                "rw_isolated", "interference",
            )
        }
        scalars = {
            "form_factor": self.form_factor,
            "correlation_allowance": self.correlation_allowance,
            "wetted_surface": self.wetted_surface,
            "length": self.length,
            "s_over_l": self.s_over_l,
            "separation": self.separation,
            "stagger": self.stagger,
            "n_hulls": self.n_hulls,
            "transom_drag": self.transom_drag,
            "transom_area": self.transom_area,
            "rho": self.rho,
            "nu": self.nu,
            "g": self.g,
        }
        return {**arrays, **scalars}



def froude_numbers(fn: Any) -> np.ndarray:
    """``fn`` as a 1-D array of Froude numbers, each finite and > 0, else a :class:`HullInputError` naming ``fn``."""
    fn_arr = np.atleast_1d(np.asarray(fn, dtype=float))
    if fn_arr.ndim != 1 or fn_arr.size == 0:
        raise HullInputError("fn: give at least one Froude number", parameter="fn")
    for value in fn_arr:
        check_number(float(value), "fn", minimum=0.0, strict=True)
    return fn_arr


def catamaran_separation(hull: Hull, s_over_l: float | None, length: float) -> float | None:
    """The demihull centre spacing S = s_over_l L (m), checked; None for a monohull (``s_over_l`` None).

    Raises
    ------
    HullInputError
        Naming ``s_over_l``: not finite, not > 0, or the demihulls overlap
        (:func:`hullblend.geometry.check_separation`).
    """
    if s_over_l is None:
        return None
    s_over_l = check_number(s_over_l, "s_over_l", minimum=0.0, strict=True)
    try:
        return check_separation(s_over_l * length, -float(hull.y.min()))
    except HullInputError as exc:  # name the parameter the caller gave: S/L, not S
        raise HullInputError(f"s_over_l {s_over_l:g}: {exc}", parameter="s_over_l") from None


def _check_froude(fn: np.ndarray, nodes: np.ndarray) -> None:
    """Refuse a Froude number whose Michell integral takes more than MAX_NODES_PER_SPEED wave-angle nodes.

    Michell's integrand oscillates with the phase k0 L lambda (k0 L = 1 / Fn^2), 8 nodes per 4 pi of it,
    so the count is about 2.55 / Fn^2 (monohull, :func:`~hullblend.resistance.michell.wave_angle_nodes`)
    and the limit is reached near Fn = 0.0036 (:data:`~hullblend.resistance.michell.MIN_FROUDE`); the
    lowest Fn of this hull is estimated from that scaling.
    """
    i = int(np.argmax(nodes))
    if nodes[i] <= MAX_NODES_PER_SPEED:
        return
    fn_min = float(fn[i]) * math.sqrt(nodes[i] / MAX_NODES_PER_SPEED)
    raise HullInputError(
        f"fn {fn[i]:g}: below the lowest Froude number at which Michell's integral is computed on this hull, about "
        f"{fn_min:.2g}: its integrand oscillates as k0 L lambda (k0 L = 1 / Fn^2) and would take {nodes[i]} "
        f"wave-angle nodes, more than the limit {MAX_NODES_PER_SPEED} (about 2.55 / Fn^2 nodes; memory and time "
        "per node); the wave resistance there is below 1e-7 of the friction on every library parent", parameter="fn")


def _transom(ah: Hull, x_aft: float, wl: float, length: float) -> tuple[float, float]:
    """(area, centroid depth) of the wetted transom: the section at the aft end of the wetted length."""
    sec = cut_sections(ah, np.array([x_aft]), wl)[0]
    if sec.is_empty:
        return 0.0, 0.0
    area = sec.area
    if area <= TOL.resistance.transom_area * length * length:
        return 0.0, 0.0
    return area, wl - sec.centroid[1]


def _transom_drag(
    hull: Hull, off: CentreplaneOffsets, length: float, n_hulls: int, rho: float, g: float, n_fn: int
) -> tuple[np.ndarray, float]:
    """The dry-transom drag n_hulls rho g A_T z_c at every speed (N, shape (n_fn,)) and one transom's area A_T."""
    area_t, depth_t = _transom(analysis_hull(hull), float(off.x[0]), off.waterline_z, length)
    return np.full(n_fn, n_hulls * rho * g * area_t * depth_t), area_t


def resistance(
    hull: Hull,
    fn: np.ndarray,
    *,
    s_over_l: float | None = None,
    stagger: float = 0.0,
    form_factor: float = 0.0,
    correlation_allowance: float = 0.0,
    transom_drag: bool = False,
    rho: float = RHO_SEA_WATER,
    nu: float = NU_SEA_WATER,
    g: float = GRAVITY,
    n_theta: int | None = None,
    n_x: int = DEFAULT_N_X,
    n_z: int = DEFAULT_N_Z,
) -> ResistanceResult:
    """Calm-water resistance of a monohull, or of a catamaran of two mirror-image demihulls.

    Parameters
    ----------
    hull : Hull
        A monohull, or the port demihull (own frame) of a catamaran.
    fn : array_like, shape (n_fn,)
        Froude numbers U / sqrt(g L_WL) (> 0).
    s_over_l : float, optional
        Demihull centre spacing over the waterline length; None for a monohull.
    stagger : float
        Longitudinal offset of the port demihull ahead of the starboard one, m (catamaran only).
    form_factor : float
        k in (1 + k) C_F (for a catamaran the (1 + beta k) - 1 of Insel & Molland 1992), > -1.
    correlation_allowance : float
        C_A added to C_T (default 0).
    transom_drag : bool
        Add the hydrostatic drag rho g A_T z_c of a dry transom (Doctors & Day 1997).
    rho, nu, g : float
        Density (kg/m^3), kinematic viscosity (m^2/s), gravity (m/s^2).
    n_theta : int, optional
        Wave-angle nodes per Froude number (default adaptive).
    n_x, n_z : int
        Odd sizes of the offsets table (stations, waterlines).

    Returns
    -------
    ResistanceResult

    Raises
    ------
    HullInputError
        Naming the parameter: Fn <= 0, a spacing that makes the demihulls overlap, a bad option;
        or naming the hull: a zero-length waterline.
    """
    # over 80 lines only by its numpydoc docstring; the code is under 60 lines of named steps
    fn_arr = froude_numbers(fn)
    rho = check_number(rho, "rho", minimum=0.0, strict=True)
    nu = check_number(nu, "nu", minimum=0.0, strict=True)
    g = check_number(g, "g", minimum=0.0, strict=True)
    k = check_number(form_factor, "form_factor", minimum=-1.0, strict=True)
    ca = check_number(correlation_allowance, "correlation_allowance")
    stagger = check_number(stagger, "stagger")
    hs = hydrostatics(hull)
    length = hs.length_wl
    if not length > 0:
        raise HullInputError(f"hull '{hull.name}': zero-length waterline")
    if s_over_l is None and stagger != 0.0:
        raise HullInputError(f"stagger {stagger!r}: needs s_over_l (a catamaran)", parameter="stagger")
    separation = catamaran_separation(hull, s_over_l, length)
    s_over_l = None if s_over_l is None else float(s_over_l)
    n_hulls = 1 if separation is None else 2
    # wave resistance (Michell) of the configuration and of its hulls far apart
    off = centreplane_offsets(hull, n_x, n_z)
    speed = fn_arr * math.sqrt(g * length)
    if n_theta is None:
        _check_froude(fn_arr, wave_angle_nodes(off.x, off.z, speed, separation=separation, stagger=stagger, g=g))
    rw, rw_iso = michell_wave_resistance(off.x, off.z, off.half_thickness, speed, separation=separation,
                                         stagger=stagger, rho=rho, g=g, n_theta=n_theta, isolated=True)
    # coefficients on the whole vessel's wetted surface (ITTC 1978)
    wetted = n_hulls * hs.wetted_surface
    q = 0.5 * rho * speed * speed
    reynolds = speed * length / nu
    cf = ittc57_friction(reynolds)
    cw = rw / (q * wetted)
    r_tr, area_t = (_transom_drag(hull, off, length, n_hulls, rho, g, fn_arr.size) if transom_drag
                    else (np.full(fn_arr.shape, 0.0), 0.0))
    c_tr = r_tr / (q * wetted)
    ct = (1.0 + k) * cf + cw + ca + c_tr
    with np.errstate(divide="ignore", invalid="ignore"):
        inter = np.where(rw_iso > 0, rw / np.where(rw_iso > 0, rw_iso, 1.0), 1.0)
    notes = ("transom drag asked but the hull has no wetted transom",) if transom_drag and area_t == 0.0 else ()
    return ResistanceResult(
        fn=fn_arr, speed=speed, reynolds=reynolds, cw=cw, cf=cf, ct=ct, c_transom=c_tr, rw=rw,
        rf=q * wetted * (1.0 + k) * cf, r_transom=r_tr, rt=q * wetted * ct, rw_isolated=rw_iso, interference=inter,
        form_factor=k, correlation_allowance=ca, wetted_surface=wetted, length=length, s_over_l=s_over_l,
        separation=separation, stagger=stagger, n_hulls=n_hulls, rho=rho, nu=nu, g=g,
        transom_drag=bool(transom_drag), transom_area=n_hulls * area_t, notes=notes,
    )
