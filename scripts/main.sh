#!/usr/bin/env bash
# capsph main job: set up if needed, then run the main scene and its analysis.
# (Until the capillary tube lands, the main scene is the shear-wave deck.)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$ROOT/scripts/setup.sh"
cd "$ROOT"
mkdir -p runs/shear_wave
lmp -in inputs/shear_wave.in -log runs/shear_wave/log.lammps
