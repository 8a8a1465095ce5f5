"""``python -m pylib <scene> RUN_DIR [options]``: run one measurement on a run folder;
``python -m pylib sweep DEFINITION [options]``: run a set of cases (:mod:`pylib.sweep`).

Each sub-command reads ``RUN_DIR/<scene>.dump`` (or ``--dump``) and ``RUN_DIR/meta.json``,
writes CSV/JSON and PNG files into ``RUN_DIR/analysis/`` (or ``--out``) and prints a
one-line summary. Exit status 2 with a one-line message for a missing dump column, an
empty selection, a non-converged state, a missing file or meta.json key.
"""
from __future__ import annotations

import argparse
import os
import sys

from . import io


def _droplet(args):
    from .droplet import DropletProfile
    return DropletProfile(args.dump, pressure_column=args.pressure_column, f_bulk=args.f_bulk,
                          n_last=args.n_last, rtol=args.rtol)


def _poiseuille(args):
    from .poiseuille import PoiseuilleViscosity
    return PoiseuilleViscosity(args.dump, t_start=args.t_start, nbins=args.nbins)


def _channel(args):
    from .channel import ChannelProfile
    return ChannelProfile(args.dump, t_start=args.t_start, nbins=args.nbins)


def _slab(args):
    from .slab import SlabTension
    return SlabTension(args.run_dir)


def _sessile(args):
    from .contact_angle import SessileContactAngle
    return SessileContactAngle(args.dump, t_start=args.t_start, angular_bins=args.angular_bins)


def _tube(args):
    from .tube import TubeMeniscus, quasi_static_angle
    theta_s = args.theta_s
    if theta_s is None and args.theta_s_from:
        qs = quasi_static_angle(_dump_of(args.theta_s_from, "tube"), t_start=args.t_start)
        theta_s = qs["theta_mean"]
        print(f"quasi-static angle from {args.theta_s_from}: {theta_s:.2f} deg "
              f"({qs['n_frames']} frames)")
    return TubeMeniscus(args.dump, theta_s=theta_s, window=args.window, t_start=args.t_start)


def _bridge(args):
    from .bridge import BridgeRupture
    return BridgeRupture(args.dump, link=args.link, attach_dist=args.attach_dist,
                         min_satellite=args.min_satellite)


SCENES = {
    "droplet": (_droplet, "droplet in vacuum: roundness, profiles, gamma = dP R (Eq. 4.3)"),
    "poiseuille": (_poiseuille, "body-force Poiseuille flow: viscosity (Eq. 4.2 and curvature)"),
    "channel": (_channel, "gravity flow between plates: profile vs no-slip parabola, slip length"),
    "sessile": (_sessile, "sessile drop: static contact angle (circle fit)"),
    "slab": (_slab, "periodic slab: surface tension from the pressure-tensor anisotropy"),
    "tube": (_tube, "capillary tube: dynamic contact angles, v_t, Ca, power-law histogram"),
    "bridge": (_bridge, "liquid bridge: pieces, rupture, neck, transfer ratio, force"),
}


def _dump_of(run_dir: str, scene: str) -> str:
    path = os.path.join(run_dir, f"{scene}.dump")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no dump; give it with --dump")
    return path


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m pylib", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="scene", required=True, metavar="SCENE")
    for name, (_, help_) in SCENES.items():
        s = sub.add_parser(name, help=help_, description=help_)
        s.add_argument("run_dir", metavar="RUN_DIR", help="run folder with meta.json and the dump")
        s.add_argument("--dump", help=f"dump file (default RUN_DIR/{name}.dump)")
        s.add_argument("--out", help="output folder (default RUN_DIR/analysis)")
        s.add_argument("--start", type=int, help="first frame index")
        s.add_argument("--stop", type=int, help="frame index to stop before")
        s.add_argument("--step", type=int, help="use every STEP-th frame")
        s.add_argument("--quiet", action="store_true", help="no progress bar")
        if name == "droplet":
            s.add_argument("--pressure-column", default="v_P",
                           help="dump column of the pressure for dP (default v_P, the EOS pressure)")
            s.add_argument("--f-bulk", type=float, default=0.5, help="bulk region r < F R (default 0.5)")
            s.add_argument("--n-last", type=int, default=5, help="frames judged for convergence")
            s.add_argument("--rtol", type=float, default=0.05, help="allowed relative spread")
        if name in ("poiseuille", "channel", "sessile", "tube"):
            s.add_argument("--t-start", type=float, default=0.0,
                           help="leave out frames before this time (s)")
        if name in ("poiseuille", "channel"):
            s.add_argument("--nbins", type=int, default=40, help="profile bins across the channel")
        if name == "sessile":
            s.add_argument("--angular-bins", type=int, default=120, help="bins of the outermost-particle pick")
        if name == "tube":
            s.add_argument("--theta-s", type=float, help="quasi-static angle, deg")
            s.add_argument("--theta-s-from", metavar="SLOW_RUN_DIR",
                           help="take the quasi-static angle from a very slow run")
            s.add_argument("--window", type=int, default=5, help="frames of the v_t smoothing")
        if name == "bridge":
            s.add_argument("--link", type=float, default=1.5, help="cluster link distance, L0")
            s.add_argument("--attach-dist", type=float, default=2.0, help="attachment distance, L0")
            s.add_argument("--min-satellite", type=int, default=3, help="smallest satellite, particles")
    _add_sweep_parser(sub)
    t = sub.add_parser("tube-table", help="angle-vs-Ca table and plot of a set of tube runs",
                       description="angle-vs-Ca table and plot of the tube runs under ROOT "
                                   "(the layout of inputs/tube.in and the tube sweeps)")
    t.add_argument("root", metavar="ROOT", help="folder with equil.dump and the run folders")
    t.add_argument("--t-start", type=float, help="average after this time (s); default half the run")
    t.add_argument("--out", help="output folder (default ROOT)")
    b = sub.add_parser("bridge-table", help="rupture-mode and transfer-ratio table and plots of a set of bridge runs",
                       description="table of the bridge runs under ROOT (inputs/bridge.in and the bridge "
                                   "sweeps' layout): rupture mode at 3 mm and at the end, rupture gap, omega")
    b.add_argument("root", metavar="ROOT", help="folder holding the <mode>_U<U>_floor<floor> run folders")
    b.add_argument("--out", help="output folder (default ROOT)")
    return p


SWEEP_HELP = "run a sweep (a set of deck cases) in parallel, restartably; collect a results table"


def _add_sweep_parser(sub) -> None:
    from . import sweep
    s = sub.add_parser("sweep", help=SWEEP_HELP, description=sweep.__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    sweep.add_arguments(s)


def _run_analysis(args):
    """Build, run and save the measurement of parsed scene ``args``: (analysis, files)."""
    if args.scene != "slab":    # the slab analysis reads its time series, not a dump
        args.dump = args.dump or _dump_of(args.run_dir, args.scene)
    analysis = SCENES[args.scene][0](args)
    analysis.run(args.start, args.stop, args.step, verbose=not args.quiet)
    return analysis, analysis.save(args.out)


def analyse(scene: str, run_dir: str, options=()):
    """The measurement of ``scene`` on ``run_dir`` as the sub-command does it, with its
    command-line ``options`` (e.g. ``["--t-start", "0.001"]``): (analysis, files written).
    The sweep collection uses this; errors are raised, not turned into exit codes."""
    if scene not in SCENES:
        raise KeyError(f"no analysis {scene!r}; known: {', '.join(SCENES)}")
    return _run_analysis(parser().parse_args([scene, run_dir, *options]))


def _table_main(build, summary_line) -> int:
    """A table sub-command: ``build()`` writes the files; exit status 2 with a one-line
    message for a missing or unfinished run folder."""
    try:
        files = build()
    except (io.NotConvergedError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(summary_line(files))
    print(f"wrote {', '.join(sorted(files.values()))}")
    return 0


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    if args.scene == "sweep":
        return _sweep_main(args)
    if args.scene == "bridge-table":
        from . import bridge_table
        return _table_main(lambda: bridge_table.bridge_table(args.root, args.out), bridge_table.summary_line)
    if args.scene == "tube-table":
        from . import tube_table
        return _table_main(lambda: tube_table.tube_table(args.root, args.t_start, args.out),
                           tube_table.summary_line)
    try:
        analysis, files = _run_analysis(args)
    except (io.MissingColumnError, io.EmptySelectionError, io.NotConvergedError,
            FileNotFoundError, KeyError) as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"error: {msg}", file=sys.stderr)
        return 2
    print(analysis.summary_line())
    print(f"wrote {len(files)} files to {os.path.dirname(next(iter(files.values())))}")
    return 0


def _sweep_main(args) -> int:
    from . import sweep
    try:
        return sweep.main(args)
    except sweep.SweepError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
