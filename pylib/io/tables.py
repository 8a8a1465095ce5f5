"""Tables: LAMMPS text outputs (``fix ave/time``, ``fix print``) in, CSV and JSON out and in."""
from __future__ import annotations

import csv
import json
import math

import numpy as np

from .errors import DamagedFileError, MissingColumnError


def read_table(path: str, names) -> dict:
    """Numeric columns of a LAMMPS text output (``fix ave/time``, ``fix print``) by position.

    Lines starting with ``#`` are comments; ``names`` names the columns in order."""
    with open(path) as fh:
        rows = [line.split() for line in fh if line.strip() and not line.lstrip().startswith("#")]
    if not rows:
        raise ValueError(f"{path}: no data rows")
    try:
        data = np.array([[float(v) for v in r[:len(names)]] for r in rows], dtype=float)
    except ValueError as exc:
        raise DamagedFileError(f"{path}: a row is not numbers or is cut short ({exc})") from None
    if data.shape[1] < len(names):
        raise MissingColumnError(f"{path}: {data.shape[1]} columns, expected {len(names)}: {' '.join(names)}")
    return {name: data[:, k] for k, name in enumerate(names)}


def plain(value):
    """``value`` with numpy scalars and arrays as Python numbers and lists, NaN/inf as None."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [plain(v) for v in value]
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
        json.dump(plain(data), fh, indent=1)
    return path


def write_csv(path: str, columns: dict, digits: int = 10) -> str:
    """Equal-length 1-D ``columns`` (name -> sequence) as a CSV with a header row, floats
    to ``digits`` significant digits."""
    names = list(columns)
    arrays = [np.asarray(columns[n]) for n in names]
    lengths = {len(a) for a in arrays}
    if len(lengths) > 1:
        raise ValueError(f"{path}: columns of unequal length {dict(zip(names, map(len, arrays)))}")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(names)
        for row in zip(*arrays):
            w.writerow([f"{v:.{digits}g}" if isinstance(v, (float, np.floating)) else v for v in row])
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
