"""Where the liquid's first layer rests above a solid: one standoff or two (docs/calibration.md
"A core that reaches the standoff").

A liquid particle's standoff is its distance from the nearest solid surface, in spacings: the
plate's (``plate_top`` of a sessile run, y), a tube's walls (``x_wall_left``, ``x_wall_right``,
x) and its substrate (its solids' top row + L0/2, y).  The lattice puts the first layer at 0.5
L0; at rest it settles near 1.3 L0 (the **first** layer, 0.8 <= d < 1.8 L0), and on a wall whose
core does not reach that far the adhesion pulls particles into a **close** standoff below it
(d < 0.8 L0, ~0.35 L0).  :func:`layer_counts` counts both in a frame; :func:`run_row` averages
them over a run's last frames.

    python -m pylib.studies.standoff RUN_DIR [RUN_DIR ...] --out docs/data/wetting --name standoff

writes ``NAME.csv`` (one row a run: scene, size, wall, core, the counts and the close share) and
``NAME.png``.  The dump is the run's ``sessile.dump`` or ``equil.dump`` (the tube's static stage)
or ``tube.dump``, the first that exists."""
from __future__ import annotations

import argparse
import os

import numpy as np

from ..io import dump, read_csv, read_meta, write_csv
from ..report import plots

CLOSE = 0.8     # below this standoff (L0) a particle is in the close layer
FIRST = 1.8     # the first layer's upper bound (L0)
DUMPS = ("sessile.dump", "equil.dump", "tube.dump")


def standoffs(fr, meta: dict) -> np.ndarray:
    """Each liquid particle's distance to the nearest solid surface of the scene, in L0."""
    L0 = float(meta["L0"])
    liq = np.isin(fr.types, meta.get("liquid_types", [1]))
    x, y = fr.x[liq, 0], fr.x[liq, 1]
    if meta.get("scene") == "tube":
        sub = fr.types == int(meta.get("substrate_type", 3))
        ysub = fr.x[sub, 1].max() + 0.5 * L0
        d = np.minimum.reduce([x - float(meta["x_wall_left"]), float(meta["x_wall_right"]) - x, y - ysub])
    elif meta.get("scene") == "sessile":
        d = y - float(meta.get("plate_top", 0.0))
    else:
        raise ValueError(f"scene {meta.get('scene')!r}: standoffs are measured in sessile and tube runs")
    return d / L0


def layer_counts(fr, meta: dict) -> tuple:
    """(close, first): the liquid particles below CLOSE and in [CLOSE, FIRST) L0 of a solid."""
    d = standoffs(fr, meta)
    return int((d < CLOSE).sum()), int(((d >= CLOSE) & (d < FIRST)).sum())


def dump_of(run_dir: str) -> str:
    """The run's dump: the first of DUMPS that exists."""
    path = next((os.path.join(run_dir, n) for n in DUMPS if os.path.exists(os.path.join(run_dir, n))), None)
    if path is None:
        raise FileNotFoundError(f"{run_dir}: no {', '.join(DUMPS)}")
    return path


def run_row(run_dir: str, frames: int = 5) -> dict:
    """The counts averaged over a run's last ``frames`` frames, with the scene and the wall."""
    meta = read_meta(run_dir)
    last = list(dump.frames(dump_of(run_dir)))[-frames:]
    counts = np.array([layer_counts(fr, meta) for fr in last], float)
    close, first = counts.mean(0)
    size = meta.get("R0") if meta.get("scene") == "sessile" else meta.get("x_wall_right")
    return {"run": run_dir, "scene": meta.get("scene"), "size_mm": 1e3 * float(size), "wallbc": meta.get("wallbc"),
            "wallcoreh": float(meta.get("wallcoreh", 0.0)) if float(meta.get("wallcore", 0.0)) > 0 else 0.0,
            "alpha2": float(meta["alpha2"]), "t_end": last[-1].time, "close": close, "first": first,
            "close_share": close / (close + first) if close + first else float("nan")}


def run_series(run_dir: str) -> dict:
    """The counts in every frame of a run, with its angle where its analysis has one
    (``analysis/tube_meniscus.csv``'s theta_mean or ``analysis/sessile_angles.csv``'s theta)."""
    meta = read_meta(run_dir)
    t, close, first = [], [], []
    for fr in dump.frames(dump_of(run_dir)):
        c, f = layer_counts(fr, meta)
        t.append(fr.time), close.append(c), first.append(f)
    out = {"time": np.array(t), "close": np.array(close, float), "first": np.array(first, float)}
    for name, col in (("tube_meniscus.csv", "theta_mean"), ("sessile_angles.csv", "theta")):
        a = os.path.join(run_dir, "analysis", name)
        if os.path.exists(a):
            table = read_csv(a)
            if col in table and len(table[col]) == len(t):
                out["theta"] = np.asarray(table[col], float)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m pylib.studies.standoff", description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--frames", type=int, default=5, help="the last frames averaged")
    ap.add_argument("--out", default=".")
    ap.add_argument("--name", default="standoff")
    ap.add_argument("--series", action="store_true",
                    help="also NAME_series.png: the close share (and the angle) of each run against time")
    a = ap.parse_args(argv)
    rows = [run_row(r, a.frames) for r in a.runs]
    os.makedirs(a.out, exist_ok=True)
    cols = {k: [r[k] for r in rows] for k in rows[0]}
    csv_path = write_csv(os.path.join(a.out, a.name + ".csv"), cols, digits=6)
    fig, ax = plots.figure(size=(6.0, 3.6))
    labels = [f"{r['wallbc']} {r['scene']} {r['size_mm']:.1f} mm\nh_c {r['wallcoreh']:g} L0" for r in rows]
    ax.bar(range(len(rows)), [100 * r["close_share"] for r in rows], color=["C0" if r["wallcoreh"] > 0.6 else "C3" for r in rows])
    ax.set_xticks(range(len(rows)))
    ax.set_xticklabels(labels, fontsize=6, rotation=30, ha="right")
    ax.set_ylabel("close layer [% of the first layer]")
    png = plots.save(fig, os.path.join(a.out, a.name + ".png"))
    print(f"wrote {csv_path} and {png}")
    if a.series:
        fig, (top, bottom) = plots.figure(nrows=2, size=(6.0, 2.8))
        for r, label in zip(a.runs, labels):
            s = run_series(r)
            line, = top.plot(1e3 * s["time"], 100 * s["close"] / np.maximum(s["close"] + s["first"], 1), label=label.replace("\n", ", "))
            if "theta" in s:
                bottom.plot(1e3 * s["time"], s["theta"], color=line.get_color())
        top.set_ylabel("close layer [%]")
        top.legend(fontsize=6)
        bottom.set_xlabel("t [ms]")
        bottom.set_ylabel("angle [deg]")
        print(f"wrote {plots.save(fig, os.path.join(a.out, a.name + '_series.png'))}")


if __name__ == "__main__":
    main()
