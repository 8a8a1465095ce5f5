"""The schema of ``meta.json``: the type, sign and range of every field the decks write
(inputs/include/setup/meta.lmp and each deck's ``scene_meta``/``stage_meta``), and the
agreement of its geometry with the dump's own box.

A field that is present must be valid; a field that is absent is the analysis's business
(:meth:`pylib.measure.base.DumpAnalysis.meta_value` names it).  Fields the schema does not
know are left alone (a newer deck may add some).  Every violation is one
:class:`pylib.io.DamagedFileError` naming the file, the field, its value and what is allowed:
the command line turns it into one line and exit status 2.

Before this, ``"L0": true`` or ``-1e-4`` gave misleading geometry errors, ``"eta": "fast"`` a
numpy traceback, and ``"x_wall_right": 1.2`` (1000x too large) an angle of 150 deg with exit 0.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import DamagedFileError


@dataclass(frozen=True)
class Number:
    """A finite JSON number (not a boolean) with optional bounds; ``null`` allowed if ``nullable``."""
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False          # lo < value (else lo <= value)
    integer: bool = False
    nullable: bool = False
    what: str = ""

    def problem(self, value) -> str | None:
        if value is None:
            return None if self.nullable else "is null"
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            return "is not a finite number"
        if self.integer and value != int(value):
            return "is not a whole number"
        if self.lo is not None and (value <= self.lo if self.lo_open else value < self.lo):
            return f"must be {'>' if self.lo_open else '>='} {self.lo:g}"
        if self.hi is not None and value > self.hi:
            return f"must be <= {self.hi:g}"
        return None

    def allowed(self) -> str:
        parts = [self.what or ("a whole number" if self.integer else "a number")]
        if self.lo is not None:
            parts.append(f"{'>' if self.lo_open else '>='} {self.lo:g}")
        if self.hi is not None:
            parts.append(f"<= {self.hi:g}")
        return " ".join(parts) + (" or null" if self.nullable else "")


@dataclass(frozen=True)
class Word:
    """A JSON string among ``words``."""
    words: tuple

    def problem(self, value) -> str | None:
        if not isinstance(value, str):
            return "is not a string"
        return None if value in self.words else "is not one of the allowed words"

    def allowed(self) -> str:
        return "one of " + ", ".join(repr(w) for w in self.words)


@dataclass(frozen=True)
class Types:
    """A JSON list of particle types (whole numbers >= 1)."""

    def problem(self, value) -> str | None:
        if not isinstance(value, list):
            return "is not a list of particle types"
        if any(isinstance(t, bool) or not isinstance(t, int) or t < 1 for t in value):
            return "holds something that is not a particle type"
        return None

    def allowed(self) -> str:
        return "a list of particle types (whole numbers >= 1)"


@dataclass(frozen=True)
class OneOf:
    """Any of ``rules`` (a field two scenes use differently: the bridge's mode is a word, the
    oscillating drop's a number)."""
    rules: tuple

    def problem(self, value) -> str | None:
        whys = [r.problem(value) for r in self.rules]
        return None if any(w is None for w in whys) else whys[0]

    def allowed(self) -> str:
        return " or ".join(r.allowed() for r in self.rules)


def positive(what="a number"):
    return Number(0.0, lo_open=True, what=what)


def nonnegative(what="a number"):
    return Number(0.0, what=what)


REAL = Number(what="a position or number (m)")
LENGTH = positive("a length (m)")
TIME = nonnegative("a time (s)")

SCHEMA = {
    # the model (setup/meta.lmp)
    "L0": LENGTH, "h": LENGTH, "L0ref": LENGTH,
    "rho0": positive("a density (kg/m3)"), "rhoeq": positive("a density (kg/m3)"),
    "c": positive("a speed (m/s)"), "B": nonnegative("a pressure (Pa)"), "dt": positive("a time step (s)"),
    "m0": positive("a mass per depth (kg/m)"),
    "kernel": Number(0, 2, integer=True, what="a kernel code (0 gaussian, 1 wendland2, 2 cubic)"),
    "floor": Number(0, 1, integer=True, what="0 or 1"),
    "floor_mode": Word(("yes", "no", "reset")),
    "av": nonnegative(), "avL": nonnegative(), "psi": Number(0.0, 1.0),
    "alpha1": nonnegative("an energy (J)"), "alpha2": nonnegative("an energy (J)"),
    "a1": nonnegative("an energy (J)"), "a2": nonnegative("an energy (J)"),
    "alpha2top": nonnegative("an energy (J)"), "alpha2bot": nonnegative("an energy (J)"),
    "ipfC": nonnegative(), "ipfD": nonnegative(), "ipfh1": positive(), "ipfh2": positive(),
    "wallK": nonnegative("m2/s2"), "wallb": nonnegative(), "wallhw": positive("h_w / L0"),
    "wallcore": nonnegative(), "wallcoreh": positive("h_c / L0"), "walltau": positive("a time (s)"),
    "walldry": Number(-1.0, what="a pressure (Pa), -1: the rest pressure"),
    "skinz": Number(-0.5, 0.5, what="the skins' z / L0"),
    "wallsph": Word(("yes", "no")), "wallskin": Word(("yes", "no")), "wallbc": Word(("mirror", "rest", "adami", "follow", "follow_type")),
    "etastar": nonnegative("a viscosity (Pa s)"), "Ls": Number(-1.0, what="a slip length (m), -1: none"),
    "zeta": nonnegative("a friction (Pa s)"),
    "eta": Number(0.0, lo_open=True, nullable=True, what="a viscosity (Pa s)"),
    "gamma": Number(0.0, lo_open=True, nullable=True, what="a surface tension (N/m)"),
    # the scenes and stages (the decks' scene_meta, stage_meta)
    "scene": Word(("tube", "bridge", "rise", "channel", "couette", "droplet", "oscillation", "poiseuille",
                   "sessile", "slab", "shear_wave")),
    "liquid_types": Types(), "solid_types": Types(), "skin_types": Types(),
    "top_types": Types(), "bottom_types": Types(), "moving_types": Types(),
    "substrate_type": Number(1, integer=True, what="a particle type"),
    "direction": Word(("advancing", "receding", "equilibrium")),
    "mode": OneOf((Word(("top", "both", "equilibrium")), Number(0, integer=True, what="a mode number"))),
    "U": nonnegative("a speed (m/s)"), "duration": TIME, "tdamp": TIME, "alpha2_start": nonnegative("an IPF strength (J)"), "taudamp": TIME, "tequil": TIME,
    "tramp": TIME, "travel": LENGTH, "g": Number(what="an acceleration (m/s2)"),
    "skip_layers": nonnegative("layers"), "R0": LENGTH, "side": LENGTH, "w": LENGTH,
    "plate_thickness": LENGTH, "Wout": LENGTH, "Lx": LENGTH, "h0": nonnegative("a height (m)"),
    "gap0": LENGTH, "gapmax": LENGTH, "gapmode": LENGTH,
    "vnoise": nonnegative("a speed (m/s)"), "seed": Number(0, integer=True, what="a seed"),
    "nx": Number(1, integer=True), "ny": Number(1, integer=True),
    "x_wall_left": REAL, "x_wall_right": REAL, "x_wall_lo": REAL, "x_wall_hi": REAL,
    "y_wall_lo": REAL, "y_wall_hi": REAL, "plate_top": REAL, "y_plate_bottom": REAL,
    "y_plate_top": REAL, "y_substrate": REAL,
}

# pairs (low, high) of positions that must be in that order
ORDERED = (("x_wall_left", "x_wall_right"), ("x_wall_lo", "x_wall_hi"), ("y_wall_lo", "y_wall_hi"),
           ("y_plate_bottom", "y_plate_top"), ("gap0", "gapmax"))
# positions along x (0) or y (1), which must lie in the dump's box
POSITIONS = {"x_wall_left": 0, "x_wall_right": 0, "x_wall_lo": 0, "x_wall_hi": 0, "y_wall_lo": 1,
             "y_wall_hi": 1, "plate_top": 1, "y_plate_bottom": 1, "y_plate_top": 1, "y_substrate": 1}


def check_meta(meta: dict, path: str = "meta.json") -> dict:
    """``meta`` if every field the schema knows is valid; else :class:`DamagedFileError` for the
    first that is not (its name, value and what is allowed)."""
    for key, rule in SCHEMA.items():
        if key not in meta:
            continue
        why = rule.problem(meta[key])
        if why:
            raise DamagedFileError(f"{path}: {key} = {meta[key]!r} {why}: it must be {rule.allowed()}; "
                                   "rerun the deck or repair the file")
    for lo, hi in ORDERED:
        if lo in meta and hi in meta and not meta[lo] < meta[hi]:
            raise DamagedFileError(f"{path}: {lo} = {meta[lo]!r} must be below {hi} = {meta[hi]!r}; "
                                   "rerun the deck or repair the file")
    return meta


def check_geometry(meta: dict, lo, hi, path: str = "meta.json", dump: str = "the dump") -> None:
    """The positions of ``meta`` (walls, plates, substrate) lie within the dump's box
    ``lo``..``hi`` (a margin of 10 % of the box edge), and the box spans at least two spacings;
    else :class:`DamagedFileError` (a meta.json written for another run, or edited)."""
    for key, axis in POSITIONS.items():
        if key not in meta or meta[key] is None:
            continue
        edge = float(hi[axis] - lo[axis])
        margin = 0.1 * edge
        if not (lo[axis] - margin <= meta[key] <= hi[axis] + margin):
            name = "xy"[axis]
            raise DamagedFileError(
                f"{path}: {key} = {meta[key]!r} lies outside the box of {dump} ({name} from "
                f"{lo[axis]:.6g} to {hi[axis]:.6g} m); was meta.json written for another run, or "
                "in other units? Rerun the deck or repair the file")
    L0 = meta.get("L0")
    if L0 is not None:
        for axis in (0, 1):
            if hi[axis] - lo[axis] < 2.0 * L0:
                raise DamagedFileError(
                    f"{path}: L0 = {L0!r} is more than half the box of {dump} along {'xy'[axis]} "
                    f"({hi[axis] - lo[axis]:.6g} m); was meta.json written for another run?")
