"""Reading what the decks write: LAMMPS custom dumps and ``times.txt``.

Every deck in ``inputs/`` writes into its output folder (``-var out DIR``):

``meta.json``
    the scene and model parameters (SI units), e.g. ``L0``, ``h``, ``rho0``, ``c``,
    ``dt``, ``liquid_types``, ``solid_types`` and scene geometry (:mod:`pylib.io.meta`);
``<scene>.dump``
    a LAMMPS custom dump, columns ``id type x y z vx vy vz c_rho v_P`` (density and
    EOS pressure), sorted by id;
``times.txt``
    ``step time`` for every dump frame (needed when dt is adaptive).

Dumps are read with MDAnalysis (``additional_columns`` for rho and P).  MDAnalysis
shifts the box to the origin; :func:`frame` returns absolute LAMMPS coordinates.

A damaged dump is an error that says what is wrong (:class:`DamagedFileError`): empty,
not a LAMMPS text dump, unreadable numbers, non-finite coordinates (naming the frame and
the particle).  A dump cut inside its last frame (a run still writing, or killed) is read
without that frame, with a :class:`DumpWarning` naming it (:func:`scan`).
"""
from __future__ import annotations

import os
import warnings
from dataclasses import dataclass

import numpy as np

from .errors import DamagedFileError, DumpWarning, MissingColumnError
from .meta import read_meta

DEFAULT_COLUMNS = ("c_rho", "v_P")
HEADER_LINES = 9


def dump_header(path: str) -> dict:
    """Columns and box bounds of the first frame of a LAMMPS text dump."""
    with open(path, errors="replace") as fh:
        lines = [fh.readline() for _ in range(HEADER_LINES)]
    if not lines[0]:
        raise DamagedFileError(f"{path}: empty dump (no frame was written; did the run start?)")
    if not lines[0].startswith("ITEM: TIMESTEP"):
        raise DamagedFileError(f"{path}: not a LAMMPS text dump (first line {lines[0][:60]!r}); "
                               "write it with 'dump custom' and no 'dump_modify time/units yes'")
    if not lines[8]:
        raise DamagedFileError(f"{path}: cut inside the header of its first frame; no frame to read")
    if not lines[8].startswith("ITEM: ATOMS"):
        raise DamagedFileError(f"{path}: triclinic or unexpected header: {lines[8][:60]!r}")
    try:
        lo = [float(lines[5 + d].split()[0]) for d in range(3)]
        hi = [float(lines[5 + d].split()[1]) for d in range(3)]
        natoms = int(lines[3])
    except (ValueError, IndexError):
        raise DamagedFileError(f"{path}: unreadable atom count or box bounds in the first frame's header") from None
    return {"columns": lines[8].split()[2:], "lo": np.array(lo), "hi": np.array(hi), "natoms": natoms}


@dataclass
class DumpIndex:
    """How many whole frames a dump holds, and what is left of a cut last frame."""
    path: str
    natoms: int
    n_frames: int                 # whole frames
    cut_step: int | None = None   # step of an incomplete last frame
    cut_lines: int = 0            # its atom lines present (of natoms)

    @property
    def note(self) -> str | None:
        """One line about the incomplete last frame, None if there is none."""
        if self.cut_step is None and not self.cut_lines:
            return None
        step = "?" if self.cut_step is None else self.cut_step
        return (f"{self.path}: the last frame (step {step}) is incomplete ({self.cut_lines} of "
                f"{self.natoms} atom lines); it was left out, {self.n_frames} whole frames read")


def scan(path: str, natoms: int | None = None) -> DumpIndex:
    """Count the whole frames of a dump of constant atom count (what MDAnalysis reads), and
    describe an incomplete last frame: :class:`DumpIndex`."""
    natoms = dump_header(path)["natoms"] if natoms is None else natoms
    per_frame = natoms + HEADER_LINES
    lines, last = 0, b"\n"
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 24), b""):
            lines += chunk.count(b"\n")
            last = chunk[-1:]
    partial = last != b"\n"                      # a last line cut before its newline
    n_frames, rest = divmod(lines, per_frame)    # newline-terminated lines
    index = DumpIndex(path, natoms, n_frames)
    if rest or partial:                          # a frame begun, not finished
        index.cut_lines = max(0, rest - HEADER_LINES)
        index.cut_step = _step_of_last_frame(path)
    return index


def _step_of_last_frame(path: str):
    """The step written in the header of the dump's last frame (None if unreadable)."""
    size = os.path.getsize(path)
    tail = 1 << 16
    with open(path, "rb") as fh:
        while True:
            fh.seek(max(0, size - tail))
            buf = fh.read()
            at = buf.rfind(b"ITEM: TIMESTEP")
            if at >= 0 or tail >= size:
                break
            tail *= 4
    if at < 0:
        return None
    parts = buf[at:].split(b"\n")
    try:
        return int(parts[1])
    except (IndexError, ValueError):
        return None


def check_dump(path: str) -> DumpIndex:
    """:func:`scan` a dump; a :class:`DumpWarning` for an incomplete last frame and a
    :class:`DamagedFileError` if not one whole frame is left."""
    index = scan(path)
    if index.n_frames == 0:
        raise DamagedFileError(f"{path}: not one whole frame ({index.cut_lines} of {index.natoms} "
                               "atom lines of the first); the run wrote too little or the file was cut")
    if index.note:
        warnings.warn(index.note, DumpWarning, stacklevel=2)
    return index


def require_columns(path: str, needed) -> dict:
    """Header of ``path``; :class:`MissingColumnError` if a needed column is absent."""
    head = dump_header(path)
    missing = [c for c in needed if c not in head["columns"]]
    if missing:
        raise MissingColumnError(
            f"{path}: the dump lacks column(s) {', '.join(missing)} (it has "
            f"{' '.join(head['columns'])}); dump them, e.g. 'dump ... custom N file id type "
            f"x y z vx vy vz c_rho v_P' with 'include inputs/include/physics/pressure.lmp'")
    return head


def universe(path: str, columns=DEFAULT_COLUMNS):
    """An MDAnalysis Universe of a capsph dump, with ``columns`` in ``ts.data``."""
    import MDAnalysis as mda

    require_columns(path, ("id", "type", "x", "y", "z") + tuple(columns))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")    # "Guessed all Masses to 1.0"
        try:
            return mda.Universe(path, format="LAMMPSDUMP", additional_columns=list(columns),
                                lammps_coordinate_convention="unscaled")
        except (ValueError, IndexError, EOFError) as exc:
            raise DamagedFileError(f"{path}: unreadable first frame ({exc})") from None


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


def check_finite(fr: Frame, path: str, index: int) -> Frame:
    """``fr`` if its coordinates and velocities are finite, else :class:`DamagedFileError`
    naming the frame and the first particle id that is not."""
    for what, values in (("coordinates", fr.x), ("velocities", fr.v)):
        bad = ~np.isfinite(values).all(axis=1)
        if bad.any():
            first = int(np.flatnonzero(bad)[0])
            shown = ", ".join(f"{v:.4g}" for v in values[first])
            raise DamagedFileError(
                f"{path}: frame {index} (step {fr.step}): particle id {int(fr.ids[first])} has "
                f"non-finite {what} ({shown}), {int(bad.sum())} particle(s) in all; "
                "the run went unstable before this frame")
    return fr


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
    """Iterate over the whole frames of a dump as :class:`Frame` objects."""
    head = dump_header(path)
    n_whole = check_dump(path).n_frames
    run_dir = os.path.dirname(os.path.abspath(path))
    try:
        dt = read_meta(run_dir).get("dt")
    except FileNotFoundError:
        dt = None
    times = read_times(run_dir)
    u = universe(path, columns)
    for index in range(*slice(start, stop, step).indices(n_whole)):
        yield check_finite(frame(u, u.trajectory[index], head["lo"], dt, times), path, index)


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
