"""What every capsph measurement shares: an MDAnalysis ``AnalysisBase`` over a capsph dump.

A measurement is built like any MDAnalysis analysis::

    a = SomeAnalysis("runs/tube/tube.dump", ...)     # or a Universe from io.universe
    a.run(start, stop, step, verbose=True)           # verbose: tqdm progress bar
    a.results.<key>                                  # numbers
    a.save("runs/tube/analysis")                     # CSV/JSON + PNG

:class:`DumpAnalysis` reads ``meta.json`` from the dump's folder (or takes ``meta=``),
checks that the dump has the columns the measurement needs
(:class:`pylib.io.MissingColumnError` otherwise) and hands each frame to the subclass
as a :class:`pylib.io.Frame` in absolute SI coordinates.
"""
from __future__ import annotations

import csv
import json
import math
import os
import warnings

import numpy as np
from MDAnalysis.analysis.base import AnalysisBase

from . import io

_REQUIRED = object()


class DumpAnalysis(AnalysisBase):
    """Base of the capsph measurements.

    Subclasses set ``columns`` (extra dump columns read into ``Frame.data``),
    ``needs_velocity``, implement ``_prepare``/``_analyse(frame)``/``_conclude`` and
    ``save(outdir)``."""

    columns: tuple = io.DEFAULT_COLUMNS
    needs_velocity: bool = False

    def __init__(self, dump, meta: dict | None = None, columns=None, verbose=False, **kwargs):
        columns = tuple(self.columns if columns is None else columns)
        if isinstance(dump, (str, os.PathLike)):
            path = os.fspath(dump)
            if not os.path.exists(path):
                raise FileNotFoundError(f"{path}: no such dump")
            universe = None
        else:
            universe, path = dump, dump.trajectory.filename
        needed = ("id", "type", "x", "y", "z") + columns
        if self.needs_velocity:
            needed += ("vx", "vy", "vz")
        self._head = io.require_columns(path, needed)
        if universe is None:
            universe = io.universe(path, columns)
        self.dump_path = path
        self.run_dir = os.path.dirname(os.path.abspath(path))
        self.meta = dict(io.read_meta(self.run_dir) if meta is None else meta)
        self.universe = universe
        self._columns = columns
        self._times = io.read_times(self.run_dir)
        super().__init__(universe.trajectory, verbose=verbose, **kwargs)

    # -- meta.json ----------------------------------------------------------------
    def meta_value(self, key: str, default=_REQUIRED):
        """``meta[key]``; a clear :class:`KeyError` if absent and no default is given."""
        value = self.meta.get(key, default)
        if value is _REQUIRED:
            raise KeyError(f"{self.run_dir}/meta.json lacks key {key!r}, which "
                           f"{type(self).__name__} needs (it has {', '.join(sorted(self.meta))})")
        return value

    @property
    def L0(self) -> float:
        return float(self.meta_value("L0"))

    @property
    def liquid_types(self) -> list:
        return [int(t) for t in self.meta_value("liquid_types")]

    @property
    def solid_types(self) -> list:
        return [int(t) for t in self.meta_value("solid_types", [])]

    # -- frames -------------------------------------------------------------------
    def frame_at(self, index: int) -> io.Frame:
        """Frame ``index`` of the dump (0-based), independent of :meth:`run`."""
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="Reader has no dt information")
            ts = self._trajectory[index]
        return io.frame(self.universe, ts, self._head["lo"], self.meta.get("dt"), self._times)

    def liquid(self, frame: io.Frame) -> io.Frame:
        """The liquid particles of ``frame``; :class:`EmptySelectionError` if none."""
        liq = frame.of_types(self.liquid_types)
        if len(liq.ids) == 0:
            raise io.EmptySelectionError(
                f"{self.dump_path} step {frame.step}: no particle of liquid types "
                f"{self.liquid_types} (types present: {sorted(set(frame.types.tolist()))})")
        return liq

    def _single_frame(self):
        missing = [c for c in self._columns if c not in self._ts.data]
        if missing:
            raise io.MissingColumnError(f"{self.dump_path}: the universe was built without "
                                        f"column(s) {missing}; use pylib.io.universe(path, columns)")
        self._analyse(io.frame(self.universe, self._ts, self._head["lo"],
                               self.meta.get("dt"), self._times))

    def _analyse(self, frame: io.Frame):
        raise NotImplementedError

    def run(self, *args, **kwargs):
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message="Reader has no dt information")
            return super().run(*args, **kwargs)

    def _outdir(self, outdir):
        outdir = outdir or os.path.join(self.run_dir, "analysis")
        os.makedirs(outdir, exist_ok=True)
        return outdir


# -- convergence ------------------------------------------------------------------
def converged_mean(values, n_last: int = 5, rtol: float = 0.02, name: str = "value",
                   atol: float = 0.0):
    """Mean and standard error of the last ``n_last`` finite values of a time series.

    Raises :class:`pylib.io.NotConvergedError` if fewer than ``n_last`` values exist or
    their spread (max - min) exceeds ``rtol * |mean| + atol``."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if len(v) < n_last:
        raise io.NotConvergedError(f"{name}: {len(v)} frames, need at least {n_last} to judge convergence")
    tail = v[-n_last:]
    mean = float(tail.mean())
    spread = float(tail.max() - tail.min())
    if spread > rtol * abs(mean) + atol:
        raise io.NotConvergedError(
            f"{name} not converged: the last {n_last} frames spread over {spread:.4g} "
            f"(mean {mean:.4g}, allowed {rtol:.3g} relative + {atol:.3g}); run longer")
    err = float(tail.std(ddof=1) / math.sqrt(n_last)) if n_last > 1 else float("nan")
    return mean, err


# -- writing ------------------------------------------------------------------------
def _plain(value):
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def write_json(path: str, data: dict) -> str:
    """``data`` as JSON (numpy values converted, NaN/inf written as null)."""
    with open(path, "w") as fh:
        json.dump(_plain(data), fh, indent=1)
    return path


def write_csv(path: str, columns: dict) -> str:
    """Equal-length 1-D ``columns`` (name -> sequence) as a CSV with a header row."""
    names = list(columns)
    arrays = [np.asarray(columns[n]) for n in names]
    lengths = {len(a) for a in arrays}
    if len(lengths) > 1:
        raise ValueError(f"{path}: columns of unequal length {dict(zip(names, map(len, arrays)))}")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(names)
        for row in zip(*arrays):
            w.writerow([f"{v:.10g}" if isinstance(v, (float, np.floating)) else v for v in row])
    return path


def read_csv(path: str) -> dict:
    """A CSV written by :func:`write_csv` as name -> float array (non-numeric kept as str)."""
    with open(path) as fh:
        rows = list(csv.reader(fh))
    out = {}
    for k, name in enumerate(rows[0]):
        col = [r[k] for r in rows[1:]]
        try:
            out[name] = np.array([float(c) if c not in ("", "nan") else np.nan for c in col])
        except ValueError:
            out[name] = np.array(col)
    return out


def nanmean(a, axis=None):
    """``np.nanmean`` without the 'Mean of empty slice' warning (all-NaN gives NaN)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanmean(a, axis=axis)
