"""capsph analysis package: reads LAMMPS dumps (MDAnalysis), measures, fits, plots, runs sweeps.

Layers, each importing only those below it (tests/unit/test_layers.py checks):

    io        dumps, meta.json, tables; the error classes
    core      geometry, fits with uncertainties, statistics
    measure   one MDAnalysis AnalysisBase per scene, the registry analyse(scene, run_dir, ...)
    report    the files (CSV/JSON, PNG) and summary line of each measurement
    studies   what combines many runs: tube table, bridge table, calibration
    sweep     sets of deck cases: definitions, status, launch, scheduling, mpi4py, collection
    cli       the command line, imported only by __main__ (python -m pylib ...)

One direction only (shared/ARCHITECTURE.md): analyses read files written by the decks in
``inputs/``; they never need a live LAMMPS.  Only :mod:`pylib.sweep` and the tests start it.
"""
__all__ = ["io", "core", "measure", "report", "studies", "sweep"]
