"""``python -m pylib <sub-command> ...``: see :mod:`pylib.cli`."""
import sys

from .cli import main

sys.exit(main())
