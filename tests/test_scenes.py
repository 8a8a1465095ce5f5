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
    velocity follows -g t within the stick-slip of the wall's corrugation (the liquid
    rows pass over the wall particles: +-10% while it slides less than one spacing,
    1.2 ms here), never braked below 0.97 g t.  A wall force acting from the lattice
    itself instead of the half-spaced skins is a friction (docs/calibration.md: the 1.2 mm
    channel then reaches a steady 0.034 m/s)."""
    t, vy, meta = channel(tmp_path, 0.0)
    keep = t > 0
    ratio = vy[keep] / (-meta["g"] * t[keep])
    assert np.all(ratio > 0.97) and np.all(ratio < 1.12), ratio


def test_ivf_is_the_wall_friction(tmp_path):
    """With eta* = 0.006 Pa s (Sec. 4.5) the same liquid is braked.  Over 4.8 ms (twice the
    time viscosity needs to carry the wall's drag to the middle, (W/2)^2/nu = 2.3 ms) its
    mean velocity falls below 80% of that of the frictionless run (which shares the
    corrugation's stick-slip), and the lag grows with time."""
    t, vy_ivf, _ = channel(tmp_path, 0.006, steps=6000)
    _, vy_free, _ = channel(tmp_path, 0.0, steps=6000)
    ratio = vy_ivf[1:] / vy_free[1:]
    assert ratio[-1] < 0.8, ratio
    assert ratio[-1] < ratio[len(ratio) // 2] < 1.0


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
