"""``python -m pylib <scene> RUN_DIR``: see :mod:`pylib.cli`."""
import sys

from .cli import main

sys.exit(main())
