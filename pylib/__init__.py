"""capsph analysis layer: reads LAMMPS dumps (MDAnalysis), measures, fits, plots.

One direction only (docs/ARCHITECTURE): analyses read files written by the decks
in ``inputs/``; they never need a live LAMMPS.  Only :mod:`pylib.sweep` and the
tests start LAMMPS.
"""
__all__ = ["io", "analysis", "geometry", "fit", "plots", "droplet", "flow_profile", "poiseuille",
           "channel", "contact_angle", "tube", "bridge", "cli"]
