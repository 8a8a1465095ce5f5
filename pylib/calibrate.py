"""Deprecated alias: ``python -m pylib.calibrate ARGS`` runs ``python -m pylib calibrate ARGS``.

The calibration itself is :mod:`pylib.studies.calibrate`."""
import runpy
import sys

if __name__ == "__main__":
    sys.argv[1:1] = ["calibrate"]
    runpy.run_module("pylib", run_name="__main__", alter_sys=True)
