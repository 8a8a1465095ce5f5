#!/usr/bin/env bash
# capsph main job: set up if needed, then the capillary tube (inputs/tube.in, thesis
# Chapter 5) and its analysis.  Runs the main_tube sweep - one shared equilibration on
# both cores, then advancing and receding at U = 20 mm/s with the interfacial viscous force
# (eta* = 0.15 Pa s, near no-slip, with the viscous default liquid) and without, two cases
# at a time, over the full 1.2 mm travel - analyses every case and writes
# the angle-vs-Ca table and plot to runs/main/ (tube_table.csv, tube_angles_vs_ca.png).
# ~3.5 min on 2 cores the first time (7 min on a shared machine); a second run skips the finished cases (seconds).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$ROOT/scripts/setup.sh"
cd "$ROOT"
PY="$ROOT/.venv/bin/python"
"$PY" -m pylib sweep main_tube --jobs 2 --root runs/main
"$PY" -m pylib tube-table runs/main
echo "main job: table runs/main/tube_table.csv, plot runs/main/tube_angles_vs_ca.png"
