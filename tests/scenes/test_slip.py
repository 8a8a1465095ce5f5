"""The IVF's slip length against Navier slip (thesis Eq. 3.29; issue 14: the wall-friction
test compares the measured slip with the prediction).  Gravity-driven flow between two plates
1.2 mm apart (inputs/channel.in, the channel_slip sweep's case at L0 = 1e-4 m: ~10 s per run),
the thesis's liquid (eta = 0.040 Pa s), 60 ms; the slip length from the steady profile
(pylib.measure.channel.ChannelProfile, averaged from 35 ms).

Measured (docs/tube.md, the slip table): Ls = 0.260 +- 0.009 mm at eta* = 0.006 Pa s (Eq. 3.29:
0.283 mm, ratio 0.92) and 0.480 +- 0.013 mm at eta* = 0.003 (Eq. 3.29: 0.617 mm, ratio 0.78): at
this coarse spacing the slope of Ls against Eq. 3.29 is 0.57 with an offset of +0.77 L0, 0.96
and +0.96 L0 at the thesis's 2.5e-5 m.  Without the IVF the wall is free-slip: the flow is a
plug, and the slip length is many channel widths (the test then fails)."""
import pytest

from lmp_run import run_lmp
from pylib.measure import analyse
from pylib.studies.slip_table import eq329_slip

CHANNEL = {"W": 0.0012, "Ly": 0.0005, "av": 0.225, "eta_cal": 0.04, "L0": 1e-4, "steps": 37330, "every": 620}


@pytest.fixture(scope="module")
def slip(tmp_path_factory):
    out = {}
    for es in (0.006, 0.003):
        d = tmp_path_factory.mktemp(f"slip_{es}")
        run_lmp("inputs/channel.in", dict(CHANNEL, etastar=es, out=d), timeout=600)
        out[es] = analyse("channel", str(d), t_start=0.035).results.summary
    return out


def test_slip_length_follows_navier_slip_eq_3_29(slip):
    s = slip[0.006]
    pred = eq329_slip(0.040, 0.006, 1e-4)
    assert s["Ls"] == pytest.approx(pred, rel=0.2)              # measured 0.92 of Eq. 3.29
    assert s["Ls"] == pytest.approx(0.260e-3, abs=max(4 * s["sigma_Ls"], 0.03e-3))


def test_halving_etastar_lengthens_the_slip_as_eq_3_29_says(slip):
    """Eq. 3.29: Ls(0.003) / Ls(0.006) = (eta/0.003 - 1) / (eta/0.006 - 1) = 2.18; measured 1.85
    (the offset of ~1 L0 and the coarse slope); a 2x error in the IVF would give 1.4 or 3.4."""
    r = slip[0.003]["Ls"] / slip[0.006]["Ls"]
    assert 1.6 < r < 2.4
