#!/usr/bin/env bash
# capsph: set up if needed, then run the test suite (pytest).  Extra arguments go to pytest.
# It runs on CAPSPH_TEST_WORKERS workers (default: the cores, at most 4; pytest-xdist, one test
# file per worker); `bash scripts/test.sh -n 0` runs it in one process.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$ROOT/scripts/setup.sh"
cd "$ROOT"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
workers=${CAPSPH_TEST_WORKERS:-$(n=$(nproc); echo $(( n < 4 ? n : 4 )))}
exec "$ROOT/.venv/bin/python" -m pytest -q -n "$workers" --dist loadfile --no-loadscope-reorder "$@" tests
