"""Numbers without files: geometry of particle sets (:mod:`.geometry`), fits with
uncertainties (:mod:`.fit`), statistics of correlated series (:mod:`.stats`).  Imports only
:mod:`pylib.io` (for its error classes)."""
