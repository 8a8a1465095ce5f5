"""Reading what the decks write: ``meta.json``, LAMMPS custom dumps, ``times.txt``.

Every deck in ``inputs/`` writes into its output folder (``-var out DIR``):

``meta.json``
    the scene and model parameters (SI units), e.g. ``L0``, ``h``, ``rho0``, ``c``,
    ``dt``, ``liquid_types``, ``solid_types`` and scene geometry;
``<scene>.dump``
    a LAMMPS custom dump, columns ``id type x y z vx vy vz c_rho v_P`` (density and
    EOS pressure), sorted by id;
``times.txt``
    ``step time`` for every dump frame (needed when dt is adaptive).

Dumps are read with MDAnalysis (``additional_columns`` for rho and P).  MDAnalysis
shifts the box to the origin; :func:`frame` returns absolute LAMMPS coordinates.
"""
from __future__ import annotations

import json
import os
import warnings
from dataclasses import dataclass

import numpy as np

DEFAULT_COLUMNS = ("c_rho", "v_P")


class MissingColumnError(ValueError):
    """A dump lacks a column an analysis needs."""


class EmptySelectionError(ValueError):
    """A selection (e.g. the bulk of a droplet) holds no particle."""


class NotConvergedError(RuntimeError):
    """The state analysed is not converged enough for the measurement asked."""


def read_meta(run_dir: str) -> dict:
    """The ``meta.json`` of a run folder (or of the folder of a dump file)."""
    if os.path.isfile(run_dir):
        run_dir = os.path.dirname(run_dir)
    path = os.path.join(run_dir, "meta.json")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no meta.json; was this folder written by a capsph deck?")
    with open(path) as fh:
        return json.load(fh)


def dump_header(path: str) -> dict:
    """Columns and box bounds of the first frame of a LAMMPS text dump."""
    with open(path) as fh:
        lines = [fh.readline() for _ in range(9)]
    if not lines[0].startswith("ITEM: TIMESTEP"):
        raise ValueError(f"{path}: not a LAMMPS text dump (first line {lines[0]!r}); "
                         "write it with 'dump custom' and no 'dump_modify time/units yes'")
    lo = [float(lines[5 + d].split()[0]) for d in range(3)]
    hi = [float(lines[5 + d].split()[1]) for d in range(3)]
    if not lines[8].startswith("ITEM: ATOMS"):
        raise ValueError(f"{path}: triclinic or unexpected header: {lines[8]!r}")
    cols = lines[8].split()[2:]
    return {"columns": cols, "lo": np.array(lo), "hi": np.array(hi),
            "natoms": int(lines[3])}


def require_columns(path: str, needed) -> dict:
    """Header of ``path``; :class:`MissingColumnError` if a needed column is absent."""
    head = dump_header(path)
    missing = [c for c in needed if c not in head["columns"]]
    if missing:
        raise MissingColumnError(
            f"{path}: the dump lacks column(s) {', '.join(missing)} (it has "
            f"{' '.join(head['columns'])}); dump them, e.g. 'dump ... custom N file id type "
            f"x y z vx vy vz c_rho v_P' with 'include inputs/include/pressure.lmp'")
    return head


def universe(path: str, columns=DEFAULT_COLUMNS):
    """An MDAnalysis Universe of a capsph dump, with ``columns`` in ``ts.data``."""
    import MDAnalysis as mda

    require_columns(path, ("id", "type", "x", "y", "z") + tuple(columns))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")    # "Guessed all Masses to 1.0"
        return mda.Universe(path, format="LAMMPSDUMP", additional_columns=list(columns),
                            lammps_coordinate_convention="unscaled")


@dataclass
class Frame:
    """One dump frame as numpy arrays in absolute LAMMPS coordinates (SI)."""
    step: int
    time: float
    ids: np.ndarray
    types: np.ndarray
    x: np.ndarray          # (n, 3)
    v: np.ndarray          # (n, 3)
    data: dict             # extra columns by name, e.g. data['c_rho']

    def select(self, mask) -> "Frame":
        return Frame(self.step, self.time, self.ids[mask], self.types[mask], self.x[mask],
                     self.v[mask], {k: val[mask] for k, val in self.data.items()})

    def of_types(self, types) -> "Frame":
        return self.select(np.isin(self.types, list(types)))

    @property
    def rho(self):
        return self.data["c_rho"]

    @property
    def pressure(self):
        return self.data["v_P"]


def read_times(run_dir: str) -> dict:
    """``{step: time}`` from ``times.txt`` if the run wrote one, else ``{}``."""
    path = os.path.join(run_dir, "times.txt")
    out = {}
    if os.path.exists(path):
        for line in open(path):
            parts = line.split()
            if len(parts) >= 2 and not line.startswith("#"):
                out[int(float(parts[0]))] = float(parts[1])
    return out


def frame(u, ts, lo, dt=None, times=None) -> Frame:
    """The current frame ``ts`` of universe ``u`` as a :class:`Frame`.

    ``lo`` is the box lower corner from :func:`dump_header` (MDAnalysis moved it to 0);
    the time comes from ``times`` (``{step: time}``) or ``step * dt``."""
    step = int(ts.data.get("step", ts.frame))
    if times and step in times:
        t = times[step]
    elif dt is not None:
        t = step * dt
    else:
        t = float("nan")
    atoms = u.atoms
    extra = {k: np.asarray(ts.data[k], dtype=float).copy() for k in ts.data
             if k not in ("dt", "step", "time")}
    vel = atoms.velocities.copy() if ts.has_velocities else np.zeros_like(atoms.positions)
    return Frame(step, t, atoms.ids.copy(), atoms.types.astype(int), atoms.positions.astype(float) + lo,
                 vel.astype(float), extra)


def frames(path: str, columns=DEFAULT_COLUMNS, start=None, stop=None, step=None):
    """Iterate over the frames of a dump as :class:`Frame` objects."""
    head = dump_header(path)
    run_dir = os.path.dirname(os.path.abspath(path))
    try:
        dt = read_meta(run_dir).get("dt")
    except FileNotFoundError:
        dt = None
    times = read_times(run_dir)
    u = universe(path, columns)
    for ts in u.trajectory[start:stop:step]:
        yield frame(u, ts, head["lo"], dt, times)


def write_meta(run_dir: str, meta: dict) -> str:
    """Write ``meta`` as ``run_dir/meta.json`` (used by tests and by converters)."""
    os.makedirs(run_dir, exist_ok=True)
    path = os.path.join(run_dir, "meta.json")
    with open(path, "w") as fh:
        json.dump(meta, fh, indent=1)
    return path


def write_dump(path: str, frame_dicts, lo, hi, boundary="pp ff pp",
               columns=("id", "type", "x", "y", "z", "vx", "vy", "vz") + DEFAULT_COLUMNS) -> str:
    """Write frames as a LAMMPS custom text dump, the format the decks write.

    ``frame_dicts`` is an iterable of dicts with ``step`` and one array per column
    (``x``, ``y``, ``z`` ... may be given together as ``pos`` (n, 3) and ``vx`` ...
    as ``vel`` (n, 3)); ``id`` defaults to 1..n and ``type`` to 1.  Rows are
    written sorted by id, as ``dump_modify sort id`` does."""
    with open(path, "w") as fh:
        for fr in frame_dicts:
            cols = dict(fr)
            n = len(cols["pos"]) if "pos" in cols else len(cols["x"])
            for key, names in (("pos", ("x", "y", "z")), ("vel", ("vx", "vy", "vz"))):
                if key in cols:
                    arr = np.asarray(cols.pop(key), dtype=float)
                    for d, name in enumerate(names):
                        cols[name] = arr[:, d]
            cols.setdefault("id", np.arange(1, n + 1))
            cols.setdefault("type", np.ones(n, dtype=int))
            order = np.argsort(cols["id"])
            fh.write(f"ITEM: TIMESTEP\n{int(cols.get('step', 0))}\n"
                     f"ITEM: NUMBER OF ATOMS\n{n}\nITEM: BOX BOUNDS {boundary}\n")
            for d in range(3):
                fh.write(f"{lo[d]:.16e} {hi[d]:.16e}\n")
            fh.write("ITEM: ATOMS " + " ".join(columns) + "\n")
            table = [np.asarray(cols[c])[order] if c in cols else np.zeros(n) for c in columns]
            for row in zip(*table):
                fh.write(" ".join(str(int(v)) if c in ("id", "type") else repr(float(v))
                                  for c, v in zip(columns, row)) + "\n")
    return path


def read_table(path: str, names) -> dict:
    """Numeric columns of a LAMMPS text output (``fix ave/time``, ``fix print``) by position.

    Lines starting with ``#`` are comments; ``names`` names the columns in order."""
    with open(path) as fh:
        rows = [line.split() for line in fh if line.strip() and not line.lstrip().startswith("#")]
    if not rows:
        raise ValueError(f"{path}: no data rows")
    data = np.array([[float(v) for v in r[:len(names)]] for r in rows], dtype=float)
    if data.shape[1] < len(names):
        raise MissingColumnError(f"{path}: {data.shape[1]} columns, expected {len(names)}: {' '.join(names)}")
    return {name: data[:, k] for k, name in enumerate(names)}
