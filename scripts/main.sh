#!/usr/bin/env bash
# capsph main job: set up if needed, then the capillary tube (inputs/tube.in, thesis
# Chapter 5) and its analysis.  Runs the main_tube sweep - one shared equilibration on
# both cores, then advancing and receding at U = 20 mm/s with the interfacial viscous force
# (eta* = 0.15 Pa s, near no-slip, with the viscous default liquid) and without, two cases
# at a time, over twice the thesis's 1.2 mm travel (the receding meniscus needs ~1 mm to reach
# its plateau) - analyses every case from the start of its plateau and writes
# the angle-vs-Ca table and plot to runs/main/ (tube_table.csv, tube_angles_vs_ca.png).
# ~6 min on 2 cores the first time; a second run skips the finished cases (seconds).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$ROOT/scripts/setup.sh"
cd "$ROOT"
PY="$ROOT/.venv/bin/python"
"$PY" -m pylib sweep main_tube --jobs 2 --root runs/main
"$PY" -m pylib tube-table runs/main --t-start auto
echo "main job: table runs/main/tube_table.csv, plot runs/main/tube_angles_vs_ca.png"
