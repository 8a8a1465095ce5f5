"""pylib.studies.slip_table: Eq. 3.29 solved for the slip length, and the per-spacing fit."""
import pytest

from pylib.studies.slip_table import eq329_slip


@pytest.mark.parametrize("eta,etastar,L0", [(0.04, 0.003, 5e-5), (0.04, 0.04, 2.5e-5), (0.177, 0.15, 5e-5)])
def test_eq329_slip_inverts_eq329(eta, etastar, L0):
    ls = eq329_slip(eta, etastar, L0)
    assert eta * L0 / (L0 + 2 * ls) == pytest.approx(etastar, rel=1e-12)
    assert (ls == 0.0) == (eta == etastar)
