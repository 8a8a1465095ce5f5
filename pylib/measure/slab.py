"""Surface tension of a periodic liquid slab from the pressure-tensor anisotropy.

``inputs/slab.in`` writes ``gamma.txt`` (fix ave/time: step, gamma, bulk density) where
gamma = (W_yy - W_xx) / (2 Lx) is the mechanical (Kirkwood-Buff) surface tension of the
two flat interfaces (W = pair virial; :func:`pylib.measure.droplet.kirkwood_buff_gamma` is
the same in pressures).  :class:`SlabTension` averages the second half of the series and
gives the standard error from block averages (the slab breathes: samples are correlated),
the blocking plateau's error and the steadiness verdict of :mod:`pylib.core.stats` beside it.

It reads a time series, not a trajectory, so it is a plain class with the face of the
other measurements (:class:`pylib.measure.base.Measurement`), not an ``AnalysisBase``.
"""
from __future__ import annotations

import os

import numpy as np
from MDAnalysis.analysis.results import Results

from .. import io
from ..core import stats
from .base import Measurement


class SlabTension(Measurement):
    """gamma and bulk density of a slab run folder (``RUN_DIR/gamma.txt``).

    :meth:`run` averages the samples (rows ``start:stop:step`` of gamma.txt) in the last
    ``1 - t_start_fraction`` of the steps. ``results``: ``step``, ``gamma_series``,
    ``rho_series`` and ``summary`` (``gamma``, ``gamma_err`` from 5 blocks, ``rho_bulk``,
    ``rho_bulk_err``, ``gamma_sem_blocking`` and ``gamma_tau_int`` (samples) when the
    series allows, ``gamma_steadiness`` ('steady'/'transient') and ``gamma_drift`` over
    the window, ``alpha1``, ``L0``, ``n_samples``)."""
    scene = "slab"
    help = "periodic slab: surface tension from the pressure-tensor anisotropy"

    def __init__(self, run_dir: str, t_start_fraction: float = 0.5):
        self.run_dir = run_dir
        self.meta = io.read_meta(run_dir)
        self.path = os.path.join(run_dir, "gamma.txt")
        if not os.path.exists(self.path):
            raise FileNotFoundError(f"{self.path}: no gamma.txt; run inputs/slab.in with -var out {run_dir}")
        self.fraction = t_start_fraction
        self.results = Results()

    @classmethod
    def source(cls, run_dir: str, dump=None) -> str:
        """The run folder itself: the slab reads ``RUN_DIR/gamma.txt``, not a dump."""
        return run_dir

    def run(self, start=None, stop=None, step=None, verbose=False):
        try:
            data = np.loadtxt(self.path, comments="#", ndmin=2)[start:stop:step]
        except ValueError as exc:
            raise io.DamagedFileError(f"{self.path}: unreadable ({exc})") from None
        if len(data) < 4:
            raise io.NotConvergedError(f"{self.path}: {len(data)} samples; run longer")
        if not np.isfinite(data[:, :3]).all():
            raise io.DamagedFileError(f"{self.path}: non-finite values at step "
                                      f"{int(data[~np.isfinite(data[:, :3]).all(axis=1)][0, 0])}")
        step_, gamma, rho = data[:, 0], data[:, 1], data[:, 2]
        keep = step_ >= step_[0] + self.fraction * (step_[-1] - step_[0])
        g = gamma[keep]
        summary = {"gamma": float(g.mean()), "gamma_err": stats.block_error(g),
                   "rho_bulk": float(rho[keep].mean()), "rho_bulk_err": stats.block_error(rho[keep]),
                   "alpha1": self.meta.get("alpha1"), "L0": self.meta.get("L0"),
                   "n_samples": int(keep.sum())}
        summary.update(self._correlation(step_[keep], g))
        self.results = Results(step=step_, gamma_series=gamma, rho_series=rho, summary=summary)
        return self

    @staticmethod
    def _correlation(t, g) -> dict:
        """The blocking error, autocorrelation time and steadiness of the averaged samples."""
        out = {"gamma_sem_blocking": None, "gamma_tau_int": None, "gamma_steadiness": None,
               "gamma_drift": None}
        if len(g) >= 8:
            st = stats.steadiness(t, g)
            out.update(gamma_steadiness=st.verdict, gamma_drift=st.drift, gamma_tau_int=st.tau_int)
        if len(g) >= 64:
            out["gamma_sem_blocking"] = stats.blocked_sem(g)
        return out
