r"""S3, the one-way twin interaction of van 't Veer & Siregar (1995, §2.1): the twin's wave on the right-hand side.

Frank's twin system of the port section A and its twin B at station j (Lee, Jones & Bedel
1971; van 't Veer & Siregar 1995 eq. 1) with the block B <- A zeroed (their eq. 2) is
block-triangular::

    G_BB sigma_B = r_B                       (B alone: the S0 problem)
    G_AA sigma_A = r_A - G_AB sigma_B        (A with B's sources as a known incident field)

B does not feel A's waves (they are swept aft of it), A feels B's. At forward speed the wave
that reaches A's section j was radiated by the twin's section i upstream (the *origin*,
:mod:`hullblend.interaction` eq. 1, a fractional index), so sigma_B is the S0 solution of
section i, mirrored with the sign eps of the twin motion (+1 heave, -1 sway and roll about the
configuration's centre): "the incoming hull's source strengths taken from the section where
its wave originates", on the twin block G_AB of section j itself (eq. 2 is the system of the
twin section j). Panel n of the origin carries its strength to panel n of the twin's contour
at j (every section has the same panels; a lid panel only where both have a lid). The
strengths of floor(i) and ceil(i) are combined linearly in the fractional part of i
(:func:`origin_pairs`), so the one-way term is continuous in speed and spacing; at zero speed
i = j and S3 is eq. 2 exactly. Elsewhere one complex factor per (section, frequency, mode) makes
the wave sigma_B sends towards A the wave of the origin's own twin (amplitude and phase, the
Kochin function of Newman 1977 sec. 6.17): the wave that arrives is the one that left; only its
local near field is that of section j's twin. Only the first interaction wave is kept (§2.1): A's response does
not feed back into B.

Cost (:func:`~.coefficients.one_way_coefficients`; compiled in :mod:`.numba_one_way`): the own
system G_AA of every (section, frequency) is built and factorised once (it serves S0 and the
second solve; a symmetric section's in its symmetric and antisymmetric halves, a quarter of the
work), the twin block G_AB is the one S2 builds, and the second solve is a back-substitution
with the same factors: S3 costs no more than S2 (measured 0.96x on the benchmark's catamaran),
and S0 comes with it.
"""

from __future__ import annotations

import numpy as np

__all__ = ["origin_pairs"]



def origin_pairs(source_index: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The two origin sections of every (section, frequency) and their weights, from a fractional index.

    Parameters
    ----------
    source_index : ndarray, shape (S, F)
        Fractional index of the twin section whose wave reaches section j at frequency f
        (:attr:`hullblend.interaction.WaveArrival.source_index`), NaN where none does.

    Returns
    -------
    index : ndarray of int, shape (S, F, 2)
        floor(i) and ceil(i) (-1 where NaN).
    weight : ndarray, shape (S, F, 2)
        1 - frac(i) and frac(i) (0 where NaN; (1, 0) at an integer index).
    """
    si = np.asarray(source_index, float)
    ok = np.isfinite(si)
    lo = np.floor(np.where(ok, si, 0.0))
    t = np.where(ok, si - lo, 0.0)
    hi = np.where(t > 0, lo + 1, lo)
    index = np.stack([np.where(ok, lo, -1), np.where(ok, hi, -1)], axis=-1).astype(np.intp)
    weight = np.stack([np.where(ok, 1.0 - t, 0.0), t], axis=-1)
    return index, weight
