"""Calibration scenes on reduced decks (doubled spacing L0 = 5e-5 m, short runs): the
physical facts the calibration rests on (docs/calibration.md)."""
import json

import numpy as np
import pytest

from lmp_run import run_lmp, thermo_table

COARSE = {"L0": 5e-5}


def channel(tmp_path, etastar, steps=12500):
    """The 1.2 mm channel of the thesis (Sec. 4.5), periodic height 0.5 mm, 10 ms."""
    out = tmp_path / f"ch_{etastar}"
    v = dict(COARSE, W=1.2e-3, Ly=5.0e-4, etastar=etastar, steps=steps, every=500, out=out)
    th = thermo_table(run_lmp("inputs/channel.in", v))
    meta = json.load(open(out / "meta.json"))
    return np.array(th["Time"]), np.array(th["c_vy"]), meta


def test_wall_without_ivf_is_frictionless(tmp_path):
    """Sec. 3.4: the IPF and the pressure exert no tangential force on a liquid sliding
    along a flat wall.  With eta* = 0 the liquid between two plates falls freely for 10 ms:
    its mean velocity follows -g t within the stick-slip of the wall's corrugation.  For the
    first 4.5 ms every run gives the same numbers (1.004 - 1.050 of -g t); near 5 ms the
    liquid is kicked by a stick-slip event whose size and sign round-off decides: six runs
    that differ only in summation order (the single styles and sph/capillary; newton on and
    off; 1 and 2 ranks) end at 0.87, 0.93, 0.97, 1.00, 1.03 and 1.06 of free fall, with
    excursions from 0.77 to 1.25.  Asserted: the deterministic part within +-12%, the end
    within 15% (the IVF of the next test brakes it to 0.63).  A wall force acting from the
    lattice itself instead of the half-spaced skins is a friction (docs/calibration.md:
    0.037 m/s instead of 0.098)."""
    t, vy, meta = channel(tmp_path, 0.0)
    keep = t > 0
    ratio = vy[keep] / (-meta["g"] * t[keep])
    early = t[keep] <= 4.5e-3
    assert np.all(ratio[early] > 0.97) and np.all(ratio[early] < 1.12), ratio
    assert ratio[-1] == pytest.approx(1.0, abs=0.15), ratio


def test_ivf_is_the_wall_friction(tmp_path):
    """With eta* = 0.006 Pa s (Sec. 4.5) the same liquid is braked: after 10 ms its mean
    velocity is below 80% of free fall (measured 0.63), and the lag grows with time."""
    t, vy, meta = channel(tmp_path, 0.006)
    ratio = vy[1:] / (-meta["g"] * t[1:])
    assert ratio[-1] < 0.8, ratio
    assert ratio[-1] < ratio[len(ratio) // 2] < 1.12


def test_surface_tension_is_linear_in_alpha1(tmp_path):
    """Sec. 4.3, Fig. 4.7: doubling alpha1 doubles gamma (slab, Kirkwood-Buff), to 3%; at
    twice the spacing gamma keeps its value within 5% of the fine table (alpha rescaled)."""
    g = {}
    for a1 in (2.71e-4, 5.42e-4):
        out = tmp_path / f"slab_{a1}"
        run_lmp("inputs/slab.in", dict(COARSE, alpha1=a1, nx=30, ny=24, steps=2500, every=100, out=out))
        from pylib.measure import SlabTension
        g[a1] = SlabTension(str(out)).run().results.summary["gamma"]
    assert g[5.42e-4] / g[2.71e-4] == pytest.approx(2.0, rel=0.03)
    assert g[5.42e-4] == pytest.approx(0.28, rel=0.05)
