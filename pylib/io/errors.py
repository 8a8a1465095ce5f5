"""What can be wrong with the files an analysis reads, as exception and warning classes.

The command line (``python -m pylib``) turns each error into one line on stderr and exit
status 2; the library raises them.
"""


class MissingColumnError(ValueError):
    """A dump lacks a column an analysis needs."""


class EmptySelectionError(ValueError):
    """A selection (e.g. the bulk of a droplet) holds no particle."""


class NotConvergedError(RuntimeError):
    """The state analysed is not converged enough for the measurement asked."""


class DamagedFileError(ValueError):
    """A dump, meta.json or table is empty, truncated, unreadable or holds non-finite numbers."""


class DumpWarning(UserWarning):
    """Something in a dump was left out (e.g. an incomplete last frame); the analysis went on."""
