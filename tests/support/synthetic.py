"""Synthetic run folders for the tests of pylib: a meta.json and a dump written as the decks
write them, with known answers."""
import numpy as np

from pylib import io

L0 = 2.5e-5
DROPLET_META = {"scene": "droplet", "L0": L0, "h": 3 * L0, "rho0": 1000.0, "c": 3.0, "B": 1285.7,
                "dt": 1e-6, "liquid_types": [1], "solid_types": [], "alpha1": 5.42e-4, "alpha2": 0.0,
                "etastar": 0.0, "eta": None, "gamma": None, "side": 2.6e-3}


def droplet_frames(gamma=0.3, R=25 * L0, nframes=5):
    """A lattice disc at bulk pressure gamma / R, ``nframes`` frames 100 steps apart."""
    k = np.arange(-30, 31) * L0
    X, Y = np.meshgrid(k, k)
    xy = np.column_stack([X.ravel(), Y.ravel()])
    xy = xy[np.hypot(*xy.T) <= R]
    n = len(xy)
    return [{"step": s, "pos": np.column_stack([xy, np.zeros(n)]), "vel": np.zeros((n, 3)),
             "c_rho": np.full(n, 1000.0), "v_P": np.full(n, gamma / R)} for s in range(0, 100 * nframes, 100)]


def make_droplet_run(tmp_path, gamma=0.3, R=25 * L0, columns=None, frames=None):
    """meta.json + droplet.dump in ``tmp_path`` (a pathlib.Path): :func:`droplet_frames`."""
    io.write_meta(str(tmp_path), DROPLET_META)
    kw = {} if columns is None else {"columns": columns}
    io.write_dump(str(tmp_path / "droplet.dump"), frames or droplet_frames(gamma, R),
                  (-1e-3, -1e-3, -L0 / 2), (1e-3, 1e-3, L0 / 2), boundary="ff ff pp", **kw)
    return tmp_path
