"""The one-way twin scheme S3 (van 't Veer & Siregar 1995 §2.1, eq. 2): hullblend.hydrodynamics.one_way.

Twin semicircles at Hs/B = 2 (their Figs 5-6), S3 against eq. 2 solved as one block-triangular
2N x 2N system, S0 on the way, continuity in the origin index, frequency chunks.
"""

from __future__ import annotations

import numpy as np
import pytest

from hullblend.conventions import GRAVITY as G
from hullblend.conventions import RHO_SEA_WATER as RHO
from hullblend.hydrodynamics import one_way_coefficients, section_coefficients
from hullblend.hydrodynamics.backends import get_backend
from hullblend.hydrodynamics.layout import build_layout, far_field, segments
from hullblend.hydrodynamics.one_way import origin_pairs

BACKENDS = ["numpy"] + (["numba"] if get_backend("auto").name == "numba" else [])


def semicircle(radius: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Semicircle contour, n segments per side, starboard waterline -> keel -> port waterline."""
    th = np.linspace(-np.pi / 2, np.pi / 2, 2 * n + 1)
    y, z = radius * np.sin(th), -radius * np.cos(th)
    z[0] = z[-1] = 0.0
    return y, z


@pytest.fixture(scope="module")
def fig5():
    """S0, S2 and S3 of twin semicircles (B = 2 m) at Hs/B = 2 over xi = omega^2 B / (2 g) in [0.05, 2.5]."""
    y, z = semicircle(1.0, 16)
    xi = np.linspace(0.05, 2.5, 50)
    om = np.sqrt(xi * G)  # B/2 = 1 m
    s0, s3 = one_way_coefficients(y, z, om, separation=4.0, backend="numpy")
    s2 = section_coefficients(y, z, om, separation=4.0, interaction="2d", backend="numpy")
    norm = RHO * np.pi / 2  # rho x the half-circle's area
    out = {"xi": xi}
    for name, r in (("S0", s0), ("S2", s2), ("S3", s3)):
        out[name] = (r.added_mass[0, :, 0, 0] / norm, r.damping[0, :, 0, 0] / (norm * om))
    return out


def test_fig5_first_interaction_peak_disappears(fig5):
    """van 't Veer & Siregar (1995) §3.2, Figs 5-6: with S3 the first interaction peak of S2 disappears.

    S2's added mass dips below zero at the first twin-gap resonance (xi in [0.4, 0.7], where it
    leaves S0 by more than 0.5); S3's stays positive at every frequency ("it is not possible to
    obtain negative hydrodynamic mass"), is closer to S0 than S2 is over that peak (added mass and damping), and has no spike:
    its largest step between neighbouring frequencies (xi >= 0.3) is under a quarter of S2's.
    """
    xi = fig5["xi"]
    (a0, b0), (a2, b2), (a3, b3) = fig5["S0"], fig5["S2"], fig5["S3"]
    peak = (xi >= 0.4) & (xi <= 0.7) & (np.abs(a2 - a0) > 0.5)  # the spike of S2
    assert peak.sum() >= 3 and a2[peak].min() < 0.0
    assert a3.min() > 0.0
    assert np.all(np.abs(a3 - a0)[peak] < np.abs(a2 - a0)[peak])
    assert np.all(np.abs(b3 - b0)[peak] < np.abs(b2 - b0)[peak])
    mid = xi >= 0.3  # above the steep low-frequency rise common to all three
    assert np.abs(np.diff(a3[mid])).max() < 0.25 * np.abs(np.diff(a2[mid])).max()


def test_fig5_s3_bounded_by_the_incoming_wave(fig5):
    """§3.2: the incoming wave of an equal section is never larger than the outgoing one, so the
    one-way damping is at most that of a doubled S0 amplitude: 0 <= b_S3 <= 4 b_S0 (and S3 lies
    between S0 and S2 at the lowest frequencies, xi <= 0.1, where the gap is short on the wave scale)."""
    xi = fig5["xi"]
    (a0, b0), (a2, _), (a3, b3) = fig5["S0"], fig5["S2"], fig5["S3"]
    assert np.all(b3 >= -1e-9) and np.all(b3 <= 4.0 * b0 + 1e-9)
    low = xi <= 0.1
    assert np.all((a3[low] - a0[low]) * (a2[low] - a3[low]) > 0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_s3_is_the_block_triangular_system_of_eq2(backend):
    """S3 equals van 't Veer & Siregar's eq. 2 solved as one 2N x 2N system [[G_AA, G_AB], [0, G_BB]].

    Two sections of different shape, heave (eps +1) and sway (eps -1), section 1's wave from
    section 0 (source_index 0): the twin's block G_BB is section 0's own (mirror symmetry), its
    right-hand side c eps r_0, c the factor that gives the twin's wave towards A the amplitude of
    section 0's own twin (far-field factors of the two mirror sets, Newman 1977 6.17; c = 1 for
    section 0 itself); the 2N system is assembled from the layout's own and mirror influences and
    solved whole by numpy (no triangular shortcut, no factor reuse). Tolerance 1e-8 of the largest
    value (round-off of two solves against one; the numba backend takes the own set from the port
    half, 1e-6)."""
    n = 8
    y, z = semicircle(1.0, n)
    ys, zs = np.stack([y, 0.9 * y]), np.stack([z, 0.7 * z])
    om = np.array([0.8, 1.7, 3.1])
    nu = np.broadcast_to(om**2 / G, (2, 3))
    sep = 3.0
    modes = ("sway", "heave")
    s0, s3 = one_way_coefficients(ys, zs, om, separation=sep, modes=modes, source_index=np.zeros((2, 3)),
                                  lid=False, backend=backend)
    be = get_backend("numpy")
    lay = build_layout(ys, zs, be, n_lid=0, twin_shift=sep, n_gauss=4, nu_min=nu.min(), nu_max=nu.max())
    phi_a, dn_a = be.influences(lay, nu, (1.0, 0.0))
    phi_b, dn_b = be.influences(lay, nu, (0.0, 1.0))
    towards_a = far_field(lay, 1, nu)[1]  # the mirror sets' far-field factors towards +y (S, F, N)
    seg = segments(ys, zs)
    N = 2 * n
    r = np.stack([seg["ny"], seg["nz"]], axis=-1)  # sway, heave normals (S, N, 2)
    for k, eps in enumerate((-1.0, 1.0)):
        # the wave of section 0's twin on section 1: B's system is section 0's own, its strengths on 1's mirror set
        big = np.zeros((3, 2 * N, 2 * N), complex)
        big[:, :N, :N] = dn_a[1]
        big[:, :N, N:] = dn_b[1]
        big[:, N:, N:] = dn_a[0]
        rhs = np.concatenate([np.broadcast_to(r[1, :, k], (3, N)), eps * np.broadcast_to(r[0, :, k], (3, N))], -1) + 0j
        x = np.linalg.solve(big, rhs[..., None])[..., 0]
        c = np.einsum("fj,fj->f", towards_a[0], x[:, N:]) / np.einsum("fj,fj->f", towards_a[1], x[:, N:])
        rhs[..., N:] *= c[:, None]
        x = np.linalg.solve(big, rhs[..., None])[..., 0]
        pot = np.einsum("fij,fj->fi", phi_a[1], x[:, :N]) + np.einsum("fij,fj->fi", phi_b[1], x[:, N:])
        scale = np.abs(pot).max()
        tol = 1e-8 if backend == "numpy" else 1e-6
        assert np.abs(s3.potential[1, :, k] - pot).max() < tol * scale
        # section 0 receives its own wave (index 0): the same system with its own blocks
        big[:, :N, :N], big[:, :N, N:] = dn_a[0], dn_b[0]
        rhs[..., :N] = r[0, :, k]
        rhs[..., N:] = eps * r[0, :, k]
        x = np.linalg.solve(big, rhs[..., None])[..., 0]
        pot = np.einsum("fij,fj->fi", phi_a[0], x[:, :N]) + np.einsum("fij,fj->fi", phi_b[0], x[:, N:])
        assert np.abs(s3.potential[0, :, k] - pot).max() < tol * scale


def test_s3_frequency_chunks_do_not_change_it():
    """The frequencies go in chunks of bounded memory: one chunk per frequency gives the same S0, S3 and S2."""
    from hullblend.hydrodynamics.coefficients import _check_contours, _one_way

    y, z = semicircle(1.0, 8)
    ys, zs = np.stack([y, 0.9 * y, 0.7 * y]), np.stack([z, 0.8 * z, 0.6 * z])
    om = np.linspace(0.6, 3.0, 5)
    c = _check_contours(ys, zs)
    om2 = np.broadcast_to(om, (3, 5))
    nu = om2**2 / G
    si = np.full((3, 5), 1.5)
    need = np.array([True, False, True])
    quad = dict(n_gauss=4, far_gauss=1, near=2.0)
    args = (c, om2, nu, need, ("heave",), 3.0, si, get_backend("numpy"), None, quad, RHO, np.array([1, 3]))
    whole = _one_way(*args)
    parts = _one_way(*args, max_chunk=1)
    for a, b in zip(whole, parts):
        assert np.abs(a.added_mass - b.added_mass).max() <= 1e-12 * np.abs(a.added_mass).max()
        assert np.abs(a.potential - b.potential).max() <= 1e-12 * np.abs(a.potential).max()


@pytest.mark.parametrize("backend", BACKENDS)
def test_s0_on_the_way_and_no_wave(backend):
    """The S0 of one_way_coefficients is interaction='none' (to 1e-8); NaN origins give S3 = S0."""
    y, z = semicircle(1.0, 8)
    ys, zs = np.stack([y, 0.9 * y]), np.stack([z, 0.8 * z])
    om = np.linspace(0.5, 4.0, 7)
    ref = section_coefficients(ys, zs, om, separation=3.0, interaction="none", backend=backend)
    nan = np.full((2, 7), np.nan)
    s0, s3 = one_way_coefficients(ys, zs, om, separation=3.0, source_index=nan, backend=backend)
    scale = np.abs(ref.added_mass).max()
    assert np.abs(s0.added_mass - ref.added_mass).max() < 1e-8 * scale
    assert np.abs(s0.damping - ref.damping).max() < 1e-8 * scale
    assert np.array_equal(s3.added_mass, s0.added_mass) and np.array_equal(s3.potential, s0.potential)


def test_one_way_is_continuous_in_the_fractional_origin():
    """The twin's strengths come from floor(i) and ceil(i), weighted 1 - frac(i) and frac(i): no step where i
    crosses a section (continuous in U and S). At i = k +- 1e-9 the S3 potentials equal those at k to 1e-7 of
    their largest value (the origins 0 and 1 give potentials 4.8 % apart: a step would show)."""
    y, z = semicircle(1.0, 8)
    ys, zs = np.stack([y, 0.9 * y, 0.7 * y]), np.stack([z, 0.8 * z, 0.6 * z])
    om = np.linspace(0.6, 3.0, 5)

    def s3(i):
        return one_way_coefficients(ys, zs, om, separation=3.0, source_index=np.full((3, 5), i),
                                    backend="numpy")[1].potential

    at_1 = s3(1.0)
    scale = np.abs(at_1).max()
    for i in (1.0 - 1e-9, 1.0 + 1e-9):
        assert np.abs(s3(i) - at_1).max() < 1e-7 * scale
    assert np.abs(s3(0.0) - at_1).max() > 1e-2 * scale  # the origins differ (4.8 %): continuity is not trivial
    idx, w = origin_pairs(np.array([[0.25, np.nan, 2.0]]))
    assert idx.tolist() == [[[0, 1], [-1, -1], [2, 2]]] and w.tolist() == [[[0.75, 0.25], [0.0, 0.0], [1.0, 0.0]]]


def test_one_way_bad_origin_index():
    """source_index outside [0, n_sec - 1] or of the wrong shape: HullInputError naming it."""
    from hullblend.errors import HullInputError

    y, z = semicircle(1.0, 6)
    with pytest.raises(HullInputError, match="source_index"):
        one_way_coefficients(y, z, np.array([1.0]), separation=3.0, source_index=np.array([[1.5]]))
    with pytest.raises(HullInputError, match="auto"):
        section_coefficients(y, z, np.array([1.0]), separation=3.0, interaction="auto")


@pytest.mark.parametrize("backend", BACKENDS)
def test_two_way_from_the_one_way_layout_is_2d(backend):
    """``two_way`` columns: S2 from the S0 layout plus the twin's mirror set equals interaction='2d' (to 1e-5
    of the largest coefficient; the numba 2d solve takes the own part from the port half, 1e-6)."""
    y, z = semicircle(1.0, 8)
    ys, zs = np.stack([y, 0.9 * y]), np.stack([z, 0.8 * z])
    om = np.linspace(0.5, 4.0, 7)
    full = section_coefficients(ys, zs, om, separation=3.0, interaction="2d", backend=backend)
    ref = {k: full[k][:, [1, 4]] for k in ("added_mass", "damping", "potential")}
    *_, s2 = one_way_coefficients(ys, zs, om, separation=3.0, two_way=np.array([1, 4]), backend=backend)
    scale = np.abs(ref["added_mass"]).max()
    assert np.abs(s2.added_mass - ref["added_mass"]).max() < 1e-5 * scale
    assert np.abs(s2.damping - ref["damping"]).max() < 1e-5 * scale
    assert np.abs(s2.potential - ref["potential"]).max() < 1e-5 * np.abs(ref["potential"]).max()


@pytest.mark.skipif(len(BACKENDS) < 2, reason="the numba backend is not installed")
@pytest.mark.parametrize("asymmetric", [False, True])
def test_numba_one_way_is_the_dense_solve(asymmetric):
    """The compiled passes against the numpy backend's dense solves (S0, S3 and S2 columns; sway, heave, roll;
    origins fractional and NaN): a symmetric section's own system goes in its symmetric and antisymmetric
    halves, an asymmetric one (an effective hull's section) whole. Both backends use the same K(q) table and
    quadrature, so only the solves' round-off differs (measured 8e-15): tolerance 1e-9 of the largest value."""
    y, z = semicircle(1.0, 8)
    if asymmetric:
        y = np.where(y > 0, 1.25 * y, y)  # the port side wider
        assert np.abs(y + y[::-1]).max() > 0.1
    ys, zs = np.stack([y, 0.9 * y, 0.7 * y]), np.stack([z, 0.8 * z, 0.6 * z])
    om = np.linspace(0.6, 3.5, 6)
    si = np.array([[0.0, 0.5, 1.0, np.nan, 2.0, 0.0]] * 3)
    si[2, :3] = [1.5, 2.0, 0.25]
    kw = dict(separation=3.0, modes=("sway", "heave", "roll"), source_index=si, two_way=np.array([1, 4]))
    ref = one_way_coefficients(ys, zs, om, backend="numpy", **kw)
    out = one_way_coefficients(ys, zs, om, backend="numba", **kw)
    assert len(ref) == len(out) == 3
    for a, b in zip(ref, out):
        for key in ("added_mass", "damping", "potential"):
            scale = np.abs(a[key]).max()
            assert np.abs(a[key] - b[key]).max() < 1e-9 * scale, key
        assert np.array_equal(a.flagged, b.flagged)


@pytest.mark.skipif(len(BACKENDS) < 2, reason="the numba backend is not installed")
def test_zero_thickness_keel_fin():
    """Symmetric sections with a zero-thickness keel fin (two panels in the plane of symmetry, each its own
    mirror image) on the numba backend, which solves their own systems in symmetric and antisymmetric halves.

    The fin's antisymmetric unknown cancels against its mirror (a singular half: before, every frequency of
    such a section failed and a default-study design with one was refused); a source method cannot meet its
    antisymmetric condition, and in heave nothing crosses the plane of symmetry. So the fin adds nothing: S0
    and S3 (section 1's twin wave from section 0) equal those of the same sections without the fin to 1e-9
    of the largest value (round-off), and no frequency is flagged."""
    y, z = semicircle(1.0, 8)
    keel = y.size // 2
    yf = np.concatenate([y[:keel + 1], [0.0], y[keel:]])
    zf = np.concatenate([z[:keel + 1], [-1.2], z[keel:]])
    om = np.linspace(0.6, 3.5, 6)
    si = np.stack([np.full(6, np.nan), np.zeros(6)])
    kw = dict(separation=3.0, modes=("heave",), source_index=si, lid=False, backend="numba")
    plain = one_way_coefficients(np.stack([y, 0.9 * y]), np.stack([z, 0.8 * z]), om, **kw)
    fin = one_way_coefficients(np.stack([yf, 0.9 * yf]), np.stack([zf, 0.8 * zf]), om, **kw)
    for a, b in zip(plain, fin):
        for key in ("added_mass", "damping"):
            assert np.abs(a[key] - b[key]).max() < 1e-9 * np.abs(a[key]).max(), key
        assert not b.flagged.any()
