"""Roll damping in the evaluation: Ikeda's viscous part on a monohull by default, a fraction of critical on any
hull, and how B44 splits (hullblend.seakeeping.evaluation with hullblend.seakeeping.roll_damping)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hullblend.errors import HullInputError
from hullblend.parents import load_parent
from hullblend.seakeeping import seakeeping
from hullblend.seakeeping.roll_damping import ikeda_roll_damping

FREQ = np.linspace(0.5, 4.0, 8)


@pytest.fixture(scope="module")
def hull():
    return load_parent("chine-transom")


def test_monohull_default_adds_ikeda(hull):
    """The monohull's B44 is the potential part plus Ikeda's viscous part, computed with the vessel's own
    particulars (C_M from the largest section) at the encounter frequencies, 10 deg roll amplitude."""
    r = seakeeping(hull, 0.3, heading_deg=90.0, freq_nd=FREQ, n_sections=12)
    c = r.coefficients
    np.testing.assert_allclose(c["B44"], c["B44_potential"] + c["B44_extra"], rtol=1e-12)
    np.testing.assert_allclose(c["B44_extra"], c["B44_viscous"], rtol=1e-12)
    from hullblend.hydrostatics import hydrostatics
    from hullblend.sections import strip_sections

    hs = hydrostatics(hull, n_sections=0)
    cm = float(np.max(strip_sections(hull, 12, 20).area)) / (hs.beam_wl * hs.draft)
    ref = ikeda_roll_damping(length=hs.length_wl, beam=hs.beam_wl, draft=hs.draft, block_coefficient=hs.cb,
                             midship_coefficient=cm, kg=r.kg, speed=r.speed, omega=np.abs(r.omega_e),
                             roll_amplitude=math.radians(10.0))
    np.testing.assert_allclose(c["B44_viscous"], ref.total, rtol=1e-9)
    off = seakeeping(hull, 0.3, heading_deg=90.0, freq_nd=FREQ, n_sections=12, viscous_roll_damping=False)
    assert "B44_viscous" not in off.coefficients
    assert off.roll_rao.max() > r.roll_rao.max()  # more damping, a lower roll peak


def test_fraction_of_critical_on_a_catamaran(hull):
    """A catamaran gets no Ikeda (refused when asked); a fraction of critical adds 2 zeta sqrt((I44 + A44) C44)."""
    with pytest.raises(HullInputError, match="viscous_roll_damping"):
        seakeeping(hull, 0.3, s_over_l=0.3, heading_deg=90.0, freq_nd=FREQ, viscous_roll_damping=True)
    r = seakeeping(hull, 0.3, s_over_l=0.3, heading_deg=90.0, freq_nd=FREQ, n_sections=12, roll_damping=0.1,
                   interaction="none")
    c = r.coefficients
    c44 = r.gm_t * r.mass * 9.81
    np.testing.assert_allclose(c["B44_extra"], 0.2 * np.sqrt((r.roll_inertia + c["A44"]) * c44), rtol=1e-6)
    assert np.all(c["B44_potential"] > 0)


def test_roll_amplitude_and_bilge_keel_raise_damping(hull):
    a = seakeeping(hull, 0.3, heading_deg=90.0, freq_nd=FREQ, n_sections=12, roll_amplitude_deg=5.0)
    b = seakeeping(hull, 0.3, heading_deg=90.0, freq_nd=FREQ, n_sections=12, roll_amplitude_deg=15.0)
    k = seakeeping(hull, 0.3, heading_deg=90.0, freq_nd=FREQ, n_sections=12, bilge_keel=(8.0, 0.2))
    assert np.all(b.coefficients["B44_viscous"] > a.coefficients["B44_viscous"])  # eddy part grows with phi_a
    ten = seakeeping(hull, 0.3, heading_deg=90.0, freq_nd=FREQ, n_sections=12)
    assert np.all(k.coefficients["B44_viscous"] > ten.coefficients["B44_viscous"])
    with pytest.raises(HullInputError, match="roll_amplitude_deg"):
        seakeeping(hull, 0.3, heading_deg=90.0, freq_nd=FREQ, roll_amplitude_deg=0.0)
