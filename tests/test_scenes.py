"""Calibration scenes on reduced decks (doubled spacing L0 = 5e-5 m, short runs): the
physical facts the calibration rests on (docs/calibration.md)."""
import json

import numpy as np
import pytest

from lmp_run import run_lmp, thermo_table

COARSE = {"L0": 5e-5}


def channel(tmp_path, etastar, steps=1500):
    out = tmp_path / f"ch_{etastar}"
    v = dict(COARSE, W=6e-4, Ly=1.0e-3, etastar=etastar, steps=steps, every=100, out=out)
    th = thermo_table(run_lmp("inputs/channel.in", v))
    meta = json.load(open(out / "meta.json"))
    return np.array(th["Time"]), np.array(th["c_vy"]), meta


def test_wall_without_ivf_is_frictionless(tmp_path):
    """Sec. 3.4: the IPF and the pressure exert no tangential force on a liquid sliding
    along a flat wall.  With eta* = 0 the liquid between two plates falls freely: its mean
    velocity is -g t to 2% (the wall force acts from the half-spaced skins, whose
    corrugation is negligible; a repulsion from the lattice itself would brake it)."""
    t, vy, meta = channel(tmp_path, 0.0)
    keep = t > 0
    np.testing.assert_allclose(vy[keep], -meta["g"] * t[keep], rtol=0.02)


def test_ivf_is_the_wall_friction(tmp_path):
    """With eta* = 0.006 Pa s (Sec. 4.5) the same liquid is braked: after 1.2 ms its mean
    velocity is below 85% of free fall, and its deceleration grows with its speed."""
    t, vy, meta = channel(tmp_path, 0.006)
    free = -meta["g"] * t
    assert vy[-1] > 0.85 * free[-1]          # both negative: |vy| < 0.85 |free|
    lag = (free - vy) / free
    assert lag[-1] > lag[len(lag) // 2] > 0.0


def test_surface_tension_is_linear_in_alpha1(tmp_path):
    """Sec. 4.3, Fig. 4.7: doubling alpha1 doubles gamma (slab, Kirkwood-Buff), to 3%; at
    twice the spacing gamma keeps its value within 5% of the fine table (alpha rescaled)."""
    g = {}
    for a1 in (2.71e-4, 5.42e-4):
        out = tmp_path / f"slab_{a1}"
        run_lmp("inputs/slab.in", dict(COARSE, alpha1=a1, nx=30, ny=24, steps=2500, every=100, out=out))
        from pylib.slab import SlabTension
        g[a1] = SlabTension(str(out)).run().results.summary["gamma"]
    assert g[5.42e-4] / g[2.71e-4] == pytest.approx(2.0, rel=0.03)
    assert g[5.42e-4] == pytest.approx(0.28, rel=0.05)
